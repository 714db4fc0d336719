//! Closed-mesh generators for primitives: boxes, prisms from 2D polygons (convex or not),
//! cylinders, lathes (solids of revolution), ellipsoids, capsules and swept tubes.
//! Every generator returns a closed, outward-oriented mesh.
use super::mesh::TriMesh;
use std::f64::consts::PI;

/// A box of full size `size`, centred at the origin.
pub fn cuboid(size: [f64; 3]) -> TriMesh {
    let (x, y) = (size[0] / 2.0, size[1] / 2.0);
    prism(&[[-x, -y], [x, -y], [x, y], [-x, y]], size[2])
}

/// A cylinder of radius `r` and length `h` along z, centred at the origin, with `n` sides
/// (vertices on the circle, so the mesh is inscribed).
pub fn cylinder(r: f64, h: f64, n: usize) -> TriMesh {
    prism(&regular_polygon(r, n, 0.0), h)
}

/// A regular `n`-gon of circumradius `r`, first vertex at angle `phase` (radians), CCW.
pub fn regular_polygon(r: f64, n: usize, phase: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = phase + 2.0 * PI * i as f64 / n as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// A rectangle `w` x `h` centred at the origin with corners rounded to radius `rc`
/// (`per_corner` segments per quarter circle), CCW.
pub fn rounded_rectangle(w: f64, h: f64, rc: f64, per_corner: usize) -> Vec<[f64; 2]> {
    let (cx, cy) = (w / 2.0 - rc, h / 2.0 - rc);
    let centres = [[cx, cy], [-cx, cy], [-cx, -cy], [cx, -cy]];
    let mut pts = Vec::new();
    for (q, c) in centres.iter().enumerate() {
        for k in 0..=per_corner {
            let a = (q as f64 + k as f64 / per_corner as f64) * PI / 2.0;
            pts.push([c[0] + rc * a.cos(), c[1] + rc * a.sin()]);
        }
    }
    pts
}

/// Signed area of a 2D polygon (positive when counter-clockwise).
pub fn polygon_area(poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

fn cross2(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Triangulates a simple polygon (convex or concave) by ear clipping. Returns index
/// triples into `poly`, counter-clockwise whatever the input winding.
pub fn triangulate_polygon(poly: &[[f64; 2]]) -> Vec<[usize; 3]> {
    let mut idx: Vec<usize> = (0..poly.len()).collect();
    if polygon_area(poly) < 0.0 {
        idx.reverse();
    }
    let mut tris = Vec::new();
    while idx.len() > 3 {
        let n = idx.len();
        let mut clipped = None;
        for i in 0..n {
            let (a, b, c) = (idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]);
            if cross2(poly[a], poly[b], poly[c]) <= 1e-18 {
                continue;
            }
            let inside = idx.iter().any(|&p| {
                p != a && p != b && p != c && {
                    let q = poly[p];
                    cross2(poly[a], poly[b], q) >= 0.0 && cross2(poly[b], poly[c], q) >= 0.0 && cross2(poly[c], poly[a], q) >= 0.0
                }
            });
            if !inside {
                clipped = Some(i);
                break;
            }
        }
        // Numerical fallback: clip the most convex vertex.
        let i = clipped.unwrap_or_else(|| {
            (0..n)
                .max_by(|&i, &j| {
                    let f = |i: usize| cross2(poly[idx[(i + n - 1) % n]], poly[idx[i]], poly[idx[(i + 1) % n]]);
                    f(i).total_cmp(&f(j))
                })
                .unwrap_or(0)
        });
        tris.push([idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]]);
        idx.remove(i);
    }
    if idx.len() == 3 {
        tris.push([idx[0], idx[1], idx[2]]);
    }
    tris
}

/// Extrudes a simple 2D polygon (in the xy plane) along z over `h`, centred on z = 0.
pub fn prism(poly: &[[f64; 2]], h: f64) -> TriMesh {
    let n = poly.len();
    let mut vertices = Vec::with_capacity(2 * n);
    for z in [-h / 2.0, h / 2.0] {
        vertices.extend(poly.iter().map(|p| [p[0], p[1], z]));
    }
    let mut faces = Vec::new();
    for t in triangulate_polygon(poly) {
        faces.push([t[0] as u32, t[2] as u32, t[1] as u32]);
        faces.push([(t[0] + n) as u32, (t[1] + n) as u32, (t[2] + n) as u32]);
    }
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b, c, d) = (i as u32, j as u32, (j + n) as u32, (i + n) as u32);
        faces.push([a, b, c]);
        faces.push([a, c, d]);
    }
    let mut m = TriMesh { vertices, faces };
    m.orient_outward();
    m
}

/// Maps a mesh built with its profile in the xy plane (extruded along z) so that the
/// profile lies in the xz plane (profile y becomes height z, extrusion along y).
pub fn profile_to_xz(m: &TriMesh) -> TriMesh {
    let mut out = TriMesh { vertices: m.vertices.iter().map(|v| [v[0], -v[2], v[1]]).collect(), faces: m.faces.clone() };
    out.orient_outward();
    out
}

/// A solid of revolution about z. `profile` is a list of (radius, z) points from one pole
/// to the other (end points normally at radius 0); `angles` are the sample angles around
/// z (increasing, spanning less than a full turn; the seam closes itself). Returns the mesh
/// and the grid of vertex indices `grid[profile_index][angle_index]` so callers can cut
/// and stitch (the mug handle does).
pub fn lathe_grid(profile: &[[f64; 2]], angles: &[f64]) -> (TriMesh, Vec<Vec<u32>>) {
    let mut vertices = Vec::new();
    let mut grid = Vec::new();
    for p in profile {
        if p[0].abs() < 1e-15 {
            vertices.push([0.0, 0.0, p[1]]);
            grid.push(vec![(vertices.len() - 1) as u32; angles.len()]);
        } else {
            let row = angles
                .iter()
                .map(|a| {
                    vertices.push([p[0] * a.cos(), p[0] * a.sin(), p[1]]);
                    (vertices.len() - 1) as u32
                })
                .collect();
            grid.push(row);
        }
    }
    (TriMesh { vertices, faces: Vec::new() }, grid)
}

/// Adds the two triangles of the lathe band quad between profile rows `i`, `i + 1` and
/// angle columns `j`, `j + 1` (wrapping), skipping degenerate pole triangles.
pub fn lathe_quad(m: &mut TriMesh, grid: &[Vec<u32>], i: usize, j: usize) {
    let n = grid[i].len();
    let (a, b) = (grid[i][j], grid[i][(j + 1) % n]);
    let (c, d) = (grid[i + 1][(j + 1) % n], grid[i + 1][j]);
    for f in [[a, b, c], [a, c, d]] {
        if f[0] != f[1] && f[1] != f[2] && f[0] != f[2] {
            m.faces.push(f);
        }
    }
}

/// A closed solid of revolution about z from a (radius, z) profile running pole to pole,
/// with `n` uniform angular samples.
pub fn lathe(profile: &[[f64; 2]], n: usize) -> TriMesh {
    let angles: Vec<f64> = (0..n).map(|j| 2.0 * PI * j as f64 / n as f64).collect();
    let (mut m, grid) = lathe_grid(profile, &angles);
    for i in 0..profile.len() - 1 {
        for j in 0..n {
            lathe_quad(&mut m, &grid, i, j);
        }
    }
    m.orient_outward();
    m
}

/// An ellipsoid with semi-axes `r`, centred at the origin (`n_lon` x `n_lat` samples).
pub fn ellipsoid(r: [f64; 3], n_lon: usize, n_lat: usize) -> TriMesh {
    let profile: Vec<[f64; 2]> = (0..=n_lat)
        .map(|i| {
            let t = PI * i as f64 / n_lat as f64;
            [t.sin(), -t.cos()]
        })
        .collect();
    let unit = lathe(&profile, n_lon);
    unit.scaled(r)
}

/// A capsule of radius `r` whose cylinder part has length `length`, axis z, centred.
pub fn capsule(r: f64, length: f64, n: usize) -> TriMesh {
    let half = n.max(2) / 2;
    let mut profile = Vec::new();
    for i in 0..=half {
        let t = PI / 2.0 * i as f64 / half as f64;
        profile.push([r * t.sin(), -length / 2.0 - r * t.cos()]);
    }
    for i in 0..=half {
        let t = PI / 2.0 * i as f64 / half as f64;
        profile.push([r * t.cos(), length / 2.0 + r * t.sin()]);
    }
    lathe(&profile, n)
}

/// A closed tube through `rings` (each a closed loop of the same vertex count), capped by
/// the points `start` and `end` (fans). Used for the banana.
pub fn loft_with_poles(start: [f64; 3], rings: &[Vec<[f64; 3]>], end: [f64; 3]) -> TriMesh {
    let k = rings[0].len() as u32;
    let mut vertices = vec![start];
    for r in rings {
        vertices.extend_from_slice(r);
    }
    vertices.push(end);
    let end_idx = (vertices.len() - 1) as u32;
    let ring = |i: usize, j: u32| 1 + i as u32 * k + (j % k);
    let mut faces = Vec::new();
    for j in 0..k {
        faces.push([0, ring(0, j + 1), ring(0, j)]);
        faces.push([end_idx, ring(rings.len() - 1, j), ring(rings.len() - 1, j + 1)]);
    }
    for i in 0..rings.len() - 1 {
        for j in 0..k {
            let (a, b, c, d) = (ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j));
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    let mut m = TriMesh { vertices, faces };
    m.orient_outward();
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generators_are_closed_and_outward() {
        let meshes = [
            cuboid([0.01, 0.02, 0.03]),
            cylinder(0.02, 0.05, 24),
            prism(&regular_polygon(0.02, 6, 0.0), 0.04),
            lathe(&[[0.0, 0.0], [0.02, 0.0], [0.02, 0.03], [0.0, 0.03]], 16),
            ellipsoid([0.03, 0.02, 0.01], 16, 10),
            capsule(0.01, 0.04, 12),
            profile_to_xz(&prism(&rounded_rectangle(0.05, 0.03, 0.01, 4), 0.02)),
        ];
        for m in &meshes {
            assert!(m.is_closed(), "open mesh");
            assert!(m.volume() > 0.0);
        }
    }

    #[test]
    fn concave_polygon_triangulation_covers_its_area() {
        // A U shape: a 3 x 2 rectangle less a 1 x 1 notch, area 5.
        let u = [[0.0, 0.0], [3.0, 0.0], [3.0, 2.0], [2.0, 2.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
        let tris = triangulate_polygon(&u);
        assert_eq!(tris.len(), u.len() - 2);
        let area: f64 = tris.iter().map(|t| cross2(u[t[0]], u[t[1]], u[t[2]]) / 2.0).sum();
        assert!((area - 5.0).abs() < 1e-12, "area {area}");
        for t in &tris {
            assert!(cross2(u[t[0]], u[t[1]], u[t[2]]) > 0.0);
        }
    }

    #[test]
    fn ellipsoid_volume_approaches_analytic() {
        let m = ellipsoid([0.03, 0.02, 0.01], 96, 64);
        let v = 4.0 / 3.0 * PI * 0.03 * 0.02 * 0.01;
        assert!((m.volume() - v).abs() / v < 2e-3);
    }
}
