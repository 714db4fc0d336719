//! What a dataset stores per arrangement and per attempt ([`ArrangementRecord`] is a line of
//! arrangements.jsonl, [`CandidateRecord`] a row of candidates.csv), and the hex coding of
//! the settled qpos.
use crate::outcome::Outcome;
use anyhow::{bail, Result};
use serde::{Deserialize, Serialize};

/// One finished arrangement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArrangementRecord {
    /// Arrangement index.
    pub index: usize,
    /// Its scene seed.
    pub seed: u64,
    /// Objects dropped.
    pub n_objects: usize,
    /// Target kind.
    pub target_kind: String,
    /// Target instances.
    pub target_instances: Vec<usize>,
    /// Target instances with visible pixels.
    pub visible_targets: usize,
    /// Settling came to rest.
    pub at_rest: bool,
    /// Settling steps.
    pub settle_steps: usize,
    /// Hash of the rendered depth and instance mask (hex).
    pub observation_hash: String,
    /// Candidates skipped because IK could not reach them.
    pub unreachable: usize,
    /// Settled qpos, f64 bit patterns as 16 hex digits each.
    pub settled_qpos: String,
    /// Why the arrangement has no attempts, when it was skipped (its pile never came to rest:
    /// a scene is never used frozen in motion). Skipped arrangements are recorded so that a
    /// resumed collection does not retry them, and counted by `dataset-stats`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skipped: Option<String>,
    /// The code that collected it (git commit, "+dirty" with uncommitted changes); absent in
    /// datasets collected before it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub commit: Option<String>,
}

impl ArrangementRecord {
    /// The record of arrangement `index` (scene seed `seed`), skipped for `reason`.
    pub fn skipped(index: usize, seed: u64, reason: String) -> ArrangementRecord {
        ArrangementRecord {
            index,
            seed,
            n_objects: 0,
            target_kind: String::new(),
            target_instances: Vec::new(),
            visible_targets: 0,
            at_rest: false,
            settle_steps: 0,
            observation_hash: String::new(),
            unreachable: 0,
            settled_qpos: String::new(),
            skipped: Some(reason),
            commit: None,
        }
    }
}

/// One attempt.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CandidateRecord {
    /// Arrangement index.
    pub arrangement: usize,
    /// Attempt index within the arrangement.
    pub attempt: usize,
    /// Sampler name.
    pub sampler: String,
    /// Target instance the candidate was sampled on.
    pub instance: usize,
    /// TCP position x (world, m).
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// TCP orientation quaternion w.
    pub qw: f64,
    /// x.
    pub qx: f64,
    /// y.
    pub qy: f64,
    /// z.
    pub qz: f64,
    /// Opening, m.
    pub width: f64,
    /// Outcome of the (possibly shortcut) execution.
    pub outcome: Outcome,
    /// 1 when the outcome is success: the trial's success rule.
    pub label: u8,
    /// Object held at the end, if any.
    pub held_instance: Option<usize>,
    /// Simulation steps.
    pub steps: usize,
    /// Label of the full execution (only with `--verify-shortcut`).
    pub label_full: Option<u8>,
}

/// f64 bit patterns as hex.
pub fn encode_f64s(v: &[f64]) -> String {
    v.iter().map(|x| format!("{:016x}", x.to_bits())).collect()
}

/// Inverse of [`encode_f64s`].
pub fn decode_f64s(s: &str) -> Result<Vec<f64>> {
    if !s.len().is_multiple_of(16) {
        bail!("settled_qpos has {} hex digits, not a multiple of 16", s.len());
    }
    (0..s.len() / 16).map(|i| Ok(f64::from_bits(u64::from_str_radix(&s[16 * i..16 * i + 16], 16)?))).collect()
}
