//! PointNet++ (Qi et al. 2017) as the 6-DoF GraspNet baseline uses it: three set-abstraction
//! levels and two fully connected layers giving one 1024-vector per point set.
//!
//! A set-abstraction level picks `npoint` centres by farthest point sampling, groups the
//! `nsample` first points within `radius` of each (ball query), runs a shared MLP on each
//! grouped point's position relative to its centre concatenated with its features, and keeps
//! the channel-wise maximum per centre. The last level groups every point (positions
//! absolute). Sampling and grouping choose indices from the values (no gradient, as in
//! PointNet++); positions and features are gathered with differentiable ops, so the
//! evaluator's gradient reaches the input positions (refinement moves gripper points).
//! The MLP runs on each group's distinct members only: the ball query pads a group to
//! `nsample` with copies of its first member, which change no maximum, and on a one-view
//! cloud most of a level-2 group is padding (about three quarters on a 5 x 7 x 10 cm box).
//!
//! Sizes are the public 6-DoF GraspNet defaults (`SA(128, 0.02, 64, [64, 64, 128])`,
//! `SA(32, 0.04, 128, [128, 128, 256])`, `SA(all, [256, 256, 512])`, FC 512-1024-1024).
//! One deviation: no batch normalisation (as for our other networks: a score must not depend
//! on the rest of the batch); ReLU after every layer. In its place the layers start from He
//! initialisation ([`super::layers::linear_he`]), which keeps the signal's scale through the
//! depth as batch norm would.
use super::layers::linear_he;
use super::point_ops::{ball_query_distinct, farthest_point_sample};
use candle_core::{DType, Device, Result, Tensor};
use candle_nn::{Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// One set-abstraction level.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SaConfig {
    /// Centres (None: one group of every point).
    pub npoint: Option<usize>,
    /// Ball radius, metres.
    pub radius: f32,
    /// Points per group.
    pub nsample: usize,
    /// Output widths of the shared MLP's layers.
    pub mlp: Vec<usize>,
}

/// The backbone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointNetConfig {
    /// Per-point input features (beside the position, which every level adds itself).
    pub in_features: usize,
    /// The levels.
    pub levels: Vec<SaConfig>,
    /// Widths of the fully connected layers after the last level.
    pub fc: Vec<usize>,
}

impl PointNetConfig {
    /// The public 6-DoF GraspNet backbone for `in_features` per-point features.
    pub fn graspnet(in_features: usize) -> PointNetConfig {
        PointNetConfig {
            in_features,
            levels: vec![
                SaConfig { npoint: Some(128), radius: 0.02, nsample: 64, mlp: vec![64, 64, 128] },
                SaConfig { npoint: Some(32), radius: 0.04, nsample: 128, mlp: vec![128, 128, 256] },
                SaConfig { npoint: None, radius: 0.0, nsample: 0, mlp: vec![256, 256, 512] },
            ],
            fc: vec![1024, 1024],
        }
    }

    /// Multiply-adds of one forward pass on `n` points counting every group full, the
    /// nominal PointNet++ cost (the shared MLPs and the FC layers; gathers and max pooling
    /// are not counted; the network itself skips the padding, see the module's note).
    pub fn macs(&self, n: usize) -> u64 {
        let (mut total, mut points, mut c) = (0u64, n, self.in_features);
        for l in &self.levels {
            // A level's MLP runs on every grouped point; the group-all level groups them all.
            let rows = l.npoint.map(|m| m * l.nsample).unwrap_or(points) as u64;
            let mut i = 3 + c;
            for &o in &l.mlp {
                total += rows * (i * o) as u64;
                i = o;
            }
            (points, c) = (l.npoint.unwrap_or(1), i);
        }
        for &o in &self.fc {
            total += (c * o) as u64;
            c = o;
        }
        total
    }

    /// Width of the output vector.
    pub fn out_width(&self) -> usize {
        self.fc.last().copied().or_else(|| self.levels.last().and_then(|l| l.mlp.last().copied())).unwrap_or(self.in_features)
    }
}

/// Linear layers, each followed by ReLU (He-initialised: no batch norm here).
#[derive(Debug, Clone)]
struct SharedMlp {
    lins: Vec<Linear>,
    /// Each layer as the chain kernel reads it, where its weights are loaded (not trained).
    frozen: Vec<Option<super::fused::FrozenLinear>>,
}

impl SharedMlp {
    fn new(vb: VarBuilder, input: usize, widths: &[usize]) -> Result<Self> {
        let mut lins = Vec::new();
        let mut i = input;
        for (k, &o) in widths.iter().enumerate() {
            lins.push(linear_he(vb.pp(format!("{k}")), i, o)?);
            i = o;
        }
        let frozen = lins.iter().map(super::fused::FrozenLinear::of).collect::<Result<Vec<_>>>()?;
        Ok(Self { lins, frozen })
    }

    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let mut h = x.clone();
        for (l, f) in self.lins.iter().zip(&self.frozen) {
            h = match f {
                Some(f) => super::fused::frozen_linear_relu(&h, f, l)?,
                None => super::fused::linear_relu(&h, l)?,
            };
        }
        Ok(h)
    }
}

/// One level's weights.
#[derive(Debug, Clone)]
struct SetAbstraction {
    cfg: SaConfig,
    mlp: SharedMlp,
}

/// The gather indices of one level for a batch, into the flattened `[B*N]` rows: the centres
/// `[B*M]`; each group's distinct members one after another (the ball query without its
/// padding, which repeats the first member and so changes no maximum: on a one-view cloud
/// three quarters of a level-2 group is padding); for each member row, its group (`0..B*M`);
/// and the `B*M + 1` offsets where each group's rows start.
struct Groups {
    centres: Vec<u32>,
    members: Vec<u32>,
    member_groups: Vec<u32>,
    offsets: Vec<usize>,
}

/// The [`Groups`] of one level for clouds `xyz` of `n` points each.
fn group_indices(xyz: &[Vec<[f32; 3]>], cfg: &SaConfig, n: usize) -> Groups {
    let mut out = Groups { centres: Vec::new(), members: Vec::new(), member_groups: Vec::new(), offsets: vec![0] };
    let m = cfg.npoint.unwrap_or(1);
    // One cloud's centres and groups, as indices into it.
    let (mut c, mut groups) = (Vec::new(), Vec::new());
    for (b, pts) in xyz.iter().enumerate() {
        // The sampler decodes many latents on one cloud: the same points give the same
        // centres and groups (they depend on the positions alone), so they are found once.
        if b == 0 || pts != &xyz[b - 1] {
            c = farthest_point_sample(pts, m, 0);
            let cxyz: Vec<[f32; 3]> = c.iter().map(|&i| pts[i]).collect();
            groups = ball_query_distinct(pts, &cxyz, cfg.radius, cfg.nsample);
        }
        let base = (b * n) as u32;
        for (g, &centre) in groups.iter().zip(&c) {
            out.member_groups.extend(std::iter::repeat_n(out.centres.len() as u32, g.len()));
            out.centres.push(base + centre as u32);
            out.members.extend(g.iter().map(|&i| base + i as u32));
            out.offsets.push(out.members.len());
        }
    }
    out
}

impl SetAbstraction {
    /// `xyz [B, N, 3]`, `feats [B, N, C]` -> `(xyz [B, M, 3], feats [B, M, C'])`; the
    /// group-all level gives `M = 1` and centre 0.
    fn forward(&self, xyz: &Tensor, feats: &Tensor) -> Result<(Tensor, Tensor)> {
        let (b, n, _) = xyz.dims3()?;
        let c = feats.dim(2)?;
        let dev = xyz.device();
        if self.cfg.npoint.is_none() {
            let h = self.mlp.forward(&Tensor::cat(&[xyz, feats], 2)?.reshape((b * n, 3 + c))?)?;
            let w = h.dim(1)?;
            return Ok((Tensor::zeros((b, 1, 3), DType::F32, dev)?, super::fused::group_max(&h.reshape((b, n, w))?)?.unsqueeze(1)?));
        }
        let pts: Vec<Vec<[f32; 3]>> = xyz.to_vec3::<f32>()?.into_iter().map(|p| p.into_iter().map(|v| [v[0], v[1], v[2]]).collect()).collect();
        let g = group_indices(&pts, &self.cfg, n);
        let m = self.cfg.npoint.unwrap_or(1);
        let flat_xyz = xyz.reshape((b * n, 3))?;
        let flat_feats = feats.reshape((b * n, c))?;
        let centre_xyz = flat_xyz.index_select(&Tensor::new(g.centres.as_slice(), dev)?, 0)?;
        let members = Tensor::new(g.members.as_slice(), dev)?;
        // Each row's centre gathered from the centres (not from the points): a centre's
        // gradient is then summed over its group first, in row order, as the padded layout's
        // broadcast did, so refinement's gradients keep their bits.
        let rel = (flat_xyz.index_select(&members, 0)? - centre_xyz.index_select(&Tensor::new(g.member_groups.as_slice(), dev)?, 0)?)?;
        let grouped = Tensor::cat(&[rel, flat_feats.index_select(&members, 0)?], 1)?;
        let h = self.mlp.forward(&grouped)?;
        let w = h.dim(1)?;
        Ok((centre_xyz.reshape((b, m, 3))?, super::fused::segment_max(&h, &g.offsets)?.reshape((b, m, w))?))
    }
}

/// PointNet++: levels, then the fully connected layers. Weights `sa.{l}.{k}`, `fc.{k}`.
#[derive(Debug, Clone)]
pub struct PointNet {
    levels: Vec<SetAbstraction>,
    fc: SharedMlp,
    cfg: PointNetConfig,
}

impl PointNet {
    /// Builds (or loads, depending on `vb`) the weights.
    pub fn new(vb: VarBuilder, cfg: &PointNetConfig) -> Result<Self> {
        let mut levels = Vec::new();
        let mut c = cfg.in_features;
        for (l, s) in cfg.levels.iter().enumerate() {
            levels.push(SetAbstraction { cfg: s.clone(), mlp: SharedMlp::new(vb.pp(format!("sa.{l}")), 3 + c, &s.mlp)? });
            c = s.mlp.last().copied().unwrap_or(c);
        }
        Ok(Self { levels, fc: SharedMlp::new(vb.pp("fc"), c, &cfg.fc)?, cfg: cfg.clone() })
    }

    /// `xyz [B, N, 3]` (metres, object-centred) and per-point features `[B, N, in_features]`
    /// -> `[B, out_width]`.
    pub fn forward(&self, xyz: &Tensor, feats: &Tensor) -> Result<Tensor> {
        if feats.dim(2)? != self.cfg.in_features {
            candle_core::bail!("PointNet: {} features per point, expected {}", feats.dim(2)?, self.cfg.in_features);
        }
        let (mut x, mut f) = (xyz.clone(), feats.clone());
        for l in &self.levels {
            (x, f) = l.forward(&x, &f)?;
        }
        let b = f.dim(0)?;
        let w = f.dim(2)?;
        self.fc.forward(&f.reshape((b, w))?)
    }

    /// The configuration.
    pub fn config(&self) -> &PointNetConfig {
        &self.cfg
    }
}

/// `[B, N, 3]` positions as a tensor.
pub fn points_tensor(clouds: &[Vec<[f32; 3]>], dev: &Device) -> Result<Tensor> {
    let n = clouds.first().map(Vec::len).unwrap_or(0);
    if clouds.iter().any(|c| c.len() != n) {
        candle_core::bail!("points_tensor: every cloud needs the same number of points");
    }
    let flat: Vec<f32> = clouds.iter().flat_map(|c| c.iter().flat_map(|p| p.iter().copied())).collect();
    Tensor::from_vec(flat, (clouds.len(), n, 3), dev)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::Module;
    use candle_nn::{Optimizer, VarMap};
    use rand::{Rng, SeedableRng};

    fn small() -> PointNetConfig {
        PointNetConfig {
            in_features: 1,
            levels: vec![SaConfig { npoint: Some(16), radius: 0.03, nsample: 8, mlp: vec![16, 32] }, SaConfig { npoint: None, radius: 0.0, nsample: 0, mlp: vec![32, 64] }],
            fc: vec![32],
        }
    }

    /// A box or a rod of 64 points: the two shapes the tiny classifier must tell apart.
    fn shape(kind: usize, seed: u64) -> Vec<[f32; 3]> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let h: [f32; 3] = if kind == 0 { [0.03, 0.03, 0.03] } else { [0.06, 0.008, 0.008] };
        (0..64).map(|_| [rng.gen_range(-h[0]..h[0]), rng.gen_range(-h[1]..h[1]), rng.gen_range(-h[2]..h[2])]).collect()
    }

    #[test]
    fn one_level_equals_a_naive_loop() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = PointNet::new(crate::init::SeededInit::var_builder(&vm, 2, &dev), &small()).unwrap();
        let clouds = vec![shape(0, 1), shape(1, 2)];
        let xyz = points_tensor(&clouds, &dev).unwrap();
        let feats = Tensor::ones((2, 64, 1), DType::F32, &dev).unwrap();
        let (cx, f) = net.levels[0].forward(&xyz, &feats).unwrap();
        assert_eq!(f.dims(), &[2, 16, 32]);
        let (cx, f) = (cx.to_vec3::<f32>().unwrap(), f.to_vec3::<f32>().unwrap());
        for (b, pts) in clouds.iter().enumerate() {
            let c = farthest_point_sample(pts, 16, 0);
            let groups = crate::point_ops::ball_query(pts, &c.iter().map(|&i| pts[i]).collect::<Vec<_>>(), 0.03, 8);
            for (m, (ci, g)) in c.iter().zip(&groups).enumerate() {
                assert_eq!(cx[b][m], pts[*ci].to_vec());
                // The shared MLP on every member, then the channel-wise max.
                let rows: Vec<f32> = g.iter().flat_map(|&i| [pts[i][0] - pts[*ci][0], pts[i][1] - pts[*ci][1], pts[i][2] - pts[*ci][2], 1.0]).collect();
                let h = net.levels[0].mlp.forward(&Tensor::from_vec(rows, (g.len(), 4), &dev).unwrap()).unwrap().max(0).unwrap().to_vec1::<f32>().unwrap();
                for (a, e) in f[b][m].iter().zip(&h) {
                    assert!((a - e).abs() < 1e-6);
                }
            }
        }
    }

    /// The padded layout PointNet++ defines: every group `nsample` rows (the ball query's
    /// padding repeats its first member), the MLP on all of them, the maximum over each.
    fn padded_level(l: &SetAbstraction, xyz: &Tensor, feats: &Tensor) -> Tensor {
        let (b, n, _) = xyz.dims3().unwrap();
        let c = feats.dim(2).unwrap();
        let (m, k) = (l.cfg.npoint.unwrap(), l.cfg.nsample);
        let pts: Vec<Vec<[f32; 3]>> = xyz.to_vec3::<f32>().unwrap().into_iter().map(|p| p.into_iter().map(|v| [v[0], v[1], v[2]]).collect()).collect();
        let (mut centres, mut members) = (Vec::new(), Vec::new());
        for (bi, p) in pts.iter().enumerate() {
            let cs = farthest_point_sample(p, m, 0);
            centres.extend(cs.iter().map(|&i| (bi * n + i) as u32));
            for g in crate::point_ops::ball_query(p, &cs.iter().map(|&i| p[i]).collect::<Vec<_>>(), l.cfg.radius, k) {
                members.extend(g.into_iter().map(|i| (bi * n + i) as u32));
            }
        }
        let dev = xyz.device();
        let fx = xyz.reshape((b * n, 3)).unwrap();
        let cx = fx.index_select(&Tensor::new(centres.as_slice(), dev).unwrap(), 0).unwrap();
        let mi = Tensor::new(members.as_slice(), dev).unwrap();
        let rel = (fx.index_select(&mi, 0).unwrap().reshape((b * m, k, 3)).unwrap() - cx.reshape((b * m, 1, 3)).unwrap().broadcast_as((b * m, k, 3)).unwrap()).unwrap();
        let grouped = Tensor::cat(&[rel.reshape((b * m * k, 3)).unwrap(), feats.reshape((b * n, c)).unwrap().index_select(&mi, 0).unwrap()], 1).unwrap();
        let h = l.mlp.forward(&grouped).unwrap();
        let w = h.dim(1).unwrap();
        crate::fused::group_max(&h.reshape((b * m, k, w)).unwrap()).unwrap().reshape((b, m, w)).unwrap()
    }

    #[test]
    fn skipping_the_padding_keeps_values_and_gradients() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let net = PointNet::new(crate::init::SeededInit::var_builder(&vm, 3, &dev), &small()).unwrap();
        // Sparse clouds, so most groups are short of nsample and padded.
        let clouds: Vec<Vec<[f32; 3]>> = (0..3).map(|i| shape(i % 2, 20 + i as u64).into_iter().map(|p| [p[0] * 2.0, p[1] * 2.0, p[2] * 2.0]).collect()).collect();
        let xyz = candle_core::Var::from_tensor(&points_tensor(&clouds, &dev).unwrap()).unwrap();
        let feats = Tensor::ones((3, 64, 1), DType::F32, &dev).unwrap();
        let up = Tensor::randn(0f32, 1.0, (3, 16, 32), &dev).unwrap();
        let rows = group_indices(&clouds, &net.levels[0].cfg, 64).members.len();
        assert!(rows < 3 * 16 * 8 * 3 / 4, "{rows} distinct rows: the clouds must leave groups padded");
        let (_, ours) = net.levels[0].forward(xyz.as_tensor(), &feats).unwrap();
        let theirs = padded_level(&net.levels[0], xyz.as_tensor(), &feats);
        assert_eq!(ours.flatten_all().unwrap().to_vec1::<f32>().unwrap(), theirs.flatten_all().unwrap().to_vec1::<f32>().unwrap(), "values to the bit");
        let g1 = (&ours * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let g2 = (&theirs * &up).unwrap().sum_all().unwrap().backward().unwrap();
        // The points' gradient keeps its bits (refinement's path); the weights' gradients
        // are the same sums in another order.
        assert_eq!(g1.get(xyz.as_tensor()).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap(), g2.get(xyz.as_tensor()).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap());
        let mut compared = 0;
        for v in vm.all_vars() {
            let (Some(a), Some(b)) = (g1.get(v.as_tensor()), g2.get(v.as_tensor())) else {
                assert!(g1.get(v.as_tensor()).is_none() && g2.get(v.as_tensor()).is_none(), "a gradient in one layout only");
                continue;
            };
            let scale = b.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap().max(1e-6);
            let diff = (a - b).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
            assert!(diff <= 1e-5 * scale, "a weight's gradient differs by {diff} (scale {scale})");
            compared += 1;
        }
        assert!(compared >= 4, "level 0's weights and biases had gradients");
    }

    #[test]
    fn overfits_a_tiny_batch_and_passes_gradients_to_the_points() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let vb = crate::init::SeededInit::var_builder(&vm, 4, &dev);
        let net = PointNet::new(vb.pp("pn"), &small()).unwrap();
        let head = crate::layers::linear(vb.pp("head"), 32, 1).unwrap();
        let clouds: Vec<Vec<[f32; 3]>> = (0..8).map(|i| shape(i % 2, 10 + i as u64)).collect();
        let labels = Tensor::new(&[0f32, 1., 0., 1., 0., 1., 0., 1.], &dev).unwrap();
        let xyz = points_tensor(&clouds, &dev).unwrap();
        let feats = Tensor::ones((8, 64, 1), DType::F32, &dev).unwrap();
        let loss = |x: &Tensor| crate::ops3d::bce_with_logits(&head.forward(&net.forward(x, &feats).unwrap()).unwrap().squeeze(1).unwrap(), &labels).unwrap();
        let mut opt = candle_nn::AdamW::new(vm.all_vars(), candle_nn::ParamsAdamW { lr: 3e-3, weight_decay: 0.0, ..Default::default() }).unwrap();
        let first = loss(&xyz).to_scalar::<f32>().unwrap();
        for _ in 0..150 {
            opt.backward_step(&loss(&xyz)).unwrap();
        }
        let last = loss(&xyz).to_scalar::<f32>().unwrap();
        assert!(last < 0.05 && last < first / 10.0, "loss {first} -> {last}");
        // The loss depends on the positions through the gathers: a gradient reaches them.
        let var = candle_core::Var::from_tensor(&xyz).unwrap();
        let g = loss(var.as_tensor()).backward().unwrap();
        let gx = g.get(var.as_tensor()).expect("a gradient for the points").abs().unwrap().sum_all().unwrap().to_scalar::<f32>().unwrap();
        assert!(gx > 0.0);
    }
}
