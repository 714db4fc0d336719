//! Materials and their friction: one common value per material (the G2N2 paper's simulation
//! gives every object one friction; the values per surface pair are below), keyed by the
//! URDF visual material name.
//!
//! Coefficients are MuJoCo's `friction` triple (sliding, torsional, rolling); MuJoCo uses
//! the larger value of the two geoms in contact, so these are the object's side of a
//! contact against the table or the finger pads. Sliding values are mid-range dry static
//! coefficients for the named surface pairs (wood on wood 0.3-0.6, cardboard 0.4-0.6,
//! coated tin can 0.3-0.4, plastic / foam / glazed ceramic 0.4-0.8). Torsional and rolling
//! values are MuJoCo-style small values (torsional in metres: a contact patch of a few mm).
//! Rolling resistance (0.5 mm) is what stops a wooden cylinder or a can within a few
//! centimetres, as real ones do; with less, settled piles kept rolling apart for seconds.
//! MuJoCo applies torsional and rolling friction only on condim-6 contacts: the table (and
//! any user scene that sets condim 6) uses them, object-object contacts are condim 3.
use serde::{Deserialize, Serialize};

/// A surface material: its URDF name and MuJoCo friction coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Name as written in the URDF `<material name=...>`.
    pub name: String,
    /// Sliding, torsional, rolling friction coefficients (MuJoCo order).
    pub friction: [f64; 3],
}

/// The friction table: (name, [sliding, torsional, rolling]).
pub const MATERIALS: [(&str, [f64; 3]); 4] = [("wood", [0.5, 0.005, 0.0005]), ("cardboard", [0.5, 0.005, 0.0005]), ("metal", [0.35, 0.003, 0.0005]), ("plastic", [0.6, 0.005, 0.0005])];

/// The material of that name from [`MATERIALS`], or `None`.
pub fn material(name: &str) -> Option<Material> {
    MATERIALS.iter().find(|(n, _)| *n == name).map(|(n, f)| Material { name: n.to_string(), friction: *f })
}

/// The known material names, comma separated (for error messages).
pub fn known_materials() -> String {
    MATERIALS.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_lookup() {
        assert_eq!(material("wood").unwrap().friction[0], 0.5);
        assert!(material("granite").is_none());
        assert_eq!(known_materials(), "wood, cardboard, metal, plastic");
    }
}
