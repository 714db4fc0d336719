//! clutterbench: a benchmark harness for target-driven 6-DoF grasping in dense clutter,
//! reproducing G2N2 (Lou, Yang, Choi, ICRA 2022) on MuJoCo.
//!
//! Module map (one concern each):
//! - [`math`]: poses, frames, small geometry helpers (nalgebra).
//! - [`objects`]: the object library: mesh generator, URDF writer and loader.
//! - [`sim`]: the only code that touches MuJoCo: world building, scenes, Panda control,
//!   ray-cast camera, grasp execution.
//! - [`observation`]: what a planner sees (depth, masks, clouds, target ids).
//! - [`rng`]: seed derivation, so every scene and trial is reproducible from integers.
//! - [`report`]: success-rate statistics (Wilson, Clopper-Pearson, McNemar) and table exports.
//! - [`perception`]: grasp-frame voxel grids, grasp graphs, TSDF + mesh, parry collision
//!   checks, clutteredness: planner-side geometry, no simulator.
//! - [`grasp`]: `Grasp { pose, width }`, the hand geometry, grasp samplers.
//! - [`planner`]: the `Planner` trait and every planner.
//! - [`harness`]: trials, the resumable parallel runner, result files.
//! - [`dataset`]: grasp data collection (labelled attempts on training clutter) and statistics.
//! - [`nn`]: the networks (candle): 3D convolutions, autoencoder, shape completion, GSP, G2N2.
#![warn(missing_docs)]

pub mod alloc;
pub mod dataset;
pub mod files;
pub mod folder_lock;
pub mod grasp;
pub mod harness;
pub mod imaging;
pub mod math;
pub mod nn;
pub mod objects;
pub mod observation;
pub mod outcome;
pub mod perception;
pub mod planner;
pub mod provenance;
pub mod report;
pub mod rng;
pub mod shard;
pub mod sim;
pub mod train;
pub mod voxel;
pub mod workspace;
