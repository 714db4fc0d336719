//! Looks at the samplers outside the benchmark: [`inspect`] (one scene's candidates, with
//! pictures) and [`sample_quality`] (what fraction of each sampler's candidates succeed).
pub mod inspect;
pub mod sample_quality;
