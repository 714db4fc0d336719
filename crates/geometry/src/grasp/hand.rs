//! The Franka hand's collision geometry, shared by parry (collision checks, width fitting) and
//! MuJoCo (`mjcf/panda.xml`). [`HandGeometry::from_mjcf`] reads the geoms of the bodies
//! `panda_hand`, `left_finger` and `right_finger`, so both engines see one hand;
//! [`HandGeometry::default`] is the same geometry written out, for code that has no file.
//!
//! Frames: the hand frame is MuJoCo's `panda_hand` body frame (origin at the flange). The TCP
//! frame has the same orientation, shifted by `tcp_offset` along +z.
use nalgebra::Vector3;
use thiserror::Error;

/// Shape of one rigid hand part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PartShape {
    /// A box with these half-extents.
    Box {
        /// Half-extents along the part's x, y, z, metres.
        half: Vector3<f64>,
    },
    /// A cylinder about the hand's z axis.
    Cylinder {
        /// Radius, metres.
        radius: f64,
        /// Half of the length along z, metres.
        half_height: f64,
    },
}

impl PartShape {
    /// Half-extents of the part's bounding box in the hand frame (a cylinder about z is
    /// bounded by its square prism).
    pub fn half_extents(&self) -> Vector3<f64> {
        match *self {
            PartShape::Box { half } => half,
            PartShape::Cylinder { radius, half_height } => Vector3::new(radius, radius, half_height),
        }
    }
}

/// One rigid (non-moving) part of the hand, axis-aligned in the hand frame.
#[derive(Clone, Debug, PartialEq)]
pub struct HandPart {
    /// Geom name in the MJCF.
    pub name: String,
    /// Centre in the hand frame, metres.
    pub centre: Vector3<f64>,
    /// Its shape.
    pub shape: PartShape,
}

/// One finger pad: a box that slides along `axis` by the finger's opening q in [0, 0.04].
#[derive(Clone, Debug, PartialEq)]
pub struct HandBox {
    /// Geom name in the MJCF.
    pub name: String,
    /// Box centre in the hand frame at q = 0 (fingers closed), metres.
    pub base: Vector3<f64>,
    /// Unit slide direction in the hand frame (+y for the left finger, -y for the right).
    pub axis: Vector3<f64>,
    /// Half-extents, metres.
    pub half: Vector3<f64>,
}

/// The hand: rigid parts, two sliding finger pads and the TCP offset.
#[derive(Clone, Debug, PartialEq)]
pub struct HandGeometry {
    /// Distance of the TCP beyond the flange along the hand's +z, metres.
    pub tcp_offset: f64,
    /// Palm and mount.
    pub parts: Vec<HandPart>,
    /// Left and right finger pads.
    pub fingers: [HandBox; 2],
}

/// Why the hand could not be read from an MJCF file.
#[derive(Debug, Error)]
pub enum HandError {
    /// The file is not well-formed XML.
    #[error("mjcf/panda.xml is not valid XML: {0}")]
    Xml(#[from] roxmltree::Error),
    /// A body, site or attribute the hand needs is missing or malformed.
    #[error("mjcf/panda.xml: {0}")]
    Missing(String),
}

impl Default for HandGeometry {
    /// The geometry of `mjcf/panda.xml` (checked by a test against the file).
    fn default() -> Self {
        let finger_half = Vector3::new(0.0105, 0.006, 0.027);
        HandGeometry {
            tcp_offset: 0.1034,
            parts: vec![
                HandPart { name: "hand_mount".into(), centre: Vector3::new(0.0, 0.0, 0.006), shape: PartShape::Cylinder { radius: 0.035, half_height: 0.006 } },
                HandPart { name: "hand_palm".into(), centre: Vector3::new(0.0, 0.0, 0.0332), shape: PartShape::Box { half: Vector3::new(0.025, 0.1, 0.0252) } },
            ],
            fingers: [
                HandBox { name: "left_finger_pad".into(), base: Vector3::new(0.0, 0.006, 0.0584 + 0.027), axis: Vector3::y(), half: finger_half },
                HandBox { name: "right_finger_pad".into(), base: Vector3::new(0.0, -0.006, 0.0584 + 0.027), axis: -Vector3::y(), half: finger_half },
            ],
        }
    }
}

impl HandGeometry {
    /// Centre of finger `i` (0 = left, 1 = right) in the TCP frame at opening `width`
    /// (each finger moves by width / 2).
    pub fn finger_centre_tcp(&self, i: usize, width: f64) -> Vector3<f64> {
        let f = &self.fingers[i];
        f.base + f.axis * (0.5 * width) - Vector3::new(0.0, 0.0, self.tcp_offset)
    }

    /// Every part at opening `width` as (centre in the TCP frame, shape); fingers last.
    pub fn parts_tcp(&self, width: f64) -> Vec<(Vector3<f64>, PartShape)> {
        let down = Vector3::new(0.0, 0.0, self.tcp_offset);
        let mut out: Vec<_> = self.parts.iter().map(|p| (p.centre - down, p.shape)).collect();
        for i in 0..2 {
            out.push((self.finger_centre_tcp(i, width), PartShape::Box { half: self.fingers[i].half }));
        }
        out
    }

    /// The corners of every part's bounding box in the TCP frame at opening `width` (8 per
    /// part): the hand's lowest point in any pose is among them.
    pub fn corners_tcp(&self, width: f64) -> Vec<nalgebra::Point3<f64>> {
        let mut out = Vec::new();
        for (c, shape) in self.parts_tcp(width) {
            let half = shape.half_extents();
            for k in 0..8 {
                let s = |b: usize| if k & b != 0 { 1.0 } else { -1.0 };
                out.push(nalgebra::Point3::from(c + Vector3::new(s(1) * half.x, s(2) * half.y, s(4) * half.z)));
            }
        }
        out
    }

    /// The z range [min, max] of the finger pads in the TCP frame: the slab that holds an object.
    pub fn pad_z_range_tcp(&self) -> (f64, f64) {
        let f = &self.fingers[0];
        let c = f.base.z - self.tcp_offset;
        (c - f.half.z, c + f.half.z)
    }

    /// Half-extent of the finger pads along the TCP x axis.
    pub fn pad_half_x(&self) -> f64 {
        self.fingers[0].half.x
    }

    /// Reads the hand from the text of `mjcf/panda.xml`.
    pub fn from_mjcf(xml: &str) -> Result<Self, HandError> {
        let doc = roxmltree::Document::parse(xml)?;
        let body = |name: &str| doc.descendants().find(|n| n.has_tag_name("body") && n.attribute("name") == Some(name)).ok_or_else(|| HandError::Missing(format!("no body named {name}")));
        let hand = body("panda_hand")?;
        let tcp = hand.children().find(|n| n.has_tag_name("site") && n.attribute("name") == Some("tcp")).ok_or_else(|| HandError::Missing("no site named tcp in panda_hand".into()))?;
        let tcp_pos = vec3(tcp, "pos")?;
        if tcp_pos.x.abs() > 1e-12 || tcp_pos.y.abs() > 1e-12 {
            return Err(HandError::Missing("site tcp must lie on the hand's z axis".into()));
        }
        let mut parts = Vec::new();
        for g in hand.children().filter(|n| n.has_tag_name("geom")) {
            no_rotation(g)?;
            let name = g.attribute("name").unwrap_or("").to_string();
            let size = floats(g, "size")?;
            let shape = match geom_type(&doc, g).as_str() {
                "box" if size.len() == 3 => PartShape::Box { half: Vector3::new(size[0], size[1], size[2]) },
                "cylinder" if size.len() >= 2 => PartShape::Cylinder { radius: size[0], half_height: size[1] },
                t => return Err(HandError::Missing(format!("hand geom {name}: unsupported type {t} / size"))),
            };
            parts.push(HandPart { name, centre: vec3_or_zero(g, "pos")?, shape });
        }
        let finger = |body_name: &str| -> Result<HandBox, HandError> {
            let b = body(body_name)?;
            no_rotation(b)?;
            let joint = b.children().find(|n| n.has_tag_name("joint")).ok_or_else(|| HandError::Missing(format!("{body_name} has no joint")))?;
            let axis = vec3(joint, "axis")?.normalize();
            let g = b.children().find(|n| n.has_tag_name("geom")).ok_or_else(|| HandError::Missing(format!("{body_name} has no geom")))?;
            no_rotation(g)?;
            let size = floats(g, "size")?;
            if geom_type(&doc, g) != "box" || size.len() != 3 {
                return Err(HandError::Missing(format!("{body_name}: the finger geom must be a box")));
            }
            Ok(HandBox { name: g.attribute("name").unwrap_or("").to_string(), base: vec3_or_zero(b, "pos")? + vec3_or_zero(g, "pos")?, axis, half: Vector3::new(size[0], size[1], size[2]) })
        };
        Ok(HandGeometry { tcp_offset: tcp_pos.z, parts, fingers: [finger("left_finger")?, finger("right_finger")?] })
    }

    /// Reads `mjcf/panda.xml` (or another file with the same bodies).
    pub fn from_mjcf_file(path: &std::path::Path) -> anyhow::Result<Self> {
        use anyhow::Context;
        let xml = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        Self::from_mjcf(&xml).with_context(|| format!("hand geometry from {}", path.display()))
    }
}

fn floats(n: roxmltree::Node, attr: &str) -> Result<Vec<f64>, HandError> {
    let s = n.attribute(attr).ok_or_else(|| HandError::Missing(format!("<{}> lacks {attr}", n.tag_name().name())))?;
    s.split_whitespace().map(|t| t.parse::<f64>().map_err(|_| HandError::Missing(format!("bad number {t:?} in {attr}")))).collect()
}

fn vec3(n: roxmltree::Node, attr: &str) -> Result<Vector3<f64>, HandError> {
    let v = floats(n, attr)?;
    if v.len() != 3 {
        return Err(HandError::Missing(format!("{attr} needs 3 numbers")));
    }
    Ok(Vector3::new(v[0], v[1], v[2]))
}

fn vec3_or_zero(n: roxmltree::Node, attr: &str) -> Result<Vector3<f64>, HandError> {
    if n.attribute(attr).is_some() {
        vec3(n, attr)
    } else {
        Ok(Vector3::zeros())
    }
}

/// Hand geoms and finger bodies are axis-aligned in the hand frame; anything else is refused
/// rather than silently misread.
fn no_rotation(n: roxmltree::Node) -> Result<(), HandError> {
    if let Some(q) = n.attribute("quat") {
        let v: Vec<f64> = q.split_whitespace().filter_map(|t| t.parse().ok()).collect();
        if v.len() != 4 || (v[0].abs() - 1.0).abs() > 1e-9 {
            return Err(HandError::Missing(format!("{:?}: rotated hand parts are not supported", n.attribute("name"))));
        }
    }
    for a in ["euler", "axisangle", "xyaxes", "zaxis", "fromto"] {
        if n.attribute(a).is_some() {
            return Err(HandError::Missing(format!("{:?}: attribute {a} is not supported", n.attribute("name"))));
        }
    }
    Ok(())
}

/// The geom's type: its own attribute, else the one of its class (own `class`, else the
/// nearest ancestor's `childclass`), else MuJoCo's default, sphere.
fn geom_type(doc: &roxmltree::Document, g: roxmltree::Node) -> String {
    if let Some(t) = g.attribute("type") {
        return t.to_string();
    }
    let class = g.attribute("class").or_else(|| g.ancestors().find_map(|a| a.attribute("childclass")));
    let mut cls = class.and_then(|c| doc.descendants().find(|n| n.has_tag_name("default") && n.attribute("class") == Some(c)));
    // Walk up the default tree until a geom default names a type.
    while let Some(d) = cls {
        if let Some(t) = d.children().find(|n| n.has_tag_name("geom")).and_then(|n| n.attribute("type")) {
            return t.to_string();
        }
        cls = d.parent().filter(|p| p.has_tag_name("default"));
    }
    "sphere".to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_matches_mjcf_panda() {
        let path = crate::files::checkout_dir().join("mjcf/panda.xml");
        let from_file = HandGeometry::from_mjcf_file(&path).unwrap();
        let d = HandGeometry::default();
        assert_eq!(from_file.parts.len(), d.parts.len());
        assert!((from_file.tcp_offset - d.tcp_offset).abs() < 1e-12);
        for (a, b) in from_file.parts.iter().zip(&d.parts) {
            assert_eq!(a.name, b.name);
            assert!((a.centre - b.centre).norm() < 1e-12);
            assert_eq!(a.shape, b.shape);
        }
        for (a, b) in from_file.fingers.iter().zip(&d.fingers) {
            assert_eq!(a.name, b.name);
            assert!((a.base - b.base).norm() < 1e-12, "{} {}", a.base, b.base);
            assert!((a.axis - b.axis).norm() < 1e-12 && (a.half - b.half).norm() < 1e-12);
        }
    }

    #[test]
    fn fingers_open_symmetrically_about_the_tcp() {
        let h = HandGeometry::default();
        let l = h.finger_centre_tcp(0, 0.08);
        let r = h.finger_centre_tcp(1, 0.08);
        // Inner pad faces are `width` apart.
        assert!(((l.y - h.fingers[0].half.y) - (r.y + h.fingers[1].half.y) - 0.08).abs() < 1e-12);
        assert!((l.y + r.y).abs() < 1e-12);
        let (z0, z1) = h.pad_z_range_tcp();
        assert!(z0 < 0.0 && z1 > 0.0, "the TCP lies within the pads' z range");
    }
}
