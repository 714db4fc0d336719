//! The report's pictures, as pixel buffers: a trial's camera image with the target objects
//! outlined and the executed grasp's hand drawn at its recorded pose and opening in its
//! outcome's colour, cut to the workspace, and the strip of scenario images. Rendering the scenes is the caller's
//! (the simulator's) job; writing files is [`geometry::imaging`]'s.
use super::raster::{text_width, Canvas};
use geometry::grasp::{Grasp, HandGeometry};
use geometry::math::Pose;
use geometry::observation::Intrinsics;
use geometry::outcome::Outcome;
use geometry::perception::overlay::hand_outline;
use geometry::workspace::FOOTPRINT_CENTRE;
use geometry::workspace::FOOTPRINT_HALF;
use geometry::workspace::TABLE_HEIGHT;
use nalgebra::Point3;

/// What the report keeps of a rendered scene.
#[derive(Clone, Debug)]
pub struct View {
    /// Intrinsics of the image.
    pub intrinsics: Intrinsics,
    /// World pose of the OpenCV camera frame.
    pub world_from_camera: Pose,
    /// Colour image, RGB8 row-major.
    pub rgb: Vec<u8>,
    /// Instance id per pixel (negative: none).
    pub instance_mask: Vec<i32>,
    /// The scene's target instances.
    pub targets: Vec<usize>,
    /// The scene's target kind.
    pub target_kind: String,
}

/// Margin around the drop footprint kept by [`View::workspace`], metres: room for the hand.
const WORKSPACE_MARGIN: f64 = 0.05;
/// Height above the table kept by [`View::workspace`], metres.
const WORKSPACE_HEIGHT: f64 = 0.10;

impl View {
    /// The part of the image around the drop footprint (the objects and the hand at its
    /// grasp), with the image's aspect: the camera also sees much empty table.
    pub fn workspace(&self) -> View {
        let k = &self.intrinsics;
        let camera_from_world = self.world_from_camera.inverse();
        let (c, half) = (FOOTPRINT_CENTRE, FOOTPRINT_HALF + WORKSPACE_MARGIN);
        let (mut u0, mut v0, mut u1, mut v1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for (dx, dy, z) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)].into_iter().flat_map(|(a, b)| [(a, b, TABLE_HEIGHT), (a, b, TABLE_HEIGHT + WORKSPACE_HEIGHT)]) {
            let p = camera_from_world * Point3::new(c[0] + dx * half, c[1] + dy * half, z);
            if let Some((u, v)) = k.project([p.x, p.y, p.z]) {
                (u0, v0, u1, v1) = (u0.min(u), v0.min(v), u1.max(u), v1.max(v));
            }
        }
        // Grow the short side to the image's aspect, then clamp to the image.
        let aspect = k.width as f64 / k.height as f64;
        let (cu, cv) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
        let (mut bw, mut bh) = (u1 - u0, v1 - v0);
        if !(bw > 0.0 && bh > 0.0) {
            return self.clone();
        }
        if bw / bh < aspect {
            bw = bh * aspect
        } else {
            bh = bw / aspect
        }
        let (bw, bh) = (bw.min(k.width as f64), bh.min(k.height as f64));
        let u0 = (cu - bw / 2.0).clamp(0.0, k.width as f64 - bw).round() as usize;
        let v0 = (cv - bh / 2.0).clamp(0.0, k.height as f64 - bh).round() as usize;
        let (w, h) = ((bw.round() as usize).min(k.width - u0), (bh.round() as usize).min(k.height - v0));
        let mut rgb = Vec::with_capacity(3 * w * h);
        let mut instance_mask = Vec::with_capacity(w * h);
        for v in v0..v0 + h {
            rgb.extend_from_slice(&self.rgb[3 * (v * k.width + u0)..3 * (v * k.width + u0 + w)]);
            instance_mask.extend_from_slice(&self.instance_mask[v * k.width + u0..v * k.width + u0 + w]);
        }
        let intrinsics = Intrinsics { width: w, height: h, cx: k.cx - u0 as f64, cy: k.cy - v0 as f64, ..*k };
        View { intrinsics, rgb, instance_mask, ..self.clone() }
    }
}

/// The colour of an outcome, in the pictures and in the page's legend.
pub fn outcome_colour(o: Outcome) -> [u8; 3] {
    match o {
        Outcome::Success => [40, 200, 60],
        Outcome::WrongObject => [250, 150, 30],
        Outcome::Empty => [235, 45, 45],
        Outcome::Slipped => [245, 225, 40],
        Outcome::SimError | Outcome::PlannerError => [170, 70, 210],
        Outcome::Collision => [30, 120, 245],
        Outcome::IkFailed | Outcome::NoGrasp => [160, 160, 160],
    }
}

/// Colour of the target objects' outlines.
pub const TARGET_OUTLINE: [u8; 3] = [255, 255, 255];

/// The trial's picture: `view` with its targets outlined and, when a grasp was executed, the
/// hand's outline at the grasp in the outcome's colour.
pub fn trial_picture(view: &View, grasp: Option<&Grasp>, outcome: Outcome) -> Vec<u8> {
    let k = &view.intrinsics;
    let (w, h) = (k.width, k.height);
    let mut cv = Canvas::from_rgb(w, h, view.rgb.clone());
    let is_target = |m: i32| m >= 0 && view.targets.contains(&(m as usize));
    for v in 0..h {
        for u in 0..w {
            let m = view.instance_mask[v * w + u];
            if !is_target(m) {
                continue;
            }
            let edge = [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)].iter().any(|&(du, dv)| {
                let (uu, vv) = (u as i64 + du, v as i64 + dv);
                uu < 0 || vv < 0 || uu >= w as i64 || vv >= h as i64 || view.instance_mask[vv as usize * w + uu as usize] != m
            });
            if edge {
                cv.put(u as i64, v as i64, TARGET_OUTLINE);
            }
        }
    }
    if let Some(g) = grasp {
        let colour = outcome_colour(outcome);
        for (a, b) in hand_outline(k, &view.world_from_camera, &HandGeometry::default(), g) {
            cv.line(a, b, colour);
        }
    }
    cv.rgb
}

/// Images side by side on a dark band, each with its label above: (width, height, RGB8).
/// Every tile must have the first one's size.
pub fn strip(tiles: &[(String, &View)]) -> (usize, usize, Vec<u8>) {
    let (tw, th) = tiles.first().map(|t| (t.1.intrinsics.width, t.1.intrinsics.height)).unwrap_or((1, 1));
    // Labels large enough to read when the browser shrinks the strip to the page's width.
    let (gap, scale) = (8usize, 4i64);
    let label_h = 5 * scale as usize + 14;
    let (w, h) = (gap + tiles.len() * (tw + gap), label_h + th + gap);
    let mut cv = Canvas::new(w, h, [30, 32, 38]);
    for (i, (label, view)) in tiles.iter().enumerate() {
        assert_eq!((view.intrinsics.width, view.intrinsics.height), (tw, th), "strip tiles differ in size");
        let x = (gap + i * (tw + gap)) as i64;
        cv.paste(x, label_h as i64, tw, th, &view.rgb);
        cv.text_scaled(x + (tw as i64 - scale / 2 * text_width(label)) / 2, 7, label, [235, 235, 235], scale);
    }
    (cv.w, cv.h, cv.rgb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::grasp::grasp_rotation;
    use geometry::math::look_at;
    use nalgebra::{Point3, Translation3, Vector3};

    fn view() -> View {
        let intrinsics = Intrinsics { width: 64, height: 48, fx: 60.0, fy: 60.0, cx: 32.0, cy: 24.0 };
        // A 10 x 10 pixel target (instance 3) and a bystander (instance 1).
        let mut mask = vec![-1; 64 * 48];
        for v in 10..20 {
            for u in 10..20 {
                mask[v * 64 + u] = 3;
                mask[v * 64 + u + 30] = 1;
            }
        }
        let world_from_camera = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        View { intrinsics, world_from_camera, rgb: vec![50; 64 * 48 * 3], instance_mask: mask, targets: vec![3], target_kind: "cube".into() }
    }

    #[test]
    fn targets_are_outlined_and_the_hand_takes_the_outcome_colour() {
        let v = view();
        let px = |rgb: &[u8], u: usize, y: usize| [rgb[3 * (y * 64 + u)], rgb[3 * (y * 64 + u) + 1], rgb[3 * (y * 64 + u) + 2]];
        let plain = trial_picture(&v, None, Outcome::NoGrasp);
        assert_eq!(px(&plain, 10, 15), TARGET_OUTLINE, "target edge");
        assert_eq!(px(&plain, 15, 15), [50; 3], "target inside");
        assert_eq!(px(&plain, 40, 10), [50; 3], "bystanders are not outlined");
        let g = Grasp { pose: Pose::from_parts(Translation3::new(0.5, 0.0, 0.02), grasp_rotation(&-Vector3::z(), 0.0)), width: 0.06 };
        let drawn = trial_picture(&v, Some(&g), Outcome::Slipped);
        assert!(drawn.chunks(3).any(|p| p == outcome_colour(Outcome::Slipped)));
        let (w, h, rgb) = strip(&[("a".into(), &v), ("b".into(), &v)]);
        assert_eq!((w, h, rgb.len()), (8 + 2 * 72, 34 + 48 + 8, w * h * 3));
    }

    #[test]
    fn the_workspace_cut_keeps_the_aspect_and_the_pixels_where_they_project() {
        // The real camera: 1.05 m in front of the footprint, 0.62 m up, 42.5 degrees.
        let intrinsics = geometry::observation::intrinsics_from_fovy(42.5, 640, 480);
        let world_from_camera = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let rgb: Vec<u8> = (0..640 * 480).flat_map(|i| [(i % 640 / 3) as u8, (i / 640 / 2) as u8, 7]).collect();
        let full = View { intrinsics, world_from_camera, rgb, instance_mask: vec![-1; 640 * 480], targets: vec![], target_kind: String::new() };
        let cut = full.workspace();
        let k = cut.intrinsics;
        assert!(k.width < 560 && k.width > 200, "{k:?}");
        assert!((k.width as f64 / k.height as f64 - 4.0 / 3.0).abs() < 0.02, "{k:?}");
        // The footprint centre lands on the same pixel value in both images.
        let project = |v: &View| {
            let p = v.world_from_camera.inverse() * Point3::new(0.5, 0.0, 0.0);
            let (u, y) = v.intrinsics.project([p.x, p.y, p.z]).unwrap();
            let i = 3 * (y as usize * v.intrinsics.width + u as usize);
            [v.rgb[i], v.rgb[i + 1]]
        };
        assert_eq!(project(&full), project(&cut));
    }
}
