//! Where a run's objects come from: the shipped library or another folder (`--objects`),
//! loaded by scenario, and recorded in run.json relative to the shipped library when it is
//! the shipped one, so a run folder resumes from any clone.
//!
//! `--objects DIR` is a library root holding blocks/ and novel/ for the paper's six
//! scenarios, and the user's own set (one URDF, or one subfolder holding a URDF, per kind)
//! for custom-normal, custom-medium and custom-dense. `--target-kind` fixes which kind is
//! the target (any scenario; recorded in run.json).
use crate::objects::{LoadOptions, ObjectKind};
use crate::sim::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::path::PathBuf;

/// An object library root holding blocks/ and novel/ folders of URDF files, or a user's set.
#[derive(Clone, Debug, Default)]
pub struct ObjectSource {
    /// The library root (paper scenarios) or the set folder (custom scenarios); None: the
    /// shipped `objects/`.
    pub root: Option<PathBuf>,
    /// The only kind drawn as the target (None: drawn from every kind on the table).
    pub target_kind: Option<String>,
    /// How the URDFs are read (exact collision meshes or automatic decomposition).
    pub load: LoadOptions,
}

impl ObjectSource {
    /// The set folder as recorded in run manifests.
    pub fn manifest_dir(&self, scenario: Scenario) -> PathBuf {
        match (&self.root, scenario.is_custom()) {
            (None, _) => PathBuf::from(crate::objects::LIBRARY_FOLDER).join(scenario.object_set()),
            (Some(root), false) => absolute(root).join(scenario.object_set()),
            (Some(root), true) => absolute(root),
        }
    }

    /// The set folder the kinds of `scenario` are read from.
    pub fn set_dir(&self, scenario: Scenario) -> Result<PathBuf> {
        match (&self.root, scenario.is_custom()) {
            (None, true) => bail!("{scenario} drops your own objects: name their folder with --objects DIR (one URDF, or one subfolder holding a URDF, per kind)"),
            (None, false) => Ok(crate::objects::library_dir().join(scenario.object_set())),
            (Some(root), true) => Ok(root.clone()),
            (Some(root), false) => {
                let dir = root.join(scenario.object_set());
                if !dir.is_dir() {
                    bail!(
                        "{}: no {}/ folder. For the paper's scenarios --objects names a library root holding blocks/ and novel/; a set of your own kinds runs as custom-normal, custom-medium or custom-dense",
                        root.display(),
                        scenario.object_set()
                    );
                }
                Ok(dir)
            }
        }
    }

    /// The kinds of the scenario's object set (loader warnings printed once, to stderr), with
    /// only `target_kind` drawn as the target when it is set.
    pub fn load(&self, scenario: Scenario) -> Result<Vec<ObjectKind>> {
        let dir = self.set_dir(scenario)?;
        let what = if scenario.is_custom() { format!("the object set {}", dir.display()) } else { format!("the '{}' object set", scenario.object_set()) };
        let mut kinds = crate::objects::load_set_with(&dir, &self.load).with_context(|| format!("loading {what} (--objects)"))?;
        for w in kinds.iter().flat_map(|k| &k.warnings) {
            eprintln!("warning: {w}");
        }
        restrict_target(&mut kinds, self.target_kind.as_deref()).with_context(|| format!("--target-kind, in {what}"))?;
        Ok(kinds)
    }
}

impl ObjectSource {
    /// Whether `--objects` names a set of kinds (no blocks/ or novel/ inside) rather than a
    /// library root.
    pub fn is_set_folder(&self) -> bool {
        self.root.as_ref().is_some_and(|d| !d.join("blocks").is_dir() && !d.join("novel").is_dir())
    }

    /// The kinds `collect` and the training commands work on: the library's blocks/, or the
    /// set `--objects` names when it is a set folder (objects/household for the 6gn
    /// baseline's household data, or a set of the user's own).
    pub fn training_kinds(&self) -> Result<Vec<ObjectKind>> {
        self.load(if self.is_set_folder() { Scenario::CustomNormal } else { Scenario::BlockNormal })
    }
}

/// One line of `clutterbench scenarios`.
pub struct ScenarioCount {
    /// The scenario.
    pub scenario: Scenario,
    /// Kinds in its set (None: a custom scenario without a set of the user's own).
    pub kinds: Option<usize>,
}

impl ObjectSource {
    /// Every scenario with the number of kinds it drops. `root` is a library root for the
    /// paper's six and a set of the user's own for the custom three: counted is whichever
    /// it is (the shipped library for the paper's six when it is a user's set).
    pub fn scenario_counts(&self) -> Result<Vec<ScenarioCount>> {
        let custom = self.is_set_folder();
        let paper = if custom { ObjectSource { root: None, ..self.clone() } } else { self.clone() };
        let mut out = Vec::new();
        for scenario in Scenario::ALL {
            out.push(ScenarioCount { scenario, kinds: Some(paper.load(scenario)?.len()) });
        }
        for scenario in Scenario::EVERY.into_iter().filter(|s| s.is_custom()) {
            out.push(ScenarioCount { scenario, kinds: if custom { Some(self.load(scenario)?.len()) } else { None } });
        }
        Ok(out)
    }
}

/// Marks every kind but `target` as never the target; an unknown name lists the set's kinds.
pub fn restrict_target(kinds: &mut [ObjectKind], target: Option<&str>) -> Result<()> {
    let Some(target) = target else { return Ok(()) };
    if !kinds.iter().any(|k| k.name == target) {
        let names: Vec<&str> = kinds.iter().map(|k| k.name.as_str()).collect();
        bail!("no kind '{target}' in the set; its kinds are: {}", names.join(", "));
    }
    for k in kinds.iter_mut() {
        k.targetable = k.name == target;
    }
    Ok(())
}

fn absolute(p: &std::path::Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}
