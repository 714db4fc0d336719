//! What the 6gn networks train on: every labelled attempt as a grasp on its target's cloud,
//! in the object frame (the cloud's mean as origin, the world's orientation).
//! - evaluator: every attempt, class-balanced BCE on its success logit;
//! - sampler: the successful attempts, the VAE loss (control-point L1 + 0.01 KL with free
//!   bits and an optional warm-up of the KL weight, see [`crate::nn::graspnet`]); the
//!   reparameterisation noise of a batch is drawn from a stream seeded by the batch's items,
//!   so a resumed training repeats it; validation uses the posterior mean (no noise).
use super::examples::CloudExample;
use super::fit::{EvalOut, Objective, Task};
use super::tasks::{Classifier, Labelled};
use crate::dataset::store::CandidateRecord;
use crate::nn::graspnet::{grasp_tensors, kl_weight_at, standard_normal, GraspEvaluator, GraspVae, KL_WEIGHT};
use crate::nn::pointnet::points_tensor;
use candle_core::{DType, Device, Result, Tensor};
use nalgebra::{Quaternion, UnitQuaternion};
use std::collections::HashMap;

/// One attempt as the 6gn networks see it.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspItem {
    /// Arrangement (the split unit).
    pub arrangement: usize,
    /// Index of its target's cloud in the cloud list.
    pub cloud: usize,
    /// TCP rotation (rows), object frame = world orientation.
    pub rotation: [[f32; 3]; 3],
    /// TCP position relative to the cloud's mean, metres.
    pub translation: [f32; 3],
    /// 1 = success.
    pub label: u8,
}

/// The attempts of one dataset folder whose target cloud is in `clouds` (the same folder's;
/// `offset` is where they start in the joint cloud list).
pub fn grasp_items(candidates: &[CandidateRecord], clouds: &[CloudExample], offset: usize) -> Vec<GraspItem> {
    let by_key: HashMap<(usize, usize), usize> = clouds.iter().enumerate().map(|(i, c)| ((c.arrangement, c.instance), i)).collect();
    let mut out = Vec::new();
    for c in candidates {
        let Some(&k) = by_key.get(&(c.arrangement, c.instance)) else { continue };
        let m = UnitQuaternion::from_quaternion(Quaternion::new(c.qw, c.qx, c.qy, c.qz)).to_rotation_matrix();
        let mean = clouds[k].mean;
        out.push(GraspItem {
            arrangement: c.arrangement,
            cloud: offset + k,
            rotation: std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)] as f32)),
            translation: [(c.x - mean[0]) as f32, (c.y - mean[1]) as f32, (c.z - mean[2]) as f32],
            label: c.label,
        });
    }
    out
}

/// Clouds `[B, N, 3]`, rotations and translations of the attempts `items`.
fn batch<'g>(items: impl Iterator<Item = &'g GraspItem>, clouds: &[CloudExample]) -> Result<(Tensor, Tensor, Tensor)> {
    let dev = Device::Cpu;
    let (pts, grasps): (Vec<Vec<[f32; 3]>>, Vec<_>) = items.map(|g| (clouds[g.cloud].points.clone(), (g.rotation, g.translation))).unzip();
    let (r, t) = grasp_tensors(&grasps, &dev)?;
    Ok((points_tensor(&pts, &dev)?, r, t))
}

/// The evaluator on every attempt.
pub struct EvaluatorTask<'a> {
    /// The network.
    pub net: &'a GraspEvaluator,
    /// The attempts.
    pub items: &'a [GraspItem],
    /// Their clouds.
    pub clouds: &'a [CloudExample],
}

impl Labelled for GraspItem {
    fn arrangement(&self) -> usize {
        self.arrangement
    }
    fn label(&self) -> u8 {
        self.label
    }
}

impl Classifier for EvaluatorTask<'_> {
    type Example = GraspItem;
    fn examples(&self) -> &[GraspItem] {
        self.items
    }
    fn logits(&self, items: &[usize]) -> Result<Tensor> {
        let (x, r, t) = batch(items.iter().map(|&i| &self.items[i]), self.clouds)?;
        self.net.logits(&x, &r, &t)
    }
}

/// The sampler on the successful attempts.
pub struct SamplerTask<'a> {
    /// The network.
    pub net: &'a GraspVae,
    /// The successful attempts.
    pub items: Vec<&'a GraspItem>,
    /// Their clouds.
    pub clouds: &'a [CloudExample],
    /// Seed of the reparameterisation noise.
    pub seed: u64,
    /// Steps of the KL weight's warm-up ([`crate::nn::graspnet::kl_weight_at`]).
    pub kl_warmup_steps: u64,
}

impl SamplerTask<'_> {
    fn noise(&self, items: &[usize]) -> Result<Tensor> {
        let key = items.iter().fold(crate::rng::derive(self.seed, "vae-noise"), |h, &i| crate::rng::mix64(h ^ i as u64));
        standard_normal(key, items.len(), self.net.latent())
    }

    fn batch(&self, items: &[usize]) -> Result<(Tensor, Tensor, Tensor)> {
        batch(items.iter().map(|&i| self.items[i]), self.clouds)
    }
}

impl Task for SamplerTask<'_> {
    fn objective(&self) -> Objective {
        Objective::Reconstruct
    }
    fn len(&self) -> usize {
        self.items.len()
    }
    fn arrangement(&self, i: usize) -> usize {
        self.items[i].arrangement
    }
    fn label(&self, _i: usize) -> u8 {
        1
    }
    fn loss(&self, items: &[usize], _w: (f64, f64), step: u64) -> Result<Tensor> {
        let (x, r, t) = self.batch(items)?;
        self.net.loss(&x, &r, &t, &self.noise(items)?, kl_weight_at(step, self.kl_warmup_steps))
    }
    fn eval(&self, items: &[usize]) -> Result<EvalOut> {
        let (x, r, t) = self.batch(items)?;
        let zero = Tensor::zeros((items.len(), self.net.latent()), DType::F32, &Device::Cpu)?;
        Ok(EvalOut::LossSum(self.net.loss(&x, &r, &t, &zero, KL_WEIGHT)?.to_scalar::<f32>()? as f64 * items.len() as f64))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outcome::Outcome;

    #[test]
    fn attempts_become_object_frame_grasps_on_their_targets_cloud() {
        let cand = |arrangement, instance, label| CandidateRecord {
            arrangement,
            attempt: 0,
            sampler: "uniform".into(),
            instance,
            x: 0.5,
            y: -0.1,
            z: 0.05,
            // 90 degrees about z.
            qw: std::f64::consts::FRAC_1_SQRT_2,
            qx: 0.0,
            qy: 0.0,
            qz: std::f64::consts::FRAC_1_SQRT_2,
            width: 0.05,
            outcome: if label == 1 { Outcome::Success } else { Outcome::Empty },
            label,
            held_instance: None,
            steps: 10,
            label_full: None,
        };
        let clouds = vec![
            CloudExample { arrangement: 3, instance: 1, mean: [0.4, -0.1, 0.02], points: vec![[0.0; 3]; 4] },
            CloudExample { arrangement: 3, instance: 2, mean: [0.0; 3], points: vec![[0.0; 3]; 4] },
        ];
        // The candidate on instance 5 has no cloud (not visible): left out.
        let items = grasp_items(&[cand(3, 1, 1), cand(3, 2, 0), cand(3, 5, 1)], &clouds, 10);
        assert_eq!(items.len(), 2);
        assert_eq!((items[0].cloud, items[1].cloud, items[0].label, items[1].label), (10, 11, 1, 0));
        let t = items[0].translation;
        assert!((t[0] - 0.1).abs() < 1e-6 && t[1].abs() < 1e-6 && (t[2] - 0.03).abs() < 1e-6, "{t:?}");
        let r = items[0].rotation;
        assert!((r[0][1] + 1.0).abs() < 1e-6 && (r[1][0] - 1.0).abs() < 1e-6 && (r[2][2] - 1.0).abs() < 1e-6, "{r:?}");
    }
}
