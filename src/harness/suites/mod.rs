//! Suites: [`suite`] (the TOML file), [`suite_run`] (running one into a folder, tables
//! included) and [`merge`] (its shard folders joined).
pub mod merge;
pub mod suite;
pub mod suite_run;
