//! The object library: generated meshes, URDF files, and their loader.
//!
//! - [`mesh`]: [`TriMesh`], mass properties, closedness and convexity checks.
//! - [`shapes`]: closed-mesh generators (boxes, prisms, lathes, ellipsoids, tubes).
//! - [`hull`]: 3D convex hull for the convex collision pieces.
//! - [`obj`]: OBJ writer and reader.
//! - [`catalog`]: the 15 benchmark kinds (7 blocks, 8 novel household objects).
//! - [`household`]: the 16 kinds of the household training set (the 6gn baseline's).
//! - [`generate`]: writes the catalogue as URDF + OBJ (`clutterbench gen-objects`).
//! - [`decompose`]: convex parts of a non-convex collision mesh (VHACD), cached beside it.
//! - `load`: reads URDF kinds ([`load_kind`], [`load_set`]); `kind`: [`ObjectKind`] and its
//!   collision parts; `material`: the friction table; `error`: [`ObjectError`].
pub use error::ObjectError;
pub use kind::{CollisionPart, CollisionShape, ObjectKind};
pub use load::{library_dir, load_kind, load_kind_with, load_set, load_set_with, source_files, LoadOptions, DEFAULT_FRICTION, LIBRARY_FOLDER};
pub use material::{Material, MATERIALS};
pub use mesh::{MassProperties, TriMesh};

pub mod catalog;
pub mod decompose;
mod error;
pub mod generate;
pub mod household;
pub mod hull;
mod kind;
mod load;
pub mod material;
pub mod mesh;
pub mod obj;
pub mod shapes;
