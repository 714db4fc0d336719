//! Scripted grasps with the real arm on real library blocks: a top-down grasp on a lone block
//! lifts it, a grasp in empty air is `empty`, a grasp on a non-target is `wrong_object`, and a
//! pose out of reach is `ik_failed`.
use clutterbench::math::rotation_from_z_x;
use clutterbench::objects::{library_dir, load_set};
use clutterbench::sim::execute::{execute, plan, ExecConfig, Outcome};
use clutterbench::sim::ik::ArmIk;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use nalgebra::{Isometry3, Translation3, Vector3};

#[test]
fn scripted_top_down_grasps_on_library_blocks() {
    let blocks = load_set(&library_dir().join("blocks")).unwrap();
    let pick = |n: &str| blocks.iter().find(|k| k.name == n).unwrap_or_else(|| panic!("no block '{n}'")).clone();
    // NovelSingle places one copy of each given kind: a lone cube and a lone cylinder.
    let scene = Scene::build(Scenario::NovelSingle, 2, vec![pick("cube"), pick("cylinder")], &SettleConfig::default()).unwrap();
    let cube = scene.instances.iter().find(|i| i.kind_name == "cube").unwrap().id;
    let cyl = scene.instances.iter().find(|i| i.kind_name == "cylinder").unwrap().id;
    let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
    let cfg = ExecConfig::default();
    let mut ik = ArmIk::new().unwrap();
    let mut attempt = |at: Vector3<f64>, closing: Vector3<f64>, targets: &[usize]| {
        let closing = Vector3::new(closing.x, closing.y, 0.0).normalize();
        let pose = Isometry3::from_parts(Translation3::from(at), rotation_from_z_x(-Vector3::z(), closing.cross(&-Vector3::z())));
        let p = plan(&mut ik, &pose, &cfg).expect("reachable");
        let mut data = scene.settled_data();
        execute(&mut data, &scene.layout, &p, 0.07, &rest, targets, &cfg)
    };
    // Close across the cube's face normal that is most horizontal.
    let cp = scene.rest_poses[cube];
    let ax = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| cp.rotation * a);
    let side = *ax.iter().min_by(|a, b| a.z.abs().partial_cmp(&b.z.abs()).unwrap()).unwrap();
    let e = attempt(cp.translation.vector, side, &[cube]);
    assert_eq!(e.outcome, Outcome::Success, "{e:?}");
    assert_eq!(e.held_instance, Some(cube));
    let e = attempt(Vector3::new(0.45, 0.35, 0.12), Vector3::y(), &[cube]);
    assert_eq!(e.outcome, Outcome::Empty, "{e:?}");
    // The cylinder: close across its axis when it lies down, across its diameter when it stands.
    let yp = scene.rest_poses[cyl];
    let axis = yp.rotation * Vector3::z();
    let closing = if axis.z.abs() > 0.7 { Vector3::x() } else { axis.cross(&Vector3::z()) };
    let e = attempt(yp.translation.vector, closing, &[cube]);
    assert_eq!(e.outcome, Outcome::WrongObject, "{e:?}");
    assert_eq!(e.held_instance, Some(cyl));
    // Out of the arm's reach: ik_failed, and the simulation is not stepped.
    let far = Isometry3::from_parts(Translation3::new(1.6, 0.0, 0.1), rotation_from_z_x(-Vector3::z(), Vector3::x()));
    let mut data = scene.settled_data();
    let e = clutterbench::sim::execute::attempt(&mut data, &scene.layout, &mut ik, &far, 0.07, &rest, &[cube], &cfg);
    assert_eq!((e.outcome, e.steps), (Outcome::IkFailed, 0), "{e:?}");
}
