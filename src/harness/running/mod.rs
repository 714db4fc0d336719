//! Running trials and what a run writes:
//! - [`trial`]: one trial, start to finish; [`runner`]: trials in parallel, resumable;
//! - [`trial_set`]: which trials (0..n, or a shard's slice); [`split`]: seed splits;
//! - [`records`]: trials.csv, errors.log, summary.csv, clean-success counts;
//! - [`manifest`]: run.json; [`object_source`]: where the objects come from;
//! - [`scene_cache`]: settled scenes shared by paired trials; [`progress`]: for people;
//! - [`observe`]: one trial's observation as an external planner receives it.
pub mod manifest;
pub mod object_source;
pub mod observe;
pub mod progress;
pub mod records;
pub mod runner;
pub mod scene_cache;
pub mod split;
pub mod trial;
pub mod trial_set;
