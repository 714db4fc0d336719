//! `clutterbench report`: a folder of runs (`RUNS/<planner>/<scenario>/`, every folder with a
//! summary.csv, as `table` reads them) as one page to browse, DIR/index.html, with
//! - the success table (from the summary.csv files, as `table` makes it);
//! - the success chart, plots/success.svg and .png;
//! - the scenario strip, scenes/strip.png: trial 0 of each scenario;
//! - per cell, the first trials (failures first), cells/<planner>/<scenario>/trial_NNNN.png:
//!   the scene re-built from the trial's recorded seed and rendered by the planner's camera
//!   (settled, not executed), with the executed grasp drawn over it.
//!
//! Planners meet the same scenes (a trial's seed depends on the run's seed, the scenario
//! and the index), so each distinct scene is built and rendered once for every cell.
use super::recorded::RecordedRun;
use super::tables;
use crate::harness::running::records::CleanCounts;
use crate::harness::running::records::TrialRecord;
use crate::imaging;
use crate::objects::ObjectKind;
use crate::outcome::Outcome;
use crate::report::bars::success_bars;
use crate::report::html::{self, Entry, Gallery};
use crate::report::pictures::{strip, trial_picture, View};
use crate::sim::camera::{render, CameraConfig};
use anyhow::{anyhow, bail, Context, Result};
use rayon::prelude::*;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// How the report is made.
#[derive(Clone, Debug)]
pub struct ReportOptions {
    /// Trials shown per cell (failures first).
    pub per_cell: usize,
    /// Width of the pictures, about, in pixels (the camera rendered at twice that, cut to the
    /// workspace); the height keeps the camera's aspect.
    pub image_width: usize,
    /// Planner row order; planners not listed follow.
    pub order: Vec<String>,
    /// Worker threads building and rendering scenes.
    pub jobs: usize,
    /// The page's heading.
    pub title: String,
    /// Accept runs of one label with different weights (noted under the table).
    pub allow_mixed_weights: bool,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions { per_cell: 12, image_width: 320, order: Vec::new(), jobs: 1, title: "clutterbench report".into(), allow_mixed_weights: false }
    }
}

/// What was written.
#[derive(Clone, Debug)]
pub struct ReportSummary {
    /// DIR/index.html.
    pub index: PathBuf,
    /// Cells (run folders) in the table.
    pub cells: usize,
    /// Trial pictures written.
    pub pictures: usize,
    /// Distinct scenes built and rendered.
    pub scenes: usize,
    /// What could not be shown, and why.
    pub notes: Vec<String>,
}

/// One scene to render: the same for every run with the same set, settling and camera.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct SceneKey {
    objects: PathBuf,
    scenario: String,
    seed: u64,
    settle: String,
    size: (usize, usize),
}

/// One run folder of the report.
struct Cell {
    planner: String,
    scenario: String,
    dir: PathBuf,
    run: std::result::Result<RecordedRun, String>,
}

impl Cell {
    fn key(&self, row: &TrialRecord, width: usize) -> Option<SceneKey> {
        let run = self.run.as_ref().ok()?;
        Some(SceneKey { objects: run.objects_dir(), scenario: run.scenario.name().into(), seed: row.seed, settle: serde_json::to_string(&run.settle).ok()?, size: picture_size(&run.camera, width) })
    }

    /// The trials to show: failures first, then successes, each by index.
    fn shown(&self, n: usize) -> Vec<&TrialRecord> {
        let Ok(run) = &self.run else { return Vec::new() };
        let mut rows: Vec<&TrialRecord> = run.rows.iter().collect();
        rows.sort_by_key(|r| (r.outcome == Outcome::Success, r.trial));
        rows.truncate(n);
        rows
    }
}

/// The rendered size for pictures about `width` wide: twice that, since the workspace cut
/// keeps about half the camera's width.
fn picture_size(camera: &CameraConfig, width: usize) -> (usize, usize) {
    let w = 2 * width.max(16);
    (w, (w * camera.height / camera.width.max(1)).max(12))
}

/// A file-name-safe form of a planner or scenario name.
fn file_part(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '.' { c } else { '_' }).collect()
}

/// Builds the scene of `row` in `run`, renders the planner's camera at `size` and cuts the
/// picture to the workspace.
fn render_scene(run: &RecordedRun, row: &TrialRecord, kinds: &[ObjectKind], size: (usize, usize)) -> Result<View> {
    let scene = run.scene(row, kinds)?;
    let mut data = scene.settled_data();
    let cfg = CameraConfig { width: size.0, height: size.1, noise: None, ..run.camera };
    let f = render(&mut data, &scene.layout, &cfg, &mut crate::rng::stream(0))?;
    let full = View {
        intrinsics: f.intrinsics,
        world_from_camera: f.world_from_camera,
        rgb: f.rgb,
        instance_mask: f.instance_mask,
        targets: scene.target_instances.clone(),
        target_kind: scene.target_kind_name().to_string(),
    };
    Ok(full.workspace())
}

fn outcomes(rows: &[TrialRecord]) -> Vec<(Outcome, usize)> {
    Outcome::ALL.iter().map(|&o| (o, rows.iter().filter(|r| r.outcome == o).count())).filter(|(_, n)| *n > 0).collect()
}

/// `clutterbench report`: [`write_report`] over a folder that no unfinished merge left.
pub fn write_finished_report(runs_dir: &Path, out_dir: &Path, options: &ReportOptions) -> Result<ReportSummary> {
    super::refuse_unfinished(runs_dir)?;
    write_report(runs_dir, out_dir, options)
}

/// Writes the report of the runs under `runs_dir` into `out_dir` (see the module docs).
/// A run folder whose trials cannot be shown (an older run.json, a missing object set, a
/// scene that no longer builds) keeps its table cell; its gallery says why.
pub fn write_report(runs_dir: &Path, out_dir: &Path, options: &ReportOptions) -> Result<ReportSummary> {
    if options.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let files = super::find_summaries(runs_dir)?;
    let table_options = tables::TableOptions { order: options.order.clone(), allow_mixed_weights: options.allow_mixed_weights };
    let (table, origins) = tables::table_of_runs(&files, &table_options)?;
    let mut cells = Vec::new();
    for f in &files {
        let dir = f.parent().unwrap_or(runs_dir).to_path_buf();
        for row in tables::read_summaries(std::slice::from_ref(f))? {
            cells.push(Cell { planner: row.planner, scenario: row.scenario, run: RecordedRun::open(&dir).map_err(|e| format!("{e:#}")), dir: dir.clone() });
        }
    }
    // Table order: scenarios across, planners down; galleries planner by planner.
    let rank = |c: &Cell| (table.planners().iter().position(|p| *p == c.planner), table.scenarios().iter().position(|s| *s == c.scenario));
    cells.sort_by_key(rank);

    // Every distinct scene: the trials shown, and trial 0 of the first run of each scenario.
    let width = options.image_width;
    let mut wanted: BTreeMap<SceneKey, (&Cell, &TrialRecord)> = BTreeMap::new();
    for c in &cells {
        for row in c.shown(options.per_cell) {
            wanted.entry(c.key(row, width).expect("shown rows come from readable runs")).or_insert((c, row));
        }
    }
    let mut strip_keys = Vec::new();
    for sc in table.scenarios() {
        let first = cells.iter().filter(|c| &c.scenario == sc).find_map(|c| Some((c, c.run.as_ref().ok()?.trial(0).ok()?)));
        if let Some((c, row)) = first {
            let key = c.key(row, width).expect("a readable run");
            wanted.entry(key.clone()).or_insert((c, row));
            strip_keys.push((sc.clone(), key));
        }
    }
    let mut kinds: HashMap<PathBuf, std::result::Result<Vec<ObjectKind>, String>> = HashMap::new();
    for (key, (c, _)) in &wanted {
        if !kinds.contains_key(&key.objects) {
            let run = c.run.as_ref().expect("a readable run");
            kinds.insert(key.objects.clone(), run.load_kinds().map_err(|e| format!("{e:#}")));
        }
    }

    let total = wanted.len();
    eprintln!("report: {} cells, {total} distinct scenes to build and render ({} jobs)", cells.len(), options.jobs);
    let done = AtomicUsize::new(0);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(options.jobs).build().map_err(|e| anyhow!("starting {} worker threads: {e}", options.jobs))?;
    let jobs: Vec<(&SceneKey, &(&Cell, &TrialRecord))> = wanted.iter().collect();
    let views: HashMap<SceneKey, std::result::Result<View, String>> = pool.install(|| {
        jobs.par_iter()
            .with_max_len(1)
            .map(|(key, (c, row))| {
                let t = Instant::now();
                let run = c.run.as_ref().expect("a readable run");
                let view = match &kinds[&key.objects] {
                    Ok(k) => render_scene(run, row, k, key.size).map_err(|e| format!("{e:#}")),
                    Err(e) => Err(e.clone()),
                };
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                eprintln!("  [{n}/{total}] {} seed {}: {:.1} s", key.scenario, key.seed, t.elapsed().as_secs_f64());
                ((*key).clone(), view)
            })
            .collect()
    });

    let mut notes = Vec::new();
    let mut pictures = 0;
    let mut galleries = Vec::new();
    for c in &cells {
        let cell_dir = PathBuf::from("cells").join(file_part(&c.planner)).join(file_part(&c.scenario));
        let provenance = origins.iter().find(|o| o.dir == c.dir && o.label == c.planner).map(|o| o.summary());
        let mut g = Gallery {
            planner: c.planner.clone(),
            scenario: c.scenario.clone(),
            run_dir: c.dir.display().to_string(),
            trials: 0,
            outcomes: Vec::new(),
            entries: Vec::new(),
            clean: None,
            provenance,
            note: None,
        };
        match &c.run {
            Err(e) => {
                g.note = Some(format!("no pictures: {e}"));
                notes.push(format!("{}: {e}", c.dir.display()));
            }
            Ok(run) => {
                g.trials = run.rows.len();
                g.outcomes = outcomes(&run.rows);
                let clean = CleanCounts::of(&run.rows);
                g.clean = clean.clean_successes.zip(clean.co_lifted).map(|(a, b)| (a as usize, b as usize));
                std::fs::create_dir_all(out_dir.join(&cell_dir)).with_context(|| format!("creating {}", out_dir.join(&cell_dir).display()))?;
                for row in c.shown(options.per_cell) {
                    let mut entry = Entry {
                        trial: row.trial,
                        seed: row.seed,
                        outcome: row.outcome,
                        score: row.score,
                        disturb_mean_mm: row.disturb_mean_mm,
                        disturb_max_mm: row.disturb_max_mm,
                        disturb_moved: row.disturb_moved,
                        image: None,
                        note: None,
                    };
                    match &views[&c.key(row, width).expect("a readable run")] {
                        Err(e) => {
                            entry.note = Some(format!("no picture: {e}"));
                            notes.push(format!("{} trial {}: {e}", c.dir.display(), row.trial));
                        }
                        Ok(view) => {
                            if view.target_kind != row.target_kind {
                                entry.note = Some(format!("the rebuilt scene's target is '{}', the recorded one '{}': other code made this run", view.target_kind, row.target_kind));
                            }
                            let grasp = row.executed_grasp().map(|g| g.0);
                            let rgb = trial_picture(view, grasp.as_ref(), row.outcome);
                            let rel = cell_dir.join(format!("trial_{:04}.png", row.trial));
                            imaging::write_rgb(&out_dir.join(&rel), view.intrinsics.width, view.intrinsics.height, &rgb)?;
                            entry.image = Some(rel.to_string_lossy().replace('\\', "/"));
                            pictures += 1;
                        }
                    }
                    g.entries.push(entry);
                }
            }
        }
        galleries.push(g);
    }

    let plots = out_dir.join("plots");
    std::fs::create_dir_all(&plots).with_context(|| format!("creating {}", plots.display()))?;
    success_bars(&table, "success per scenario").write(&plots, "success")?;
    let tiles: Vec<(String, &View)> = strip_keys.iter().filter_map(|(sc, key)| Some((sc.clone(), views[key].as_ref().ok()?))).collect();
    let same_size: Vec<(String, &View)> =
        tiles.iter().filter(|t| tiles.first().is_some_and(|f| (f.1.intrinsics.width, f.1.intrinsics.height) == (t.1.intrinsics.width, t.1.intrinsics.height))).cloned().collect();
    let strip_file = if same_size.is_empty() {
        None
    } else {
        std::fs::create_dir_all(out_dir.join("scenes")).with_context(|| format!("creating {}", out_dir.join("scenes").display()))?;
        let (w, h, rgb) = strip(&same_size);
        imaging::write_rgb(&out_dir.join("scenes/strip.png"), w, h, &rgb)?;
        Some("scenes/strip.png")
    };
    // Named relative to the page when they lie beside it, so the text stays true when the
    // folder is copied (`make publish` copies out/SUITE to results/SUITE).
    let shown = match runs_dir.strip_prefix(out_dir) {
        Ok(rel) if rel.as_os_str().is_empty() => ".".to_string(),
        Ok(rel) => format!("{}/", rel.display()),
        Err(_) => runs_dir.display().to_string(),
    };
    let subtitle = format!("{} run folders under {shown}; pictures re-rendered from the recorded trial seeds.", cells.len());
    let page = html::page(&html::Page { title: &options.title, subtitle: &subtitle, table: &table, chart: Some("plots/success"), strip: strip_file, galleries: &galleries });
    let index = out_dir.join("index.html");
    crate::report::write_atomic(&index, page.as_bytes())?;
    Ok(ReportSummary { index, cells: cells.len(), pictures, scenes: total, notes })
}
