//! 3D convex hull (incremental, O(n^2)): used to build the convex collision pieces of the
//! generated objects from sampled surface points.
use super::mesh::TriMesh;
use nalgebra::Vector3;
use std::collections::HashSet;

fn v(p: [f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

/// The convex hull of `points` as a closed, outward-oriented mesh, or `None` when the
/// points are (nearly) coplanar. Points inside the hull or on its faces are dropped.
pub fn convex_hull(points: &[[f64; 3]]) -> Option<TriMesh> {
    if points.len() < 4 {
        return None;
    }
    let p: Vec<Vector3<f64>> = points.iter().map(|&q| v(q)).collect();
    let (lo, hi) = p.iter().fold((p[0], p[0]), |(lo, hi), q| (lo.inf(q), hi.sup(q)));
    let diag = (hi - lo).norm();
    if diag <= 0.0 {
        return None;
    }
    let eps = 1e-9 * diag;
    // Initial tetrahedron from extreme points.
    let i0 = (0..p.len()).min_by(|&a, &b| p[a].x.total_cmp(&p[b].x))?;
    let i1 = (0..p.len()).max_by(|&a, &b| (p[a] - p[i0]).norm().total_cmp(&(p[b] - p[i0]).norm()))?;
    let dir = (p[i1] - p[i0]).normalize();
    let line_dist = |q: &Vector3<f64>| {
        let d = q - p[i0];
        (d - dir * dir.dot(&d)).norm()
    };
    let i2 = (0..p.len()).max_by(|&a, &b| line_dist(&p[a]).total_cmp(&line_dist(&p[b])))?;
    if line_dist(&p[i2]) <= eps {
        return None;
    }
    let nrm = (p[i1] - p[i0]).cross(&(p[i2] - p[i0])).normalize();
    let i3 = (0..p.len()).max_by(|&a, &b| nrm.dot(&(p[a] - p[i0])).abs().total_cmp(&nrm.dot(&(p[b] - p[i0])).abs()))?;
    if nrm.dot(&(p[i3] - p[i0])).abs() <= eps {
        return None;
    }
    let centre = (p[i0] + p[i1] + p[i2] + p[i3]) / 4.0;
    let plane = |f: &[usize; 3]| {
        let n = (p[f[1]] - p[f[0]]).cross(&(p[f[2]] - p[f[0]])).normalize();
        (n, n.dot(&p[f[0]]))
    };
    let mut faces: Vec<[usize; 3]> = Vec::new();
    for f in [[i0, i1, i2], [i0, i1, i3], [i0, i2, i3], [i1, i2, i3]] {
        let (n, d) = plane(&f);
        faces.push(if n.dot(&centre) - d > 0.0 { [f[0], f[2], f[1]] } else { f });
    }
    let used = [i0, i1, i2, i3];
    for (k, q) in p.iter().enumerate() {
        if used.contains(&k) {
            continue;
        }
        let visible: Vec<bool> = faces
            .iter()
            .map(|f| {
                let (n, d) = plane(f);
                n.dot(q) - d > eps
            })
            .collect();
        if !visible.iter().any(|&x| x) {
            continue;
        }
        let vis_edges: HashSet<(usize, usize)> = faces.iter().zip(&visible).filter(|(_, &vis)| vis).flat_map(|(f, _)| [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])]).collect();
        let mut next: Vec<[usize; 3]> = faces.iter().zip(&visible).filter(|(_, &vis)| !vis).map(|(f, _)| *f).collect();
        let mut horizon: Vec<(usize, usize)> = vis_edges.iter().filter(|(a, b)| !vis_edges.contains(&(*b, *a))).copied().collect();
        horizon.sort_unstable();
        for (a, b) in horizon {
            next.push([a, b, k]);
        }
        faces = next;
    }
    // Compact the vertex list in first-use order (deterministic).
    let mut remap = vec![u32::MAX; p.len()];
    let mut vertices = Vec::new();
    let mut out_faces = Vec::new();
    for f in &faces {
        let mut g = [0u32; 3];
        for (slot, &i) in g.iter_mut().zip(f) {
            if remap[i] == u32::MAX {
                remap[i] = vertices.len() as u32;
                vertices.push(points[i]);
            }
            *slot = remap[i];
        }
        out_faces.push(g);
    }
    Some(TriMesh { vertices, faces: out_faces })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::shapes;

    #[test]
    fn hull_of_cube_corners_and_interior_is_the_cube() {
        let mut pts = shapes::cuboid([0.02, 0.04, 0.06]).vertices;
        pts.push([0.0, 0.0, 0.0]);
        pts.push([0.005, -0.01, 0.02]);
        let h = convex_hull(&pts).unwrap();
        assert_eq!(h.vertices.len(), 8);
        assert!(h.is_closed());
        assert!((h.volume() - 0.02 * 0.04 * 0.06).abs() < 1e-15);
        assert!(h.is_convex(1e-12));
    }

    #[test]
    fn hull_of_sphere_points_is_closed_and_convex() {
        let pts = shapes::ellipsoid([0.03, 0.02, 0.025], 20, 12).vertices;
        let h = convex_hull(&pts).unwrap();
        assert!(h.is_closed());
        assert!(h.volume() > 0.0);
        assert!(h.is_convex(1e-12));
    }

    #[test]
    fn flat_points_have_no_hull() {
        let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]];
        assert!(convex_hull(&pts).is_none());
    }
}
