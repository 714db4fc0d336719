//! Fusion of one depth image into a truncated signed distance field (TSDF) over a workspace
//! box, for the scene mesh of the object-centric baselines.
//!
//! Values are normalised to [-1, 1]: positive in front of the observed surface (free),
//! negative behind it. Per voxel (sample point at the voxel centre) the projective distance
//! along the optical axis is used, sdf = depth(pixel) - z_camera(voxel):
//! - sdf >= -truncation: value = clamp(sdf / truncation, -1, 1);
//! - behind the surface by more than the truncation (occluded, never seen): -1 (treated as
//!   solid) up to `occluded_depth` behind the surface, +1 beyond. A single view cannot tell
//!   occluded space from solid; counting it as solid for a few centimetres closes the
//!   objects' backs so that the mesh is **closed** (a hand part wholly inside an object is then
//!   caught by a point-containment test) while not walling off the space behind every object;
//!   `f64::INFINITY` gives the fully conservative reading;
//! - outside the image, behind the camera or on pixels without a return: +1 (free). A pixel
//!   without a return (sensor dropout, mostly at depth edges) first borrows the nearest depth
//!   among its 8 neighbours ([`fill_dropouts`]): the conservative choice (it grows the
//!   foreground by a pixel) and it keeps single dropped pixels from boring free tunnels
//!   through objects.
//!
//! Layout: `values[i + nx * (j + ny * k)]`, x fastest, voxel (i, j, k) centred at
//! `lo + (i + 1/2, j + 1/2, k + 1/2) * voxel`.
use crate::math::Pose;
use crate::observation::{Intrinsics, Observation};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The TSDF's box and resolution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TsdfConfig {
    /// Lower corner of the box, world frame, metres.
    pub lo: [f64; 3],
    /// Extent of the box along world x, y, z, metres.
    pub size: [f64; 3],
    /// Voxel edge, metres.
    pub voxel: f64,
    /// Truncation distance, metres.
    pub truncation: f64,
    /// How far behind an observed surface occluded space counts as solid, metres.
    pub occluded_depth: f64,
}

impl TsdfConfig {
    /// The default workspace: 0.4 x 0.4 x 0.25 m centred over (x, y), starting half a voxel
    /// above the table top (the table itself is handled by the collision check's plane test),
    /// 3 mm voxels, truncation 3 voxels, occluded space solid for 5 cm.
    pub fn over_table(centre_x: f64, centre_y: f64, table_height: f64) -> Self {
        let voxel = 0.003;
        TsdfConfig { lo: [centre_x - 0.2, centre_y - 0.2, table_height + 0.5 * voxel], size: [0.4, 0.4, 0.25], voxel, truncation: 3.0 * voxel, occluded_depth: 0.05 }
    }

    /// Voxels per axis.
    pub fn dims(&self) -> [usize; 3] {
        let n = |s: f64| ((s / self.voxel).round() as usize).max(1);
        [n(self.size[0]), n(self.size[1]), n(self.size[2])]
    }
}

/// A fused TSDF.
#[derive(Clone, Debug)]
pub struct Tsdf {
    /// Box and resolution.
    pub config: TsdfConfig,
    /// Voxels per axis.
    pub dims: [usize; 3],
    /// Normalised signed distances, layout in the module docs.
    pub values: Vec<f32>,
}

impl Tsdf {
    /// Fuses an observation's depth image.
    pub fn from_observation(obs: &Observation, config: TsdfConfig) -> Self {
        Self::fuse(&obs.intrinsics, &obs.world_from_camera, &obs.depth, config)
    }

    /// Fuses a z-depth image (row-major, metres, 0 = no return) seen from `world_from_camera`
    /// (OpenCV camera frame).
    pub fn fuse(intr: &Intrinsics, world_from_camera: &Pose, depth: &[f32], config: TsdfConfig) -> Self {
        assert_eq!(depth.len(), intr.width * intr.height, "depth image size must match the intrinsics");
        let dims = config.dims();
        let [nx, ny, nz] = dims;
        let camera_from_world = world_from_camera.inverse();
        let r = camera_from_world.rotation.to_rotation_matrix().into_inner();
        let t = camera_from_world.translation.vector;
        let h = config.voxel;
        let lo = Vector3::from(config.lo);
        let trunc = config.truncation;
        let occl = config.occluded_depth;
        let depth = fill_dropouts(depth, intr.width, intr.height);
        let mut values = vec![1.0f32; nx * ny * nz];
        values.par_chunks_mut(nx * ny).enumerate().for_each(|(k, slab)| {
            for j in 0..ny {
                for i in 0..nx {
                    let pw = lo + Vector3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * h;
                    let pc = r * pw + t;
                    if pc.z <= 1e-6 {
                        continue;
                    }
                    let u = intr.fx * pc.x / pc.z + intr.cx;
                    let v = intr.fy * pc.y / pc.z + intr.cy;
                    if u < 0.0 || v < 0.0 || u >= intr.width as f64 || v >= intr.height as f64 {
                        continue;
                    }
                    let d = depth[v as usize * intr.width + u as usize] as f64;
                    if d <= 0.0 {
                        continue;
                    }
                    let sdf = d - pc.z;
                    slab[i + nx * j] = if sdf >= -trunc {
                        (sdf / trunc).clamp(-1.0, 1.0) as f32
                    } else if -sdf <= occl {
                        -1.0
                    } else {
                        1.0
                    };
                }
            }
        });
        Tsdf { config, dims, values }
    }

    /// Linear index of voxel (i, j, k).
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.dims[0] * (j + self.dims[1] * k)
    }

    /// World-frame centre of voxel (i, j, k).
    pub fn voxel_centre(&self, i: usize, j: usize, k: usize) -> Point3<f64> {
        let h = self.config.voxel;
        Point3::from(Vector3::from(self.config.lo) + Vector3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * h)
    }
}

/// The depth image with every pixel that has no return (0) but a neighbour that has one set
/// to the nearest (smallest) depth among its 8 neighbours; pixels with no valid neighbour stay 0.
pub fn fill_dropouts(depth: &[f32], width: usize, height: usize) -> Vec<f32> {
    let mut out = depth.to_vec();
    for v in 0..height {
        for u in 0..width {
            if depth[v * width + u] > 0.0 {
                continue;
            }
            let mut best = f32::INFINITY;
            for dv in -1i64..=1 {
                for du in -1i64..=1 {
                    let (x, y) = (u as i64 + du, v as i64 + dv);
                    if x < 0 || y < 0 || x >= width as i64 || y >= height as i64 {
                        continue;
                    }
                    let d = depth[y as usize * width + x as usize];
                    if d > 0.0 && d < best {
                        best = d;
                    }
                }
            }
            if best.is_finite() {
                out[v * width + u] = best;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::synthetic::{look_at, render_spheres};

    pub(crate) fn vga() -> Intrinsics {
        Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 }
    }

    #[test]
    fn dropouts_borrow_the_nearest_neighbour() {
        let d = vec![0.5, 0.0, 0.7, 0.6, 0.0, 0.0, 0.0, 0.0, 0.0];
        let f = fill_dropouts(&d, 3, 3);
        assert_eq!(f[1], 0.5);
        assert_eq!(f[4], 0.5);
        assert_eq!(f[5], 0.7);
        assert_eq!(f[8], 0.0, "no valid neighbour: stays without a return");
        assert_eq!(f[0], 0.5);
    }

    #[test]
    fn sphere_tsdf_has_the_right_sign_pattern() {
        let c = Point3::new(0.5, 0.0, 0.05);
        let cam = look_at(Point3::new(0.5, 0.0, 0.6), c);
        let intr = vga();
        let (depth, _) = render_spheres(&intr, &cam, &[(c, 0.05)], Some(0.0));
        let cfg = TsdfConfig::over_table(0.5, 0.0, 0.0);
        let t = Tsdf::fuse(&intr, &cam, &depth, cfg);
        let value_at = |p: Point3<f64>| {
            let q = (p - Point3::from(cfg.lo)) / cfg.voxel;
            t.values[t.index(q.x as usize, q.y as usize, q.z as usize)]
        };
        assert_eq!(value_at(Point3::new(0.5, 0.0, 0.2)), 1.0, "free above");
        assert_eq!(value_at(Point3::new(0.5, 0.0, 0.05)), -1.0, "solid at the centre");
        assert_eq!(value_at(Point3::new(0.62, 0.1, 0.05)), 1.0, "free beside");
    }
}
