//! The experiment harness: one trial, the parallel resumable runner, its result files and
//! its manifest; suites of runs, their shards and the merge of shards; finished runs read
//! back for replays and the browsable report.
pub mod assumptions;
pub mod cells;
pub mod clean;
pub mod compare;
pub mod inspect;
pub mod manifest;
pub mod merge;
pub mod object_source;
pub mod origins;
pub mod progress;
pub mod recorded;
pub mod records;
pub mod replay;
pub mod report_page;
pub mod runner;
pub mod sample_quality;
pub mod scene_cache;
pub mod split;
pub mod suite;
pub mod suite_run;
pub mod tables;
pub mod trial;
pub mod trial_set;
