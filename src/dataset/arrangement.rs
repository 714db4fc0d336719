//! Arrangements: random clutter of the training blocks (never the novel objects) with an
//! object count spread over normal to dense, and the grasp candidates attempted on each.
//! Everything is a function of (collection seed, arrangement index).
use super::records::{decode_f64s, ArrangementRecord};
use crate::grasp::Grasp;
use crate::nn::ShapeCompletion;
use crate::objects::ObjectKind;
use crate::observation::Observation;
use crate::planner::sampling::{round_robin, sample_all, SamplerKind, Sources};
use crate::rng;
use crate::sim::camera::CameraConfig;
use crate::sim::execute::ExecConfig;
use crate::sim::scene::{Population, Scene, SettleConfig};
use anyhow::{bail, Context, Result};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// The label that seeds collection scenes (distinct from every scenario's).
pub const LABEL: &str = "train-blocks";

/// What a collection does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollectConfig {
    /// Base seed of the collection.
    pub seed: u64,
    /// Arrangements 0..n.
    pub arrangements: usize,
    /// Grasp attempts per arrangement (all from the same settled state).
    pub attempts: usize,
    /// Fewest objects in an arrangement.
    pub min_objects: usize,
    /// Most objects in an arrangement.
    pub max_objects: usize,
    /// The samplers whose candidates are attempted, with their share of the attempts.
    pub samplers: Vec<(String, f64)>,
    /// Stop an attempt after closing when no target is between the pads (label 0 then; the
    /// outcome is `empty`). Checked against full execution by `--verify-shortcut`.
    pub shortcut: bool,
    /// Attempt on a copy of the model with MuJoCo's sleeping enabled (objects at rest are
    /// not simulated until touched). Checked against full execution by `--verify-shortcut`.
    pub sleep: bool,
    /// Also execute every attempt in full and record both labels.
    pub verify_shortcut: bool,
    /// The shape-completion weights the `normal_completed` sampler runs (the bootstrap
    /// round); absent when no sampler needs them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub completion: Option<WeightsRef>,
}

/// A weights file as a collection records it: where it was read, and its sha256 (a resume
/// with other weights is refused).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeightsRef {
    /// Path as given.
    pub path: String,
    /// sha256 of the file, lowercase hex.
    pub sha256: String,
}

impl Default for CollectConfig {
    fn default() -> Self {
        CollectConfig {
            seed: 1,
            arrangements: 3000,
            attempts: 32,
            min_objects: 10,
            max_objects: 35,
            samplers: vec![("uniform".into(), 0.5), ("normal_truth".into(), 0.5)],
            shortcut: true,
            sleep: true,
            verify_shortcut: false,
            completion: None,
        }
    }
}

/// Settings that are not the collection's own but decide its labels (recorded in the manifest).
#[derive(Clone, Debug, Serialize)]
pub struct World {
    /// Camera.
    pub camera: CameraConfig,
    /// Settling.
    pub settle: SettleConfig,
    /// Execution (the shortcut flag is set from [`CollectConfig::shortcut`]).
    pub exec: ExecConfig,
}

impl CollectConfig {
    /// Checks the settings, naming the flag to fix.
    pub fn validate(&self) -> Result<()> {
        if self.attempts == 0 {
            bail!("--attempts must be at least 1");
        }
        if self.min_objects == 0 || self.min_objects > self.max_objects {
            bail!("--objects {}-{}: need 1 <= MIN <= MAX", self.min_objects, self.max_objects);
        }
        if self.samplers.is_empty() {
            bail!("--samplers: name at least one sampler");
        }
        for (name, share) in &self.samplers {
            let sampler = sampler_by_name(name)?;
            if !(*share > 0.0) {
                bail!("--samplers: share of '{name}' must be positive");
            }
            if sampler == SamplerKind::NormalCompleted && self.completion.is_none() {
                bail!("--samplers: '{name}' samples on the shape-completion network's output; name its weights with --completion PATH");
            }
        }
        Ok(())
    }

    /// Arrangement `a`'s seed.
    pub fn arrangement_seed(&self, a: usize) -> u64 {
        rng::derive_index(rng::derive(self.seed, LABEL), a as u64)
    }

    /// Arrangement `a`'s object count, uniform over [min, max].
    pub fn object_count(&self, a: usize) -> usize {
        rng::stream(rng::derive(self.arrangement_seed(a), "count")).gen_range(self.min_objects..=self.max_objects)
    }

    /// Builds and settles arrangement `a` from the training blocks.
    pub fn build(&self, a: usize, blocks: &[ObjectKind], settle: &SettleConfig) -> Result<Scene> {
        let population = Population { label: LABEL.to_string(), count: self.object_count(a) };
        Scene::build_population(population, self.arrangement_seed(a), blocks.to_vec(), settle)
    }

    /// Arrangement `record.index` put straight into its recorded settled state (no settling;
    /// see [`Scene::restore_population`]).
    pub fn restore(&self, record: &ArrangementRecord, blocks: &[ObjectKind]) -> Result<Scene> {
        let a = record.index;
        if (self.arrangement_seed(a), self.object_count(a)) != (record.seed, record.n_objects) {
            bail!("arrangement {a}: the record's seed and object count ({}, {}) are not this collection's ({}, {})", record.seed, record.n_objects, self.arrangement_seed(a), self.object_count(a));
        }
        let population = Population { label: LABEL.to_string(), count: record.n_objects };
        let qpos = decode_f64s(&record.settled_qpos).with_context(|| format!("arrangement {a}: its settled_qpos"))?;
        Scene::restore_population(population, record.seed, blocks.to_vec(), &qpos, &record.target_kind, record.target_instances.clone())
    }

    /// Attempts per sampler: shares rounded so they sum to `attempts` (largest remainders).
    pub fn attempts_per_sampler(&self) -> Result<Vec<(SamplerKind, usize)>> {
        let total: f64 = self.samplers.iter().map(|s| s.1).sum();
        let exact: Vec<f64> = self.samplers.iter().map(|s| s.1 / total * self.attempts as f64).collect();
        let mut counts: Vec<usize> = exact.iter().map(|e| e.floor() as usize).collect();
        let mut order: Vec<usize> = (0..exact.len()).collect();
        order.sort_by(|&a, &b| (exact[b] - exact[b].floor()).partial_cmp(&(exact[a] - exact[a].floor())).unwrap().then(a.cmp(&b)));
        let mut left = self.attempts - counts.iter().sum::<usize>();
        for i in order {
            if left == 0 {
                break;
            }
            counts[i] += 1;
            left -= 1;
        }
        self.samplers.iter().zip(counts).map(|((n, _), c)| Ok((sampler_by_name(n)?, c))).collect()
    }

    /// The candidate stream of arrangement `a`, per sampler: (attempts wanted, candidates),
    /// oversampled (4x) so that candidates IK cannot reach can be skipped; round-robin over
    /// the target instances. `completion` is the network of [`CollectConfig::completion`].
    pub fn candidate_pool(&self, a: usize, scene: &Scene, obs: &Observation, completion: Option<&ShapeCompletion>) -> Result<Vec<(usize, Vec<(SamplerKind, usize, Grasp)>)>> {
        let visible = obs.target_instances.iter().filter(|&&i| obs.cloud(i).is_some()).count().max(1);
        let mut out = Vec::new();
        for (sampler, n) in self.attempts_per_sampler()? {
            let per_instance = (4 * n).div_ceil(visible);
            let seed = rng::derive(self.arrangement_seed(a), sampler.name());
            if sampler == SamplerKind::NormalCompleted && completion.is_none() {
                bail!("arrangement {a}: the normal_completed sampler needs the shape-completion network");
            }
            let sources = Sources { scene: Some(scene), completion };
            out.push((n, round_robin(sample_all(&[sampler], obs, sources, per_instance, seed)?)));
        }
        Ok(out)
    }
}

/// A sampler by its result-file name.
pub fn sampler_by_name(name: &str) -> Result<SamplerKind> {
    SamplerKind::ALL.into_iter().find(|s| s.name() == name).ok_or_else(|| anyhow::anyhow!("unknown sampler '{name}' (--samplers); known: {}", SamplerKind::ALL.map(|s| s.name()).join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_round_to_the_attempts() {
        let cfg = CollectConfig { attempts: 32, samplers: vec![("uniform".into(), 1.0), ("normal_truth".into(), 1.0), ("normal_partial".into(), 1.0)], ..Default::default() };
        let counts: Vec<usize> = cfg.attempts_per_sampler().unwrap().into_iter().map(|c| c.1).collect();
        assert_eq!(counts.iter().sum::<usize>(), 32);
        assert_eq!(counts, vec![11, 11, 10]);
        let counts: Vec<usize> = (0..200).map(|a| cfg.object_count(a)).collect();
        assert!(counts.iter().all(|&n| (10..=35).contains(&n)) && counts.contains(&10) && counts.contains(&35));
        assert!(CollectConfig { samplers: vec![("vae".into(), 1.0)], ..Default::default() }.validate().unwrap_err().to_string().contains("--samplers"));
        let err = CollectConfig { samplers: vec![("normal_completed".into(), 1.0)], ..Default::default() }.validate().unwrap_err().to_string();
        assert!(err.contains("--completion"), "{err}");
    }
}
