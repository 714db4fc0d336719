//! The runner: trials in parallel (rayon, one MjData per worker), appended to trials.csv as
//! they finish, summary.csv rewritten after every trial, and resume: rerunning the same
//! command into the same folder keeps finished trials and runs only the missing ones. A run
//! covers a [`TrialSet`]: trials 0..n, or one shard's slice of them (`suite --shard`).
//!
//! A trial whose simulation fails ([`SimError`]: a diverging settle, a MuJoCo instability
//! warning) is a `sim_error` row with its message in errors.log, and the run goes on. Any
//! other error (planner, I/O) ends the run: it is a bug or the user's to fix.
use super::manifest::{self, Manifest};
use super::progress::Progress;
use super::records::{append_error, drop_torn_tail, read_trials, summarize, write_summary, TrialRecord, TrialWriter};
use super::scene_cache::SceneCache;
use super::split::TrialSeeds;
use super::trial::{run_trial, TrialContext};
use super::trial_set::TrialSet;
use crate::objects::ObjectKind;
use crate::outcome::Outcome;
use crate::planner::memo::StageMemo;
use crate::planner::{PlanConfig, Planner, PlannerFailure};
use crate::report::table::SummaryRow;
use crate::sim::camera::CameraConfig;
use crate::sim::error::SimError;
use crate::sim::execute::ExecConfig;
use crate::sim::scenario::Scenario;
use crate::sim::scene::SettleConfig;
use anyhow::{anyhow, bail, Context, Result};
use rayon::prelude::*;
use std::path::PathBuf;
use std::sync::Mutex;

/// A run request.
pub struct RunRequest<'a> {
    /// The planner.
    pub planner: &'a dyn Planner,
    /// The planner's name in trials.csv, summary.csv and tables when not its own (a suite's
    /// label, `run --label`).
    pub label: Option<String>,
    /// Scenario.
    pub scenario: Scenario,
    /// The trials: 0..n, or a shard's slice of them.
    pub trials: TrialSet,
    /// Where the trial seeds come from (split and base seed).
    pub seeds: TrialSeeds,
    /// Output folder.
    pub out: PathBuf,
    /// Worker threads.
    pub jobs: usize,
    /// Planner settings.
    pub plan: PlanConfig,
    /// Camera settings.
    pub camera: CameraConfig,
    /// Settling rules.
    pub settle: SettleConfig,
    /// Grasp execution settings.
    pub exec: ExecConfig,
    /// The object set.
    pub kinds: &'a [ObjectKind],
    /// Where the set was loaded from.
    pub objects_dir: PathBuf,
    /// Resume even when the folder's run.json differs (recorded in run.json).
    pub force_resume: bool,
    /// Write each trial's ranked candidates to OUT/candidates/trial_NNNN.csv.
    pub save_candidates: bool,
    /// Settled scenes shared with the other pairs of a suite (None: settle every scene).
    pub scenes: Option<&'a SceneCache>,
    /// Stages shared with the other pairs of a suite (None: every planner computes its own).
    pub memo: Option<&'a StageMemo>,
}

impl RunRequest<'_> {
    /// The planner's name in the rows: the label, or the planner's own name.
    pub fn row_name(&self) -> &str {
        self.label.as_deref().unwrap_or(self.planner.name())
    }

    /// The manifest this request would write.
    pub fn manifest(&self) -> Result<Manifest> {
        Ok(Manifest {
            planner: self.planner.name().to_string(),
            planner_config: self.planner.config(),
            label: Some(self.row_name()).filter(|l| *l != self.planner.name()).map(str::to_string),
            weights: crate::provenance::weights_sha256(&self.planner.weights())?,
            scenario: self.scenario.name().to_string(),
            seed: self.seeds.seed,
            split: self.seeds.split,
            shard: self.trials.is_shard().then(|| self.trials.shard.one_based()),
            candidates: self.plan.candidates_per_instance,
            objects: self.objects_dir.display().to_string(),
            // --target-kind leaves one kind targetable (ObjectSource::load).
            target_kind: (!self.kinds.iter().all(|k| k.targetable)).then(|| self.kinds.iter().filter(|k| k.targetable).map(|k| k.name.clone()).collect::<Vec<_>>().join(",")),
            object_files: crate::provenance::object_files_sha256(self.kinds)?,
            camera: serde_json::to_value(self.camera)?,
            settle: serde_json::to_value(self.settle)?,
            exec: serde_json::to_value(self.exec)?,
            version: env!("CARGO_PKG_VERSION").to_string(),
            commit: crate::provenance::GIT_COMMIT.to_string(),
            dirty: crate::provenance::git_dirty(),
            forced_resumes: Vec::new(),
            adopted_by: Vec::new(),
            merged_shards: Vec::new(),
        })
    }
}

/// Runs trial `i`; a simulation failure becomes a `sim_error` row and its message, a
/// planner's failure a `planner_error` row. Every row records the commit that computed it.
fn trial_row(ctx: &TrialContext<'_>, i: u64) -> Result<(TrialRecord, Option<String>)> {
    let (mut rec, message) = trial_outcome(ctx, i)?;
    rec.commit = Some(crate::provenance::GIT_COMMIT.to_string());
    Ok((rec, message))
}

fn trial_outcome(ctx: &TrialContext<'_>, i: u64) -> Result<(TrialRecord, Option<String>)> {
    match run_trial(ctx, i) {
        Ok(rec) if rec.outcome == Outcome::SimError => Ok((rec, Some("MuJoCo flagged an instability while executing the grasp".to_string()))),
        Ok(rec) => Ok((rec, None)),
        Err(e) if e.downcast_ref::<SimError>().is_some() => {
            let mut rec = TrialRecord::new(ctx.scenario.name(), ctx.label, i, ctx.seeds.trial(ctx.scenario, i));
            rec.set_outcome(Outcome::SimError);
            Ok((rec, Some(format!("{e:#}"))))
        }
        Err(e) if e.downcast_ref::<PlannerFailure>().is_some() => {
            let mut rec = TrialRecord::new(ctx.scenario.name(), ctx.label, i, ctx.seeds.trial(ctx.scenario, i));
            rec.set_outcome(Outcome::PlannerError);
            Ok((rec, Some(format!("{e:#}"))))
        }
        Err(e) => Err(e),
    }
}

/// A folder without run.json is a new run only when it holds nothing (its lock file aside):
/// rows without a manifest could be any planner's.
fn refuse_unless_empty(dir: &std::path::Path) -> Result<()> {
    let found = crate::folder_lock::contents_besides_lock(dir);
    if found.is_empty() {
        return Ok(());
    }
    bail!("{} holds {} but no run.json, so nothing says which run its files belong to; choose an empty or new --out (or move those files away)", dir.display(), found.join(", "))
}

/// Every row already in trials.csv must be this run's: its scenario, planner name, trial seed
/// and (for a shard) trial slice.
fn check_rows(req: &RunRequest<'_>, path: &std::path::Path, rows: &[TrialRecord]) -> Result<()> {
    for (k, r) in rows.iter().enumerate() {
        let line = k + 2;
        if r.scenario != req.scenario.name() || r.planner != req.row_name() {
            bail!("{}: line {line} is a row of {} on {}, but run.json says {} on {}; the folder mixes runs", path.display(), r.planner, r.scenario, req.row_name(), req.scenario.name());
        }
        let seed = req.seeds.trial(req.scenario, r.trial);
        if r.seed != seed {
            bail!("{}: line {line} (trial {}) has seed {}, but the {} split with seed {} gives {seed}; the folder mixes runs", path.display(), r.trial, r.seed, req.seeds.split, req.seeds.seed);
        }
        if r.trial as usize % req.trials.shard.count != req.trials.shard.index {
            bail!("{}: line {line} holds trial {}, which is not in shard {}; the folder mixes runs", path.display(), r.trial, req.trials.shard.one_based());
        }
    }
    Ok(())
}

/// Runs (or resumes) the trials and returns the summary of the request's trial set.
pub fn run(req: &RunRequest<'_>) -> Result<SummaryRow> {
    if req.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let manifest_path = req.out.join("run.json");
    let want = req.manifest()?;
    // Refused before the lock file is made (a folder that is not ours is left as it was),
    // and checked again under the lock.
    if !manifest_path.exists() {
        refuse_unless_empty(&req.out)?;
    }
    let _lock = crate::folder_lock::FolderLock::acquire(&req.out, "run")?;
    if !manifest_path.exists() {
        refuse_unless_empty(&req.out)?;
    }
    let admission = manifest::admit(&manifest_path, &want, req.force_resume)?;
    let trials_path = req.out.join("trials.csv");
    let summary_path = req.out.join("summary.csv");
    let errors_path = req.out.join("errors.log");
    if let Some(torn) = drop_torn_tail(&trials_path)? {
        eprintln!("note: {} ended in an unfinished line (a run stopped mid-write); dropped it, and its trial runs again: {:?}", trials_path.display(), torn.chars().take(80).collect::<String>());
    }
    let existing = read_trials(&trials_path)?;
    check_rows(req, &trials_path, &existing)?;
    let writer = TrialWriter::open(&trials_path)?;
    manifest::record(&manifest_path, &want, admission, existing.len())?;
    let done: std::collections::BTreeSet<u64> = existing.iter().map(|r| r.trial).collect();
    let todo: Vec<u64> = req.trials.iter().filter(|i| !done.contains(i)).collect();

    req.planner.set_output_dir(&req.out);
    let ctx = TrialContext {
        scenario: req.scenario,
        seeds: req.seeds,
        kinds: req.kinds,
        planner: req.planner,
        label: req.row_name(),
        plan: req.plan,
        camera: req.camera,
        settle: req.settle,
        exec: req.exec,
        save_candidates: req.save_candidates.then(|| req.out.join("candidates")),
        scenes: req.scenes,
        memo: req.memo,
    };
    if let Some(dir) = &ctx.save_candidates {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let label = format!("{} on {}", req.row_name(), req.scenario);
    let in_range = existing.iter().filter(|r| req.trials.contains(r.trial));
    let progress = Progress::new(label, req.trials.len(), in_range.clone().count() as u64, in_range.filter(|r| r.success == 1).count() as u64);
    struct Sink {
        writer: TrialWriter,
        rows: Vec<TrialRecord>,
        progress: Progress,
    }
    let sink = Mutex::new(Sink { writer, rows: existing, progress });
    let (scenario, planner) = (req.scenario.name(), req.row_name());
    if let Ok(s) = sink.lock() {
        write_summary(&summary_path, &summarize(scenario, planner, &s.rows, &req.trials))?;
    }
    let pool = rayon::ThreadPoolBuilder::new().num_threads(req.jobs).build().map_err(|e| anyhow!("starting {} worker threads: {e}", req.jobs))?;
    pool.install(|| {
        todo.par_iter().with_max_len(1).try_for_each(|&i| -> Result<()> {
            let (rec, error) = trial_row(&ctx, i)?;
            crate::alloc::release_freed_memory();
            let mut s = sink.lock().map_err(|_| anyhow!("a worker panicked"))?;
            // The message before the row: a crash between the two repeats a line, never loses one.
            if let Some(message) = error {
                append_error(&errors_path, rec.trial, rec.seed, &message)?;
            }
            s.writer.append(&rec)?;
            let ok = rec.outcome == Outcome::Success;
            s.rows.push(rec);
            write_summary(&summary_path, &summarize(scenario, planner, &s.rows, &req.trials))?;
            s.progress.finish_trial(ok);
            Ok(())
        })
    })?;
    let s = sink.into_inner().map_err(|_| anyhow!("a worker panicked"))?;
    s.progress.finish();
    Ok(summarize(scenario, planner, &s.rows, &req.trials))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::by_name;
    use crate::sim::scene::test_kinds;
    use std::path::Path;

    fn request<'a>(planner: &'a dyn Planner, kinds: &'a [ObjectKind], out: &Path, trials: u64, jobs: usize) -> RunRequest<'a> {
        RunRequest {
            planner,
            label: None,
            scenario: Scenario::BlockNormal,
            trials: TrialSet::all(trials),
            seeds: TrialSeeds { split: super::super::split::Split::Dev, seed: 7 },
            out: out.to_path_buf(),
            jobs,
            plan: PlanConfig { candidates_per_instance: 20 },
            camera: CameraConfig { width: 160, height: 120, ..Default::default() },
            settle: SettleConfig::default(),
            exec: ExecConfig::default(),
            kinds,
            objects_dir: PathBuf::from("test"),
            force_resume: false,
            save_candidates: false,
            scenes: None,
            memo: None,
        }
    }

    /// A scratch folder's path (not created) and its guard (removed when dropped, also on a
    /// panic).
    fn temp(tag: &str) -> (tempfile::TempDir, PathBuf) {
        let root = tempfile::tempdir().unwrap();
        let d = root.path().join(tag);
        (root, d)
    }

    fn outcome_columns(dir: &Path) -> Vec<(u64, u64, String, Outcome, Option<usize>, Option<u8>)> {
        let mut rows: Vec<_> = read_trials(&dir.join("trials.csv")).unwrap().into_iter().map(|r| (r.trial, r.seed, r.target_kind, r.outcome, r.chosen_instance, r.scene_at_rest)).collect();
        rows.sort_by_key(|r| r.0);
        rows
    }

    fn run_json(dir: &Path) -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap()
    }

    #[test]
    fn jobs_do_not_change_outcomes_and_runs_resume() {
        let kinds = test_kinds::three();
        let planner = by_name("random").unwrap();
        let (_tmp_scratch, tmp) = temp("resume");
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
        other.seeds.seed = 8;
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("seed: folder has 7, command asks 8"), "{err}");
        // ... and --force-resume never mixes another run's trials into it: not another seed,
        // split or scenario.
        other.force_resume = true;
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("seed: folder has 7, command asks 8") && err.contains("never changes"), "{err}");
        other.seeds = TrialSeeds { split: super::super::split::Split::Test, seed: 7 };
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("split: folder has \"dev\", command asks \"test\"") && err.contains("never changes"), "{err}");
        other.seeds.split = super::super::split::Split::Dev;
        other.scenario = Scenario::BlockMedium;
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("scenario: folder has \"block-normal\", command asks \"block-medium\"") && err.contains("never changes"), "{err}");
        assert_eq!(read_trials(&path).unwrap().len(), 4, "a refused run writes nothing");
        assert!(summary.starts_with("scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted\n"), "{summary}");
        let _ = std::fs::remove_dir_all(&tmp);
    }

    /// Untrained (seeded) weights of every network the learned planners load, in `dir`.
    fn seeded_weights(dir: &Path) {
        use crate::nn::checkpoint::{save, Network, Provenance};
        use crate::nn::{Gsp, ShapeCompletion, VoxelAutoencoder, G2N2};
        fn one<N: Network>(dir: &Path, file: &str)
        where
            N::Config: Default,
        {
            let vm = candle_nn::VarMap::new();
            let cfg = N::Config::default();
            N::build(crate::nn::init::SeededInit::var_builder(&vm, 3, &candle_core::Device::Cpu), &cfg).unwrap();
            save::<N>(&vm, &cfg, &Provenance::default(), &dir.join(file)).unwrap();
        }
        std::fs::create_dir_all(dir).unwrap();
        one::<Gsp>(dir, "gsp.safetensors");
        one::<VoxelAutoencoder>(dir, "ae.safetensors");
        one::<ShapeCompletion>(dir, "sc.safetensors");
        one::<G2N2>(dir, "g2n2.safetensors");
    }

    #[test]
    fn learned_planners_score_the_same_whatever_the_jobs() {
        let kinds = test_kinds::three();
        let (_tmp_scratch, tmp) = temp("learned");
        let w = tmp.join("w");
        seeded_weights(&w);
        let d = |f: &str| w.join(f).display().to_string();
        for spec in [format!("gsp:weights={}", d("gsp.safetensors")), format!("g2n2:weights={},encoder={},completion={}", d("g2n2.safetensors"), d("ae.safetensors"), d("sc.safetensors"))] {
            let planner = by_name(&spec).unwrap();
            let name = planner.name().to_string();
            let rows = |jobs: usize| {
                let out = tmp.join(format!("{name}_{jobs}"));
                let mut req = request(planner.as_ref(), &kinds, &out, 3, jobs);
                req.save_candidates = true;
                run(&req).unwrap();
                let mut r: Vec<_> = read_trials(&out.join("trials.csv")).unwrap().into_iter().map(|r| (r.trial, r.outcome, r.chosen_instance, r.score.map(f64::to_bits))).collect();
                r.sort_by_key(|r| r.0);
                let cands: Vec<String> = (0..3).map(|t| std::fs::read_to_string(out.join(format!("candidates/trial_{t:04}.csv"))).unwrap()).collect();
                (r, cands)
            };
            let (one, two) = (rows(1), rows(2));
            assert!(one.0.iter().any(|r| r.3.is_some()), "{name}: no trial executed a candidate");
            assert_eq!(one, two, "{name}: --jobs changed a score or an outcome");
            assert!(one.1[0].lines().count() > 1, "{name}: no candidate saved");
        }
        // A missing weights file names itself and the command that makes it.
        let err = by_name(&format!("gsp:weights={}", d("none.safetensors"))).err().unwrap().to_string();
        assert!(err.contains("none.safetensors") && err.contains("clutterbench train gsp"), "{err}");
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
        let (_out_scratch, out) = temp("diverge");
        // Each scene gets one 6 s drop (the settling this test was written against; with more
        // time every one of these scenes diverges).
        let mut req = request(planner.as_ref(), &kinds, &out, 12, 1);
        req.settle = SettleConfig { max_time: 6.0, max_rebuilds: 0, ..SettleConfig::default() };
        let s = run(&req).unwrap();
        assert_eq!(s.trials, 12);
        let rows = outcome_columns(&out);
        let failed: Vec<u64> = rows.iter().filter(|r| r.3 == Outcome::SimError).map(|r| r.0).collect();
        assert!(!failed.is_empty(), "no trial diverged: the test no longer tests anything");
        // The spinner never rests: its scenes either diverge or are refused as never at rest;
        // either way every trial after the first failure still ran and has its row.
        assert_eq!(rows.iter().map(|r| r.0).collect::<Vec<_>>(), (0..12).collect::<Vec<_>>(), "the run went on after a failure: {rows:?}");
        for r in rows.iter().filter(|r| r.3 == Outcome::SimError) {
            assert_eq!((r.2.as_str(), r.5), ("", None), "a scene that never settled has no target and no settling figures");
        }
        let log = std::fs::read_to_string(out.join("errors.log")).unwrap();
        let lines: Vec<&str> = log.lines().skip(1).collect();
        assert_eq!(lines.len(), failed.len(), "{log}");
        for (line, t) in lines.iter().zip(&failed) {
            let diverged = line.contains("unstable while settling") && line.contains("bad qacc");
            assert!(line.starts_with(&format!("{t}\t")) && (diverged || line.contains("did not come to rest")), "{line}");
        }
        assert!(lines.iter().any(|l| l.contains("bad qacc")), "no trial diverged: {log}");
        // A resume keeps the failed rows: the same seed would fail the same way.
        run(&req).unwrap();
        assert_eq!(outcome_columns(&out), rows);
        assert_eq!(std::fs::read_to_string(out.join("errors.log")).unwrap(), log);
        let _ = std::fs::remove_dir_all(&out);
    }

    /// `random` with a weights file, to see the runner hash it.
    struct Weighted(PathBuf);

    impl Planner for Weighted {
        fn name(&self) -> &str {
            "random"
        }
        fn plan(&self, input: crate::planner::PlanInput<'_>, rng: &mut rand_chacha::ChaCha8Rng) -> Result<Vec<crate::planner::Candidate>> {
            crate::planner::RandomPlanner.plan(input, rng)
        }
        fn weights(&self) -> Vec<PathBuf> {
            vec![self.0.clone()]
        }
    }

    #[test]
    fn a_changed_config_is_refused_on_resume_unless_forced_and_forcing_is_recorded() {
        let kinds = test_kinds::three();
        let (_dir_scratch, dir) = temp("config");
        std::fs::create_dir_all(&dir).unwrap();
        let weights = dir.join("w.safetensors");
        std::fs::write(&weights, b"first").unwrap();
        let planner = Weighted(weights.clone());
        let out = dir.join("run");
        run(&request(&planner, &kinds, &out, 2, 1)).unwrap();
        let m = run_json(&out);
        assert_eq!(m["exec"]["t_lift"], 1.0);
        assert_eq!(m["settle"]["max_redrops"], 5);
        assert_eq!(m["weights"]["w.safetensors"].as_str().unwrap().len(), 64);
        assert_eq!(m["commit"], crate::provenance::GIT_COMMIT);
        // Another execution config: refused, naming the field.
        let mut changed = request(&planner, &kinds, &out, 2, 1);
        changed.exec.t_lift = 0.8;
        let err = run(&changed).unwrap_err();
        assert!(err.to_string().contains("exec.t_lift: folder has 1.0, command asks 0.8"), "{err}");
        assert!(matches!(err.downcast_ref::<manifest::ResumeError>(), Some(manifest::ResumeError::Differs { .. })));
        // Forced: it goes on and run.json says what differed and how many rows it kept.
        changed.force_resume = true;
        run(&changed).unwrap();
        let m = run_json(&out);
        assert_eq!(m["exec"]["t_lift"], 0.8);
        let forced = m["forced_resumes"].as_array().unwrap();
        assert_eq!(forced.len(), 1);
        assert_eq!(forced[0]["differences"], serde_json::json!(["exec.t_lift: folder has 1.0, command asks 0.8"]));
        assert_eq!(forced[0]["kept_trials"], 2);
        assert_eq!(forced[0]["commit"], crate::provenance::GIT_COMMIT);
        assert!(forced[0]["at_utc"].as_str().unwrap().ends_with('Z'));
        assert!(m.get("adopted_by").is_none(), "the same commit with other settings adopts nothing");
        // The forced config is now the folder's: the same command resumes without force.
        changed.force_resume = false;
        run(&changed).unwrap();
        // Other weights are another planner: refused too.
        std::fs::write(&weights, b"second").unwrap();
        let err = run(&changed).unwrap_err().to_string();
        assert!(err.contains("weights.w.safetensors: folder has"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_forced_resume_by_other_code_is_an_adoption_and_every_row_names_its_commit() {
        let kinds = test_kinds::three();
        let planner = by_name("random").unwrap();
        let (_out_scratch, out) = temp("adopt");
        run(&request(planner.as_ref(), &kinds, &out, 2, 1)).unwrap();
        // As if another commit had made the folder: a plain resume is refused, a forced one
        // adopts it and says from which commit, with how many rows.
        let mut m = run_json(&out);
        let other = "0".repeat(40);
        m["commit"] = serde_json::json!(other);
        std::fs::write(out.join("run.json"), m.to_string()).unwrap();
        let err = run(&request(planner.as_ref(), &kinds, &out, 3, 1)).unwrap_err().to_string();
        assert!(err.contains("commit: folder has"), "{err}");
        let mut forced = request(planner.as_ref(), &kinds, &out, 3, 1);
        forced.force_resume = true;
        run(&forced).unwrap();
        let m = run_json(&out);
        assert_eq!(m["commit"], crate::provenance::GIT_COMMIT);
        let adopted = m["adopted_by"].as_array().expect("an adoption is recorded");
        assert_eq!(adopted.len(), 1);
        assert_eq!((adopted[0]["from_commit"].as_str(), adopted[0]["commit"].as_str(), adopted[0]["kept_trials"].as_u64()), (Some(other.as_str()), Some(crate::provenance::GIT_COMMIT), Some(2)));
        assert!(adopted[0]["at_utc"].as_str().unwrap().ends_with('Z'));
        assert_eq!(m["forced_resumes"].as_array().unwrap().len(), 1, "and it is a forced resume too");
        // Each row names the commit that computed it: the two kept and the one added.
        let rows = read_trials(&out.join("trials.csv")).unwrap();
        assert_eq!(rows.len(), 3);
        assert!(rows.iter().all(|r| r.commit.as_deref() == Some(crate::provenance::GIT_COMMIT)), "{:?}", rows.iter().map(|r| r.commit.clone()).collect::<Vec<_>>());
        // The adoption is history: the same command resumes without force.
        run(&request(planner.as_ref(), &kinds, &out, 3, 1)).unwrap();
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn an_old_format_manifest_names_the_way_out() {
        let kinds = test_kinds::three();
        let planner = by_name("random").unwrap();
        let (_dir_scratch, dir) = temp("old");
        std::fs::create_dir_all(&dir).unwrap();
        let old = r#"{"planner":"random","scenario":"block-normal","seed":7,"candidates":20,"width":160,"height":120,"noise":false,"objects":"test","version":"0.1.0"}"#;
        std::fs::write(dir.join("run.json"), old).unwrap();
        let err = run(&request(planner.as_ref(), &kinds, &dir, 0, 1)).unwrap_err().to_string();
        assert!(err.contains("older clutterbench") && err.contains("new --out") && err.contains("--force-resume"), "{err}");
        let mut forced = request(planner.as_ref(), &kinds, &dir, 0, 1);
        forced.force_resume = true;
        run(&forced).unwrap();
        let m = run_json(&dir);
        let diffs = m["forced_resumes"][0]["differences"].as_array().unwrap();
        assert!(diffs.iter().any(|d| d == "width: folder has 160, command asks nothing"), "{diffs:?}");
        assert!(diffs.iter().any(|d| d.as_str().unwrap().starts_with("exec: folder has nothing")), "{diffs:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn rows_without_a_manifest_or_of_another_run_are_refused() {
        let kinds = test_kinds::three();
        let planner = by_name("random").unwrap();
        let (_dir_scratch, dir) = temp("identity");
        run(&request(planner.as_ref(), &kinds, &dir, 2, 1)).unwrap();
        let rows = std::fs::read_to_string(dir.join("trials.csv")).unwrap();
        // trials.csv without run.json: nothing says whose rows they are.
        let (_bare_scratch, bare) = temp("identity_bare");
        std::fs::create_dir_all(&bare).unwrap();
        std::fs::write(bare.join("trials.csv"), &rows).unwrap();
        let err = run(&request(planner.as_ref(), &kinds, &bare, 2, 1)).unwrap_err().to_string();
        assert!(err.contains("holds trials.csv but no run.json") && err.contains("--out"), "{err}");
        assert_eq!(std::fs::read_to_string(bare.join("trials.csv")).unwrap(), rows, "nothing written");
        assert!(!bare.join("run.json").exists());
        // A row whose seed is not this run's (pasted from another run) is named by its line.
        let trial1 = rows.lines().nth(2).unwrap();
        let seed = trial1.split(',').nth(3).unwrap();
        std::fs::write(dir.join("trials.csv"), rows.replacen(seed, "12345", 1)).unwrap();
        let err = run(&request(planner.as_ref(), &kinds, &dir, 3, 1)).unwrap_err().to_string();
        assert!(err.contains("trials.csv: line 3 (trial 1) has seed 12345") && err.contains("mixes runs"), "{err}");
        // ... and so is another planner's row.
        std::fs::write(dir.join("trials.csv"), rows.replacen("block-normal,random,1,", "block-normal,g2n2,1,", 1)).unwrap();
        let err = run(&request(planner.as_ref(), &kinds, &dir, 3, 1)).unwrap_err().to_string();
        assert!(err.contains("line 3 is a row of g2n2 on block-normal, but run.json says random"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
        let _ = std::fs::remove_dir_all(&bare);
    }
}
