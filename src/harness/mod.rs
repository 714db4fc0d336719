//! The experiment harness, by concern; a lower group never imports a higher one
//! (running < suites < results; studies stand beside them):
//! - [`running`]: one trial, the parallel resumable runner, what it writes (trials.csv,
//!   summary.csv, run.json), seed splits, where objects come from, progress;
//! - [`suites`]: suite files, running them, and joining their shards;
//! - [`results`]: finished runs read back: tables, per-cell details, paired comparisons,
//!   provenance, assumptions, replays and the browsable report;
//! - [`studies`]: one-off looks at the samplers (`inspect`, `sample-quality`).
pub mod results;
pub mod running;
pub mod studies;
pub mod suites;
