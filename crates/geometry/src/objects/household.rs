//! The household training set: 16 generated kinds (boxes, cans, a jar, bottles, bowls, mugs
//! and fruit-like shapes, spread in size and mass) that the 6-DoF GraspNet-style baseline
//! learns from, as the paper's 6-DoF GraspNet learnt from household objects rather than from
//! our blocks. No benchmark scenario draws from it.
//!
//! It is disjoint from the eight novel test kinds: where a household kind is of the same
//! shape family as a test kind (a box, a can, a mug, a fruit), at least one of its sorted
//! bounding-box dimensions differs from the test kind's by more than 15% (tested below).
//! Masses are those of such objects when full (a filled bottle is mostly water), spread
//! uniformly over the visual volume, as for the novel set.
use super::catalog::{box_kind, convex_kind, cylinder_kind, hull_part, mug_with, sphere_pair_hull, Geometry, KindSpec, MassSpec};
use super::kind::{CollisionPart, CollisionShape};
use super::shapes;
use crate::math::Pose;
use nalgebra::Translation3;
use std::f64::consts::PI;

fn at_z(z: f64) -> Pose {
    Pose::from_parts(Translation3::new(0.0, 0.0, z), nalgebra::UnitQuaternion::identity())
}

/// A bottle: body radius and height, shoulder height, neck radius and height (m). Visual:
/// one lathe; collision: the body and neck cylinders and the shoulder's frustum.
fn bottle_with([rb, hb, hs, rn, hn]: [f64; 5]) -> Geometry {
    let top = hb + hs + hn;
    let profile = [[0.0, 0.0], [rb, 0.0], [rb, hb], [rn, hb + hs], [rn, top], [0.0, top]];
    let n = 32;
    let visual = shapes::lathe(&profile, n);
    let ring = |r: f64, z: f64| -> Vec<[f64; 3]> { (0..n).map(|j| 2.0 * PI * j as f64 / n as f64).map(|a| [r * a.cos(), r * a.sin(), z]).collect() };
    let mut shoulder = ring(rb, hb);
    shoulder.extend(ring(rn, hb + hs));
    let collision = vec![
        CollisionPart { origin: at_z(hb / 2.0), shape: CollisionShape::Cylinder { radius: rb, length: hb } },
        hull_part(&shoulder),
        CollisionPart { origin: at_z(hb + hs + hn / 2.0), shape: CollisionShape::Cylinder { radius: rn, length: hn } },
    ];
    Geometry { visual, collision }
}

/// Wall sectors of a bowl's flared wall.
const BOWL_SECTORS: usize = 16;

/// A bowl: bottom and rim outer radii, height, wall and bottom thickness (m). Visual: one
/// lathe (outside up, inside down); collision: flared wall sectors and the bottom disc.
fn bowl_with([rb, rt, h, t, tb]: [f64; 5]) -> Geometry {
    // The inner wall is the outer one moved in by t (horizontally), cut at the bottom's top.
    let slope = (rt - rb) / h;
    let inner = |z: f64| rb - t + slope * z;
    let profile = [[0.0, 0.0], [rb, 0.0], [rt, h], [rt - t, h], [inner(tb), tb], [0.0, tb]];
    let visual = shapes::lathe(&profile, 48);
    let mut collision = Vec::new();
    let step = 2.0 * PI / BOWL_SECTORS as f64;
    for k in 0..BOWL_SECTORS {
        let (a0, a1) = (step * (k as f64 - 0.5), step * (k as f64 + 0.5));
        let mut pts = Vec::new();
        for a in [a0, a1] {
            for (r, z) in [(rb, 0.0), (rt, h), (rt - t, h), (inner(0.0), 0.0)] {
                pts.push([r * a.cos(), r * a.sin(), z]);
            }
        }
        collision.push(hull_part(&pts));
    }
    collision.push(CollisionPart { origin: at_z(tb / 2.0), shape: CollisionShape::Cylinder { radius: inner(tb), length: tb } });
    Geometry { visual, collision }
}

fn tea_box() -> Geometry {
    box_kind([0.12, 0.065, 0.045])
}
fn flat_box() -> Geometry {
    box_kind([0.15, 0.1, 0.022])
}
fn small_box() -> Geometry {
    box_kind([0.055, 0.04, 0.035])
}
fn tall_box() -> Geometry {
    box_kind([0.07, 0.04, 0.18])
}
fn tuna_can() -> Geometry {
    cylinder_kind(0.0425, 0.035, 48)
}
fn tall_can() -> Geometry {
    cylinder_kind(0.027, 0.125, 32)
}
fn jar() -> Geometry {
    cylinder_kind(0.036, 0.06, 48)
}
fn bottle() -> Geometry {
    bottle_with([0.031, 0.13, 0.03, 0.014, 0.025])
}
fn slim_bottle() -> Geometry {
    bottle_with([0.022, 0.14, 0.02, 0.011, 0.02])
}
fn bowl() -> Geometry {
    bowl_with([0.035, 0.065, 0.05, 0.005, 0.006])
}
fn small_bowl() -> Geometry {
    bowl_with([0.0275, 0.05, 0.04, 0.004, 0.005])
}
fn large_mug() -> Geometry {
    // As wide as tall: a taller mug's bottom disc would lie farther from the link origin
    // than the bounding box's corner (the loader's bounding radius, tested).
    mug_with([0.05, 0.1, 0.005, 0.007], [0.014, 0.01, 0.025, 0.08, 0.008])
}
fn cup() -> Geometry {
    mug_with([0.03, 0.065, 0.004, 0.005], [0.012, 0.008, 0.015, 0.048, 0.007])
}
fn plum() -> Geometry {
    convex_kind(shapes::ellipsoid([0.025, 0.025, 0.023], 32, 20))
}
fn lemon() -> Geometry {
    convex_kind(shapes::ellipsoid([0.038, 0.027, 0.027], 32, 20))
}
fn gourd() -> Geometry {
    convex_kind(sphere_pair_hull(0.026, 0.018, 0.135))
}

/// A household kind: its catalogue entry and its shape family (for the disjointness rule).
macro_rules! household {
    ($name:literal, $material:literal, $rgba:expr, $mass:expr, $width:expr, $note:literal, $desc:literal, $build:ident) => {
        KindSpec { name: $name, set: "household", material: $material, rgba: $rgba, mass: MassSpec::Mass($mass), grasp_width: $width, grasp_note: $note, description: $desc, build: $build }
    };
}

/// The household set, in file-name order.
pub const HOUSEHOLD: [KindSpec; 16] = [
    household!("bottle", "plastic", [0.3, 0.6, 0.9, 1.0], 0.4, 0.062, "body diameter; the neck 28 mm", "62 mm bottle, 185 mm tall, 28 mm neck (filled)", bottle),
    household!("bowl", "plastic", [0.95, 0.95, 0.9, 1.0], 0.15, 0.005, "rim wall", "130 mm bowl, 50 mm deep, 5 mm wall (concave)", bowl),
    household!("cup", "plastic", [0.85, 0.85, 0.95, 1.0], 0.15, 0.012, "handle width (y); the rim wall is 4 mm", "60 mm cup, 65 mm tall, handle (concave)", cup),
    household!("flat_box", "cardboard", [0.95, 0.8, 0.3, 1.0], 0.18, 0.022, "thickness (z)", "150 x 100 x 22 mm box", flat_box),
    household!("gourd", "plastic", [0.55, 0.7, 0.25, 1.0], 0.09, 0.052, "diameter", "hull of a 52 mm and a 36 mm sphere, 135 mm tall", gourd),
    household!("jar", "plastic", [0.7, 0.45, 0.2, 1.0], 0.25, 0.06, "height (z); 72 mm across", "72 mm jar, 60 mm tall (filled)", jar),
    household!("large_mug", "plastic", [0.3, 0.3, 0.35, 1.0], 0.35, 0.014, "handle width (y); the rim wall is 5 mm", "100 mm mug, 100 mm tall, handle (concave)", large_mug),
    household!("lemon", "plastic", [0.95, 0.9, 0.2, 1.0], 0.06, 0.054, "across (y or z)", "76 x 54 x 54 mm ellipsoid", lemon),
    household!("plum", "plastic", [0.45, 0.1, 0.35, 1.0], 0.04, 0.046, "height (z)", "50 mm ellipsoid squashed to 46 mm", plum),
    household!("slim_bottle", "plastic", [0.2, 0.75, 0.55, 1.0], 0.22, 0.044, "body diameter; the neck 22 mm", "44 mm bottle, 180 mm tall, 22 mm neck (filled)", slim_bottle),
    household!("small_bowl", "plastic", [0.9, 0.5, 0.5, 1.0], 0.09, 0.004, "rim wall", "100 mm bowl, 40 mm deep, 4 mm wall (concave)", small_bowl),
    household!("small_box", "cardboard", [0.4, 0.7, 0.9, 1.0], 0.06, 0.035, "height (z)", "55 x 40 x 35 mm box", small_box),
    household!("tall_box", "cardboard", [0.9, 0.35, 0.2, 1.0], 0.2, 0.04, "depth (y)", "70 x 40 x 180 mm box", tall_box),
    household!("tall_can", "metal", [0.75, 0.75, 0.78, 1.0], 0.33, 0.054, "diameter", "54 mm can, 125 mm tall", tall_can),
    household!("tea_box", "cardboard", [0.2, 0.55, 0.3, 1.0], 0.1, 0.045, "height (z)", "120 x 65 x 45 mm box", tea_box),
    household!("tuna_can", "metal", [0.8, 0.8, 0.7, 1.0], 0.18, 0.035, "height (z)", "85 mm can, 35 mm tall", tuna_can),
];

/// Shape families for the disjointness rule: kinds of one family are the "same kind".
pub fn family(name: &str) -> Option<&'static str> {
    Some(match name {
        "foam_brick" | "gelatin_box" | "potted_meat_can" | "tea_box" | "flat_box" | "small_box" | "tall_box" => "box",
        "tomato_soup_can" | "tuna_can" | "tall_can" | "jar" => "can",
        "mug" | "large_mug" | "cup" => "mug",
        "apple" | "banana" | "pear" | "plum" | "lemon" | "gourd" => "fruit",
        "bottle" | "slim_bottle" => "bottle",
        "bowl" | "small_bowl" => "bowl",
        _ => return None,
    })
}

/// The largest relative difference between two kinds' sorted bounding-box dimensions
/// (relative to `b`'s): under 0.15 means the first is within 15% of the second everywhere.
pub fn size_difference(a: [f64; 3], b: [f64; 3]) -> f64 {
    let (mut a, mut b) = (a, b);
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    (0..3).map(|k| (a[k] - b[k]).abs() / b[k]).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::catalog::{checks, KINDS};

    fn extents(k: &KindSpec) -> [f64; 3] {
        let (lo, hi) = (k.build)().visual.aabb();
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
    }

    #[test]
    fn no_household_kind_is_within_15_percent_of_a_test_kind_of_its_family() {
        let novel: Vec<&KindSpec> = KINDS.iter().filter(|k| k.set == "novel").collect();
        assert_eq!(novel.len(), 8);
        for h in &HOUSEHOLD {
            let fam = family(h.name).unwrap_or_else(|| panic!("{}: no family", h.name));
            for t in &novel {
                assert!(family(t.name).is_some(), "{}: no family", t.name);
                // The same name is never allowed, whatever the family.
                assert_ne!(h.name, t.name);
                if family(t.name) == Some(fam) {
                    let d = size_difference(extents(h), extents(t));
                    assert!(d > 0.15, "{} is within 15% of the test kind {} ({:.1}% at most)", h.name, t.name, 100.0 * d);
                }
            }
        }
        // The rule bites: the novel mug is "within 15%" of itself.
        let mug = novel.iter().find(|k| k.name == "mug").unwrap();
        assert!(size_difference(extents(mug), extents(mug)) < 1e-12);
        assert!(size_difference([0.05, 0.05, 0.075], [0.055, 0.052, 0.07]) < 0.15);
    }

    #[test]
    fn household_kinds_are_closed_convex_parted_graspable_and_sorted() {
        let names: Vec<&str> = HOUSEHOLD.iter().map(|k| k.name).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(names, sorted);
        HOUSEHOLD.iter().for_each(checks::assert_kind_well_formed);
    }

    #[test]
    fn concave_household_parts_fill_about_the_visual_volume() {
        checks::assert_parts_fill_visual(&HOUSEHOLD, &["bottle", "slim_bottle", "bowl", "small_bowl", "large_mug", "cup"], 0.05);
    }
}
