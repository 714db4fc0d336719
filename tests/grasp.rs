//! Scripted grasps with the real arm on real library blocks, through the one execution path
//! (`Rehearsal`): a top-down grasp on a lone block lifts it, with the fingers never faster
//! than the Franka Hand's, the TCP within 2 mm of the plan when closing starts, and the finger
//! pads' own contact parameters applied; a grasp in empty air is `empty`, a grasp on a
//! non-target is `wrong_object`, and a pose out of reach is `ik_failed`.
use clutterbench::math::rotation_from_z_x;
use clutterbench::objects::{library_dir, load_set};
use clutterbench::sim::execute::{ExecConfig, Execution, Outcome};
use clutterbench::sim::rehearsal::Rehearsal;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use clutterbench::sim::world::FINGER_SPEED;
use nalgebra::{Isometry3, Translation3, Vector3};

fn top_down(at: Vector3<f64>, closing: Vector3<f64>) -> clutterbench::math::Pose {
    let closing = Vector3::new(closing.x, closing.y, 0.0).normalize();
    Isometry3::from_parts(Translation3::from(at), rotation_from_z_x(-Vector3::z(), closing.cross(&-Vector3::z())))
}

/// The execution met the fidelity bounds: fingers no faster than the hand's, the TCP at the
/// grasp when closing started.
fn assert_faithful(e: &Execution) {
    let d = e.diagnostics;
    assert!(d.max_finger_speed <= FINGER_SPEED + 1e-6, "finger speed {} m/s over the hand's {FINGER_SPEED}", d.max_finger_speed);
    assert!(d.max_finger_speed > 0.5 * FINGER_SPEED, "the fingers hardly moved: {d:?}");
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
