//! Renders every library object (visual mesh, and collision parts) to a PNG contact sheet
//! with a tiny z-buffer rasterizer: `cargo run --release --example preview_objects OUT.png blocks|novel`.
use clutterbench::objects::{library_dir, load_set, shapes, CollisionShape, TriMesh};
use nalgebra::{Rotation3, Vector3};

const S: usize = 200;

fn render(mesh: &TriMesh, rot: &Rotation3<f64>, scale: f64, img: &mut [u8], w: usize, ox: usize, oy: usize) {
    let mut z = vec![f64::NEG_INFINITY; S * S];
    let light = Vector3::new(0.3, -0.5, 0.8).normalize();
    let pts: Vec<Vector3<f64>> = mesh.vertices.iter().map(|v| rot * Vector3::new(v[0], v[1], v[2])).collect();
    for f in &mesh.faces {
        let (a, b, c) = (pts[f[0] as usize], pts[f[1] as usize], pts[f[2] as usize]);
        let n = (b - a).cross(&(c - a));
        if n.z <= 0.0 {
            continue;
        }
        let shade = 0.25 + 0.75 * n.normalize().dot(&light).max(0.0);
        let to = |p: Vector3<f64>| (S as f64 / 2.0 + p.x * scale, S as f64 / 2.0 - p.y * scale);
        let (pa, pb, pc) = (to(a), to(b), to(c));
        let minx = pa.0.min(pb.0).min(pc.0).floor().max(0.0) as usize;
        let maxx = (pa.0.max(pb.0).max(pc.0).ceil() as usize).min(S - 1);
        let miny = pa.1.min(pb.1).min(pc.1).floor().max(0.0) as usize;
        let maxy = (pa.1.max(pb.1).max(pc.1).ceil() as usize).min(S - 1);
        let area = (pb.0 - pa.0) * (pc.1 - pa.1) - (pb.1 - pa.1) * (pc.0 - pa.0);
        if area.abs() < 1e-12 {
            continue;
        }
        for y in miny..=maxy {
            for x in minx..=maxx {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let w0 = ((pb.0 - px) * (pc.1 - py) - (pb.1 - py) * (pc.0 - px)) / area;
                let w1 = ((pc.0 - px) * (pa.1 - py) - (pc.1 - py) * (pa.0 - px)) / area;
                let w2 = 1.0 - w0 - w1;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let d = w0 * a.z + w1 * b.z + w2 * c.z;
                if d > z[y * S + x] {
                    z[y * S + x] = d;
                    let v = (shade * 255.0) as u8;
                    let i = ((oy + y) * w + ox + x) * 3;
                    img[i] = v;
                    img[i + 1] = v;
                    img[i + 2] = v;
                }
            }
        }
    }
}

fn main() {
    let out = std::env::args().nth(1).unwrap_or("previews.png".into());
    let set = std::env::args().nth(2).unwrap_or("blocks".into());
    let kinds = load_set(&library_dir().join(&set)).unwrap();
    let views = [Rotation3::from_euler_angles(-1.0, 0.0, 0.6), Rotation3::from_euler_angles(-std::f64::consts::FRAC_PI_2, 0.0, 0.0), Rotation3::identity()];
    let cols = 2 * views.len();
    let (w, h) = (cols * S, kinds.len() * S);
    let mut img = vec![40u8; w * h * 3];
    for (r, k) in kinds.iter().enumerate() {
        let scale = 0.8 * S as f64 / (2.0 * k.bounding_radius());
        let mut coll = TriMesh::default();
        for p in &k.collision {
            let m = match &p.shape {
                CollisionShape::Box { half_extents: e } => shapes::cuboid([2.0 * e[0], 2.0 * e[1], 2.0 * e[2]]),
                CollisionShape::Cylinder { radius, length } => shapes::cylinder(*radius, *length, 32),
                CollisionShape::Sphere { radius } => shapes::ellipsoid([*radius; 3], 24, 12),
                CollisionShape::ConvexMesh(m) => m.clone(),
            };
            // Shrink each part a little about its centroid so the pieces are visible.
            let m = m.transformed(&p.origin);
            let c = m.mass_properties().centroid;
            let m = m.translated([-c[0], -c[1], -c[2]]).scaled([0.93; 3]).translated(c);
            coll.append(&m);
        }
        for (v, rot) in views.iter().enumerate() {
            render(&k.visual, rot, scale, &mut img, w, v * S, r * S);
            render(&coll, rot, scale, &mut img, w, (views.len() + v) * S, r * S);
        }
    }
    clutterbench::imaging::write_rgb(std::path::Path::new(&out), w, h, &img).unwrap();
    println!("wrote {out}");
}
