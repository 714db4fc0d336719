//! Fidelity probe: scripted top-down grasps on the cubes of block-normal scenes that lie flat
//! on the table, executed with the arm, printing what the execution measured about itself
//! (finger speed while closing and at first contact, pad penetration, TCP error at closing).
//!
//! `cargo run --release --example scripted_grasp -- [first seed] [scenes]`
use clutterbench::math::rotation_from_z_x;
use clutterbench::objects::{library_dir, load_set};
use clutterbench::sim::execute::{execute, plan, ExecConfig};
use clutterbench::sim::ik::ArmIk;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use nalgebra::{Isometry3, Translation3, Vector3};

fn main() -> anyhow::Result<()> {
    let args: Vec<u64> = std::env::args().skip(1).map(|a| a.parse()).collect::<Result<_, _>>()?;
    let first = args.first().copied().unwrap_or(1);
    let scenes = args.get(1).copied().unwrap_or(3);
    let blocks = load_set(&library_dir().join("blocks"))?;
    let cfg = ExecConfig::default();
    let mut ik = ArmIk::new()?;
    println!("seed,instance,outcome,tcp_error_mm,tcp_error_deg,max_finger_speed_m_s,contact_finger_speed_m_s,max_pad_penetration_mm,steps");
    for seed in first..first + scenes {
        let scene = Scene::build(Scenario::BlockNormal, seed, blocks.clone(), &SettleConfig::default())?;
        let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
        for inst in scene.instances.iter().filter(|i| i.kind_name == "cube") {
            let pose = scene.rest_poses[inst.id];
            let ax = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| pose.rotation * a);
            // Flat on the table: one face normal vertical, centre at half the cube's side.
            if !ax.iter().any(|a| a.z.abs() > 0.98) || pose.translation.vector.z > 0.025 {
                continue;
            }
            let side = *ax.iter().min_by(|a, b| a.z.abs().partial_cmp(&b.z.abs()).unwrap()).unwrap();
            let closing = Vector3::new(side.x, side.y, 0.0).normalize();
            let tcp = Isometry3::from_parts(Translation3::from(pose.translation.vector), rotation_from_z_x(-Vector3::z(), closing.cross(&-Vector3::z())));
            let Some(p) = plan(&mut ik, &tcp, &cfg) else { continue };
            let mut data = scene.settled_data();
            let e = execute(&mut data, &scene.layout, &p, 0.05, &rest, &[inst.id], &cfg);
            let d = e.diagnostics;
            println!(
                "{seed},{},{},{:.2},{:.2},{:.4},{},{:.2},{}",
                inst.id,
                e.outcome,
                d.tcp_error_m.unwrap_or(f64::NAN) * 1e3,
                d.tcp_error_rad.unwrap_or(f64::NAN).to_degrees(),
                d.max_finger_speed(),
                d.contact_finger_speed.map(|v| format!("{v:.3}")).unwrap_or_default(),
                d.max_pad_penetration * 1e3,
                e.steps
            );
        }
    }
    Ok(())
}
