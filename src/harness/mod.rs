//! The experiment harness: one trial, the parallel resumable runner, and its result files.
pub mod collect;
pub mod compare;
pub mod inspect;
pub mod progress;
pub mod records;
pub mod runner;
pub mod sample_quality;
pub mod trial;
