//! The runner: trials in parallel (rayon, one MjData per worker), appended to trials.csv as
//! they finish, summary.csv rewritten after every trial, and resume: rerunning the same
//! command into the same folder keeps finished trials and runs only the missing ones.
//!
//! A trial whose simulation fails ([`SimError`]: a diverging settle, a MuJoCo instability
//! warning) is a `sim_error` row with its message in errors.log, and the run goes on. Any
//! other error (planner, I/O) ends the run: it is a bug or the user's to fix.
use super::progress::Progress;
use super::records::{append_error, read_trials, summarize, write_file, write_summary, TrialRecord, TrialWriter};
use super::trial::{run_trial, trial_seed, TrialContext};
use crate::objects::ObjectKind;
use crate::planner::{PlanConfig, Planner};
use crate::report::table::SummaryRow;
use crate::sim::camera::CameraConfig;
use crate::sim::error::SimError;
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

/// Runs trial `i`; a simulation failure becomes a `sim_error` row and its message.
fn trial_row(ctx: &TrialContext<'_>, i: u64) -> Result<(TrialRecord, Option<String>)> {
    match run_trial(ctx, i) {
        Ok(rec) if rec.outcome == Outcome::SimError => Ok((rec, Some("MuJoCo flagged an instability while executing the grasp".to_string()))),
        Ok(rec) => Ok((rec, None)),
        Err(e) if e.downcast_ref::<SimError>().is_some() => {
            let mut rec = TrialRecord::new(ctx.scenario.name(), ctx.planner.name(), i, trial_seed(ctx.base_seed, ctx.scenario, i));
            rec.set_outcome(Outcome::SimError);
            Ok((rec, Some(format!("{e:#}"))))
        }
        Err(e) => Err(e),
    }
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
    let errors_path = req.out.join("errors.log");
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
            let (rec, error) = trial_row(&ctx, i)?;
            let mut s = sink.lock().map_err(|_| anyhow!("a worker panicked"))?;
            // The message before the row: a crash between the two repeats a line, never loses one.
            if let Some(message) = error {
                append_error(&errors_path, rec.trial, rec.seed, &message)?;
            }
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

    fn temp(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("cb_runner_{tag}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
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

    #[test]
    fn a_trial_whose_settling_diverges_is_a_sim_error_row_and_the_run_goes_on() {
        // A real divergence: a fourth kind whose inertia (1e-11 kg m^2) is about 10^6 times too
        // small for its 38 g. In some scenes a contact torque gives it an acceleration MuJoCo
        // flags as bad (mjWARN_BADQACC); with seed 7 trials 1 and 2 diverge, 0 and 3 do not.
        let mut spinner = test_kinds::boxed("spinner", [0.02, 0.02, 0.02], [0.6, 0.6, 0.1, 1.0]);
        spinner.inertia = [1e-11, 1e-11, 1e-11, 0.0, 0.0, 0.0];
        let mut kinds = test_kinds::three();
        kinds.push(spinner);
        let planner = by_name("random").unwrap();
        let out = temp("diverge");
        let s = run(&request(planner.as_ref(), &kinds, &out, 4, 1)).unwrap();
        assert_eq!(s.trials, 4);
        let rows = outcome_columns(&out);
        let failed: Vec<u64> = rows.iter().filter(|r| r.3 == Outcome::SimError).map(|r| r.0).collect();
        assert!(!failed.is_empty(), "no trial diverged: the test no longer tests anything");
        assert!(rows.iter().any(|r| r.0 > failed[0] && r.3 != Outcome::SimError), "no trial ran on after a divergence: {rows:?}");
        for r in rows.iter().filter(|r| r.3 == Outcome::SimError) {
            assert_eq!((r.2.as_str(), r.5), ("", None), "a scene that never settled has no target and no settling figures");
        }
        let log = std::fs::read_to_string(out.join("errors.log")).unwrap();
        let lines: Vec<&str> = log.lines().skip(1).collect();
        assert_eq!(lines.len(), failed.len(), "{log}");
        for (line, t) in lines.iter().zip(&failed) {
            assert!(line.starts_with(&format!("{t}\t")) && line.contains("unstable while settling") && line.contains("bad qacc"), "{line}");
        }
        // A resume keeps the failed rows: the same seed would fail the same way.
        run(&request(planner.as_ref(), &kinds, &out, 4, 1)).unwrap();
        assert_eq!(outcome_columns(&out), rows);
        assert_eq!(std::fs::read_to_string(out.join("errors.log")).unwrap(), log);
        let _ = std::fs::remove_dir_all(&out);
    }
}
