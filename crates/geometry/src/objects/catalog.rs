//! The 15 generated object kinds: 7 wooden toy blocks (the training family) and 8 household
//! objects with approximate YCB dimensions (Calli et al., "The YCB object and model set",
//! ICRA 2015, and its published object list). Each kind is a visual mesh (one
//! closed surface) plus convex collision parts, built in a convenient frame; the generator
//! re-centres both on the visual bounding-box centre.
//!
//! Masses: blocks use wood at [`WOOD_DENSITY`]; the household objects use the YCB masses
//! (Calli et al. 2015) spread uniformly over the visual volume (an effective density: a
//! full soup can is mostly soup, the mug is a shell).
use super::hull::convex_hull;
use super::kind::{CollisionPart, CollisionShape};
use super::mesh::TriMesh;
use super::shapes::{self, lathe_grid, lathe_quad};
use crate::math::Pose;
use nalgebra::Translation3;
use std::f64::consts::PI;

/// Density of the wooden blocks (beech / pine toy blocks are 500-700), kg/m^3.
pub const WOOD_DENSITY: f64 = 600.0;

/// How an object's mass is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MassSpec {
    /// Uniform density, kg/m^3.
    Density(f64),
    /// Total mass, kg (uniform over the visual volume).
    Mass(f64),
}

/// Geometry of one kind in its build frame.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// The whole object's closed surface.
    pub visual: TriMesh,
    /// Convex collision parts.
    pub collision: Vec<CollisionPart>,
}

/// A catalogue entry.
#[derive(Clone, Copy, Debug)]
pub struct KindSpec {
    /// File stem of the URDF.
    pub name: &'static str,
    /// Folder (set) name: "blocks" or "novel".
    pub set: &'static str,
    /// Material name (a key of the friction table).
    pub material: &'static str,
    /// Colour RGBA.
    pub rgba: [f64; 4],
    /// Mass rule.
    pub mass: MassSpec,
    /// A width (m) across which the 80 mm hand can close on the object.
    pub grasp_width: f64,
    /// Where `grasp_width` is measured.
    pub grasp_note: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Builds the geometry.
    pub build: fn() -> Geometry,
}

pub(super) fn at(x: f64, y: f64, z: f64) -> Pose {
    Pose::from_parts(Translation3::new(x, y, z), nalgebra::UnitQuaternion::identity())
}

pub(super) fn hull_part(points: &[[f64; 3]]) -> CollisionPart {
    let m = convex_hull(points).expect("catalogue collision pieces are full-dimensional");
    CollisionPart { origin: Pose::identity(), shape: CollisionShape::ConvexMesh(m) }
}

fn mesh_part(m: &TriMesh) -> CollisionPart {
    CollisionPart { origin: Pose::identity(), shape: CollisionShape::ConvexMesh(m.clone()) }
}

pub(super) fn box_kind(size: [f64; 3]) -> Geometry {
    Geometry { visual: shapes::cuboid(size), collision: vec![CollisionPart { origin: Pose::identity(), shape: CollisionShape::Box { half_extents: [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0] } }] }
}

pub(super) fn cylinder_kind(r: f64, h: f64, n: usize) -> Geometry {
    Geometry { visual: shapes::cylinder(r, h, n), collision: vec![CollisionPart { origin: Pose::identity(), shape: CollisionShape::Cylinder { radius: r, length: h } }] }
}

pub(super) fn convex_kind(visual: TriMesh) -> Geometry {
    let collision = vec![mesh_part(&visual)];
    Geometry { visual, collision }
}

// ---------------------------------------------------------------- blocks

fn cube() -> Geometry {
    box_kind([0.04, 0.04, 0.04])
}

fn cuboid() -> Geometry {
    box_kind([0.06, 0.03, 0.025])
}

fn cylinder() -> Geometry {
    cylinder_kind(0.02, 0.05, 32)
}

fn triangular_prism() -> Geometry {
    // Isosceles triangle, base 50 mm, height 40 mm, 30 mm deep.
    let tri = [[-0.025, 0.0], [0.025, 0.0], [0.0, 0.04]];
    convex_kind(shapes::profile_to_xz(&shapes::prism(&tri, 0.03)))
}

/// Arch block dimensions: width, height, depth, cut-out radius (m).
const ARCH: [f64; 4] = [0.06, 0.035, 0.03, 0.015];
const ARCH_VISUAL_SEGMENTS: usize = 16;
const ARCH_SLABS: usize = 8;

fn arch() -> Geometry {
    let [w, h, d, r] = ARCH;
    let mut poly = vec![[-w / 2.0, 0.0]];
    for k in 0..=ARCH_VISUAL_SEGMENTS {
        let a = PI - PI * k as f64 / ARCH_VISUAL_SEGMENTS as f64;
        poly.push([r * a.cos(), r * a.sin()]);
    }
    poly.extend([[w / 2.0, 0.0], [w / 2.0, h], [-w / 2.0, h]]);
    let visual = shapes::profile_to_xz(&shapes::prism(&poly, d));
    // Two pillars, then one convex slab above each chord of a coarser arc (the slabs dip
    // at most r (1 - cos(pi / 16)) = 0.29 mm into the cut-out).
    let pillar = (w / 2.0 - r) / 2.0;
    let mut collision = vec![
        CollisionPart { origin: at(-(w / 2.0 + r) / 2.0, 0.0, h / 2.0), shape: CollisionShape::Box { half_extents: [pillar, d / 2.0, h / 2.0] } },
        CollisionPart { origin: at((w / 2.0 + r) / 2.0, 0.0, h / 2.0), shape: CollisionShape::Box { half_extents: [pillar, d / 2.0, h / 2.0] } },
    ];
    for k in 0..ARCH_SLABS {
        let a0 = PI - PI * k as f64 / ARCH_SLABS as f64;
        let a1 = PI - PI * (k + 1) as f64 / ARCH_SLABS as f64;
        let mut pts = Vec::new();
        for y in [-d / 2.0, d / 2.0] {
            for a in [a0, a1] {
                pts.push([r * a.cos(), y, r * a.sin()]);
                pts.push([r * a.cos(), y, h]);
            }
        }
        collision.push(hull_part(&pts));
    }
    Geometry { visual, collision }
}

fn half_cylinder() -> Geometry {
    // Radius 25 mm, 30 mm deep, flat face down.
    let r = 0.025;
    let poly: Vec<[f64; 2]> = (0..=16)
        .map(|k| {
            let a = PI * k as f64 / 16.0;
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    convex_kind(shapes::profile_to_xz(&shapes::prism(&poly, 0.03)))
}

fn hexagonal_prism() -> Geometry {
    // 50 mm across corners (43.3 mm across flats), 40 mm tall.
    convex_kind(shapes::prism(&shapes::regular_polygon(0.025, 6, 0.0), 0.04))
}

// ---------------------------------------------------------------- household (YCB-like)

fn tomato_soup_can() -> Geometry {
    cylinder_kind(0.033, 0.101, 48)
}

fn gelatin_box() -> Geometry {
    box_kind([0.085, 0.073, 0.028])
}

fn potted_meat_can() -> Geometry {
    // 97 x 50 footprint, 12 mm corner radius, 82 mm tall.
    convex_kind(shapes::prism(&shapes::rounded_rectangle(0.097, 0.05, 0.012, 5), 0.082))
}

/// Banana: centreline arc radius, arc angle, cross-section semi-axes (in-plane, vertical).
const BANANA: [f64; 4] = [0.16, 1.27, 0.018, 0.017];
const BANANA_RINGS: usize = 24;
const BANANA_RING_POINTS: usize = 16;
const BANANA_PIECES: usize = 6;

fn banana() -> Geometry {
    let [rc, span, a, b] = BANANA;
    let centre = |t: f64| {
        let th = -span / 2.0 + span * t;
        ([rc * th.sin(), rc * th.cos(), 0.0], [th.sin(), th.cos(), 0.0])
    };
    let mut rings = Vec::new();
    for k in 1..=BANANA_RINGS {
        let t = k as f64 / (BANANA_RINGS + 1) as f64;
        let (c, n) = centre(t);
        let s = (PI * t).sin().powf(0.4);
        let ring: Vec<[f64; 3]> = (0..BANANA_RING_POINTS)
            .map(|j| {
                let u = 2.0 * PI * j as f64 / BANANA_RING_POINTS as f64;
                let (du, dz) = (s * a * u.cos(), s * b * u.sin());
                [c[0] + du * n[0], c[1] + du * n[1], dz]
            })
            .collect();
        rings.push(ring);
    }
    let (start, _) = centre(0.0);
    let (end, _) = centre(1.0);
    let visual = shapes::loft_with_poles(start, &rings, end);
    // Convex pieces: hulls of consecutive ring groups (sharing their boundary ring).
    let per = (BANANA_RINGS - 1) as f64 / BANANA_PIECES as f64;
    let mut collision = Vec::new();
    for p in 0..BANANA_PIECES {
        let (i0, i1) = ((p as f64 * per).round() as usize, ((p + 1) as f64 * per).round() as usize);
        let mut pts: Vec<[f64; 3]> = rings[i0..=i1].iter().flatten().copied().collect();
        if p == 0 {
            pts.push(start);
        }
        if p == BANANA_PIECES - 1 {
            pts.push(end);
        }
        collision.push(hull_part(&pts));
    }
    Geometry { visual, collision }
}

/// Mug body: outer radius, height, wall thickness, bottom thickness (m).
const MUG: [f64; 4] = [0.04, 0.082, 0.005, 0.006];
/// Mug handle: width (y), thickness, lower and upper attachment heights, stand-off (m).
const MUG_HANDLE: [f64; 5] = [0.014, 0.010, 0.020, 0.064, 0.008];
const MUG_ANGLES: usize = 30;
const MUG_WALL_PIECES: usize = 12;
const MUG_HANDLE_ARC_SEGMENTS: usize = 8;

fn mug() -> Geometry {
    mug_with(MUG, MUG_HANDLE)
}

/// A mug of body `[outer radius, height, wall, bottom]` and handle `[width (y), thickness,
/// lower and upper attachment heights, stand-off]` (m): one closed surface, wall sectors,
/// the bottom disc and handle pieces as convex parts.
pub(super) fn mug_with(body: [f64; 4], handle: [f64; 5]) -> Geometry {
    let [r, h, t, tb] = body;
    let [w, th, z_lo, z_hi, standoff] = handle;
    let (za, zb, zc, zd) = (z_lo - th / 2.0, z_lo + th / 2.0, z_hi - th / 2.0, z_hi + th / 2.0);
    // Cup as a lathe whose first angular column spans exactly the handle width, so the two
    // wall quads there can be cut out and stitched to the handle tube: one closed surface.
    let delta = (w / 2.0 / r).asin();
    let mut angles = vec![-delta, delta];
    for j in 1..=MUG_ANGLES {
        angles.push(delta + (2.0 * PI - 2.0 * delta) * j as f64 / (MUG_ANGLES + 1) as f64);
    }
    let profile = [[0.0, 0.0], [r, 0.0], [r, za], [r, zb], [r, zc], [r, zd], [r, h], [r - t, h], [r - t, tb], [0.0, tb]];
    let (mut visual, grid) = lathe_grid(&profile, &angles);
    for i in 0..profile.len() - 1 {
        for j in 0..angles.len() {
            if j == 0 && (i == 2 || i == 4) {
                continue;
            }
            lathe_quad(&mut visual, &grid, i, j);
        }
    }
    // Handle rings, corners ordered (y-, outer), (y+, outer), (y+, inner), (y-, inner).
    let (xc, zm, rh) = (r + standoff, (z_lo + z_hi) / 2.0, (z_hi - z_lo) / 2.0);
    let arc_ring = |phi: f64| -> Vec<[f64; 3]> {
        let (cx, cz) = (xc + rh * phi.cos(), zm + rh * phi.sin());
        let (ox, oz) = (phi.cos() * th / 2.0, phi.sin() * th / 2.0);
        vec![[cx + ox, -w / 2.0, cz + oz], [cx + ox, w / 2.0, cz + oz], [cx - ox, w / 2.0, cz - oz], [cx - ox, -w / 2.0, cz - oz]]
    };
    let mut rings: Vec<[u32; 4]> = vec![[grid[2][0], grid[2][1], grid[3][1], grid[3][0]]];
    let mut arc_rings = Vec::new();
    for k in 0..=MUG_HANDLE_ARC_SEGMENTS {
        let phi = -PI / 2.0 + PI * k as f64 / MUG_HANDLE_ARC_SEGMENTS as f64;
        let ring = arc_ring(phi);
        let base = visual.vertices.len() as u32;
        visual.vertices.extend_from_slice(&ring);
        rings.push([base, base + 1, base + 2, base + 3]);
        arc_rings.push(ring);
    }
    rings.push([grid[5][0], grid[5][1], grid[4][1], grid[4][0]]);
    for pair in rings.windows(2) {
        let (p, q) = (pair[0], pair[1]);
        for c in 0..4 {
            let d = (c + 1) % 4;
            visual.faces.push([p[c], p[d], q[d]]);
            visual.faces.push([p[c], q[d], q[c]]);
        }
    }
    visual.orient_outward();

    // Collision: wall sectors (trapezoid prisms), the bottom disc, handle pieces.
    let mut collision = Vec::new();
    for k in 0..MUG_WALL_PIECES {
        let step = 2.0 * PI / MUG_WALL_PIECES as f64;
        let (a0, a1) = (step * (k as f64 - 0.5), step * (k as f64 + 0.5));
        let mut pts = Vec::new();
        for rad in [r - t, r] {
            for a in [a0, a1] {
                for z in [0.0, h] {
                    pts.push([rad * a.cos(), rad * a.sin(), z]);
                }
            }
        }
        collision.push(hull_part(&pts));
    }
    collision.push(CollisionPart { origin: at(0.0, 0.0, tb / 2.0), shape: CollisionShape::Cylinder { radius: r - t / 2.0, length: tb } });
    // Handle ends reach into the wall (x = r - t) so the pieces overlap the wall sector.
    let wall_ring = |z0: f64, z1: f64| vec![[r - t, -w / 2.0, z0], [r - t, w / 2.0, z0], [r - t, w / 2.0, z1], [r - t, -w / 2.0, z1]];
    let mut first = wall_ring(za, zb);
    first.extend_from_slice(&arc_rings[0]);
    collision.push(hull_part(&first));
    for g in 0..MUG_HANDLE_ARC_SEGMENTS / 2 {
        let pts: Vec<[f64; 3]> = arc_rings[2 * g..=2 * g + 2].iter().flatten().copied().collect();
        collision.push(hull_part(&pts));
    }
    let mut last = wall_ring(zc, zd);
    last.extend_from_slice(&arc_rings[MUG_HANDLE_ARC_SEGMENTS]);
    collision.push(hull_part(&last));
    Geometry { visual, collision }
}

fn apple() -> Geometry {
    // 75 mm across, squashed to 68 mm tall.
    convex_kind(shapes::ellipsoid([0.0375, 0.0375, 0.034], 32, 20))
}

fn pear() -> Geometry {
    // Convex hull of two spheres on the z axis: bottom R 33 mm, top R 21 mm, 100 mm tall.
    convex_kind(sphere_pair_hull(0.033, 0.021, 0.1))
}

/// The convex hull of a sphere of radius `r1` resting on z = 0 and one of radius `r2`
/// touching z = `height`, both on the z axis: a lathe of their tangent profile.
pub(super) fn sphere_pair_hull(r1: f64, r2: f64, height: f64) -> TriMesh {
    let z1 = r1;
    let z2 = height - r2;
    let phi = ((r1 - r2) / (z2 - z1)).asin();
    let mut profile = Vec::new();
    let n1 = 14;
    for k in 0..=n1 {
        let a = -PI / 2.0 + (phi + PI / 2.0) * k as f64 / n1 as f64;
        profile.push([r1 * a.cos(), z1 + r1 * a.sin()]);
    }
    let n2 = 8;
    for k in 0..=n2 {
        let a = phi + (PI / 2.0 - phi) * k as f64 / n2 as f64;
        profile.push([r2 * a.cos(), z2 + r2 * a.sin()]);
    }
    profile[0][0] = 0.0;
    let last = profile.len() - 1;
    profile[last][0] = 0.0;
    shapes::lathe(&profile, 32)
}

fn foam_brick() -> Geometry {
    box_kind([0.075, 0.05, 0.05])
}

/// The catalogue, blocks first, in file-name order within each set.
pub const KINDS: [KindSpec; 15] = [
    KindSpec {
        name: "arch",
        set: "blocks",
        material: "wood",
        rgba: [1.0, 0.5, 0.0, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.03,
        grasp_note: "depth (y)",
        description: "60 x 30 x 35 mm block with a 15 mm radius semicircular cut-out (concave)",
        build: arch,
    },
    KindSpec {
        name: "cube",
        set: "blocks",
        material: "wood",
        rgba: [0.9, 0.1, 0.1, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.04,
        grasp_note: "any face pair",
        description: "40 mm cube",
        build: cube,
    },
    KindSpec {
        name: "cuboid",
        set: "blocks",
        material: "wood",
        rgba: [0.1, 0.3, 0.95, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.025,
        grasp_note: "height (z)",
        description: "60 x 30 x 25 mm bar",
        build: cuboid,
    },
    KindSpec {
        name: "cylinder",
        set: "blocks",
        material: "wood",
        rgba: [1.0, 0.9, 0.0, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.04,
        grasp_note: "diameter",
        description: "40 mm diameter, 50 mm tall cylinder",
        build: cylinder,
    },
    KindSpec {
        name: "half_cylinder",
        set: "blocks",
        material: "wood",
        rgba: [0.6, 0.1, 0.85, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.025,
        grasp_note: "height (z)",
        description: "half of a 50 mm diameter cylinder, 30 mm deep",
        build: half_cylinder,
    },
    KindSpec {
        name: "hexagonal_prism",
        set: "blocks",
        material: "wood",
        rgba: [0.0, 0.85, 0.9, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.04,
        grasp_note: "height (z); 43.3 mm across flats",
        description: "hexagon 50 mm across corners, 40 mm tall",
        build: hexagonal_prism,
    },
    KindSpec {
        name: "triangular_prism",
        set: "blocks",
        material: "wood",
        rgba: [0.1, 0.8, 0.2, 1.0],
        mass: MassSpec::Density(WOOD_DENSITY),
        grasp_width: 0.03,
        grasp_note: "depth (y)",
        description: "isosceles triangle 50 mm base x 40 mm high, 30 mm deep",
        build: triangular_prism,
    },
    KindSpec {
        name: "apple",
        set: "novel",
        material: "plastic",
        rgba: [0.72, 0.08, 0.16, 1.0],
        mass: MassSpec::Mass(0.068),
        grasp_width: 0.068,
        grasp_note: "height (z)",
        description: "YCB 013 apple: 75 mm sphere squashed to 68 mm",
        build: apple,
    },
    KindSpec {
        name: "banana",
        set: "novel",
        material: "plastic",
        rgba: [0.93, 0.83, 0.42, 1.0],
        mass: MassSpec::Mass(0.066),
        grasp_width: 0.034,
        grasp_note: "thickness (z)",
        description: "YCB 011 banana: 190 mm tip to tip, 36 mm thick, curved (concave)",
        build: banana,
    },
    KindSpec {
        name: "foam_brick",
        set: "novel",
        material: "plastic",
        rgba: [0.78, 0.3, 0.25, 1.0],
        mass: MassSpec::Mass(0.028),
        grasp_width: 0.05,
        grasp_note: "y or z",
        description: "YCB 061 foam brick: 75 x 50 x 50 mm",
        build: foam_brick,
    },
    KindSpec {
        name: "gelatin_box",
        set: "novel",
        material: "cardboard",
        rgba: [0.9, 0.55, 0.7, 1.0],
        mass: MassSpec::Mass(0.097),
        grasp_width: 0.028,
        grasp_note: "thickness (z)",
        description: "YCB 009 gelatin box: 85 x 73 x 28 mm",
        build: gelatin_box,
    },
    KindSpec {
        name: "mug",
        set: "novel",
        material: "plastic",
        rgba: [0.93, 0.93, 0.88, 1.0],
        mass: MassSpec::Mass(0.118),
        grasp_width: 0.014,
        grasp_note: "handle width (y); the rim wall is 5 mm; the 80 mm body does not fit the hand",
        description: "YCB 025 mug: 80 mm diameter x 82 mm, 5 mm wall, handle (concave)",
        build: mug,
    },
    KindSpec {
        name: "pear",
        set: "novel",
        material: "plastic",
        rgba: [0.68, 0.75, 0.28, 1.0],
        mass: MassSpec::Mass(0.049),
        grasp_width: 0.066,
        grasp_note: "diameter",
        description: "YCB 016 pear: 66 mm diameter x 100 mm, hull of two spheres",
        build: pear,
    },
    KindSpec {
        name: "potted_meat_can",
        set: "novel",
        material: "metal",
        rgba: [0.2, 0.3, 0.55, 1.0],
        mass: MassSpec::Mass(0.37),
        grasp_width: 0.05,
        grasp_note: "width (y)",
        description: "YCB 010 potted meat can: 97 x 50 x 82 mm, rounded corners",
        build: potted_meat_can,
    },
    KindSpec {
        name: "tomato_soup_can",
        set: "novel",
        material: "metal",
        rgba: [0.6, 0.15, 0.1, 1.0],
        mass: MassSpec::Mass(0.349),
        grasp_width: 0.066,
        grasp_note: "diameter",
        description: "YCB 005 tomato soup can: 66 mm diameter x 101 mm",
        build: tomato_soup_can,
    },
];

/// Checks shared by the tests of every object set.
#[cfg(test)]
pub(super) mod checks {
    use super::*;

    /// A kind's visual mesh is closed with a volume, its collision meshes closed and convex,
    /// and it is narrow enough for the hand.
    pub fn assert_kind_well_formed(k: &KindSpec) {
        let g = (k.build)();
        assert!(g.visual.is_closed(), "{} visual not closed ({} bad edges)", k.name, g.visual.open_edges());
        assert!(g.visual.volume() > 0.0, "{}", k.name);
        assert!(k.grasp_width < 0.08, "{}", k.name);
        for (i, p) in g.collision.iter().enumerate() {
            if let CollisionShape::ConvexMesh(m) = &p.shape {
                assert!(m.is_closed(), "{} part {i} open", k.name);
                assert!(m.is_convex(1e-9), "{} part {i} not convex: {}", k.name, m.convexity_violation());
            }
        }
    }

    /// The summed volume of a geometry's collision parts.
    pub fn collision_volume(g: &Geometry) -> f64 {
        g.collision
            .iter()
            .map(|p| match &p.shape {
                CollisionShape::ConvexMesh(m) => m.volume(),
                CollisionShape::Box { half_extents: h } => 8.0 * h[0] * h[1] * h[2],
                CollisionShape::Cylinder { radius, length } => PI * radius * radius * length,
                CollisionShape::Sphere { radius } => 4.0 / 3.0 * PI * radius.powi(3),
            })
            .sum()
    }

    /// The collision parts of the named concave kinds fill their visual volume to within
    /// `tolerance` (overlaps and chords make it differ a little).
    pub fn assert_parts_fill_visual(kinds: &[KindSpec], names: &[&str], tolerance: f64) {
        for &name in names {
            let k = kinds.iter().find(|k| k.name == name).unwrap_or_else(|| panic!("no kind {name}"));
            let g = (k.build)();
            let (v, c) = (g.visual.volume(), collision_volume(&g));
            eprintln!("{name}: collision / visual volume = {:.4}", c / v);
            assert!(g.collision.len() > 1, "{name}: one collision part");
            assert!((c - v).abs() / v < tolerance, "{name}: visual {v} collision {c}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::checks::*;
    use super::*;

    #[test]
    fn every_kind_is_closed_convex_parted_and_graspable() {
        KINDS.iter().for_each(assert_kind_well_formed);
    }

    #[test]
    fn collision_parts_fill_about_the_visual_volume() {
        assert_parts_fill_visual(&KINDS, &["arch", "banana", "mug"], 0.03);
    }

    #[test]
    fn names_are_sorted_within_sets() {
        for set in ["blocks", "novel"] {
            let names: Vec<_> = KINDS.iter().filter(|k| k.set == set).map(|k| k.name).collect();
            let mut sorted = names.clone();
            sorted.sort();
            assert_eq!(names, sorted);
        }
        assert_eq!(KINDS.iter().filter(|k| k.set == "blocks").count(), 7);
        assert_eq!(KINDS.iter().filter(|k| k.set == "novel").count(), 8);
    }
}
