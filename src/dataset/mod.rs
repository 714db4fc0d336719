//! Grasp data: labelled grasp attempts on random clutter of the training blocks, stored as a
//! compact dataset (what is expensive: labels and settled states; what is cheap, observations,
//! grids and graphs, is regenerated from the arrangement's seed), and its statistics.
//! - [`arrangement`]: which scene an arrangement index is (object count, seeds) and the
//!   candidates attempted on it;
//! - [`records`]: an arrangement's line and an attempt's row, as stored;
//! - [`store`]: the dataset folder (manifest, arrangements, candidates), append and resume;
//! - [`collect`]: the parallel, resumable, shardable collection loop;
//! - [`stats`]: `dataset-stats`: arrangements, candidates and positives per sampler and density.
pub mod arrangement;
pub mod collect;
pub mod records;
pub mod stats;
pub mod store;

pub use arrangement::{CollectConfig, WeightsRef};

/// The training set's folder: where `collect` writes and `train` and `evaluate` read by default.
pub const TRAINING_SET: &str = "data/train-blocks";
pub use store::{ArrangementRecord, CandidateRecord, Dataset};
