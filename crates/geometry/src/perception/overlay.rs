//! Pictures a person can check (for `inspect`): grasp candidates as hand outlines drawn over
//! the camera image, and grasp-frame voxel grids as tiled slices. Only pixel buffers here
//! (RGB8, row-major); writing files is `crate::imaging`'s job.
use super::graph::GraspGraph;
use crate::grasp::hand::PartShape;
use crate::grasp::{Grasp, HandGeometry};
use crate::math::Pose;
use crate::observation::Intrinsics;
use crate::voxel::{linear_index, GRID_N};
use nalgebra::{Point3, Vector3};

/// A line segment in continuous pixel coordinates (x right, y down).
pub type Segment = ((f64, f64), (f64, f64));

/// The edges of every hand part's bounding box (12 per part) at the grasp, projected into the
/// image; edges with an end behind the camera are left out.
pub fn hand_outline(intr: &Intrinsics, world_from_camera: &Pose, hand: &HandGeometry, grasp: &Grasp) -> Vec<Segment> {
    let camera_from_tcp = world_from_camera.inverse() * grasp.pose;
    let mut out = Vec::new();
    for (c, shape) in hand.parts_tcp(grasp.width) {
        let half = match shape {
            PartShape::Box { half } => half,
            PartShape::Cylinder { radius, half_height } => Vector3::new(radius, radius, half_height),
        };
        let corner = |k: usize| {
            let s = |b: usize| if k & b != 0 { 1.0 } else { -1.0 };
            camera_from_tcp * Point3::from(c + Vector3::new(s(1) * half.x, s(2) * half.y, s(4) * half.z))
        };
        for a in 0..8usize {
            for bit in [1usize, 2, 4] {
                let b = a | bit;
                if b == a {
                    continue;
                }
                let (p, q) = (corner(a), corner(b));
                if let (Some(u), Some(v)) = (intr.project([p.x, p.y, p.z]), intr.project([q.x, q.y, q.z])) {
                    out.push((u, v));
                }
            }
        }
    }
    out
}

/// Draws segments into an RGB8 image (clipped to the image).
pub fn draw_segments(rgb: &mut [u8], width: usize, height: usize, segments: &[Segment], colour: [u8; 3]) {
    assert_eq!(rgb.len(), width * height * 3);
    for &((x0, y0), (x1, y1)) in segments {
        let steps = ((x1 - x0).abs().max((y1 - y0).abs()).ceil() as usize).clamp(1, 4 * (width + height));
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            let (x, y) = (x0 + (x1 - x0) * t, y0 + (y1 - y0) * t);
            if x >= 0.0 && y >= 0.0 && (x as usize) < width && (y as usize) < height {
                let k = (y as usize * width + x as usize) * 3;
                rgb[k..k + 3].copy_from_slice(&colour);
            }
        }
    }
}

/// Node colours for slice pictures: the target red, the others from a fixed palette.
pub const NODE_COLOURS: [[u8; 3]; 8] = [[230, 40, 40], [60, 140, 230], [60, 200, 90], [240, 200, 40], [180, 90, 220], [40, 210, 210], [250, 140, 40], [200, 200, 200]];

/// The 32 slices of a grasp graph's grids along the grasp frame's x axis (the tensor's D),
/// tiled 8 across and 4 down, each slice `scale` pixels per voxel with y to the right and z
/// downwards (the approach points down the picture). Node i is drawn in
/// `NODE_COLOURS[i % 8]` (the target, node 0, red, painted last so it stays visible); empty
/// voxels are dark grey, slice borders black. Returns (width, height, rgb).
pub fn graph_slices(graph: &GraspGraph, scale: usize) -> (usize, usize, Vec<u8>) {
    let cell = GRID_N * scale + 1;
    let (w, h) = (8 * cell + 1, 4 * cell + 1);
    let mut rgb = vec![0u8; w * h * 3];
    let order: Vec<usize> = (1..graph.num_nodes()).chain(std::iter::once(0)).collect();
    for x in 0..GRID_N {
        let (ox, oy) = ((x % 8) * cell + 1, (x / 8) * cell + 1);
        for y in 0..GRID_N {
            for z in 0..GRID_N {
                let mut c = [40u8, 40, 40];
                for &n in &order {
                    if graph.grid(n)[linear_index([x, y, z])] != 0 {
                        c = NODE_COLOURS[n % NODE_COLOURS.len()];
                    }
                }
                for dy in 0..scale {
                    for dx in 0..scale {
                        let (px, py) = (ox + y * scale + dx, oy + z * scale + dy);
                        let k = (py * w + px) * 3;
                        rgb[k..k + 3].copy_from_slice(&c);
                    }
                }
            }
        }
    }
    (w, h, rgb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::grasp_rotation;
    use crate::observation::InstanceCloud;
    use crate::perception::cloud::SceneClouds;
    use crate::perception::graph::GraspGraphs;
    use crate::perception::synthetic::look_at;
    use nalgebra::Translation3;

    #[test]
    fn outline_surrounds_the_grasp_point_in_the_image() {
        let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let g = Grasp { pose: Pose::from_parts(Translation3::new(0.5, 0.0, 0.0), grasp_rotation(&-Vector3::z(), 0.0)), width: 0.08 };
        let segs = hand_outline(&intr, &cam, &HandGeometry::default(), &g);
        assert_eq!(segs.len(), 4 * 12);
        let xs: Vec<f64> = segs.iter().flat_map(|s| [s.0 .0, s.1 .0]).collect();
        let ys: Vec<f64> = segs.iter().flat_map(|s| [s.0 .1, s.1 .1]).collect();
        let min = |v: &[f64]| v.iter().cloned().fold(f64::MAX, f64::min);
        let max = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max);
        assert!(min(&xs) < 320.0 && max(&xs) > 320.0 && min(&ys) < 240.0 && max(&ys) > 240.0);
        // The hand is above the TCP: in the image it extends upwards (smaller y).
        assert!(min(&ys) < 240.0 - 50.0);
        let mut rgb = vec![0u8; 640 * 480 * 3];
        draw_segments(&mut rgb, 640, 480, &segs, [255, 0, 0]);
        assert!(rgb.chunks(3).any(|p| p == [255, 0, 0]));
    }

    #[test]
    fn slices_show_the_target_in_red() {
        let pts: Vec<_> = (0..5).map(|i| Point3::new(0.5 + i as f64 * 0.001, 0.0, 0.05)).collect();
        let clouds = vec![InstanceCloud { instance: 4, points: pts }];
        let sc = SceneClouds::from_clouds(&clouds);
        let g = Grasp { pose: Pose::from_parts(Translation3::new(0.5, 0.0, 0.05), grasp_rotation(&-Vector3::z(), 0.0)), width: 0.05 };
        let b = GraspGraphs::build(&sc, &[(g, 4)]);
        let (w, h, rgb) = graph_slices(&b.graph(0), 2);
        assert_eq!((w, h), (8 * 65 + 1, 4 * 65 + 1));
        assert_eq!(rgb.len(), w * h * 3);
        assert!(rgb.chunks(3).any(|p| p == NODE_COLOURS[0]));
    }
}
