//! Scene generation: objects dropped in random poses over one fixed workspace footprint and
//! simulated until at rest. Everything is derived from (scenario, seed): the same seed gives
//! the same scene bit for bit (MuJoCo is deterministic on one thread).
use super::error::{check_stable, SimError};
use super::mjcf::{self, Fragment};
use super::scenario::Scenario;
use super::world::{Layout, FINGER_MAX, FINGER_SPEED, READY_Q};
use anyhow::{bail, Result};
use geometry::math::Pose;
use geometry::objects::ObjectKind;
use geometry::rng;
use geometry::workspace::{FOOTPRINT_CENTRE, FOOTPRINT_HALF, TABLE_HEIGHT, TABLE_X, TABLE_Y};
use mujoco_rs::prelude::*;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::seq::SliceRandom;
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::time::Instant;

/// True when an object at world position `p` has left the table: outside its extent, or
/// more than 3 cm below its top (fallen past the edge).
pub fn off_table(p: &Vector3<f64>) -> bool {
    p.z < TABLE_HEIGHT - 0.03 || p.x < TABLE_X.0 || p.x > TABLE_X.1 || p.y < TABLE_Y.0 || p.y > TABLE_Y.1
}

/// Settling rules: simulate in 0.1 s windows until every object's mean speed over the last
/// window is under the thresholds. Mean speed (displacement / window) rather than
/// instantaneous velocity, because resting contacts vibrate at a few hundredths of a rad/s
/// with no net motion. A pile still moving after `max_time` (a rocking banana, a creeping
/// apple) is never used frozen: the whole pile is dropped again from the scene's own random
/// stream (deterministic) and settles anew, up to `max_rebuilds` times; a scene that never
/// rests is a simulation failure (a `sim_error` trial).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct SettleConfig {
    /// Linear speed threshold, m/s.
    pub max_linear: f64,
    /// Angular speed threshold, rad/s.
    pub max_angular: f64,
    /// Simulated time limit of one drop of the pile, seconds.
    pub max_time: f64,
    /// Minimum simulated time, seconds.
    pub min_time: f64,
    /// Re-drops allowed per object before the scene is accepted as it is.
    pub max_redrops: usize,
    /// Drops of the whole pile after the first when it did not come to rest in `max_time`.
    #[serde(default)]
    pub max_rebuilds: usize,
    /// Settle with MuJoCo's sleeping (objects at rest stop being simulated). Off: the
    /// published setting; left out of records when off.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub sleep: bool,
}

impl Default for SettleConfig {
    fn default() -> Self {
        SettleConfig { max_linear: 0.002, max_angular: 0.02, max_time: 15.0, min_time: 0.4, max_redrops: 5, max_rebuilds: 3, sleep: false }
    }
}

/// What a scene drops: a label (the scenario's name; it also seeds the scene) and a count.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Population {
    /// Scenario name, or another label for scenes outside the six scenarios.
    pub label: String,
    /// Number of objects.
    pub count: usize,
}

/// One object in a scene.
#[derive(Clone, Debug, Serialize)]
pub struct Instance {
    /// Instance id (index in the scene's object list, body `obj{id}`).
    pub id: usize,
    /// Index of its kind in the scene's kind list.
    pub kind: usize,
    /// Kind name.
    pub kind_name: String,
}

/// What settling did.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct SettleStats {
    /// Steps simulated.
    pub steps: usize,
    /// Simulated seconds.
    pub sim_time: f64,
    /// Objects re-dropped after falling off the table.
    pub redrops: usize,
    /// True when every object met the speed thresholds (always, for a scene that was built:
    /// one that never rests is an error).
    pub at_rest: bool,
    /// Times the whole pile was dropped again because it had not come to rest.
    pub rebuilds: usize,
    /// Largest mean object speed over the last settling window, m/s.
    pub final_max_speed: f64,
    /// Instances still above the speed thresholds when the time limit ended settling.
    pub still_moving: Vec<usize>,
    /// Instances off the table when settling ended (their re-drops ran out); never targets.
    pub off_table: Vec<usize>,
    /// Wall-clock seconds to assemble and compile the model.
    pub build_s: f64,
    /// Wall-clock seconds to settle.
    pub settle_s: f64,
}

/// A settled scene: its model, its settled state, and what is in it.
pub struct Scene {
    /// What was dropped (a scenario, or a data-collection arrangement).
    pub population: Population,
    /// Scene seed.
    pub seed: u64,
    /// The object kinds of the set, in library order.
    pub kinds: Vec<ObjectKind>,
    /// The objects.
    pub instances: Vec<Instance>,
    /// Index of the target kind.
    pub target_kind: usize,
    /// The instances of the target kind that are on the table.
    pub target_instances: Vec<usize>,
    /// The compiled model.
    pub model: Arc<MjModel>,
    /// Indices into the model.
    pub layout: Layout,
    /// Full settled qpos (arm at ready, fingers open, objects at rest).
    pub settled_qpos: Vec<f64>,
    /// Controls that hold the settled state.
    pub settled_ctrl: Vec<f64>,
    /// Rest pose of each object.
    pub rest_poses: Vec<Pose>,
    /// Settling statistics.
    pub stats: SettleStats,
    fragments: Vec<Fragment>,
}

/// A uniformly random rotation.
fn random_rotation<R: Rng>(rng: &mut R) -> UnitQuaternion<f64> {
    // Shoemake's method: uniform on SO(3).
    let (u1, u2, u3): (f64, f64, f64) = (rng.gen(), rng.gen(), rng.gen());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(b * (tau * u3).cos(), a * (tau * u2).sin(), a * (tau * u2).cos(), b * (tau * u3).sin()))
}

/// A uniform (x, y) over the footprint shrunk by `margin` on every side.
fn footprint_xy<R: Rng>(rng: &mut R, margin: f64) -> [f64; 2] {
    let h = FOOTPRINT_HALF - margin;
    [FOOTPRINT_CENTRE[0] + rng.gen_range(-h..h), FOOTPRINT_CENTRE[1] + rng.gen_range(-h..h)]
}

/// A drop position over the footprint whose bounding sphere clears the spheres placed so far.
fn drop_position<R: Rng>(rng: &mut R, radius: f64, placed: &[([f64; 3], f64)]) -> [f64; 3] {
    let [x, y] = footprint_xy(rng, 0.5 * radius);
    let mut z = TABLE_HEIGHT + radius + 0.005;
    for (c, r) in placed {
        let dxy = ((c[0] - x).powi(2) + (c[1] - y).powi(2)).sqrt();
        let reach = r + radius + 0.004;
        if dxy < reach {
            z = z.max(c[2] + (reach * reach - dxy * dxy).sqrt());
        }
    }
    [x, y, z]
}

/// A population dropped but not yet settled: the shuffled instances, the compiled model (the
/// objects at their drop poses), and the scene's random stream where settling continues it.
struct Dropped {
    instances: Vec<Instance>,
    model: Arc<MjModel>,
    layout: Layout,
    fragments: Vec<Fragment>,
    rng: rand_chacha::ChaCha8Rng,
}

impl Dropped {
    fn new(population: &Population, seed: u64, kinds: &[ObjectKind]) -> Result<Dropped> {
        if kinds.is_empty() {
            bail!("the object set for '{}' has no objects", population.label);
        }
        let scene_seed = rng::derive(rng::derive(seed, &population.label), "scene");
        let mut rng = rng::stream(scene_seed);
        let copies = population.count.div_ceil(kinds.len());
        let mut instances: Vec<Instance> = (0..copies).flat_map(|_| kinds.iter().enumerate()).map(|(k, kind)| Instance { id: 0, kind: k, kind_name: kind.name.clone() }).collect();
        instances.shuffle(&mut rng);
        instances.truncate(population.count);
        for (i, inst) in instances.iter_mut().enumerate() {
            inst.id = i;
        }
        let initial = drop_poses(&mut rng, kinds, &instances);
        let fragments = mjcf::standard_fragments()?;
        let xml = scene_xml(&fragments, kinds, &instances, &initial, None);
        let model = MjModel::from_xml_string(&xml).map_err(|e| anyhow::anyhow!("MuJoCo rejected the scene model: {e}"))?;
        let layout = Layout::new(&model, instances.len())?;
        Ok(Dropped { instances, model: Arc::new(model), layout, fragments, rng })
    }
}

/// A copy of `model` with MuJoCo's sleeping enabled.
pub fn with_sleep(model: &MjModel) -> MjModel {
    let mut copy = MjModel::clone(model);
    copy.opt_mut().enableflags |= mujoco_rs::mujoco_c::mjtEnableBit::mjENBL_SLEEP as i32;
    copy
}

/// Fresh data with the arm at its ready pose holding it, the fingers open, objects at their
/// drop poses.
fn ready_data(model: &Arc<MjModel>, layout: &Layout) -> MjData<Arc<MjModel>> {
    let mut data = MjData::new(model.clone());
    layout.set_arm_q(&mut data, &READY_Q);
    layout.set_arm_target(&mut data, &READY_Q, &[0.0; 7]);
    data.qpos_mut()[layout.finger_qpos[0]] = FINGER_MAX;
    data.qpos_mut()[layout.finger_qpos[1]] = FINGER_MAX;
    layout.set_finger_speed(&mut data, 0.0);
    layout.set_finger_spindle(&mut data, true, (-FINGER_SPEED, FINGER_SPEED));
    data
}

impl Scene {
    /// Builds and settles the scene of `scenario` with `seed` from the set's kinds.
    pub fn build(scenario: Scenario, seed: u64, kinds: Vec<ObjectKind>, settle: &SettleConfig) -> Result<Scene> {
        Scene::build_population(Scene::population(scenario, kinds.len()), seed, kinds, settle)
    }

    /// The objects `scenario` drops from a set of `n_kinds` kinds.
    pub fn population(scenario: Scenario, n_kinds: usize) -> Population {
        Population { label: scenario.name().to_string(), count: scenario.copies() * n_kinds }
    }

    /// Builds and settles `population.count` objects of the set's kinds (whole copies of the
    /// set, shuffled, the first `count` kept) with `seed`.
    pub fn build_population(population: Population, seed: u64, kinds: Vec<ObjectKind>, settle: &SettleConfig) -> Result<Scene> {
        let t0 = Instant::now();
        let Dropped { instances, model, layout, fragments, mut rng } = Dropped::new(&population, seed, &kinds)?;
        let build_s = t0.elapsed().as_secs_f64();

        let t1 = Instant::now();
        // Sleeping needs its flag set before MjData exists: settle on a copy of the model.
        let settle_model = if settle.sleep { Arc::new(with_sleep(&model)) } else { model.clone() };
        let mut data = ready_data(&settle_model, &layout);
        let mut stats = settle_objects(&mut data, &layout, &kinds, &instances, settle, &mut rng)?;
        stats.build_s = build_s;
        stats.settle_s = t1.elapsed().as_secs_f64();

        let target_seed = rng::derive(rng::derive(seed, &population.label), "target");
        let targetable: Vec<bool> = kinds.iter().map(|k| k.targetable).collect();
        let (target_kind, target_instances) = draw_target(&instances, &stats.off_table, &targetable, &mut rng::stream(target_seed))?;
        Ok(Scene::assemble(population, seed, kinds, instances, (target_kind, target_instances), model, layout, &data, stats, fragments))
    }

    /// The scene `build_population` gives for this population and seed, put straight into a
    /// settled state recorded earlier (`settled_qpos`, with its target) instead of settling
    /// again: the same objects, model and camera-noise stream, so its observation is the
    /// recorded one (callers check its hash). Settling statistics are not recomputed.
    pub fn restore_population(population: Population, seed: u64, kinds: Vec<ObjectKind>, settled_qpos: &[f64], target_kind: &str, target_instances: Vec<usize>) -> Result<Scene> {
        let Dropped { instances, model, layout, fragments, .. } = Dropped::new(&population, seed, &kinds)?;
        let mut data = ready_data(&model, &layout);
        if settled_qpos.len() != data.qpos().len() {
            bail!("the recorded settled state has {} coordinates, the scene {}", settled_qpos.len(), data.qpos().len());
        }
        let Some(kind) = kinds.iter().position(|k| k.name == target_kind) else { bail!("the recorded target kind '{target_kind}' is not in the object set") };
        if let Some(i) = target_instances.iter().find(|&&i| i >= instances.len() || instances[i].kind != kind) {
            bail!("the recorded target instance {i} is not a '{target_kind}' of this scene");
        }
        data.qpos_mut().copy_from_slice(settled_qpos);
        data.forward();
        Ok(Scene::assemble(population, seed, kinds, instances, (kind, target_instances), model, layout, &data, SettleStats::default(), fragments))
    }

    #[allow(clippy::too_many_arguments)]
    fn assemble(
        population: Population,
        seed: u64,
        kinds: Vec<ObjectKind>,
        instances: Vec<Instance>,
        (target_kind, target_instances): (usize, Vec<usize>),
        model: Arc<MjModel>,
        layout: Layout,
        data: &MjData<Arc<MjModel>>,
        stats: SettleStats,
        fragments: Vec<Fragment>,
    ) -> Scene {
        let rest_poses = (0..instances.len()).map(|i| layout.object_pose(data, i)).collect();
        let settled_qpos = data.qpos().to_vec();
        let settled_ctrl = data.ctrl().to_vec();
        Scene { population, seed, kinds, instances, target_kind, target_instances, layout, settled_qpos, settled_ctrl, rest_poses, stats, model, fragments }
    }

    /// The observation of this scene: rendered from `data` (which must hold the settled
    /// state) with the scene's own camera-noise stream, so trials, collection, rebuilt
    /// arrangements and inspection all see the same image of the same scene.
    pub fn observe<M: mujoco_rs::wrappers::mj_model::traits::ModelType>(
        &self,
        data: &mut MjData<M>,
        cfg: &super::camera::CameraConfig,
    ) -> Result<(super::camera::Frame, geometry::observation::Observation)> {
        let mut noise_rng = rng::stream(rng::derive(self.seed, "camera-noise"));
        let frame = super::camera::render(data, &self.layout, cfg, &mut noise_rng)?;
        let obs = super::camera::observation(&frame, &self.target_instances, TABLE_HEIGHT);
        Ok((frame, obs))
    }

    /// A fresh MjData in the settled state (velocities zero, forward pass done).
    pub fn settled_data(&self) -> MjData<Arc<MjModel>> {
        let mut data = MjData::new(self.model.clone());
        self.restore_settled(&mut data);
        data
    }

    /// Puts `data` (of this scene's model) back into the settled state: a full reset
    /// (`mj_resetData`: time, velocities, warm start, warnings), then the settled qpos and
    /// controls and a forward pass. Identical to [`Scene::settled_data`] bit for bit.
    pub fn restore_settled<M: mujoco_rs::wrappers::mj_model::traits::ModelType>(&self, data: &mut MjData<M>) {
        data.reset();
        data.qpos_mut().copy_from_slice(&self.settled_qpos);
        data.ctrl_mut().copy_from_slice(&self.settled_ctrl);
        data.forward();
    }

    /// The scene as one self-contained MJCF document: objects placed at their rest poses (so
    /// the model's initial state is the settled one) and a keyframe `settled` that also puts
    /// the arm in its ready pose.
    pub fn to_xml(&self) -> String {
        let key = mjcf::keyframe("settled", &self.settled_qpos, &self.settled_ctrl);
        scene_xml(&self.fragments, &self.kinds, &self.instances, &self.rest_poses, Some(&key))
    }

    /// Name of the target kind.
    pub fn target_kind_name(&self) -> &str {
        &self.kinds[self.target_kind].name
    }
}

/// Draws the target kind uniformly among the kinds with at least one instance on the table;
/// returns it with its on-table instances. With nothing off the table this is the draw among
/// all kinds present, so scenes keep their targets.
fn draw_target<R: Rng>(instances: &[Instance], off: &[usize], targetable: &[bool], rng: &mut R) -> Result<(usize, Vec<usize>), SimError> {
    let on_table = || instances.iter().filter(|i| !off.contains(&i.id));
    // Only targetable kinds (every kind unless --target-kind names one): with all of them
    // targetable the draw is the one every published scene made.
    let mut kinds: Vec<usize> = on_table().map(|i| i.kind).filter(|&k| targetable[k]).collect();
    kinds.sort_unstable();
    kinds.dedup();
    let &kind = kinds.choose(rng).ok_or(SimError::NothingOnTable)?;
    Ok((kind, on_table().filter(|i| i.kind == kind).map(|i| i.id).collect()))
}

fn scene_xml(fragments: &[Fragment], kinds: &[ObjectKind], instances: &[Instance], poses: &[Pose], key: Option<&str>) -> String {
    let used: Vec<&ObjectKind> = kinds.iter().collect();
    let assets = mjcf::object_assets(&used);
    let bodies: String = instances.iter().zip(poses).map(|(inst, p)| mjcf::object_body(inst.id, &kinds[inst.kind], p)).collect();
    mjcf::assemble("clutterbench_scene", fragments, &assets, &bodies, key.unwrap_or(""))
}

/// A drop pose for every instance, in order: stacked over the footprint so that bounding
/// spheres do not overlap, each turned at random.
fn drop_poses<R: Rng>(rng: &mut R, kinds: &[ObjectKind], instances: &[Instance]) -> Vec<Pose> {
    let mut placed = Vec::new();
    let mut poses = Vec::new();
    for inst in instances {
        let r = kinds[inst.kind].bounding_radius();
        let p = drop_position(rng, r, &placed);
        placed.push((p, r));
        poses.push(Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), random_rotation(rng)));
    }
    poses
}

/// Puts object `i` at `pose`, at rest.
fn place_object(data: &mut MjData<Arc<MjModel>>, layout: &Layout, i: usize, pose: &Pose) {
    let (p, q) = (pose.translation.vector, pose.rotation);
    let a = layout.object_qpos[i];
    let qp = data.qpos_mut();
    qp[a..a + 3].copy_from_slice(&[p.x, p.y, p.z]);
    qp[a + 3..a + 7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    let d = layout.object_dof[i];
    data.qvel_mut()[d..d + 6].fill(0.0);
}

/// Puts every object at a new drop pose (drawn as the first drop's, from the scene's
/// stream), at rest.
fn redrop_pile<R: Rng>(data: &mut MjData<Arc<MjModel>>, layout: &Layout, kinds: &[ObjectKind], instances: &[Instance], rng: &mut R) {
    for (i, pose) in drop_poses(rng, kinds, instances).iter().enumerate() {
        place_object(data, layout, i, pose);
    }
    data.qacc_warmstart_mut().fill(0.0);
}

/// Simulates until at rest, re-dropping objects that fall off the table and the whole pile
/// when it does not come to rest.
fn settle_objects<R: Rng>(data: &mut MjData<Arc<MjModel>>, layout: &Layout, kinds: &[ObjectKind], instances: &[Instance], cfg: &SettleConfig, rng: &mut R) -> Result<SettleStats> {
    let dt = data.model().opt().timestep;
    let window = 0.1;
    let chunk = ((window / dt).round() as usize).max(1);
    let mut last: Vec<Pose> = (0..instances.len()).map(|i| layout.object_pose(data, i)).collect();
    let mut cold_restart_at: Option<f64> = None;
    let mut stats = SettleStats::default();
    let mut redrops = vec![0usize; instances.len()];
    let mut drop_time = 0.0;
    loop {
        for _ in 0..chunk {
            data.step();
        }
        stats.steps += chunk;
        stats.sim_time = data.time();
        // data.time() restarts when MuJoCo resets an unstable state: count time from steps.
        check_stable(data, || format!("settling (step {}, {:.2} s simulated)", stats.steps, stats.steps as f64 * dt))?;
        // Re-drop objects that left the table.
        let mut redropped = false;
        for (i, inst) in instances.iter().enumerate() {
            if off_table(&layout.object_pose(data, i).translation.vector) && redrops[i] < cfg.max_redrops {
                redrops[i] += 1;
                stats.redrops += 1;
                let top = (0..instances.len()).map(|j| layout.object_pose(data, j).translation.vector.z).fold(TABLE_HEIGHT, f64::max);
                let r = kinds[inst.kind].bounding_radius();
                let [x, y] = footprint_xy(rng, r);
                let pos = Translation3::new(x, y, top + 2.0 * r + 0.02);
                place_object(data, layout, i, &Isometry3::from_parts(pos, random_rotation(rng)));
                redropped = true;
            }
        }
        let now: Vec<Pose> = (0..instances.len()).map(|i| layout.object_pose(data, i)).collect();
        let speeds: Vec<(f64, f64)> = now.iter().zip(&last).map(|(a, b)| ((a.translation.vector - b.translation.vector).norm() / window, a.rotation.angle_to(&b.rotation) / window)).collect();
        last = now;
        let max_speed = speeds.iter().fold((0.0f64, 0.0f64), |a, s| (a.0.max(s.0), a.1.max(s.1)));
        stats.final_max_speed = max_speed.0;
        let rest = max_speed.0 < cfg.max_linear && max_speed.1 < cfg.max_angular;
        if !redropped && rest && stats.sim_time >= cfg.min_time {
            if cold_restart_at.is_some_and(|t| stats.sim_time - t >= 0.3) {
                stats.at_rest = true;
                stats.still_moving.clear();
                break;
            }
            if cold_restart_at.is_none() {
                // Restart cold, as loading scene.xml will: zero velocities and the solver's
                // warm start, then require rest again, so the saved state rests from a cold start.
                data.qvel_mut().fill(0.0);
                data.qacc_warmstart_mut().fill(0.0);
                cold_restart_at = Some(stats.sim_time);
                last = (0..instances.len()).map(|i| layout.object_pose(data, i)).collect();
            }
        }
        if stats.sim_time - drop_time >= cfg.max_time {
            stats.still_moving = (0..instances.len()).filter(|&i| speeds[i].0 >= cfg.max_linear || speeds[i].1 >= cfg.max_angular).collect();
            if stats.rebuilds >= cfg.max_rebuilds {
                let moving: Vec<String> = stats.still_moving.iter().map(|&i| instances[i].kind_name.clone()).collect();
                return Err(SimError::NeverSettled { drops: stats.rebuilds + 1, seconds: cfg.max_time, moving: moving.join(", ") }.into());
            }
            // Never frozen in motion: drop the whole pile again and settle anew.
            stats.rebuilds += 1;
            redrop_pile(data, layout, kinds, instances, rng);
            redrops.fill(0);
            cold_restart_at = None;
            drop_time = stats.sim_time;
            last = (0..instances.len()).map(|i| layout.object_pose(data, i)).collect();
        }
    }
    stats.off_table = (0..instances.len()).filter(|&i| off_table(&layout.object_pose(data, i).translation.vector)).collect();
    // At rest: zero the residual velocities (under the thresholds).
    data.qvel_mut().fill(0.0);
    data.forward();
    Ok(stats)
}

/// Simple object kinds built in code, for tests (here and in the crates above) that must not
/// depend on the generated library.
pub mod test_kinds {
    use geometry::math::Pose;
    use geometry::objects::{CollisionPart, CollisionShape, Material, ObjectKind, TriMesh};

    /// A box kind with the given half extents (wood-like density).
    pub fn boxed(name: &str, h: [f64; 3], rgba: [f64; 4]) -> ObjectKind {
        let mass = 600.0 * 8.0 * h[0] * h[1] * h[2];
        let mut vertices = Vec::new();
        for i in 0..8 {
            vertices.push([if i & 1 == 0 { -h[0] } else { h[0] }, if i & 2 == 0 { -h[1] } else { h[1] }, if i & 4 == 0 { -h[2] } else { h[2] }]);
        }
        let faces = vec![[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4], [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]];
        ObjectKind {
            name: name.into(),
            set: "test".into(),
            urdf_path: Default::default(),
            mass,
            com: [0.0; 3],
            inertia: [mass / 3.0 * (h[1] * h[1] + h[2] * h[2]), mass / 3.0 * (h[0] * h[0] + h[2] * h[2]), mass / 3.0 * (h[0] * h[0] + h[1] * h[1]), 0.0, 0.0, 0.0],
            material: Material { name: "wood".into(), friction: [0.6, 0.005, 0.0001] },
            rgba,
            visual: TriMesh { vertices, faces },
            collision: vec![CollisionPart { origin: Pose::identity(), shape: CollisionShape::Box { half_extents: h } }],
            targetable: true,
            warnings: Vec::new(),
        }
    }

    /// Three block-like kinds.
    pub fn three() -> Vec<ObjectKind> {
        vec![boxed("cube", [0.02, 0.02, 0.02], [0.9, 0.2, 0.2, 1.0]), boxed("bar", [0.04, 0.015, 0.015], [0.2, 0.7, 0.2, 1.0]), boxed("plate", [0.03, 0.025, 0.01], [0.2, 0.3, 0.9, 1.0])]
    }
}

/// Loads a scene document and simulates it from its initial state (qpos0) and from its
/// `settled` keyframe; returns the largest object displacement (m) and rotation (rad) over
/// `seconds`. A settled scene must stay at rest in MuJoCo's own hands.
pub fn drift_of_saved_scene(xml: &str, n_objects: usize, seconds: f64) -> Result<(f64, f64)> {
    let model = MjModel::from_xml_string(xml).map_err(|e| anyhow::anyhow!("MuJoCo rejected scene.xml: {e}"))?;
    let layout = Layout::new(&model, n_objects)?;
    let mut worst: (f64, f64) = (0.0, 0.0);
    for key in [None, Some(0usize)] {
        let mut data = MjData::new(&model);
        if let Some(k) = key {
            data.reset_keyframe(k).map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        data.forward();
        let start: Vec<Pose> = (0..n_objects).map(|i| layout.object_pose(&data, i)).collect();
        let steps = (seconds / model.opt().timestep).round() as usize;
        for _ in 0..steps {
            data.step();
        }
        for (i, s) in start.iter().enumerate() {
            let now = layout.object_pose(&data, i);
            worst.0 = worst.0.max((now.translation.vector - s.translation.vector).norm());
            worst.1 = worst.1.max(now.rotation.angle_to(&s.rotation));
        }
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_object_off_the_table_is_never_a_target() {
        // Two copies of three kinds, shuffled as Scene::build does.
        let instances: Vec<Instance> = [2, 0, 1, 1, 0, 2].iter().enumerate().map(|(id, &kind)| Instance { id, kind, kind_name: format!("k{kind}") }).collect();
        for seed in 0..50u64 {
            // Nothing off the table: the draw that scenes have always used.
            let mut old_rng = rng::stream(seed);
            let mut present: Vec<usize> = instances.iter().map(|i| i.kind).collect();
            present.sort_unstable();
            present.dedup();
            let old_kind = *present.choose(&mut old_rng).unwrap();
            let all = [true; 3];
            let (kind, targets) = draw_target(&instances, &[], &all, &mut rng::stream(seed)).unwrap();
            assert_eq!(kind, old_kind);
            assert_eq!(targets, instances.iter().filter(|i| i.kind == kind).map(|i| i.id).collect::<Vec<_>>());
            // Both instances of kind 1 off the table, and one of kind 2: kind 1 is never drawn,
            // and the fallen kind-2 instance is not a target.
            let (kind, targets) = draw_target(&instances, &[2, 3, 5], &all, &mut rng::stream(seed)).unwrap();
            assert_ne!(kind, 1);
            assert!(!targets.is_empty() && targets.iter().all(|t| ![2, 3, 5].contains(t) && instances[*t].kind == kind), "{kind} {targets:?}");
            // --target-kind: only kind 2 is ever drawn, whatever the stream.
            let (kind, targets) = draw_target(&instances, &[], &[false, false, true], &mut rng::stream(seed)).unwrap();
            assert_eq!((kind, targets), (2, vec![0, 5]));
        }
        assert_eq!(draw_target(&instances, &[0, 1, 2, 3, 4, 5], &[true; 3], &mut rng::stream(0)), Err(SimError::NothingOnTable));
        // The only targetable kind all off the table: no target either.
        assert_eq!(draw_target(&instances, &[0, 5], &[false, false, true], &mut rng::stream(0)), Err(SimError::NothingOnTable));
    }

    #[test]
    fn a_real_scene_with_an_object_off_the_table_does_not_target_it() {
        // With a cube that cannot turn (inertia 1e12 kg m^2) the pair never comes to rest and in
        // some scenes an object leaves the table for good (its re-drops run out).
        let mut stiff = test_kinds::boxed("stiff", [0.02, 0.02, 0.02], [0.9, 0.2, 0.2, 1.0]);
        stiff.inertia = [1e12, 1e12, 1e12, 0.0, 0.0, 0.0];
        let kinds = vec![stiff, test_kinds::boxed("bar", [0.04, 0.015, 0.015], [0.2, 0.7, 0.2, 1.0])];
        let mut seen_off = 0;
        for seed in 0..3 {
            let scene = Scene::build(Scenario::NovelSingle, seed, kinds.clone(), &SettleConfig::default()).unwrap();
            seen_off += scene.stats.off_table.len();
            for &i in &scene.stats.off_table {
                assert!(off_table(&scene.rest_poses[i].translation.vector));
                assert!(!scene.target_instances.contains(&i), "seed {seed}: instance {i} is off the table but a target");
            }
            assert!(!scene.target_instances.is_empty());
        }
        assert!(seen_off > 0, "no scene had an object off the table: the test no longer tests anything");
    }

    #[test]
    fn a_pile_that_does_not_come_to_rest_is_dropped_again_and_never_used_moving() {
        // 0.3 s per drop is too short for any pile to rest: every drop fails, and the scene is
        // refused as a simulation failure instead of being frozen in motion.
        let quick = SettleConfig { max_time: 0.3, max_rebuilds: 2, ..SettleConfig::default() };
        let err = Scene::build(Scenario::BlockDense, 11, test_kinds::three(), &quick).err().expect("never at rest");
        assert!(matches!(err.downcast_ref::<SimError>(), Some(SimError::NeverSettled { drops: 3, .. })), "{err:#}");
        let scene = Scene::build(Scenario::BlockDense, 11, test_kinds::three(), &SettleConfig::default()).unwrap();
        assert!(scene.stats.at_rest && scene.stats.still_moving.is_empty(), "{:?}", scene.stats);
    }

    #[test]
    fn a_diverging_settle_is_a_sim_error() {
        // Inertia ten million times too small for the cube's mass: a contact torque gives an
        // acceleration MuJoCo flags as bad (mjWARN_BADQACC) and answers by resetting the state,
        // which leaves qpos finite: only the warning tells.
        let mut spinner = test_kinds::boxed("spinner", [0.02, 0.02, 0.02], [0.9, 0.2, 0.2, 1.0]);
        spinner.inertia = [1e-12, 1e-12, 1e-12, 0.0, 0.0, 0.0];
        let err = Scene::build(Scenario::NovelSingle, 0, vec![spinner, test_kinds::three().remove(1)], &SettleConfig::default()).err().expect("diverges");
        assert!(matches!(err.downcast_ref::<SimError>(), Some(SimError::Unstable { .. })), "{err:#}");
        assert!(err.to_string().contains("bad qacc") && err.to_string().contains("settling"), "{err}");
    }

    #[test]
    fn saved_scene_stays_at_rest_and_rebuilds_identically() {
        let a = Scene::build(Scenario::BlockDense, 11, test_kinds::three(), &SettleConfig::default()).unwrap();
        let b = Scene::build(Scenario::BlockDense, 11, test_kinds::three(), &SettleConfig::default()).unwrap();
        assert_eq!(a.settled_qpos, b.settled_qpos, "same seed, same settled state bit for bit");
        assert_eq!(a.to_xml(), b.to_xml());
        let c = Scene::build(Scenario::BlockDense, 12, test_kinds::three(), &SettleConfig::default()).unwrap();
        assert_ne!(a.settled_qpos, c.settled_qpos);
        let (d, r) = drift_of_saved_scene(&a.to_xml(), a.instances.len(), 1.0).unwrap();
        eprintln!("drift {d} m, {r} rad");
        assert!(d < 0.002 && r < 1f64.to_radians(), "settled objects moved {d} m / {r} rad in 1 s");
    }

    #[test]
    fn render_a_settled_scene_for_inspection() {
        let scene = Scene::build(Scenario::BlockDense, 3, test_kinds::three(), &SettleConfig::default()).unwrap();
        eprintln!("stats {:?}", scene.stats);
        let mut data = scene.settled_data();
        let cfg = super::super::camera::CameraConfig::default();
        let frame = super::super::camera::render(&mut data, &scene.layout, &cfg, &mut geometry::rng::stream(0)).unwrap();
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("cb_scene_test");
        std::fs::create_dir_all(&dir).unwrap();
        geometry::imaging::write_rgb(&dir.join("rgb.png"), 640, 480, &frame.rgb).unwrap();
        geometry::imaging::write_rgb(&dir.join("mask.png"), 640, 480, &geometry::imaging::mask_colours(&frame.instance_mask)).unwrap();
        std::fs::write(dir.join("scene.xml"), scene.to_xml()).unwrap();
        // The table plane in front of the pile: depth along the optical axis must match geometry.
        let k = frame.intrinsics;
        let mut checked = 0;
        for v in (0..k.height).step_by(37) {
            for u in (0..k.width).step_by(41) {
                let i = v * k.width + u;
                if frame.geom[i] < 0 || frame.instance_mask[i] >= 0 || frame.depth[i] == 0.0 {
                    continue;
                }
                let r = k.ray(u, v);
                let z = frame.depth[i] as f64;
                let p = frame.world_from_camera * nalgebra::Point3::new(r[0] * z, r[1] * z, z);
                if p.x > 0.2 && p.x < 0.95 && p.y.abs() < 0.5 && p.z.abs() < 1e-4 {
                    checked += 1;
                }
            }
        }
        assert!(checked > 10, "table pixels back-projected onto z = 0: {checked}");
    }
}
