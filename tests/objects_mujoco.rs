//! MuJoCo sanity check of the library: each kind, dropped alone onto a plane from a few
//! orientations, compiles (convex meshes, full inertia) and comes to rest on the plane
//! without sinking or exploding. The MJCF here is a minimal test-only converter; the
//! simulator builds its own from `ObjectKind`.
use clutterbench::math::{pose_from_pos_quat, quat_wxyz};
use clutterbench::objects::{library_dir, load_set, CollisionShape, ObjectKind};
use mujoco_rs::prelude::*;
use std::fmt::Write as _;

fn mjcf(k: &ObjectKind, quat: [f64; 4], drop: f64) -> String {
    let (mut assets, mut geoms) = (String::new(), String::new());
    let f = k.material.friction;
    for (i, p) in k.collision.iter().enumerate() {
        let t = p.origin.translation.vector;
        let q = quat_wxyz(&p.origin);
        let place = format!("pos=\"{} {} {}\" quat=\"{} {} {} {}\" friction=\"{} {} {}\" condim=\"4\"", t.x, t.y, t.z, q[0], q[1], q[2], q[3], f[0], f[1], f[2]);
        match &p.shape {
            CollisionShape::Box { half_extents: h } => {
                let _ = writeln!(geoms, "<geom type=\"box\" size=\"{} {} {}\" {place}/>", h[0], h[1], h[2]);
            }
            CollisionShape::Cylinder { radius, length } => {
                let _ = writeln!(geoms, "<geom type=\"cylinder\" size=\"{radius} {}\" {place}/>", length / 2.0);
            }
            CollisionShape::Sphere { radius } => {
                let _ = writeln!(geoms, "<geom type=\"sphere\" size=\"{radius}\" {place}/>");
            }
            CollisionShape::ConvexMesh(m) => {
                let verts: Vec<String> = m.vertices.iter().map(|v| format!("{} {} {}", v[0], v[1], v[2])).collect();
                let _ = writeln!(assets, "<mesh name=\"c{i}\" vertex=\"{}\"/>", verts.join(" "));
                let _ = writeln!(geoms, "<geom type=\"mesh\" mesh=\"c{i}\" {place}/>");
            }
        }
    }
    let c = k.com;
    let i = k.inertia;
    format!(
        r#"<mujoco>
  <option timestep="0.002" cone="elliptic" impratio="10" integrator="implicitfast"/>
  <asset>{assets}</asset>
  <worldbody>
    <geom type="plane" size="1 1 0.1" friction="0.5 0.005 0.0001"/>
    <body pos="0 0 {drop}" quat="{} {} {} {}">
      <freejoint/>
      <inertial pos="{} {} {}" mass="{}" fullinertia="{} {} {} {} {} {}"/>
      {geoms}
    </body>
  </worldbody>
</mujoco>"#,
        quat[0], quat[1], quat[2], quat[3], c[0], c[1], c[2], k.mass, i[0], i[1], i[2], i[3], i[4], i[5]
    )
}

#[test]
fn every_kind_settles_on_a_plane() {
    let mut kinds = load_set(&library_dir().join("blocks")).unwrap();
    kinds.extend(load_set(&library_dir().join("novel")).unwrap());
    let orientations = [[1.0, 0.0, 0.0, 0.0], [0.8, 0.6, 0.0, 0.0], [0.6, 0.3, 0.7, 0.2]];
    for k in &kinds {
        for q in orientations {
            let n = (q.iter().map(|x| x * x).sum::<f64>()).sqrt();
            let q = q.map(|x| x / n);
            let drop = k.bounding_radius() + 0.01;
            let model = MjModel::from_xml_string(&mjcf(k, q, drop)).unwrap_or_else(|e| panic!("{}: {e:?}", k.name));
            let mut data = model.make_data();
            for _ in 0..1500 {
                data.step();
            }
            let qpos = data.qpos().to_vec();
            let qvel = data.qvel().to_vec();
            assert!(qpos.iter().chain(&qvel).all(|x| x.is_finite()), "{}: NaN", k.name);
            // Lowest visual vertex in the world: on the plane (contact margin / penetration
            // of a millimetre at most).
            let pose = pose_from_pos_quat([qpos[0], qpos[1], qpos[2]], [qpos[3], qpos[4], qpos[5], qpos[6]]);
            let lowest = k.visual.vertices.iter().map(|&v| (pose * nalgebra::Point3::from(v)).z).fold(f64::INFINITY, f64::min);
            assert!(lowest.abs() < 2e-3, "{} from {q:?}: lowest visual point at {lowest} m", k.name);
            let speed = qvel.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(speed < 0.05, "{} from {q:?}: still moving ({speed})", k.name);
        }
    }
}
