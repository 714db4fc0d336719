//! Looks at the samplers and the execution outside the benchmark: [`inspect`] (one scene's
//! candidates, with pictures), [`sample_quality`] (what fraction of each sampler's candidates
//! succeed) and [`slip`] (the grip on recorded trials' objects: why they slip).
pub mod inspect;
pub mod sample_quality;
pub mod slip;
