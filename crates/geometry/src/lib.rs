//! clutterbench's bottom layer: what the world and a planner's view of it are, without the
//! simulator and without networks (no MuJoCo, no candle), so it builds and tests anywhere.
//!
//! - [`math`]: poses, frames, small geometry helpers (nalgebra).
//! - [`rng`]: seed derivation, so every scene and trial is reproducible from integers.
//! - [`imaging`]: PNG writing and the instance colours of pictures.
//! - [`files`]: crash-safe writing (a file is replaced whole or not at all).
//! - [`workspace`]: the table and the drop footprint every scene shares.
//! - [`outcome`]: how a trial ended, the words the simulator judges with and reports count.
//! - [`objects`]: the object library: mesh generator, URDF writer and loader, user sets.
//! - [`observation`]: what a planner sees (depth, masks, clouds, target ids).
//! - [`voxel`]: the 32^3 grid over a 0.2 m grasp cube (index layout, frames, inverse).
//! - [`grasp`]: `Grasp { pose, width }`, the hand geometry, grasp samplers.
//! - [`perception`]: grasp graphs, TSDF + mesh, parry collision checks, clutteredness.
#![warn(missing_docs)]

pub mod files;
pub mod grasp;
pub mod imaging;
pub mod math;
pub mod objects;
pub mod observation;
pub mod outcome;
pub mod perception;
pub mod rng;
pub mod voxel;
pub mod workspace;
