//! clutterbench: a benchmark harness for target-driven 6-DoF grasping in dense clutter,
//! reproducing G2N2 (Lou, Yang, Choi, ICRA 2022) on MuJoCo.
//!
//! The workspace's crates, bottom up (a crate uses only those above it in this list):
//! - `clutterbench-geometry` ([`math`], [`rng`], [`imaging`], [`files`], [`workspace`],
//!   [`outcome`], [`objects`], [`observation`], [`voxel`], [`grasp`], [`perception`]): the
//!   world and a planner's view of it; no MuJoCo, no candle.
//! - `clutterbench-report` ([`report`]): statistics, tables, the HTML report and its pictures.
//! - `clutterbench-nn` ([`nn`]): the networks (candle).
//! - `clutterbench-sim` ([`sim`]): the only code that touches MuJoCo.
//! - this crate, bottom up: [`provenance`], [`folder_lock`], [`shard`] (what every result
//!   folder records and how it is written and split); [`planner`] (the `Planner` trait and
//!   every planner); [`dataset`] (grasp data collection); [`train`] (training and evaluation
//!   of the networks); [`harness`] (trials, the resumable parallel runner, suites, result
//!   files); [`cli`] (the command line). [`alloc`] holds the binary's allocator settings. The git commit is stamped here
//!   only, so a commit rebuilds this crate and nothing below it.
//!
//! The lower crates are re-exported under their module names, so `clutterbench::sim::scene`
//! names the same thing as `clutterbench_sim::scene`.
#![warn(missing_docs)]

pub use ::nn;
pub use ::report;
pub use ::sim;
pub use geometry::{files, grasp, imaging, math, objects, observation, outcome, perception, rng, voxel, workspace};

pub mod alloc;
pub mod cli;
pub mod dataset;
pub mod folder_lock;
pub mod harness;
pub mod planner;
pub mod provenance;
pub mod shard;
pub mod train;
