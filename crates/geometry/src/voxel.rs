//! 32^3 occupancy grids over a 0.2 m cube (6.25 mm voxels), the input of every 3D CNN.
//!
//! **Index layout**: `cells[(ix * 32 + iy) * 32 + iz]`, C order `[x][y][z]` of the grid frame;
//! read as an NCDHW tensor `[1, 1, 32, 32, 32]` this is D = x, H = y, W = z.
//! Voxel `i` along an axis covers `[-0.1 + i h, -0.1 + (i + 1) h)` with h = 6.25 mm, so the cube
//! is centred at the grid frame's origin and a voxel's centre is `-0.1 + (i + 0.5) h`.
//!
//! Grid frames: a grasp-frame grid uses `world_from_grid = grasp.pose` (the TCP at the cube's
//! centre, axes of the gripper); an object-centred grid ([`OccupancyGrid::object_centred`]) uses
//! world-aligned axes and the centre of the cloud's bounding box.
use crate::math::Pose;
use nalgebra::{Point3, Translation3, UnitQuaternion};

/// Voxels per axis.
pub const GRID_N: usize = 32;
/// Voxels per grid.
pub const GRID_VOXELS: usize = GRID_N * GRID_N * GRID_N;
/// Edge of the cube, metres.
pub const CUBE_SIZE: f64 = 0.2;
/// Edge of one voxel, metres.
pub const VOXEL_SIZE: f64 = CUBE_SIZE / GRID_N as f64;
const HALF: f64 = 0.5 * CUBE_SIZE;

/// The voxel holding a grid-frame point, or `None` outside the cube (faces at +0.1 excluded).
#[inline]
pub fn voxel_of(p: &Point3<f64>) -> Option<[usize; 3]> {
    const INV: f64 = GRID_N as f64 / CUBE_SIZE;
    // In range the scaled coordinate is >= 0, so truncation equals floor.
    let f = |c: f64| {
        let t = (c + HALF) * INV;
        (t >= 0.0 && t < GRID_N as f64).then_some(t as usize)
    };
    Some([f(p.x)?, f(p.y)?, f(p.z)?])
}

/// The linear index of a voxel (see the module docs for the layout).
#[inline]
pub fn linear_index(v: [usize; 3]) -> usize {
    (v[0] * GRID_N + v[1]) * GRID_N + v[2]
}

/// The voxel of a linear index.
#[inline]
pub fn voxel_from_index(i: usize) -> [usize; 3] {
    [i / (GRID_N * GRID_N), (i / GRID_N) % GRID_N, i % GRID_N]
}

/// The centre of a voxel in the grid frame.
#[inline]
pub fn voxel_centre(v: [usize; 3]) -> Point3<f64> {
    let c = |i: usize| -HALF + (i as f64 + 0.5) * VOXEL_SIZE;
    Point3::new(c(v[0]), c(v[1]), c(v[2]))
}

/// Marks the voxels of grid-frame points in `out` (len [`GRID_VOXELS`], 1 = occupied);
/// points outside the cube are skipped. Returns how many points fell inside.
pub fn voxelize_into<'a>(points_grid: impl IntoIterator<Item = &'a Point3<f64>>, out: &mut [u8]) -> usize {
    debug_assert_eq!(out.len(), GRID_VOXELS);
    let mut n = 0;
    for p in points_grid {
        if let Some(v) = voxel_of(p) {
            out[linear_index(v)] = 1;
            n += 1;
        }
    }
    n
}

/// The world -> grid-frame map as a rotation matrix and an offset, p_g = R^T (p_w - t): the
/// one transform every voxelization uses, so grids built in different places agree bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct GridFromWorld {
    rt: nalgebra::Matrix3<f64>,
    t: nalgebra::Vector3<f64>,
}

impl GridFromWorld {
    /// The inverse of `world_from_grid`.
    pub fn new(world_from_grid: &Pose) -> Self {
        GridFromWorld { rt: world_from_grid.rotation.to_rotation_matrix().into_inner().transpose(), t: world_from_grid.translation.vector }
    }

    /// A world point in the grid frame.
    #[inline]
    pub fn apply(&self, p: &Point3<f64>) -> Point3<f64> {
        Point3::from(self.rt * (p.coords - self.t))
    }
}

/// One 32^3 occupancy grid with its frame.
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancyGrid {
    /// Pose of the grid frame (cube centre, cube axes) in the world.
    pub world_from_grid: Pose,
    /// Occupancy, 0 or 1, [`GRID_VOXELS`] long, layout as in the module docs.
    pub cells: Vec<u8>,
}

impl OccupancyGrid {
    /// An empty grid.
    pub fn empty(world_from_grid: Pose) -> Self {
        OccupancyGrid { world_from_grid, cells: vec![0; GRID_VOXELS] }
    }

    /// Voxelizes world-frame points in the given grid frame.
    pub fn from_world_points(world_from_grid: Pose, points_world: &[Point3<f64>]) -> Self {
        let mut g = Self::empty(world_from_grid);
        let grid_from_world = GridFromWorld::new(&world_from_grid);
        for p in points_world {
            if let Some(v) = voxel_of(&grid_from_world.apply(p)) {
                g.cells[linear_index(v)] = 1;
            }
        }
        g
    }

    /// Thresholds per-voxel probabilities (e.g. a shape-completion output, same layout).
    pub fn from_probabilities(world_from_grid: Pose, probs: &[f32], threshold: f32) -> Self {
        assert_eq!(probs.len(), GRID_VOXELS, "a grid has 32^3 voxels");
        OccupancyGrid { world_from_grid, cells: probs.iter().map(|&p| (p >= threshold) as u8).collect() }
    }

    /// The object-centred grid for shape completion: world-aligned axes, centred at the centre
    /// of the cloud's axis-aligned bounding box. `None` for an empty cloud.
    pub fn object_centred(points_world: &[Point3<f64>]) -> Option<Self> {
        let first = points_world.first()?;
        let (mut lo, mut hi) = (first.coords, first.coords);
        for p in points_world {
            lo = lo.inf(&p.coords);
            hi = hi.sup(&p.coords);
        }
        let c = 0.5 * (lo + hi);
        let frame = Pose::from_parts(Translation3::from(c), UnitQuaternion::identity());
        Some(Self::from_world_points(frame, points_world))
    }

    /// Whether a voxel is occupied; `false` outside the grid.
    #[inline]
    pub fn occupied(&self, v: [isize; 3]) -> bool {
        let n = GRID_N as isize;
        if v.iter().any(|&c| c < 0 || c >= n) {
            return false;
        }
        self.cells[linear_index([v[0] as usize, v[1] as usize, v[2] as usize])] != 0
    }

    /// Number of occupied voxels.
    pub fn count(&self) -> usize {
        self.cells.iter().filter(|&&c| c != 0).count()
    }

    /// Occupied voxel centres in the grid frame (the inverse of voxelization, up to h/2).
    pub fn points_grid(&self) -> Vec<Point3<f64>> {
        self.cells.iter().enumerate().filter(|(_, &c)| c != 0).map(|(i, _)| voxel_centre(voxel_from_index(i))).collect()
    }

    /// Occupied voxel centres in the world frame.
    pub fn points_world(&self) -> Vec<Point3<f64>> {
        self.points_grid().into_iter().map(|p| self.world_from_grid * p).collect()
    }

    /// The grid as f32 (0.0 / 1.0), ready for a tensor.
    pub fn to_f32(&self) -> Vec<f32> {
        self.cells.iter().map(|&c| c as f32).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation_from_z_x;
    use nalgebra::Vector3;

    fn iou(a: &[u8], b: &[u8]) -> f64 {
        let inter = a.iter().zip(b).filter(|(x, y)| **x != 0 && **y != 0).count();
        let uni = a.iter().zip(b).filter(|(x, y)| **x != 0 || **y != 0).count();
        inter as f64 / uni as f64
    }

    #[test]
    fn index_layout_is_c_order_xyz() {
        assert_eq!(linear_index([0, 0, 1]), 1);
        assert_eq!(linear_index([0, 1, 0]), 32);
        assert_eq!(linear_index([1, 0, 0]), 1024);
        for i in [0, 1, 33, 1025, GRID_VOXELS - 1] {
            assert_eq!(linear_index(voxel_from_index(i)), i);
            assert_eq!(voxel_of(&voxel_centre(voxel_from_index(i))), Some(voxel_from_index(i)));
        }
        assert_eq!(voxel_of(&Point3::new(0.1, 0.0, 0.0)), None);
        assert_eq!(voxel_of(&Point3::new(-0.1, -0.1, -0.1)), Some([0, 0, 0]));
    }

    #[test]
    fn axis_aligned_box_voxelizes_exactly() {
        // Box [-4h, 6h) x [-2h, 3h) x [0, 5h): dense samples strictly inside the voxels.
        let h = VOXEL_SIZE;
        let (lo, hi) = ([-4i32, -2, 0], [6i32, 3, 5]);
        let mut pts = Vec::new();
        let s = 4; // samples per voxel edge
        for x in lo[0] * s..hi[0] * s {
            for y in lo[1] * s..hi[1] * s {
                for z in lo[2] * s..hi[2] * s {
                    let c = |i: i32| (i as f64 + 0.5) * h / s as f64;
                    pts.push(Point3::new(c(x), c(y), c(z)));
                }
            }
        }
        // Seen through a rotated, shifted grasp frame: world points = world_from_grid * box.
        let frame = Pose::from_parts(Translation3::new(0.4, -0.1, 0.05), rotation_from_z_x(Vector3::new(0.2, 0.3, -1.0), Vector3::x()));
        let world: Vec<_> = pts.iter().map(|p| frame * p).collect();
        let g = OccupancyGrid::from_world_points(frame, &world);
        let mut expected = vec![0u8; GRID_VOXELS];
        for i in 0..GRID_VOXELS {
            let v = voxel_from_index(i);
            let inside = (0..3).all(|k| {
                let j = v[k] as i32 - 16;
                j >= lo[k] && j < hi[k]
            });
            expected[i] = inside as u8;
        }
        assert_eq!(g.count(), 10 * 5 * 5);
        assert_eq!(g.cells, expected);
    }

    #[test]
    fn cylinder_matches_analytic_occupancy() {
        // Solid cylinder about z, radius 30 mm, z in [-20, 35] mm, offset off the voxel lattice.
        let (r, za, zb, cx, cy) = (0.03, -0.02, 0.035, 0.0031, -0.0017);
        let step = 0.0005;
        let mut pts = Vec::new();
        let n = (r / step) as i32 + 1;
        let mut z = za;
        while z <= zb {
            for i in -n..=n {
                for j in -n..=n {
                    let (x, y) = (i as f64 * step, j as f64 * step);
                    if x * x + y * y <= r * r {
                        pts.push(Point3::new(cx + x, cy + y, z));
                    }
                }
            }
            z += step;
        }
        let g = OccupancyGrid::from_world_points(Pose::identity(), &pts);
        // Analytic: a voxel is occupied iff it intersects the cylinder.
        let mut expected = vec![0u8; GRID_VOXELS];
        for (i, e) in expected.iter_mut().enumerate() {
            let c = voxel_centre(voxel_from_index(i));
            let h2 = VOXEL_SIZE / 2.0;
            let nx = (cx).clamp(c.x - h2, c.x + h2) - cx;
            let ny = (cy).clamp(c.y - h2, c.y + h2) - cy;
            let z_ok = c.z + h2 > za && c.z - h2 < zb;
            *e = (z_ok && nx * nx + ny * ny < r * r) as u8;
        }
        let v = iou(&g.cells, &expected);
        assert!(v > 0.95, "IoU {v}");
    }

    #[test]
    fn world_grid_world_round_trip() {
        let frame = Pose::from_parts(Translation3::new(0.5, 0.02, 0.1), rotation_from_z_x(Vector3::new(-0.5, 0.1, -0.8), Vector3::y()));
        let p = Point3::new(0.47, 0.05, 0.08);
        let q = frame * (frame.inverse() * p);
        assert!((p - q).norm() < 1e-12);
        // Voxel centres map back to the voxels they came from, in any frame.
        let pts = vec![p, Point3::new(0.52, -0.03, 0.12)];
        let g = OccupancyGrid::from_world_points(frame, &pts);
        let back = g.points_world();
        assert_eq!(back.len(), 2);
        let g2 = OccupancyGrid::from_world_points(frame, &back);
        assert_eq!(g, g2);
        for b in &back {
            let d = pts.iter().map(|p| (p - b).norm()).fold(f64::MAX, f64::min);
            assert!(d <= VOXEL_SIZE * 3f64.sqrt() / 2.0 + 1e-12);
        }
    }

    #[test]
    fn object_centred_grid_is_world_aligned_at_the_bbox_centre() {
        let pts = vec![Point3::new(0.4, 0.0, 0.0), Point3::new(0.5, 0.1, 0.06)];
        let g = OccupancyGrid::object_centred(&pts).unwrap();
        assert!((g.world_from_grid.translation.vector - Vector3::new(0.45, 0.05, 0.03)).norm() < 1e-12);
        assert_eq!(g.world_from_grid.rotation, UnitQuaternion::identity());
        // The +0.05 corner lies on the cube's open upper faces only at 0.1; both points fit.
        assert_eq!(g.count(), 2);
        assert!(OccupancyGrid::object_centred(&[]).is_none());
    }
}
