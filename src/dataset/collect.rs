//! `clutterbench collect`: labelled grasp attempts on random clutter of the training blocks.
//! Per arrangement: build and settle the scene, render one observation, draw the candidates
//! of every configured sampler, and attempt each from the same settled state (the
//! [`Rehearsal`] restores it; nothing is rebuilt) with the arm, the execution every trial uses.
//! Arrangements run in parallel (rayon, one scene per worker) and are appended as they finish;
//! `--shard K/N` takes every N-th arrangement, so shards run as a cluster job array.
use super::arrangement::{CollectConfig, World};
use super::store::{encode_f64s, ArrangementRecord, CandidateRecord, Dataset};
use crate::math::{pos, quat_wxyz};
use crate::nn::ShapeCompletion;
use crate::objects::ObjectKind;
use crate::observation::Observation;
use crate::outcome::Outcome;
use crate::rng;
use crate::shard::Shard;
use crate::sim::camera::Frame;
use crate::sim::error::SimError;
use crate::sim::execute::ExecConfig;
use crate::sim::rehearsal::Rehearsal;
use crate::sim::scene::Scene;
use crate::sim::timers::{self, MjTimes, STAGES};
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Instant;

/// A collection request.
pub struct CollectRequest<'a> {
    /// What to collect.
    pub config: CollectConfig,
    /// Which slice of the arrangements.
    pub shard: Shard,
    /// Output folder.
    pub out: PathBuf,
    /// Worker threads.
    pub jobs: usize,
    /// The training blocks.
    pub blocks: &'a [ObjectKind],
    /// Camera, settling and execution settings.
    pub world: World,
    /// Called with each finished arrangement's scene and observation before it is appended
    /// (the CLI caches the training examples there, so `train` need not rebuild them).
    pub on_collected: Option<&'a OnCollected<'a>>,
    /// The shape-completion network of [`CollectConfig::completion`] (loaded from that file).
    pub completion: Option<&'a ShapeCompletion>,
}

/// What [`CollectRequest::on_collected`] is given: the settled scene, the observation that
/// was labelled, the arrangement's record and its attempts.
pub type OnCollected<'f> = dyn Fn(&Scene, &Observation, &ArrangementRecord, &[CandidateRecord]) -> Result<()> + Sync + 'f;

/// What a finished (or resumed) collection holds.
#[derive(Clone, Debug)]
pub struct CollectSummary {
    /// Finished arrangements in the folder.
    pub arrangements: usize,
    /// Attempts in the folder.
    pub candidates: usize,
    /// Successful attempts.
    pub positives: usize,
    /// Attempts made by this command.
    pub new_candidates: usize,
    /// Wall seconds of this command.
    pub seconds: f64,
    /// Where this command's worker time went.
    pub times: PhaseTimes,
}

/// Worker seconds per phase of collection, and MuJoCo's own split of the executions.
#[derive(Clone, Copy, Debug, Default)]
pub struct PhaseTimes {
    /// Building and settling arrangements.
    pub build: f64,
    /// Rendering observations.
    pub render: f64,
    /// Sampling candidates.
    pub sample: f64,
    /// Arm IK plans.
    pub plan: f64,
    /// Executions that give the labels.
    pub execute: f64,
    /// Full executions that check the shortcut (`--verify-shortcut`).
    pub verify: f64,
    /// The [`CollectRequest::on_collected`] hook (caching the training examples).
    pub hook: f64,
    /// MuJoCo's timers over the label executions.
    pub mujoco: MjTimes,
}

impl PhaseTimes {
    fn merge(&mut self, o: &PhaseTimes) {
        self.build += o.build;
        self.render += o.render;
        self.sample += o.sample;
        self.plan += o.plan;
        self.execute += o.execute;
        self.verify += o.verify;
        self.hook += o.hook;
        self.mujoco.merge(&o.mujoco);
    }

    /// Sum of the phases, seconds.
    pub fn total(&self) -> f64 {
        self.build + self.render + self.sample + self.plan + self.execute + self.verify + self.hook
    }

    /// `phase,seconds,share` rows: the phases, then MuJoCo's stages of the label executions.
    pub fn csv(&self) -> String {
        let total = self.total().max(1e-12);
        let mut out = String::from("phase,seconds,share\n");
        for (name, s) in [
            ("build_and_settle", self.build),
            ("render", self.render),
            ("sample", self.sample),
            ("plan_ik", self.plan),
            ("execute", self.execute),
            ("verify_full", self.verify),
            ("cache_examples", self.hook),
        ] {
            out.push_str(&format!("{name},{s:.3},{:.4}\n", s / total));
        }
        for (k, (name, _)) in STAGES.iter().enumerate() {
            let s = self.mujoco.seconds[k];
            out.push_str(&format!("mujoco_{name},{s:.3},{:.4}\n", s / total));
        }
        out.push_str(&format!("mujoco_steps,{},\n", self.mujoco.steps));
        out
    }
}

/// A 64-bit hash of the rendered depth and instance mask: rebuilt observations must match.
pub fn observation_hash(frame: &Frame) -> String {
    let mut h = rng::mix64(frame.depth.len() as u64);
    for d in &frame.depth {
        h = rng::mix64(h ^ d.to_bits() as u64);
    }
    for m in &frame.instance_mask {
        h = rng::mix64(h ^ (*m as u32 as u64) ^ 0x6d61_736b_0000_0000);
    }
    format!("{h:016x}")
}

/// Collects arrangement `a`: the scene, its observation and every attempt; `hook` (if any)
/// sees them before they are returned.
pub fn collect_arrangement(
    cfg: &CollectConfig,
    world: &World,
    blocks: &[ObjectKind],
    a: usize,
    completion: Option<&ShapeCompletion>,
    hook: Option<&OnCollected<'_>>,
) -> Result<(ArrangementRecord, Vec<CandidateRecord>, PhaseTimes)> {
    let mut times = PhaseTimes::default();
    let mut clock = Instant::now();
    let mut lap = |slot: &mut f64| {
        *slot += clock.elapsed().as_secs_f64();
        clock = Instant::now();
    };
    let seed = cfg.arrangement_seed(a);
    let scene = match cfg.build(a, blocks, &world.settle) {
        Ok(scene) => scene,
        Err(e) if matches!(e.downcast_ref::<SimError>(), Some(SimError::NeverSettled { .. })) => {
            lap(&mut times.build);
            return Ok((ArrangementRecord::skipped(a, seed, format!("{e:#}")), Vec::new(), times));
        }
        Err(e) => return Err(e.context(format!("building arrangement {a} (seed {seed})"))),
    };
    let exec = ExecConfig { stop_when_hopeless: cfg.shortcut, ..world.exec };
    let mut rehearsal = if cfg.sleep { Rehearsal::sleeping(&scene, exec)? } else { Rehearsal::new(&scene, exec)? };
    let mut full = if cfg.verify_shortcut { Some(Rehearsal::new(&scene, ExecConfig { stop_when_hopeless: false, ..world.exec })?) } else { None };
    lap(&mut times.build);
    // Rendered from the plain model: sleeping must not touch the observation.
    let (frame, obs) = scene.observe(&mut scene.settled_data(), &world.camera)?;
    lap(&mut times.render);
    let pools = cfg.candidate_pool(a, &scene, &obs, completion)?;
    lap(&mut times.sample);
    let mut records = Vec::new();
    let mut unreachable = 0;
    for (n, pool) in pools {
        let mut taken = 0;
        for (sampler, instance, g) in pool {
            if taken == n {
                break;
            }
            let plan = rehearsal.plan(&g.pose);
            lap(&mut times.plan);
            let Some(plan) = plan else {
                unreachable += 1;
                continue;
            };
            taken += 1;
            let e = rehearsal.execute(&plan, g.width);
            lap(&mut times.execute);
            let label_full = full.as_mut().map(|f| (f.execute(&plan, g.width).outcome == Outcome::Success) as u8);
            lap(&mut times.verify);
            let (p, q) = (pos(&g.pose), quat_wxyz(&g.pose));
            records.push(CandidateRecord {
                arrangement: a,
                attempt: records.len(),
                sampler: sampler.name().to_string(),
                instance,
                x: p[0],
                y: p[1],
                z: p[2],
                qw: q[0],
                qx: q[1],
                qy: q[2],
                qz: q[3],
                width: g.width,
                outcome: e.outcome,
                label: (e.outcome == Outcome::Success) as u8,
                held_instance: e.held_instance,
                steps: e.steps,
                label_full,
            });
        }
    }
    let arrangement = ArrangementRecord {
        index: a,
        seed,
        n_objects: scene.instances.len(),
        target_kind: scene.target_kind_name().to_string(),
        target_instances: scene.target_instances.clone(),
        visible_targets: scene.target_instances.iter().filter(|&&i| obs.cloud(i).is_some()).count(),
        at_rest: scene.stats.at_rest,
        settle_steps: scene.stats.steps,
        observation_hash: observation_hash(&frame),
        unreachable,
        settled_qpos: encode_f64s(&scene.settled_qpos),
        skipped: None,
        commit: None,
    };
    times.mujoco = *rehearsal.mujoco_times();
    if let Some(hook) = hook {
        hook(&scene, &obs, &arrangement, &records).with_context(|| format!("after collecting arrangement {a}"))?;
        lap(&mut times.hook);
    }
    Ok((arrangement, records, times))
}

/// Runs (or resumes) a collection.
pub fn run(req: &CollectRequest<'_>) -> Result<CollectSummary> {
    req.config.validate()?;
    if req.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let t0 = Instant::now();
    timers::enable();
    let _lock = crate::folder_lock::FolderLock::acquire(&req.out, "collect")?;
    let mut dataset = Dataset::open(&req.out, &req.config, &req.world, req.blocks)?;
    let done = dataset.finished();
    let todo: Vec<usize> = (0..req.config.arrangements).filter(|&a| req.shard.contains(a) && !done.contains(&a)).collect();
    let in_shard = (0..req.config.arrangements).filter(|&a| req.shard.contains(a)).count();
    let progress = Mutex::new(CollectProgress::new(in_shard as u64, (in_shard - todo.len()) as u64));
    let sink = Mutex::new(&mut dataset);
    let times = Mutex::new(PhaseTimes::default());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(req.jobs).build().map_err(|e| anyhow!("starting {} worker threads: {e}", req.jobs))?;
    pool.install(|| {
        todo.par_iter().with_max_len(1).try_for_each(|&a| -> Result<()> {
            let (arr, cands, t) = collect_arrangement(&req.config, &req.world, req.blocks, a, req.completion, req.on_collected)?;
            crate::alloc::release_freed_memory();
            times.lock().map_err(|_| anyhow!("a worker panicked"))?.merge(&t);
            let (n, pos) = (cands.len() as u64, cands.iter().filter(|c| c.label == 1).count() as u64);
            sink.lock().map_err(|_| anyhow!("a worker panicked"))?.append(arr, cands)?;
            progress.lock().map_err(|_| anyhow!("a worker panicked"))?.finish_arrangement(n, pos);
            Ok(())
        })
    })?;
    // The sink's borrow of `dataset` ends here.
    let _ = sink.into_inner();
    progress.into_inner().map_err(|_| anyhow!("a worker panicked"))?.finish();
    let all_done = (0..req.config.arrangements).filter(|&a| req.shard.contains(a)).all(|a| dataset.finished().contains(&a));
    if all_done {
        dataset.finalize()?;
    }
    let new_candidates = dataset.candidates.len() - dataset.candidates.iter().filter(|c| done.contains(&c.arrangement)).count();
    Ok(CollectSummary {
        arrangements: dataset.arrangements.len(),
        candidates: dataset.candidates.len(),
        positives: dataset.candidates.iter().filter(|c| c.label == 1).count(),
        new_candidates,
        seconds: t0.elapsed().as_secs_f64(),
        times: times.into_inner().map_err(|_| anyhow!("a worker panicked"))?,
    })
}

/// Progress for people: arrangements, grasps/s and the positive rate.
struct CollectProgress {
    bar: Option<ProgressBar>,
    total: u64,
    done: u64,
    grasps: u64,
    positives: u64,
    start: Instant,
    last_line: Instant,
}

impl CollectProgress {
    fn new(total: u64, done: u64) -> CollectProgress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            b.set_style(ProgressStyle::with_template("collect [{bar:30}] {pos}/{len} arrangements {msg} ETA {eta}").expect("valid template").progress_chars("=> "));
            b.set_position(done);
            b
        });
        CollectProgress { bar, total, done, grasps: 0, positives: 0, start: Instant::now(), last_line: Instant::now() }
    }

    fn finish_arrangement(&mut self, grasps: u64, positives: u64) {
        self.done += 1;
        self.grasps += grasps;
        self.positives += positives;
        let rate = self.grasps as f64 / self.start.elapsed().as_secs_f64().max(1e-9);
        let msg = format!("{rate:.2} grasps/s, positive {:.1}%", 100.0 * self.positives as f64 / self.grasps.max(1) as f64);
        match &self.bar {
            Some(b) => {
                b.set_position(self.done);
                b.set_message(msg);
            }
            None if self.last_line.elapsed().as_secs_f64() >= 10.0 || self.done == self.total => {
                self.last_line = Instant::now();
                eprintln!("collect: {}/{} arrangements, {msg}, {:.0} s elapsed", self.done, self.total, self.start.elapsed().as_secs_f64());
            }
            None => {}
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}

/// Rebuilds arrangement `record.index` from its seed, settling it again, and checks it against
/// the record: the settled state bit for bit and the rendered observation's hash. This is the
/// reproducibility that the record (and [`rebuild`]) rely on.
pub fn verify_rebuild(cfg: &CollectConfig, world: &World, blocks: &[ObjectKind], record: &ArrangementRecord) -> Result<()> {
    let scene = cfg.build(record.index, blocks, &world.settle)?;
    if encode_f64s(&scene.settled_qpos) != record.settled_qpos {
        bail!("arrangement {}: the rebuilt settled state differs from the recorded one", record.index);
    }
    check_observation(&scene, world, record).map(|_| ())
}

/// Arrangement `record.index` in its recorded settled state (restored, not settled again: the
/// settling costs seconds) and the observation that was labelled, its hash checked against the
/// record. What training regenerates its grids and graphs from.
pub fn rebuild(cfg: &CollectConfig, world: &World, blocks: &[ObjectKind], record: &ArrangementRecord) -> Result<(crate::sim::scene::Scene, crate::observation::Observation)> {
    let scene = cfg.restore(record, blocks)?;
    let obs = check_observation(&scene, world, record)?;
    Ok((scene, obs))
}

fn check_observation(scene: &Scene, world: &World, record: &ArrangementRecord) -> Result<Observation> {
    let (frame, obs) = scene.observe(&mut scene.settled_data(), &world.camera)?;
    let hash = observation_hash(&frame);
    if hash != record.observation_hash {
        bail!("arrangement {}: the rebuilt observation hashes to {hash}, the recorded one to {}", record.index, record.observation_hash);
    }
    Ok(obs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::camera::CameraConfig;
    use crate::sim::scene::{test_kinds, SettleConfig};

    #[test]
    fn collects_resumes_and_rebuilds_bit_identical_observations() {
        let blocks = test_kinds::three();
        let config = CollectConfig { arrangements: 3, attempts: 3, min_objects: 4, max_objects: 8, ..Default::default() };
        let world = World { camera: CameraConfig { width: 160, height: 120, ..Default::default() }, settle: SettleConfig::default(), exec: ExecConfig::default() };
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_collect");
        let _ = std::fs::remove_dir_all(&tmp);
        let req = |n: usize, jobs: usize, dir: &str| CollectRequest {
            config: CollectConfig { arrangements: n, ..config.clone() },
            shard: Shard::ALL,
            out: tmp.join(dir),
            jobs,
            blocks: &blocks,
            world: world.clone(),
            on_collected: None,
            completion: None,
        };
        // In one go, and in two goes with a crash's leftovers in between.
        let whole = run(&req(3, 2, "whole")).unwrap();
        assert_eq!(whole.arrangements, 3);
        run(&req(2, 1, "parts")).unwrap();
        let cpath = tmp.join("parts/candidates.csv");
        let mut text = std::fs::read_to_string(&cpath).unwrap();
        text.push_str("9,0,uniform,1,0.5,0,0.1,1,0,0,0,0.05,empty,0,,100,\n9,1,unif");
        std::fs::write(&cpath, text).unwrap();
        let parts = run(&req(3, 2, "parts")).unwrap();
        assert_eq!((parts.arrangements, parts.candidates), (whole.arrangements, whole.candidates));
        for f in ["arrangements.jsonl", "candidates.csv"] {
            let a = std::fs::read_to_string(tmp.join("whole").join(f)).unwrap();
            let b = std::fs::read_to_string(tmp.join("parts").join(f)).unwrap();
            assert_eq!(a, b, "{f}: resumed collection differs from the uninterrupted one");
        }
        // The manifest names the code that collected; a resume by other code that collects
        // nothing adds none.
        let (m, arrangements, candidates) = super::super::store::read(&tmp.join("whole")).unwrap();
        assert_eq!(m.commits.len(), 1, "{:?}", m.commits);
        assert!(arrangements.iter().all(|a| a.commit.as_ref() == Some(&m.commits[0])));
        let mpath = tmp.join("whole/manifest.json");
        let other_code = std::fs::read_to_string(&mpath).unwrap().replace(&format!("\"{}\"", m.commits[0]), "\"0000000\"");
        std::fs::write(&mpath, &other_code).unwrap();
        assert_eq!(run(&req(3, 1, "whole")).unwrap().new_candidates, 0);
        assert_eq!(std::fs::read_to_string(&mpath).unwrap(), other_code, "a resume that collected nothing changed the manifest");
        assert!(candidates.iter().all(|c| c.arrangement < 3 && c.label == (c.outcome == Outcome::Success) as u8));
        for a in &arrangements {
            verify_rebuild(&config, &world, &blocks, a).unwrap();
            // The restored scene (no settling) is the settled one.
            let (restored, _) = rebuild(&config, &world, &blocks, a).unwrap();
            let built = config.build(a.index, &blocks, &world.settle).unwrap();
            assert_eq!((&restored.settled_qpos, &restored.settled_ctrl, &restored.rest_poses), (&built.settled_qpos, &built.settled_ctrl, &built.rest_poses));
            assert_eq!((restored.target_kind, &restored.target_instances), (built.target_kind, &built.target_instances));
        }
        let mut moved = arrangements[0].clone();
        moved.observation_hash = "0123456789abcdef".into();
        let err = rebuild(&config, &world, &blocks, &moved).err().expect("a hash mismatch").to_string();
        assert!(err.contains("hashes to"), "{err}");
        // Other settings into the same folder are refused, naming the field.
        let mut other = req(3, 1, "whole");
        other.config.attempts = 4;
        let err = run(&other).unwrap_err().to_string();
        assert!(err.contains("collect.attempts"), "{err}");
        let _ = std::fs::remove_dir_all(&tmp);
    }

    #[test]
    fn an_arrangement_that_never_comes_to_rest_is_recorded_as_skipped_and_the_collection_goes_on() {
        // 0.3 s per drop is too short for any pile to rest.
        let blocks = test_kinds::three();
        let quick = SettleConfig { max_time: 0.3, max_rebuilds: 0, ..SettleConfig::default() };
        let world = World { camera: CameraConfig { width: 160, height: 120, ..Default::default() }, settle: quick, exec: ExecConfig::default() };
        let config = CollectConfig { arrangements: 2, attempts: 2, min_objects: 6, max_objects: 8, ..Default::default() };
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_collect_skip");
        let _ = std::fs::remove_dir_all(&tmp);
        let req = CollectRequest { config: config.clone(), shard: Shard::ALL, out: tmp.clone(), jobs: 1, blocks: &blocks, world, on_collected: None, completion: None };
        let s = run(&req).unwrap();
        assert_eq!((s.arrangements, s.candidates), (2, 0));
        let (_, arrangements, _) = super::super::store::read(&tmp).unwrap();
        for a in &arrangements {
            let why = a.skipped.as_deref().expect("skipped");
            assert!(why.contains("did not come to rest") && !a.at_rest && a.settled_qpos.is_empty(), "{a:?}");
            assert_eq!(a.seed, config.arrangement_seed(a.index));
        }
        let stats = super::super::stats::compute(&arrangements, &[]);
        assert!(stats.iter().any(|r| r.group == "skipped" && r.arrangements == 2), "{stats:?}");
        // Resuming does not retry them.
        assert_eq!(run(&req).unwrap().new_candidates, 0);
        let _ = std::fs::remove_dir_all(&tmp);
    }

    #[test]
    fn the_bootstrap_sampler_runs_the_shape_completion_it_records() {
        use crate::dataset::arrangement::WeightsRef;
        let blocks = test_kinds::three();
        let world = World { camera: CameraConfig { width: 160, height: 120, ..Default::default() }, settle: SettleConfig::default(), exec: ExecConfig::default() };
        let varmap = candle_nn::VarMap::new();
        let net = ShapeCompletion::new(crate::nn::init::SeededInit::var_builder(&varmap, 3, &candle_core::Device::Cpu), &Default::default()).unwrap();
        let weights = WeightsRef { path: "sc.safetensors".into(), sha256: "ab".into() };
        let config = CollectConfig { arrangements: 1, attempts: 4, min_objects: 4, max_objects: 6, samplers: vec![("normal_completed".into(), 1.0)], completion: Some(weights), ..Default::default() };
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_collect_sc");
        let _ = std::fs::remove_dir_all(&tmp);
        let req = |config: CollectConfig, completion| CollectRequest { config, shard: Shard::ALL, out: tmp.clone(), jobs: 1, blocks: &blocks, world: world.clone(), on_collected: None, completion };
        let s = run(&req(config.clone(), Some(&net))).unwrap();
        let (manifest, _, candidates) = super::super::store::read(&tmp).unwrap();
        assert_eq!(manifest.collect.completion.as_ref().map(|w| w.sha256.as_str()), Some("ab"));
        assert!(s.candidates > 0 && candidates.iter().all(|c| c.sampler == "normal_completed"), "{candidates:?}");
        // Other weights are another collection; no network is an error, not an empty pool.
        let mut other = config.clone();
        other.completion = Some(WeightsRef { path: "sc.safetensors".into(), sha256: "cd".into() });
        let err = run(&req(other, Some(&net))).unwrap_err().to_string();
        assert!(err.contains("collect.completion"), "{err}");
        let more = CollectConfig { arrangements: 2, ..config };
        let err = format!("{:#}", run(&req(more, None)).unwrap_err());
        assert!(err.contains("shape-completion network"), "{err}");
        let _ = std::fs::remove_dir_all(&tmp);
    }
}
