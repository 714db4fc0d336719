//! A finished run folder read back: the configurations its run.json recorded, its trial rows,
//! and any trial's settled scene rebuilt from the recorded seed (a scene is a function of
//! scenario, seed, object set and settling rules alone). Replays and the report start here.
use crate::harness::running::manifest::Manifest;
use crate::harness::running::records::{read_trials, TrialRecord};
use crate::harness::running::split::TrialSeeds;
use crate::objects::ObjectKind;
use crate::sim::camera::CameraConfig;
use crate::sim::execute::ExecConfig;
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// One run folder: run.json's settings and trials.csv's rows.
pub struct RecordedRun {
    /// The folder.
    pub dir: PathBuf,
    /// run.json.
    pub manifest: Manifest,
    /// Its scenario.
    pub scenario: Scenario,
    /// The camera the planner saw through.
    pub camera: CameraConfig,
    /// The settling rules.
    pub settle: SettleConfig,
    /// The execution settings.
    pub exec: ExecConfig,
    /// The finished trials, in file order.
    pub rows: Vec<TrialRecord>,
}

impl RecordedRun {
    /// Reads `dir`/run.json and `dir`/trials.csv.
    pub fn open(dir: &Path) -> Result<RecordedRun> {
        let path = dir.join("run.json");
        let text = std::fs::read_to_string(&path).with_context(|| format!("reading {} (is {} a run folder?)", path.display(), dir.display()))?;
        let manifest: Manifest = serde_json::from_str(&text).with_context(|| format!("{} is not a run manifest of this clutterbench (an older version made it?)", path.display()))?;
        let scenario: Scenario = manifest.scenario.parse().with_context(|| format!("{}: scenario", path.display()))?;
        let unreadable = |name: &str| format!("{}: its '{name}' settings do not read as this version's", path.display());
        let camera = serde_json::from_value(manifest.camera.clone()).with_context(|| unreadable("camera"))?;
        let settle = serde_json::from_value(manifest.settle.clone()).with_context(|| unreadable("settle"))?;
        let exec = serde_json::from_value(manifest.exec.clone()).with_context(|| unreadable("exec"))?;
        let rows = read_trials(&dir.join("trials.csv"))?;
        Ok(RecordedRun { dir: dir.to_path_buf(), manifest, scenario, camera, settle, exec, rows })
    }

    /// The object set folder: run.json records the shipped library relative to the crate
    /// (`objects/<set>`) and any other as an absolute path.
    pub fn objects_dir(&self) -> PathBuf {
        let p = PathBuf::from(&self.manifest.objects);
        if p.is_absolute() {
            return p;
        }
        let library = crate::objects::library_dir();
        library.parent().map(|root| root.join(&p)).unwrap_or(p)
    }

    /// Loads the object set.
    pub fn load_kinds(&self) -> Result<Vec<ObjectKind>> {
        let dir = self.objects_dir();
        let mut kinds = crate::objects::load_set(&dir).with_context(|| format!("loading the object set {} of {}", dir.display(), self.dir.display()))?;
        crate::harness::running::object_source::restrict_target(&mut kinds, self.manifest.target_kind.as_deref()).with_context(|| format!("{}: its target_kind", self.dir.display()))?;
        Ok(kinds)
    }

    /// The row of trial `index`.
    pub fn trial(&self, index: u64) -> Result<&TrialRecord> {
        self.rows.iter().find(|r| r.trial == index).with_context(|| format!("{} has no trial {index} in trials.csv ({} rows)", self.dir.display(), self.rows.len()))
    }

    /// Builds and settles the scene of `row` from its seed, as its trial did.
    pub fn scene(&self, row: &TrialRecord, kinds: &[ObjectKind]) -> Result<Scene> {
        let expected = TrialSeeds { split: self.manifest.split, seed: self.manifest.seed }.trial(self.scenario, row.trial);
        if row.seed != expected {
            bail!(
                "{}: trial {} has seed {}, but run.json's seed {} ({} split) gives {expected}; the folder mixes runs",
                self.dir.display(),
                row.trial,
                row.seed,
                self.manifest.seed,
                self.manifest.split
            );
        }
        Scene::build(self.scenario, row.seed, kinds.to_vec(), &self.settle).with_context(|| format!("rebuilding the scene of trial {} (seed {})", row.trial, row.seed))
    }
}
