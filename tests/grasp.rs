//! Scripted grasps with the real arm on real library blocks, through the one execution path
//! (`Rehearsal`): a top-down grasp on a lone block lifts it, with the fingers never faster
//! than the Franka Hand's, the TCP within 2 mm of the plan when closing starts, and the finger
//! pads' own contact parameters applied; a grasp in empty air is `empty`, a grasp on a
//! non-target is `wrong_object`, and a pose out of reach is `ik_failed`. The collision reflex
//! stops a grasp into the table and no other, and the fingers never outrun the hand.
use clutterbench::math::rotation_from_z_x;
use clutterbench::objects::{library_dir, load_set};
use clutterbench::outcome::Outcome;
use clutterbench::sim::execute::{ExecConfig, Execution, Phase};
use clutterbench::sim::reflex::{external_load, ReflexConfig};
use clutterbench::sim::rehearsal::Rehearsal;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use clutterbench::sim::world::FINGER_SPEED;
use nalgebra::{Isometry3, Translation3, Vector3};

fn top_down(at: Vector3<f64>, closing: Vector3<f64>) -> clutterbench::math::Pose {
    let closing = Vector3::new(closing.x, closing.y, 0.0).normalize();
    Isometry3::from_parts(Translation3::from(at), rotation_from_z_x(-Vector3::z(), closing.cross(&-Vector3::z())))
}

/// The execution met the fidelity bounds: fingers no faster than the hand's in any phase,
/// the TCP at the grasp when closing started, nothing pushing on the arm near the reflex.
fn assert_faithful(e: &Execution) {
    let d = e.diagnostics;
    assert_finger_speed_within_limit(e, "lone blocks");
    assert!(d.reflex.is_none() && d.peak_load_ratio < 0.5, "a free-standing grasp loaded the arm: {d:?}");
    assert!(d.max_finger_speed() > 0.5 * FINGER_SPEED, "the fingers hardly moved: {d:?}");
    assert_eq!(d.arrived, Some(true), "{d:?}");
    assert!(d.tcp_error_m.unwrap() < 0.002 && d.tcp_error_rad.unwrap() < 2f64.to_radians(), "TCP error at closing {d:?}");
}

#[test]
fn scripted_top_down_grasps_on_library_blocks() {
    let blocks = load_set(&library_dir().join("blocks")).unwrap();
    let pick = |n: &str| blocks.iter().find(|k| k.name == n).unwrap_or_else(|| panic!("no block '{n}'")).clone();
    // NovelSingle places one copy of each given kind: a lone cube and a lone cylinder.
    let scene = Scene::build(Scenario::NovelSingle, 2, vec![pick("cube"), pick("cylinder")], &SettleConfig::default()).unwrap();
    let cube = scene.instances.iter().find(|i| i.kind_name == "cube").unwrap().id;
    let cyl = scene.instances.iter().find(|i| i.kind_name == "cylinder").unwrap().id;
    assert_eq!(scene.target_instances, vec![cube], "seed 2 draws the cube as the target");
    let mut rehearsal = Rehearsal::new(&scene, ExecConfig::default()).unwrap();

    // Close across the cube's face normal that is most horizontal.
    let cp = scene.rest_poses[cube];
    let ax = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| cp.rotation * a);
    let side = *ax.iter().min_by(|a, b| a.z.abs().partial_cmp(&b.z.abs()).unwrap()).unwrap();
    let e = rehearsal.attempt(&top_down(cp.translation.vector, side), 0.05);
    assert_eq!(e.outcome, Outcome::Success, "{e:?}");
    assert_eq!(e.held_instance, Some(cube));
    assert_faithful(&e);
    assert!(e.diagnostics.max_pad_penetration < 0.002, "pads {} m into the cube", e.diagnostics.max_pad_penetration);

    // The held cube's pad contacts carry the pad's own parameters (priority), not a mix.
    let model = scene.model.clone();
    let data = rehearsal.data();
    let mut pad_contacts = 0;
    for c in data.contact() {
        let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
        let Some(&pad) = scene.layout.finger_geoms.iter().find(|&&p| p == g1 || p == g2) else { continue };
        let other = if pad == g1 { g2 } else { g1 };
        if scene.layout.geom_instance[other] != cube as i32 {
            continue;
        }
        pad_contacts += 1;
        let f = model.geom_friction()[pad];
        assert_ne!(f, model.geom_friction()[other], "pad and cube friction differ, so the test can tell them apart");
        assert_eq!((c.dim, c.friction[0], c.friction[1], c.friction[2]), (4, f[0], f[0], f[1]), "pad-cube contact friction");
        assert_eq!(c.solref, model.geom_solref()[pad], "pad-cube contact solref");
        assert_eq!(c.solimp, model.geom_solimp()[pad], "pad-cube contact solimp");
    }
    assert!(pad_contacts >= 2, "the held cube touches the pads ({pad_contacts} contacts)");

    let e = rehearsal.attempt(&top_down(Vector3::new(0.45, 0.35, 0.12), Vector3::y()), 0.07);
    assert_eq!(e.outcome, Outcome::Empty, "{e:?}");
    assert_faithful(&e);
    // The cylinder: close across its axis when it lies down, across its diameter when it stands.
    let yp = scene.rest_poses[cyl];
    let axis = yp.rotation * Vector3::z();
    let closing = if axis.z.abs() > 0.7 { Vector3::x() } else { axis.cross(&Vector3::z()) };
    let e = rehearsal.attempt(&top_down(yp.translation.vector, closing), 0.07);
    assert_eq!(e.outcome, Outcome::WrongObject, "{e:?}");
    assert_eq!(e.held_instance, Some(cyl));
    assert_faithful(&e);
    // Out of the arm's reach: ik_failed, and the simulation is not stepped.
    let far = Isometry3::from_parts(Translation3::new(1.6, 0.0, 0.1), rotation_from_z_x(-Vector3::z(), Vector3::x()));
    let e = rehearsal.attempt(&far, 0.07);
    assert_eq!((e.outcome, e.steps), (Outcome::IkFailed, 0), "{e:?}");
}

/// The pad tips sit 9 mm past the TCP along the approach (below it, top-down) (mjcf/panda.xml: finger body at
/// 0.0584 m on the hand, pad centre 0.027 further, half length 0.027; TCP at 0.1034).
const PAD_TIP_PAST_TCP: f64 = 0.0584 + 0.027 + 0.027 - 0.1034;

fn lone_blocks_scene() -> Scene {
    let blocks = load_set(&library_dir().join("blocks")).unwrap();
    let pick = |n: &str| blocks.iter().find(|k| k.name == n).unwrap_or_else(|| panic!("no block '{n}'")).clone();
    Scene::build(Scenario::NovelSingle, 2, vec![pick("cube"), pick("cylinder")], &SettleConfig::default()).unwrap()
}

#[test]
fn the_collision_reflex_stops_a_grasp_into_the_table_and_not_one_above_it() {
    let scene = lone_blocks_scene();
    let mut rehearsal = Rehearsal::new(&scene, ExecConfig::default()).unwrap();
    // An empty patch of table (the lone cube and cylinder are elsewhere).
    let at = |pad_tip_z: f64| top_down(Vector3::new(0.45, 0.35, pad_tip_z + PAD_TIP_PAST_TCP), Vector3::y());
    let into = rehearsal.attempt(&at(-0.01), 0.07);
    assert_eq!(into.outcome, Outcome::Collision, "{into:?}");
    let trip = into.diagnostics.reflex.expect("the reflex records its trip");
    assert!(trip.phase < Phase::Close, "tripped before closing, not in {:?}", trip.phase);
    assert!(trip.ratio > 1.0 && into.diagnostics.peak_load_ratio > 1.0, "{trip:?}");
    let above = rehearsal.attempt(&at(0.01), 0.07);
    assert_eq!(above.outcome, Outcome::Empty, "{above:?}");
    assert_eq!(above.diagnostics.reflex, None);
    assert_eq!(above.diagnostics.peak_load_ratio, 0.0, "nothing touched the arm");

    // With the reflex off the arm presses on into the table and closes there.
    let mut blind = Rehearsal::new(&scene, ExecConfig { reflex: ReflexConfig { enabled: false, ..Default::default() }, ..Default::default() }).unwrap();
    let pressed = blind.attempt(&at(-0.01), 0.07);
    assert_eq!(pressed.outcome, Outcome::Empty, "{pressed:?}");
    assert!(pressed.diagnostics.peak_load_ratio > trip.ratio, "pressing on raises the load: {:?}", pressed.diagnostics);
}

#[test]
fn the_external_torques_are_the_contact_forces_through_the_jacobians() {
    // Pressing into the table with the reflex off: the arm's share of the constraint forces
    // (qfrc_constraint; no arm joint is at a limit) is exactly the contacts' J^T f.
    let scene = lone_blocks_scene();
    let cfg = ExecConfig { reflex: ReflexConfig { enabled: false, ..Default::default() }, ..Default::default() };
    let mut rehearsal = Rehearsal::new(&scene, cfg).unwrap();
    let pose = top_down(Vector3::new(0.45, 0.35, -0.01 + PAD_TIP_PAST_TCP), Vector3::y());
    let plan = rehearsal.plan(&pose).unwrap();
    let layout = scene.layout.clone();
    let (mut worst_gap, mut largest) = (0.0f64, 0.0f64);
    rehearsal.execute_observed(&plan, 0.07, &mut |d, step, _| {
        if step == 0 {
            return;
        }
        let load = external_load(d, &layout);
        for (i, &dof) in layout.arm_dof.iter().enumerate() {
            worst_gap = worst_gap.max((load.tau[i] - d.qfrc_constraint()[dof]).abs());
            largest = largest.max(load.tau[i].abs());
        }
    });
    assert!(largest > 20.0, "the arm pressed on the table: largest external torque {largest} Nm");
    assert!(worst_gap < 1e-6 * largest, "J^T f differs from qfrc_constraint by {worst_gap} Nm");
}

/// Every phase's fastest finger speed is within the hand's limit (+1%).
fn assert_finger_speed_within_limit(e: &Execution, what: &str) {
    for (p, v) in Phase::ALL.iter().zip(e.diagnostics.finger_speed_by_phase) {
        assert!(v <= 1.01 * FINGER_SPEED, "{what}: fingers at {v} m/s in phase {p}, over the hand's {FINGER_SPEED}");
    }
}

#[test]
fn the_fingers_never_outrun_the_hand_in_any_phase_even_after_a_slip() {
    // A forced slip: the cube is lifted, then taken out of the fingers mid-air; the drive,
    // squeezing at its force limit, must close on nothing at the hand's speed.
    let scene = lone_blocks_scene();
    let cube = scene.instances.iter().find(|i| i.kind_name == "cube").unwrap().id;
    let mut rehearsal = Rehearsal::new(&scene, ExecConfig::default()).unwrap();
    let cp = scene.rest_poses[cube];
    let ax = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| cp.rotation * a);
    let side = *ax.iter().min_by(|a, b| a.z.abs().partial_cmp(&b.z.abs()).unwrap()).unwrap();
    let plan = rehearsal.plan(&top_down(cp.translation.vector, side)).unwrap();
    let (a, d) = (scene.layout.object_qpos[cube], scene.layout.object_dof[cube]);
    let rest_z = cp.translation.vector.z;
    let mut taken = false;
    let e = rehearsal.execute_observed(&plan, 0.05, &mut |data, _, _| {
        if !taken && data.qpos()[a + 2] > rest_z + 0.05 {
            data.qpos_mut()[a..a + 3].copy_from_slice(&[0.3, -0.4, rest_z]);
            data.qvel_mut()[d..d + 6].fill(0.0);
            taken = true;
        }
    });
    assert!(taken, "the cube was lifted: {e:?}");
    assert_eq!(e.outcome, Outcome::Slipped, "{e:?}");
    let after_slip = e.diagnostics.finger_speed_by_phase[Phase::Lift as usize].max(e.diagnostics.finger_speed_by_phase[Phase::Hold as usize]);
    assert!(after_slip > 0.8 * FINGER_SPEED, "the fingers closed after the slip: {:?}", e.diagnostics);
    assert_finger_speed_within_limit(&e, "forced slip");

    // Clutter: top-down grasps at every third instance of a block-dense pile, the pads
    // pushing into neighbours and onto the table; with the reflex off too, so that the arm
    // rams the pads into the pile with hundreds of newtons, more than the drive's 70 N: the
    // self-locking spindle must hold the fingers against that.
    let blocks = load_set(&library_dir().join("blocks")).unwrap();
    let pile = Scene::build(Scenario::BlockDense, 3, blocks, &SettleConfig::default()).unwrap();
    let mut outcomes = std::collections::BTreeSet::new();
    let mut rammed = 0.0f64;
    for enabled in [true, false] {
        let exec = ExecConfig { reflex: ReflexConfig { enabled, ..ReflexConfig::default() }, ..ExecConfig::default() };
        let mut rehearsal = Rehearsal::new(&pile, exec).unwrap();
        for (i, p) in pile.rest_poses.iter().enumerate().step_by(3) {
            let e = rehearsal.attempt(&top_down(p.translation.vector, p.rotation * Vector3::x()), 0.07);
            assert_finger_speed_within_limit(&e, &format!("block-dense instance {i}, reflex {enabled}: {:?}", e.outcome));
            outcomes.insert(e.outcome.name());
            if !enabled {
                rammed = rammed.max(e.diagnostics.peak_force_n);
            }
        }
    }
    assert!(rammed > 140.0, "without the reflex some grasp pressed on the arm with more than twice the drive's force: {rammed} N");
    assert!(outcomes.len() >= 2, "the grasps ended in more than one way: {outcomes:?}");
}
