//! Layers shared by the networks: 3D (transposed) convolutions with weights, the paper's
//! convolutional trunk, and a plain MLP. Weight names follow PyTorch (`weight`, `bias`).
use super::ops3d::{self, Pooled};
use candle_core::{Module, Result, Tensor};
use candle_nn::{Init, Linear, VarBuilder};

/// Side of the node occupancy grids (voxels).
pub const GRID: usize = 32;

/// PyTorch's default initialisation bound, `1/sqrt(fan_in)`, for weights and biases alike.
fn uniform(fan_in: usize) -> Init {
    let b = 1.0 / (fan_in as f64).sqrt();
    Init::Uniform { lo: -b, up: b }
}

/// `Conv3d(ci, co, k)` with bias, stride 1.
#[derive(Debug, Clone)]
pub struct Conv3d {
    weight: Tensor,
    bias: Tensor,
    padding: usize,
}

impl Conv3d {
    /// Weights `[co, ci, k, k, k]` and `bias` `[co]` under `vb`.
    pub fn new(vb: VarBuilder, ci: usize, co: usize, k: usize, padding: usize) -> Result<Self> {
        let fan_in = ci * k * k * k;
        let weight = vb.get_with_hints((co, ci, k, k, k), "weight", uniform(fan_in))?;
        let bias = vb.get_with_hints(co, "bias", uniform(fan_in))?;
        Ok(Self { weight, bias, padding })
    }

    /// The kernel `[co, ci, k, k, k]`.
    pub fn weight(&self) -> &Tensor {
        &self.weight
    }

    /// The bias `[co]`.
    pub fn bias(&self) -> &Tensor {
        &self.bias
    }
}

impl Module for Conv3d {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        ops3d::conv3d(x, &self.weight, Some(&self.bias), self.padding)
    }
}

/// `ConvTranspose3d(ci, co, k)` with bias, stride 1, no padding.
#[derive(Debug, Clone)]
pub struct ConvTranspose3d {
    weight: Tensor,
    bias: Tensor,
}

impl ConvTranspose3d {
    /// Weights `[ci, co, k, k, k]` (PyTorch's layout) and `bias` `[co]` under `vb`.
    pub fn new(vb: VarBuilder, ci: usize, co: usize, k: usize) -> Result<Self> {
        let fan_in = co * k * k * k;
        let weight = vb.get_with_hints((ci, co, k, k, k), "weight", uniform(fan_in))?;
        let bias = vb.get_with_hints(co, "bias", uniform(fan_in))?;
        Ok(Self { weight, bias })
    }

    /// `forward(upsample3d_2(x))`, computed on the coarse grid (odd kernels).
    pub fn forward_upsampled(&self, x: &Tensor) -> Result<Tensor> {
        ops3d::upsample_conv_transpose3d(x, &self.weight, Some(&self.bias))
    }

    /// The kernel `[ci, co, k, k, k]`.
    pub fn weight(&self) -> &Tensor {
        &self.weight
    }

    /// The bias `[co]`.
    pub fn bias(&self) -> &Tensor {
        &self.bias
    }
}

impl Module for ConvTranspose3d {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        ops3d::conv_transpose3d(x, &self.weight, Some(&self.bias), 0)
    }
}

/// A linear layer with PyTorch's initialisation.
pub fn linear(vb: VarBuilder, i: usize, o: usize) -> Result<Linear> {
    linear_with_bias(vb, i, o, uniform(i))
}

/// A linear layer with PyTorch's weight initialisation and the bias initialised by `bias`.
pub fn linear_with_bias(vb: VarBuilder, i: usize, o: usize, bias: Init) -> Result<Linear> {
    let w = vb.get_with_hints((o, i), "weight", uniform(i))?;
    let b = vb.get_with_hints(o, "bias", bias)?;
    Ok(Linear::new(w, Some(b)))
}

/// A linear layer that a ReLU follows, in a deep stack without normalisation: He (Kaiming)
/// normal weights, standard deviation `sqrt(2 / fan_in)`, and zero bias, so each layer keeps
/// the scale of its input. PyTorch's default (uniform `1/sqrt(fan_in)` weights and biases)
/// shrinks the signal about 2.4x a layer and lets the biases take over: through PointNet++'s
/// eleven layers the 6gn encoder's output moved 2e-5 between grasps at initialisation (He:
/// 0.5), so its sampler never learnt to use its latent.
pub fn linear_he(vb: VarBuilder, i: usize, o: usize) -> Result<Linear> {
    let w = vb.get_with_hints((o, i), "weight", Init::Randn { mean: 0.0, stdev: (2.0 / i as f64).sqrt() })?;
    let b = vb.get_with_hints(o, "bias", Init::Const(0.0))?;
    Ok(Linear::new(w, Some(b)))
}

/// Linear layers with ReLU between them (none after the last), weights `lins.{k}`.
#[derive(Debug, Clone)]
pub struct Mlp {
    lins: Vec<Linear>,
}

impl Mlp {
    /// `widths = [in, hidden.., out]`.
    pub fn new(vb: VarBuilder, widths: &[usize]) -> Result<Self> {
        let lins = widths.windows(2).enumerate().map(|(k, w)| linear(vb.pp(format!("lins.{k}")), w[0], w[1])).collect::<Result<_>>()?;
        Ok(Self { lins })
    }
}

impl Module for Mlp {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let mut h = x.clone();
        for (k, l) in self.lins.iter().enumerate() {
            if k > 0 {
                h = h.relu()?;
            }
            h = l.forward(&h)?;
        }
        Ok(h)
    }
}

/// The paper's 3D convolutional trunk on a `[B, 1, 32, 32, 32]` occupancy grid:
/// Conv3D(1,32,5) - ELU - MaxPool(2) - Conv3D(32,32,3) - ELU - MaxPool(2) - FC(6912, 128).
/// Shared by the autoencoder's encoder, the shape-completion network and GSP.
#[derive(Debug, Clone)]
pub struct ConvTrunk {
    /// Conv3D(1, 32, 5).
    pub conv1: Conv3d,
    /// Conv3D(32, 32, 3).
    pub conv2: Conv3d,
    /// FC(32 * 6^3, 128).
    pub fc: Linear,
}

/// What the decoder of the shape-completion network needs from the trunk.
#[derive(Debug, Clone)]
pub struct TrunkOutput {
    /// `[B, 128]`, the FC output (no activation).
    pub features: Tensor,
    /// Pooling after conv1 (28^3 -> 14^3).
    pub pool1: Pooled,
    /// Pooling after conv2 (12^3 -> 6^3).
    pub pool2: Pooled,
}

/// Channels of both convolutions.
pub const TRUNK_CHANNELS: usize = 32;
/// Flattened size after the second pooling: 32 * 6^3.
pub const TRUNK_FLAT: usize = TRUNK_CHANNELS * 6 * 6 * 6;
/// Feature width D.
pub const FEATURES: usize = 128;

impl ConvTrunk {
    /// Weights `conv1`, `conv2`, `fc` under `vb`.
    pub fn new(vb: VarBuilder) -> Result<Self> {
        Ok(Self {
            conv1: Conv3d::new(vb.pp("conv1"), 1, TRUNK_CHANNELS, 5, 0)?,
            conv2: Conv3d::new(vb.pp("conv2"), TRUNK_CHANNELS, TRUNK_CHANNELS, 3, 0)?,
            fc: linear(vb.pp("fc"), TRUNK_FLAT, FEATURES)?,
        })
    }

    /// Dense forward pass with the pooling indices kept.
    pub fn forward_full(&self, grids: &Tensor) -> Result<TrunkOutput> {
        let b = grids.dim(0)?;
        let h = self.conv1.forward(grids)?.elu(1.0)?;
        let pool1 = ops3d::max_pool3d_2(&h)?;
        let h = self.conv2.forward(&pool1.values)?.elu(1.0)?;
        let pool2 = ops3d::max_pool3d_2(&h)?;
        let features = self.fc.forward(&pool2.values.reshape((b, TRUNK_FLAT))?)?;
        Ok(TrunkOutput { features, pool1, pool2 })
    }
}

impl Module for ConvTrunk {
    /// `[B, 1, 32, 32, 32]` -> `[B, 128]`.
    fn forward(&self, grids: &Tensor) -> Result<Tensor> {
        Ok(self.forward_full(grids)?.features)
    }
}
