//! The experiment harness: one trial, the parallel resumable runner, its result files and
//! its manifest; suites of runs, their shards and the merge of shards.
pub mod collect;
pub mod cells;
pub mod compare;
pub mod inspect;
pub mod manifest;
pub mod merge;
pub mod object_source;
pub mod progress;
pub mod records;
pub mod runner;
pub mod sample_quality;
pub mod suite;
pub mod suite_run;
pub mod trial;
pub mod trial_set;
