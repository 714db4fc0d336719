//! The 6-DoF GraspNet baseline's networks (Mousavian et al. 2019), on the PointNet++ backbone
//! of [`super::pointnet`]: a variational grasp sampler and a grasp evaluator.
//!
//! Frames: the object's cloud centred on its mean (the object frame has the world's
//! orientation); a grasp is the TCP pose in that frame (rotation `[B, 3, 3]`, translation
//! `[B, 3]`; +z approach, +y closing axis).
//! - [`GraspVae`]: the encoder sees the cloud with the flattened 4x4 grasp pose tiled on every
//!   point (19 features per point), giving mu and log-variance of a latent of size 2; the
//!   decoder sees the cloud with z tiled (5 features), and its output heads see z again beside
//!   the backbone's vector; it gives a unit quaternion (w, x, y, z) and a translation. Loss: the control points' L1 distance (summed over x, y, z, mean over
//!   the points and the batch) between the predicted and the true grasp, the smaller of the
//!   two finger orders (the hand is symmetric), plus 0.01 x the KL to the standard normal
//!   (the public weights) with free bits: each latent dimension's batch-mean KL below
//!   [`FREE_BITS`] nats costs nothing; the KL weight may warm up from 0 ([`kl_weight_at`],
//!   `train --kl-warmup-steps`). Without them the sampler collapsed here (its decoder
//!   ignored z: one grasp per cloud), since 0.01 per nat outweighs what a 2-d latent saves
//!   in metres of control-point error on our few thousand grasps.
//! - [`GraspEvaluator`]: the cloud united with the hand's surface points placed at the grasp,
//!   each point flagged 1 (object) or 0 (hand) beside its position (4 features), giving a
//!   success logit. Differentiable in the grasp, for refinement.
//!
//! Left out of the public design: the confidence heads of both networks (they only weigh the
//! losses) and batch norm (see [`super::pointnet`]). In its place, both networks measure
//! lengths in units of 2 cm ([`GraspNetConfig::length_unit`]).
use super::layers::{linear, linear_with_bias};
use super::pointnet::{PointNet, PointNetConfig};
use candle_core::{DType, Device, Module, Result, Tensor};
use candle_nn::{Linear, VarBuilder};
use geometry::grasp::gripper_points::{control_points, surface_points, swap_fingers};
use geometry::grasp::HandGeometry;
use serde::{Deserialize, Serialize};

/// Points of an object cloud for the 6gn networks (the public 6-DoF GraspNet size).
pub const CLOUD_POINTS: usize = 1024;

/// Weight of the KL term in the sampler's loss (the public default).
pub const KL_WEIGHT: f64 = 0.01;
/// Nats of KL per latent dimension (batch mean) the sampler's loss does not charge (free
/// bits, Kingma et al. 2016): the encoder may carry this much about the grasp at no cost.
pub const FREE_BITS: f64 = 1.0;

/// The KL weight at training step `step` of a warm-up of `warmup` steps: rising linearly
/// from 0 to [`KL_WEIGHT`] (Bowman et al. 2016), then constant; `warmup = 0`: no warm-up.
/// Free bits alone did not keep the latent in use: the KL of the near-deterministic
/// starting posterior is above them, and before the decoder had learnt to use z the KL's
/// gradient widened the posterior until z was noise to it.
pub fn kl_weight_at(step: u64, warmup: u64) -> f64 {
    if warmup == 0 {
        KL_WEIGHT
    } else {
        KL_WEIGHT * (step as f64 / warmup as f64).min(1.0)
    }
}

/// Batch-mean KL(N(mu, exp(logvar)) || N(0, 1)) per latent dimension: `[latent]`.
pub fn kl_per_dim(mu: &Tensor, logvar: &Tensor) -> Result<Tensor> {
    (((mu.sqr()? + logvar.exp()?)? - logvar)?.affine(0.5, -0.5)?).mean(0)
}

/// The KL term of the sampler's loss: each dimension's KL, at least [`FREE_BITS`] (no
/// gradient below it), summed.
pub fn free_bits_kl(mu: &Tensor, logvar: &Tensor) -> Result<Tensor> {
    (kl_per_dim(mu, logvar)?.affine(1.0, -FREE_BITS)?.relu()? + FREE_BITS)?.sum_all()
}

/// Rotation matrices `[B, 3, 3]` of quaternions `[B, 4]` (w, x, y, z; normalised here).
pub fn quat_to_rotation(q: &Tensor) -> Result<Tensor> {
    let b = q.dim(0)?;
    let q = q.broadcast_div(&q.sqr()?.sum_keepdim(1)?.sqrt()?)?;
    let c = |i: usize| q.narrow(1, i, 1);
    let (w, x, y, z) = (c(0)?, c(1)?, c(2)?, c(3)?);
    let two = |a: &Tensor, b: &Tensor| (a * b)? * 2.0;
    let one = Tensor::ones((b, 1), DType::F32, q.device())?;
    let rows = [
        ((&one - two(&y, &y)?)? - two(&z, &z)?)?,
        (two(&x, &y)? - two(&z, &w)?)?,
        (two(&x, &z)? + two(&y, &w)?)?,
        (two(&x, &y)? + two(&z, &w)?)?,
        ((&one - two(&x, &x)?)? - two(&z, &z)?)?,
        (two(&y, &z)? - two(&x, &w)?)?,
        (two(&x, &z)? - two(&y, &w)?)?,
        (two(&y, &z)? + two(&x, &w)?)?,
        ((&one - two(&x, &x)?)? - two(&y, &y)?)?,
    ];
    Tensor::cat(&rows, 1)?.reshape((b, 3, 3))
}

/// Points `[P, 3]` (a fixed set in the TCP frame) placed at grasps: `[B, P, 3]`.
pub fn place(points: &Tensor, rotation: &Tensor, translation: &Tensor) -> Result<Tensor> {
    let b = rotation.dim(0)?;
    let p = points.dim(0)?;
    // x_world = R x + t, as x^T R^T for row vectors.
    points.unsqueeze(0)?.broadcast_as((b, p, 3))?.matmul(&rotation.transpose(1, 2)?)?.broadcast_add(&translation.unsqueeze(1)?)
}

fn tiled(x: &Tensor, n: usize) -> Result<Tensor> {
    let (b, c) = x.dims2()?;
    x.unsqueeze(1)?.broadcast_as((b, n, c))?.contiguous()
}

/// Sizes of both networks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GraspNetConfig {
    /// Latent size of the sampler (public default 2).
    pub latent: usize,
    /// The backbones' levels and fully connected widths (the per-point features are each
    /// network's own); radii in metres.
    pub backbone: PointNetConfig,
    /// The length the networks take as 1, metres: positions, radii and translations are
    /// divided by it on the way in (and the sampler's translation multiplied on the way out).
    /// It stands in for the batch norm we leave out: in metres, a first layer's positional
    /// inputs are ~0.01 while its biases move 5e-4 a step, so the biases drown the geometry
    /// (a 3 cm difference in a grasp reached the sampler's encoder as 0.1% of its output).
    /// Weights trained before it existed read as 1 (metres).
    #[serde(default = "one_metre")]
    pub length_unit: f32,
}

fn one_metre() -> f32 {
    1.0
}

/// [`GraspNetConfig::length_unit`] of newly trained networks: the first level's radius.
pub const LENGTH_UNIT: f32 = 0.02;

impl Default for GraspNetConfig {
    /// The public sizes.
    fn default() -> Self {
        Self { latent: 2, backbone: PointNetConfig::graspnet(0), length_unit: LENGTH_UNIT }
    }
}

impl GraspNetConfig {
    /// The backbone with `in_features` per point, its radii in length units.
    fn backbone(&self, in_features: usize) -> PointNetConfig {
        let mut b = PointNetConfig { in_features, ..self.backbone.clone() };
        for l in &mut b.levels {
            l.radius /= self.length_unit;
        }
        b
    }
}

/// Initial log-variance of the posterior (the bias of the `logvar` head).
pub const INITIAL_LOGVAR: f64 = -4.0;

/// The `logvar` head: PyTorch's weight init, its bias [`INITIAL_LOGVAR`]. The sampler starts
/// as a near-deterministic autoencoder (posterior sigma 0.14): at sigma 1 the latent's noise
/// swamped what the encoder put in it, the decoder learnt to ignore z before the encoder
/// learnt to use it, and an epoch ended with a posterior KL of 0.01 nats (one grasp per
/// cloud) even with free bits. The KL above the free bits then widens the posterior.
fn logvar_head(vb: VarBuilder, i: usize, o: usize) -> Result<Linear> {
    linear_with_bias(vb, i, o, candle_nn::Init::Const(INITIAL_LOGVAR))
}

/// The variational grasp sampler. Weights `encoder.*`, `mu`, `logvar`, `decoder.*`, `q`, `t`.
#[derive(Debug, Clone)]
pub struct GraspVae {
    encoder: PointNet,
    mu: Linear,
    logvar: Linear,
    decoder: PointNet,
    q: Linear,
    t: Linear,
    latent: usize,
    unit: f64,
    control: Tensor,
    control_swapped: Tensor,
}

impl GraspVae {
    /// Builds (or loads, depending on `vb`) the weights.
    pub fn new(vb: VarBuilder, cfg: &GraspNetConfig) -> Result<Self> {
        let enc = cfg.backbone(3 + 16);
        let dec = cfg.backbone(3 + cfg.latent);
        let w = enc.out_width();
        let dev = vb.device().clone();
        let cp = control_points(&HandGeometry::default());
        let flat = |p: [[f32; 3]; 5]| Tensor::from_iter(p.into_iter().flatten(), &dev)?.reshape((5, 3));
        Ok(Self {
            encoder: PointNet::new(vb.pp("encoder"), &enc)?,
            mu: linear(vb.pp("mu"), w, cfg.latent)?,
            logvar: logvar_head(vb.pp("logvar"), w, cfg.latent)?,
            decoder: PointNet::new(vb.pp("decoder"), &dec)?,
            q: linear(vb.pp("q"), dec.out_width() + cfg.latent, 4)?,
            t: linear(vb.pp("t"), dec.out_width() + cfg.latent, 3)?,
            latent: cfg.latent,
            unit: cfg.length_unit as f64,
            control: flat(cp)?,
            control_swapped: flat(swap_fingers(&cp))?,
        })
    }

    /// Latent size.
    pub fn latent(&self) -> usize {
        self.latent
    }

    /// `(mu, logvar)` `[B, latent]` of clouds `[B, N, 3]` and grasps.
    pub fn encode(&self, xyz: &Tensor, rotation: &Tensor, translation: &Tensor) -> Result<(Tensor, Tensor)> {
        let (b, n, _) = xyz.dims3()?;
        let (xyz, translation) = (&(xyz / self.unit)?, &(translation / self.unit)?);
        let pose = Tensor::cat(&[Tensor::cat(&[rotation, &translation.unsqueeze(2)?], 2)?, Tensor::new(&[[[0f32, 0., 0., 1.]]], xyz.device())?.broadcast_as((b, 1, 4))?], 1)?.reshape((b, 16))?;
        let h = self.encoder.forward(xyz, &Tensor::cat(&[xyz, &tiled(&pose, n)?], 2)?)?;
        Ok((self.mu.forward(&h)?, self.logvar.forward(&h)?))
    }

    /// Grasps `(rotation [B, 3, 3], translation [B, 3])` decoded from latents `[B, latent]`.
    pub fn decode(&self, xyz: &Tensor, z: &Tensor) -> Result<(Tensor, Tensor)> {
        let n = xyz.dim(1)?;
        let xyz = &(xyz / self.unit)?;
        let h = self.decoder.forward(xyz, &Tensor::cat(&[xyz, &tiled(z, n)?], 2)?)?;
        // z also goes straight to the output heads: through the backbone alone its effect on
        // the grasp starts near zero, so the encoder gets no gradient and never learns to use
        // the latent (the sampler trained that way kept a posterior KL of 0.01 nats after an
        // epoch: one grasp per cloud).
        let h = Tensor::cat(&[&h, z], 1)?;
        Ok((quat_to_rotation(&self.q.forward(&h)?)?, (self.t.forward(&h)? * self.unit)?))
    }

    /// Control-point L1 of predicted against true grasps: per point summed over x, y, z, mean
    /// over the points (the nearer finger order per grasp) and the batch; metres.
    pub fn control_point_loss(&self, pred: (&Tensor, &Tensor), truth: (&Tensor, &Tensor)) -> Result<Tensor> {
        let p = place(&self.control, pred.0, pred.1)?;
        let a = (&p - place(&self.control, truth.0, truth.1)?)?.abs()?.sum(2)?.mean(1)?;
        let b = (&p - place(&self.control_swapped, truth.0, truth.1)?)?.abs()?.sum(2)?.mean(1)?;
        a.minimum(&b)?.mean_all()
    }

    /// The training loss on clouds and their successful grasps with the KL term weighed by
    /// `kl_weight` ([`KL_WEIGHT`], or less during a warm-up: [`kl_weight_at`]); `eps
    /// [B, latent]` is the standard-normal noise of the reparameterisation (the caller's
    /// seeded draw).
    pub fn loss(&self, xyz: &Tensor, rotation: &Tensor, translation: &Tensor, eps: &Tensor, kl_weight: f64) -> Result<Tensor> {
        let (mu, logvar) = self.encode(xyz, rotation, translation)?;
        let z = (&mu + (eps * (&logvar * 0.5)?.exp()?)?)?;
        let (r, t) = self.decode(xyz, &z)?;
        let recon = self.control_point_loss((&r, &t), (rotation, translation))?;
        recon + (free_bits_kl(&mu, &logvar)? * kl_weight)?
    }
}

/// The grasp evaluator. Weights `backbone.*`, `logit`.
#[derive(Debug, Clone)]
pub struct GraspEvaluator {
    backbone: PointNet,
    logit: Linear,
    hand: Tensor,
    unit: f64,
}

impl GraspEvaluator {
    /// Builds (or loads, depending on `vb`) the weights.
    pub fn new(vb: VarBuilder, cfg: &GraspNetConfig) -> Result<Self> {
        let unit = cfg.length_unit as f64;
        let cfg = cfg.backbone(4);
        let pts = surface_points(&HandGeometry::default());
        let n = pts.len();
        Ok(Self {
            backbone: PointNet::new(vb.pp("backbone"), &cfg)?,
            logit: linear(vb.pp("logit"), cfg.out_width(), 1)?,
            hand: Tensor::from_iter(pts.into_iter().flatten(), vb.device())?.reshape((n, 3))?,
            unit,
        })
    }

    /// Success logits `[B]` of grasps on clouds `[B, N, 3]`.
    pub fn logits(&self, xyz: &Tensor, rotation: &Tensor, translation: &Tensor) -> Result<Tensor> {
        let (b, n, _) = xyz.dims3()?;
        let hand = place(&self.hand, rotation, translation)?;
        let g = hand.dim(1)?;
        let pts = (Tensor::cat(&[xyz, &hand], 1)? / self.unit)?;
        let dev = xyz.device();
        let flag = Tensor::cat(&[Tensor::ones((b, n, 1), DType::F32, dev)?, Tensor::zeros((b, g, 1), DType::F32, dev)?], 1)?;
        let h = self.backbone.forward(&pts, &Tensor::cat(&[&pts, &flag], 2)?)?;
        self.logit.forward(&h)?.squeeze(1)
    }
}

/// Refinement settings (the public defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RefineConfig {
    /// Gradient steps.
    pub steps: usize,
    /// Largest translation of one step, metres.
    pub max_translation_step: f32,
}

impl Default for RefineConfig {
    fn default() -> Self {
        Self { steps: 10, max_translation_step: 0.01 }
    }
}

/// What refinement kept for each grasp: the best grasp of its trajectory (the start
/// included), its success probability and the start's.
#[derive(Debug, Clone)]
pub struct Refined {
    /// Rotations, row-major.
    pub rotation: Vec<[[f32; 3]; 3]>,
    /// Translations.
    pub translation: Vec<[f32; 3]>,
    /// Success probability of the kept grasp.
    pub score: Vec<f32>,
    /// Success probability before refinement.
    pub start_score: Vec<f32>,
    /// Largest translation step taken, metres.
    pub largest_step: f32,
}

/// Rotation matrix of a rotation vector (Rodrigues).
fn exp_so3(w: [f32; 3]) -> [[f32; 3]; 3] {
    let v = nalgebra::Vector3::new(w[0] as f64, w[1] as f64, w[2] as f64);
    let r = nalgebra::Rotation3::new(v);
    let m = r.matrix();
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)] as f32))
}

fn mat3(a: &[[f32; 3]; 3], b: &[[f32; 3]; 3]) -> [[f32; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

impl GraspEvaluator {
    /// Success probabilities of grasps on clouds (no gradient kept).
    pub fn scores(&self, xyz: &Tensor, rotation: &Tensor, translation: &Tensor) -> Result<Vec<f32>> {
        candle_nn::ops::sigmoid(&self.logits(xyz, rotation, translation)?)?.to_vec1()
    }

    /// Gradient ascent of the success probability over each grasp's translation and a
    /// rotation increment applied in the grasp's own frame (R <- R Exp(w), the gradient taken
    /// at w = 0 through R (I + [w]x)). Each step is the gradient scaled by
    /// min(1, max_translation_step / |grad_t|), so no step moves a grasp further than the cap.
    pub fn refine(&self, xyz: &Tensor, grasps: &[([[f32; 3]; 3], [f32; 3])], cfg: &RefineConfig) -> Result<Refined> {
        let dev = xyz.device().clone();
        let b = grasps.len();
        let (mut rot, mut tr): (Vec<[[f32; 3]; 3]>, Vec<[f32; 3]>) = grasps.iter().copied().unzip();
        let (r0, t0) = grasp_tensors(grasps, &dev)?;
        let start = self.scores(xyz, &r0, &t0)?;
        let mut out = Refined { rotation: rot.clone(), translation: tr.clone(), score: start.clone(), start_score: start, largest_step: 0.0 };
        let zeros = Tensor::zeros((b, 3), DType::F32, &dev)?;
        for step in 0..=cfg.steps {
            let (r, t) = grasp_tensors(&rot.iter().copied().zip(tr.iter().copied()).collect::<Vec<_>>(), &dev)?;
            let (tv, wv) = (candle_core::Var::from_tensor(&t)?, candle_core::Var::from_tensor(&zeros)?);
            // R (I + [w]x), [w]x = [[0, -wz, wy], [wz, 0, -wx], [-wy, wx, 0]].
            let w = wv.as_tensor();
            let c = |k: usize| w.narrow(1, k, 1);
            let z1 = Tensor::zeros((b, 1), DType::F32, &dev)?;
            let skew = Tensor::cat(&[&z1, &c(2)?.neg()?, &c(1)?, &c(2)?, &z1, &c(0)?.neg()?, &c(1)?.neg()?, &c(0)?, &z1], 1)?.reshape((b, 3, 3))?;
            let eye = Tensor::eye(3, DType::F32, &dev)?.unsqueeze(0)?.broadcast_as((b, 3, 3))?;
            let rw = r.matmul(&(eye + skew)?)?;
            let p = candle_nn::ops::sigmoid(&self.logits(xyz, &rw, tv.as_tensor())?)?;
            let pv: Vec<f32> = p.to_vec1()?;
            for k in 0..b {
                if pv[k] > out.score[k] {
                    (out.score[k], out.rotation[k], out.translation[k]) = (pv[k], rot[k], tr[k]);
                }
            }
            if step == cfg.steps {
                break;
            }
            let grads = p.sum_all()?.backward()?;
            let gt: Vec<Vec<f32>> = grads.get(tv.as_tensor()).map(|g| g.to_vec2()).transpose()?.unwrap_or_else(|| vec![vec![0.0; 3]; b]);
            let gw: Vec<Vec<f32>> = grads.get(w).map(|g| g.to_vec2()).transpose()?.unwrap_or_else(|| vec![vec![0.0; 3]; b]);
            for k in 0..b {
                let norm = gt[k].iter().map(|x| x * x).sum::<f32>().sqrt();
                let alpha = if norm > 0.0 { (cfg.max_translation_step / norm).min(1.0) } else { 1.0 };
                for a in 0..3 {
                    tr[k][a] += alpha * gt[k][a];
                }
                out.largest_step = out.largest_step.max(alpha * norm);
                rot[k] = mat3(&rot[k], &exp_so3([alpha * gw[k][0], alpha * gw[k][1], alpha * gw[k][2]]));
            }
        }
        Ok(out)
    }
}

/// `[rows, cols]` standard-normal draws from a stream seeded by `seed` (candle's own
/// generator cannot be seeded): the VAE's prior latents and its reparameterisation noise.
pub fn standard_normal(seed: u64, rows: usize, cols: usize) -> Result<Tensor> {
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = geometry::rng::stream(seed);
    let v: Vec<f32> = (0..rows * cols).map(|_| StandardNormal.sample(&mut rng)).collect();
    Tensor::from_vec(v, (rows, cols), &Device::Cpu)
}

/// A grasp as arrays: rotation rows and translation (object frame).
pub type GraspArrays = ([[f32; 3]; 3], [f32; 3]);

/// Grasps on one cloud, `chunk` at a time: one pass over 100 grasps holds activations of
/// ~400 MB each (100 x 4,096 grouped points x 256 channels). No op mixes batch entries, so a
/// chunk's grasps come out as they would in one batch (scores to float round-off).
impl GraspVae {
    /// The encoder's KL to the prior per latent dimension, summed over `grasps` on `cloud`
    /// (centred points), `chunk` grasps at a time.
    pub fn posterior_kl_on_cloud(&self, cloud: &[[f32; 3]], grasps: &[GraspArrays], chunk: usize) -> Result<Vec<f64>> {
        let mut sum = vec![0.0; self.latent];
        for part in grasps.chunks(chunk.max(1)) {
            let (r, t) = grasp_tensors(part, &Device::Cpu)?;
            let (mu, logvar) = self.encode(&cloud_batch(cloud, part.len())?, &r, &t)?;
            for (acc, k) in sum.iter_mut().zip(kl_per_dim(&mu, &logvar)?.to_vec1::<f32>()?) {
                *acc += k as f64 * part.len() as f64;
            }
        }
        Ok(sum)
    }

    /// Grasps decoded from latents `z [K, latent]` on `cloud` (centred points).
    pub fn decode_on_cloud(&self, cloud: &[[f32; 3]], z: &Tensor, chunk: usize) -> Result<Vec<GraspArrays>> {
        let k = z.dim(0)?;
        let xyz = cloud_batch(cloud, k.min(chunk))?;
        let mut out = Vec::with_capacity(k);
        for start in (0..k).step_by(chunk.max(1)) {
            let n = chunk.min(k - start);
            let (r, t) = self.decode(&xyz.narrow(0, 0, n)?, &z.narrow(0, start, n)?)?;
            let (r, t): (Vec<Vec<Vec<f32>>>, Vec<Vec<f32>>) = (r.to_vec3()?, t.to_vec2()?);
            out.extend(r.iter().zip(&t).map(|(r, t)| (std::array::from_fn(|i| [r[i][0], r[i][1], r[i][2]]), [t[0], t[1], t[2]])));
        }
        Ok(out)
    }
}

impl GraspEvaluator {
    /// Success probabilities of `grasps` on `cloud` (centred points).
    pub fn scores_on_cloud(&self, cloud: &[[f32; 3]], grasps: &[GraspArrays], chunk: usize) -> Result<Vec<f32>> {
        let xyz = cloud_batch(cloud, grasps.len().min(chunk))?;
        let mut out = Vec::with_capacity(grasps.len());
        for part in grasps.chunks(chunk.max(1)) {
            let (r, t) = grasp_tensors(part, xyz.device())?;
            out.extend(self.scores(&xyz.narrow(0, 0, part.len())?, &r, &t)?);
        }
        Ok(out)
    }

    /// [`GraspEvaluator::refine`] of `grasps` on `cloud` (centred points); the parts' results
    /// joined in order, the largest step over all of them.
    pub fn refine_on_cloud(&self, cloud: &[[f32; 3]], grasps: &[GraspArrays], cfg: &RefineConfig, chunk: usize) -> Result<Refined> {
        let xyz = cloud_batch(cloud, grasps.len().min(chunk))?;
        let mut out = Refined { rotation: Vec::new(), translation: Vec::new(), score: Vec::new(), start_score: Vec::new(), largest_step: 0.0 };
        for part in grasps.chunks(chunk.max(1)) {
            let r = self.refine(&xyz.narrow(0, 0, part.len())?, part, cfg)?;
            out.rotation.extend(r.rotation);
            out.translation.extend(r.translation);
            out.score.extend(r.score);
            out.start_score.extend(r.start_score);
            out.largest_step = out.largest_step.max(r.largest_step);
        }
        Ok(out)
    }
}

/// `[n, N, 3]`: the cloud repeated `n` times.
fn cloud_batch(cloud: &[[f32; 3]], n: usize) -> Result<Tensor> {
    super::pointnet::points_tensor(&vec![cloud.to_vec(); n], &Device::Cpu)
}

/// `[B, 3, 3]` and `[B, 3]` tensors of grasps given as (rotation rows, translation).
pub fn grasp_tensors(grasps: &[([[f32; 3]; 3], [f32; 3])], dev: &Device) -> Result<(Tensor, Tensor)> {
    let b = grasps.len();
    let r = Tensor::from_iter(grasps.iter().flat_map(|g| g.0.into_iter().flatten()), dev)?.reshape((b, 3, 3))?;
    let t = Tensor::from_iter(grasps.iter().flat_map(|g| g.1), dev)?.reshape((b, 3))?;
    Ok((r, t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pointnet::{points_tensor, SaConfig};

    /// Small backbones, so the tests take seconds.
    fn small() -> GraspNetConfig {
        GraspNetConfig {
            latent: 2,
            backbone: PointNetConfig {
                in_features: 0,
                levels: vec![SaConfig { npoint: Some(16), radius: 0.03, nsample: 16, mlp: vec![32, 64] }, SaConfig { npoint: None, radius: 0.0, nsample: 0, mlp: vec![64, 128] }],
                fc: vec![128],
            },
            length_unit: LENGTH_UNIT,
        }
    }
    use candle_nn::{Optimizer, VarMap};
    use rand::{Rng, SeedableRng};

    #[test]
    fn quaternions_give_rotations() {
        let dev = Device::Cpu;
        let q = Tensor::new(&[[1f32, 0., 0., 0.], [std::f32::consts::FRAC_1_SQRT_2, 0., 0., std::f32::consts::FRAC_1_SQRT_2], [2.0, 0., 0., 0.]], &dev).unwrap();
        let r = quat_to_rotation(&q).unwrap().to_vec3::<f32>().unwrap();
        let close = |a: &[Vec<f32>], b: [[f32; 3]; 3]| a.iter().zip(b).all(|(x, y)| x.iter().zip(y).all(|(u, v)| (u - v).abs() < 1e-5));
        assert!(close(&r[0], [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]));
        assert!(close(&r[1], [[0., -1., 0.], [1., 0., 0.], [0., 0., 1.]]), "90 degrees about z: {:?}", r[1]);
        assert!(close(&r[2], [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]), "normalised first");
    }

    fn cloud(seed: u64) -> Vec<[f32; 3]> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..128).map(|_| [rng.gen_range(-0.03..0.03), rng.gen_range(-0.02..0.02), rng.gen_range(-0.025..0.025)]).collect()
    }

    fn down(t: [f32; 3]) -> ([[f32; 3]; 3], [f32; 3]) {
        // Approach -z (from above), closing along y.
        ([[1., 0., 0.], [0., -1., 0.], [0., 0., -1.]], t)
    }

    #[test]
    fn the_evaluator_overfits_a_tiny_batch() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = GraspEvaluator::new(crate::init::SeededInit::var_builder(&vm, 1, &dev), &small()).unwrap();
        // Good grasps sit on the object, bad ones 8 cm beside it.
        let grasps: Vec<_> = (0..6).map(|i| down([if i % 2 == 0 { 0.0 } else { 0.08 }, 0.0, 0.0])).collect();
        let labels = Tensor::new(&[1f32, 0., 1., 0., 1., 0.], &dev).unwrap();
        let xyz = points_tensor(&(0..6).map(|i| cloud(i as u64)).collect::<Vec<_>>(), &dev).unwrap();
        let (r, t) = grasp_tensors(&grasps, &dev).unwrap();
        let loss = || crate::ops3d::bce_with_logits(&net.logits(&xyz, &r, &t).unwrap(), &labels).unwrap();
        let mut opt = candle_nn::AdamW::new(vm.all_vars(), candle_nn::ParamsAdamW { lr: 3e-3, weight_decay: 0.0, ..Default::default() }).unwrap();
        let first = loss().to_scalar::<f32>().unwrap();
        for _ in 0..150 {
            opt.backward_step(&loss()).unwrap();
        }
        let last = loss().to_scalar::<f32>().unwrap();
        assert!(last < 0.05 && last < first / 5.0, "loss {first} -> {last}");
    }

    #[test]
    fn the_sampler_overfits_a_tiny_batch_and_its_loss_ignores_the_finger_order() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = GraspVae::new(crate::init::SeededInit::var_builder(&vm, 2, &dev), &small()).unwrap();
        let grasps: Vec<_> = (0..4).map(|i| down([0.01 * i as f32, 0.0, 0.02])).collect();
        let xyz = points_tensor(&(0..4).map(|i| cloud(10 + i as u64)).collect::<Vec<_>>(), &dev).unwrap();
        let (r, t) = grasp_tensors(&grasps, &dev).unwrap();
        // The same grasp rolled by 180 degrees about the approach costs nothing.
        let rolled = grasp_tensors(&grasps.iter().map(|g| ([[-1., 0., 0.], [0., 1., 0.], [0., 0., -1.]], g.1)).collect::<Vec<_>>(), &dev).unwrap();
        let zero = net.control_point_loss((&rolled.0, &rolled.1), (&r, &t)).unwrap().to_scalar::<f32>().unwrap();
        assert!(zero < 1e-6, "{zero}");
        let eps = Tensor::zeros((4, 2), DType::F32, &dev).unwrap();
        let mut opt = candle_nn::AdamW::new(vm.all_vars(), candle_nn::ParamsAdamW { lr: 3e-3, weight_decay: 0.0, ..Default::default() }).unwrap();
        let first = net.loss(&xyz, &r, &t, &eps, KL_WEIGHT).unwrap().to_scalar::<f32>().unwrap();
        for _ in 0..150 {
            opt.backward_step(&net.loss(&xyz, &r, &t, &eps, KL_WEIGHT).unwrap()).unwrap();
        }
        let last = net.loss(&xyz, &r, &t, &eps, KL_WEIGHT).unwrap().to_scalar::<f32>().unwrap();
        assert!(last < first / 4.0, "loss {first} -> {last}");
    }

    #[test]
    fn the_untrained_full_size_encoder_tells_grasps_apart() {
        // Eleven ReLU layers without batch norm: with PyTorch's default init the posterior
        // means of these grasps differed by about 2e-5, far below the posterior's initial
        // sigma (0.14), so z was noise and the decoder learnt to ignore it.
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = GraspVae::new(crate::init::SeededInit::var_builder(&vm, 1, &dev), &GraspNetConfig::default()).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let pts: Vec<[f32; 3]> = (0..1024).map(|_| [rng.gen_range(-0.03..0.03), rng.gen_range(-0.02..0.02), rng.gen_range(-0.025..0.025)]).collect();
        let grasps: Vec<_> = (0..8)
            .map(|i| {
                let (c, s) = ((i as f32 * 0.7).cos(), (i as f32 * 0.7).sin());
                ([[c, s, 0.], [s, -c, 0.], [0., 0., -1.]], [0.01 * (i % 3) as f32, -0.01 * (i % 2) as f32, 0.03])
            })
            .collect();
        let (r, t) = grasp_tensors(&grasps, &dev).unwrap();
        let (mu, _) = net.encode(&points_tensor(&vec![pts; 8], &dev).unwrap(), &r, &t).unwrap();
        let spread = mu.var_keepdim(0).unwrap().sqrt().unwrap().max_keepdim(1).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap()[0];
        assert!(spread > 0.05, "posterior means spread {spread} over 8 grasps");
    }

    #[test]
    fn the_kl_weight_rises_through_the_warm_up_then_stays() {
        assert_eq!(kl_weight_at(0, 100), 0.0);
        assert!((kl_weight_at(25, 100) - KL_WEIGHT / 4.0).abs() < 1e-12);
        assert_eq!(kl_weight_at(100, 100), KL_WEIGHT);
        assert_eq!(kl_weight_at(5000, 100), KL_WEIGHT);
        assert_eq!(kl_weight_at(0, 0), KL_WEIGHT, "no warm-up: the full weight from the start");
    }

    #[test]
    fn the_kl_is_free_below_the_free_bits_and_charged_above() {
        let dev = Device::Cpu;
        // Dimension 0: mu = 0.5, sigma = 1 in both rows: KL = 0.125 nats (< FREE_BITS).
        // Dimension 1: mu = 2, sigma = e^-1: KL = 0.5 (4 + e^-2 - 1 + 2) = 2.5677 nats.
        let mu = candle_core::Var::from_tensor(&Tensor::new(&[[0.5f32, 2.0], [0.5, 2.0]], &dev).unwrap()).unwrap();
        let logvar = Tensor::new(&[[0f32, -2.0], [0., -2.0]], &dev).unwrap();
        let per_dim = kl_per_dim(mu.as_tensor(), &logvar).unwrap().to_vec1::<f32>().unwrap();
        let want = 0.5 * (4.0 + (-2f32).exp() - 1.0 + 2.0);
        assert!((per_dim[0] - 0.125).abs() < 1e-6 && (per_dim[1] - want).abs() < 1e-5, "{per_dim:?}");
        let kl = free_bits_kl(mu.as_tensor(), &logvar).unwrap();
        assert!((kl.to_scalar::<f32>().unwrap() - (FREE_BITS as f32 + want)).abs() < 1e-5);
        let g = kl.backward().unwrap().get(&mu).unwrap().to_vec2::<f32>().unwrap();
        // d/dmu of the batch mean: mu / rows; nothing for the dimension under the free bits.
        assert_eq!(g[0][0], 0.0);
        assert!((g[0][1] - 1.0).abs() < 1e-6, "{g:?}");
    }

    #[test]
    fn the_sampler_keeps_two_nearby_grasps_apart() {
        // One cloud, two successful grasps 3 cm apart: a sampler that ignores its latent
        // decodes their midpoint for every z. Without the free bits it does (checked: 0 of 64
        // samples near either grasp), and without the length unit its encoder barely tells
        // the two apart (their posterior means differed by 3e-4).
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = GraspVae::new(crate::init::SeededInit::var_builder(&vm, 3, &dev), &small()).unwrap();
        let pts = cloud(40);
        let modes = [down([-0.015, 0.0, 0.03]), down([0.015, 0.0, 0.03])];
        let grasps: Vec<_> = (0..8).map(|i| modes[i % 2]).collect();
        let xyz = points_tensor(&vec![pts.clone(); 8], &dev).unwrap();
        let (r, t) = grasp_tensors(&grasps, &dev).unwrap();
        let mut opt = candle_nn::AdamW::new(vm.all_vars(), candle_nn::ParamsAdamW { lr: 3e-3, weight_decay: 0.0, ..Default::default() }).unwrap();
        for step in 0..300 {
            let eps = standard_normal(step, 8, 2).unwrap();
            opt.backward_step(&net.loss(&xyz, &r, &t, &eps, KL_WEIGHT).unwrap()).unwrap();
        }
        let samples = net.decode_on_cloud(&pts, &standard_normal(99, 64, 2).unwrap(), 64).unwrap();
        let near = |m: usize| samples.iter().filter(|s| (s.1[0] - modes[m].1[0]).abs() < 0.006).count();
        assert!(near(0) >= 8 && near(1) >= 8, "prior samples near -1.5 cm: {}, near +1.5 cm: {} of 64", near(0), near(1));
    }

    #[test]
    fn refinement_keeps_the_best_of_each_trajectory_and_caps_the_steps() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = GraspEvaluator::new(crate::init::SeededInit::var_builder(&vm, 5, &dev), &small()).unwrap();
        let xyz = points_tensor(&(0..3).map(|i| cloud(20 + i as u64)).collect::<Vec<_>>(), &dev).unwrap();
        let grasps: Vec<_> = (0..3).map(|i| down([0.02 * i as f32, -0.01, 0.01])).collect();
        let cfg = RefineConfig { steps: 5, max_translation_step: 0.01 };
        let r = net.refine(&xyz, &grasps, &cfg).unwrap();
        assert!(r.largest_step <= 0.01 + 1e-6, "a step of {} m", r.largest_step);
        for k in 0..3 {
            assert!(r.score[k] >= r.start_score[k], "grasp {k}: {} < {}", r.score[k], r.start_score[k]);
            // The kept grasp scores what refinement says it scores.
            let (rt, tt) = grasp_tensors(&[(r.rotation[k], r.translation[k])], &dev).unwrap();
            let again = net.scores(&xyz.narrow(0, k, 1).unwrap(), &rt, &tt).unwrap()[0];
            assert!((again - r.score[k]).abs() < 1e-5);
            // Kept rotations stay rotations.
            let m = r.rotation[k];
            let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            assert!((det - 1.0).abs() < 1e-4);
        }
    }

    /// Refinement with loaded weights (plain tensors, as the planner has them: no weight
    /// gradient is computed) gives the trained variables' refinement to the bit.
    #[test]
    fn refinement_with_loaded_weights_equals_refinement_with_variables() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let trained = GraspEvaluator::new(crate::init::SeededInit::var_builder(&vm, 8, &dev), &small()).unwrap();
        let loaded = GraspEvaluator::new(crate::checkpoint::frozen(&vm, &dev), &small()).unwrap();
        let xyz = points_tensor(&(0..3).map(|i| cloud(40 + i as u64)).collect::<Vec<_>>(), &dev).unwrap();
        let grasps: Vec<_> = (0..3).map(|i| down([0.01 * i as f32, 0.005, 0.015])).collect();
        let cfg = RefineConfig { steps: 4, max_translation_step: 0.01 };
        let (a, b) = (trained.refine(&xyz, &grasps, &cfg).unwrap(), loaded.refine(&xyz, &grasps, &cfg).unwrap());
        let bits = |r: &Refined| {
            let mut v: Vec<u32> = r.score.iter().chain(&r.start_score).map(|x| x.to_bits()).collect();
            v.extend(r.translation.iter().flatten().map(|x| x.to_bits()));
            v.extend(r.rotation.iter().flatten().flatten().map(|x| x.to_bits()));
            v
        };
        assert_eq!(bits(&a), bits(&b));
        assert!(a.score.iter().zip(&a.start_score).any(|(s, s0)| s > s0), "refinement moved no grasp: nothing compared");
    }

    #[test]
    fn one_cloud_in_chunks_gives_what_one_batch_gives() {
        let dev = Device::Cpu;
        let (vm1, vm2) = (VarMap::new(), VarMap::new());
        let vae = GraspVae::new(crate::init::SeededInit::var_builder(&vm1, 6, &dev), &small()).unwrap();
        let ev = GraspEvaluator::new(crate::init::SeededInit::var_builder(&vm2, 7, &dev), &small()).unwrap();
        let pts = cloud(30);
        let z = standard_normal(3, 7, 2).unwrap();
        let xyz = points_tensor(&vec![pts.clone(); 7], &dev).unwrap();
        let grasps = vae.decode_on_cloud(&pts, &z, 3).unwrap();
        let (r, t) = vae.decode(&xyz, &z).unwrap();
        let (r, t): (Vec<Vec<Vec<f32>>>, Vec<Vec<f32>>) = (r.to_vec3().unwrap(), t.to_vec2().unwrap());
        assert_eq!(grasps.len(), 7);
        for (g, (r, t)) in grasps.iter().zip(r.iter().zip(&t)) {
            assert!((0..3).all(|i| (g.1[i] - t[i]).abs() < 1e-5 && (0..3).all(|j| (g.0[i][j] - r[i][j]).abs() < 1e-5)));
        }
        let (rt, tt) = grasp_tensors(&grasps, &dev).unwrap();
        let (mu, logvar) = vae.encode(&xyz, &rt, &tt).unwrap();
        let kl_whole: Vec<f32> = kl_per_dim(&mu, &logvar).unwrap().to_vec1().unwrap();
        let kl_parts = vae.posterior_kl_on_cloud(&pts, &grasps, 3).unwrap();
        assert!(kl_whole.iter().zip(&kl_parts).all(|(w, p)| (*w as f64 * 7.0 - p).abs() < 1e-4), "{kl_whole:?} x 7 vs {kl_parts:?}");
        let whole = ev.scores(&xyz, &rt, &tt).unwrap();
        let chunked = ev.scores_on_cloud(&pts, &grasps, 3).unwrap();
        assert!(whole.iter().zip(&chunked).all(|(a, b)| (a - b).abs() < 1e-5), "{whole:?} vs {chunked:?}");
        let cfg = RefineConfig { steps: 2, max_translation_step: 0.01 };
        let one = ev.refine(&xyz, &grasps, &cfg).unwrap();
        let parts = ev.refine_on_cloud(&pts, &grasps, &cfg, 3).unwrap();
        assert_eq!(parts.score.len(), 7);
        assert!(one.score.iter().zip(&parts.score).all(|(a, b)| (a - b).abs() < 1e-4));
        assert!((one.largest_step - parts.largest_step).abs() < 1e-5);
    }
}
