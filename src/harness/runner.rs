//! The runner: trials in parallel (rayon, one MjData per worker), appended to trials.csv as
//! they finish, summary.csv rewritten after every trial, and resume: rerunning the same
//! command into the same folder keeps finished trials and runs only the missing ones.
use super::progress::Progress;
use super::records::{read_trials, summarize, write_file, write_summary, TrialRecord, TrialWriter};
use super::trial::{run_trial, TrialContext};
use crate::objects::ObjectKind;
use crate::planner::{PlanConfig, Planner};
use crate::report::table::SummaryRow;
use crate::sim::camera::CameraConfig;
use crate::sim::execute::{ExecConfig, Outcome};
use crate::sim::scenario::Scenario;
use crate::sim::scene::SettleConfig;
use anyhow::{anyhow, bail, Context, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What defines a run's results. Two commands with equal manifests produce identical
/// outcome columns; `--trials` and `--jobs` are not part of it (trial seeds do not depend on
/// the count, and jobs never change an outcome), so a run can be extended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Planner name.
    pub planner: String,
    /// Scenario name.
    pub scenario: String,
    /// Base seed S0.
    pub seed: u64,
    /// Candidates per target instance.
    pub candidates: usize,
    /// Image width.
    pub width: usize,
    /// Image height.
    pub height: usize,
    /// Depth noise on.
    pub noise: bool,
    /// Object set folder.
    pub objects: String,
    /// Crate version that wrote the run.
    pub version: String,
}

/// A run request.
pub struct RunRequest<'a> {
    /// The planner.
    pub planner: &'a dyn Planner,
    /// Scenario.
    pub scenario: Scenario,
    /// Trials 0..n.
    pub trials: u64,
    /// Base seed.
    pub seed: u64,
    /// Output folder.
    pub out: PathBuf,
    /// Worker threads.
    pub jobs: usize,
    /// Planner settings.
    pub plan: PlanConfig,
    /// Camera settings.
    pub camera: CameraConfig,
    /// The object set.
    pub kinds: &'a [ObjectKind],
    /// Where the set was loaded from.
    pub objects_dir: PathBuf,
}

fn check_manifest(path: &Path, want: &Manifest) -> Result<()> {
    if !path.exists() {
        return write_file(path, (serde_json::to_string_pretty(want)? + "\n").as_bytes());
    }
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let have: Manifest = serde_json::from_str(&text).with_context(|| format!("{} is not a clutterbench run manifest", path.display()))?;
    if &have != want {
        let mut diffs = Vec::new();
        let (a, b) = (serde_json::to_value(&have)?, serde_json::to_value(want)?);
        for (k, v) in b.as_object().expect("object") {
            if a.get(k) != Some(v) {
                diffs.push(format!("{k}: folder has {}, command asks {}", a.get(k).map(|x| x.to_string()).unwrap_or_default(), v));
            }
        }
        bail!(
            "{} holds a run made with different arguments ({}); rerun with the same arguments to resume, or choose another --out",
            path.parent().unwrap_or(path).display(),
            diffs.join("; ")
        );
    }
    Ok(())
}

/// Runs (or resumes) the trials and returns the summary of trials 0..`trials`.
pub fn run(req: &RunRequest<'_>) -> Result<SummaryRow> {
    if req.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    std::fs::create_dir_all(&req.out).with_context(|| format!("creating output folder {}", req.out.display()))?;
    let manifest = Manifest {
        planner: req.planner.name().to_string(),
        scenario: req.scenario.name().to_string(),
        seed: req.seed,
        candidates: req.plan.candidates_per_instance,
        width: req.camera.width,
        height: req.camera.height,
        noise: req.camera.noise.is_some(),
        objects: req.objects_dir.display().to_string(),
        version: env!("CARGO_PKG_VERSION").to_string(),
    };
    check_manifest(&req.out.join("run.json"), &manifest)?;
    let trials_path = req.out.join("trials.csv");
    let summary_path = req.out.join("summary.csv");
    let existing = read_trials(&trials_path)?;
    let done: std::collections::BTreeSet<u64> = existing.iter().map(|r| r.trial).collect();
    let todo: Vec<u64> = (0..req.trials).filter(|i| !done.contains(i)).collect();

    let ctx = TrialContext {
        scenario: req.scenario,
        base_seed: req.seed,
        kinds: req.kinds,
        planner: req.planner,
        plan: req.plan,
        camera: req.camera,
        settle: SettleConfig::default(),
        exec: ExecConfig::default(),
    };
    let label = format!("{} on {}", req.planner.name(), req.scenario);
    let in_range = existing.iter().filter(|r| r.trial < req.trials);
    let progress = Progress::new(label, req.trials, in_range.clone().count() as u64, in_range.filter(|r| r.success == 1).count() as u64);
    struct Sink {
        writer: TrialWriter,
        rows: Vec<TrialRecord>,
        progress: Progress,
    }
    let sink = Mutex::new(Sink { writer: TrialWriter::open(&trials_path)?, rows: existing, progress });
    let (scenario, planner) = (req.scenario.name(), req.planner.name());
    if let Ok(s) = sink.lock() {
        write_summary(&summary_path, &summarize(scenario, planner, &s.rows, req.trials))?;
    }
    let pool = rayon::ThreadPoolBuilder::new().num_threads(req.jobs).build().map_err(|e| anyhow!("starting {} worker threads: {e}", req.jobs))?;
    pool.install(|| {
        todo.par_iter().with_max_len(1).try_for_each(|&i| -> Result<()> {
            let rec = run_trial(&ctx, i)?;
            let mut s = sink.lock().map_err(|_| anyhow!("a worker panicked"))?;
            s.writer.append(&rec)?;
            let ok = rec.outcome == Outcome::Success;
            s.rows.push(rec);
            let summary = summarize(scenario, planner, &s.rows, req.trials);
            write_summary(&summary_path, &summary)?;
            s.progress.finish_trial(ok);
            Ok(())
        })
    })?;
    let s = sink.into_inner().map_err(|_| anyhow!("a worker panicked"))?;
    s.progress.finish();
    Ok(summarize(scenario, planner, &s.rows, req.trials))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::by_name;
    use crate::sim::scene::test_kinds;

    fn request<'a>(planner: &'a dyn Planner, kinds: &'a [ObjectKind], out: &Path, trials: u64, jobs: usize) -> RunRequest<'a> {
        RunRequest {
            planner,
            scenario: Scenario::BlockNormal,
            trials,
            seed: 7,
            out: out.to_path_buf(),
            jobs,
            plan: PlanConfig { candidates_per_instance: 20 },
            camera: CameraConfig { width: 160, height: 120, ..Default::default() },
            kinds,
            objects_dir: PathBuf::from("test"),
        }
    }

    fn outcome_columns(dir: &Path) -> Vec<(u64, u64, String, Outcome, Option<usize>, Option<u8>)> {
        let mut rows: Vec<_> = read_trials(&dir.join("trials.csv"))
            .unwrap()
            .into_iter()
            .map(|r| (r.trial, r.seed, r.target_kind, r.outcome, r.chosen_instance, r.scene_at_rest))
            .collect();
        rows.sort_by_key(|r| r.0);
        rows
    }

    #[test]
    fn jobs_do_not_change_outcomes_and_runs_resume() {
        let kinds = test_kinds::three();
        let planner = by_name("random").unwrap();
        let tmp = std::env::temp_dir().join(format!("cb_runner_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        let (a, b, c) = (tmp.join("a"), tmp.join("b"), tmp.join("c"));
        let sa = run(&request(planner.as_ref(), &kinds, &a, 4, 1)).unwrap();
        run(&request(planner.as_ref(), &kinds, &b, 4, 2)).unwrap();
        assert_eq!(sa.trials, 4);
        assert_eq!(outcome_columns(&a), outcome_columns(&b));
        // Interrupted run: two trials, then a crash mid-row, then resume to four.
        run(&request(planner.as_ref(), &kinds, &c, 2, 1)).unwrap();
        let path = c.join("trials.csv");
        let mut text = std::fs::read_to_string(&path).unwrap();
        text.push_str("block-normal,random,9,123,cu");
        std::fs::write(&path, text).unwrap();
        let sc = run(&request(planner.as_ref(), &kinds, &c, 4, 2)).unwrap();
        assert_eq!(sc.trials, 4);
        assert_eq!(outcome_columns(&a), outcome_columns(&c));
        // Rerunning a finished run adds nothing.
        run(&request(planner.as_ref(), &kinds, &c, 4, 1)).unwrap();
        assert_eq!(read_trials(&path).unwrap().len(), 4);
        // Asking for fewer trials than the folder holds: the summary counts only those.
        let s2 = run(&request(planner.as_ref(), &kinds, &c, 2, 1)).unwrap();
        assert_eq!(s2.trials, 2);
        let summary = std::fs::read_to_string(c.join("summary.csv")).unwrap();
        assert!(summary.lines().nth(1).unwrap().starts_with("block-normal,random,2,"), "{summary}");
        assert_eq!(read_trials(&path).unwrap().len(), 4, "rows beyond --trials stay in trials.csv");
        // Different arguments into the same folder are refused, naming the difference.
        let mut other = request(planner.as_ref(), &kinds, &c, 4, 1);
        other.seed = 8;
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("seed"), "{err}");
        assert!(summary.starts_with("scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms\n"), "{summary}");
        let _ = std::fs::remove_dir_all(&tmp);
    }
}
