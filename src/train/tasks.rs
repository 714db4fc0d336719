//! What each network trains on, and how a batch becomes a loss:
//! - autoencoder: grasp-frame node grids of the candidates' graphs (the encoder's input when
//!   it is G2N2's phi_v), reconstructed voxel by voxel;
//! - shape completion: an object's partial grid (from the observation) against its complete
//!   grid (the mesh at its true pose), both object-centred;
//! - GSP: the target's grasp-frame grid (node 0 of the grasp graph) -> success logit;
//! - G2N2 and its ablations: the grasp graph with node features precomputed by the frozen
//!   encoder (the paper's method) -> success logit.
use super::examples::{GraphExample, ObjectExample};
use super::fit::{EvalOut, Objective, Task};
use crate::nn::{GraphBatch, GraphScorer, Gsp, ShapeCompletion, SparseEncoder, SparseGrid, VoxelAutoencoder};
use candle_core::{DType, Device, Result, Tensor};

/// Class-weighted mean BCE of `logits` `[B]` against `labels`.
pub fn weighted_bce(logits: &Tensor, labels: &[u8], (w_pos, w_neg): (f64, f64)) -> Result<Tensor> {
    let dev = logits.device();
    let y = Tensor::from_vec(labels.iter().map(|&l| l as f32).collect::<Vec<_>>(), labels.len(), dev)?;
    let w = Tensor::from_vec(labels.iter().map(|&l| if l == 1 { w_pos as f32 } else { w_neg as f32 }).collect::<Vec<_>>(), labels.len(), dev)?;
    let per = ((logits.relu()? - (logits * &y)?)? + (logits.abs()?.neg()?.exp()? + 1.0)?.log()?)?;
    (per * w)?.mean_all()
}

/// An example a classifier learns from: its split unit and its label.
pub trait Labelled {
    /// Arrangement (the split unit).
    fn arrangement(&self) -> usize;
    /// 1 = success.
    fn label(&self) -> u8;
}

impl Labelled for GraphExample {
    fn arrangement(&self) -> usize {
        self.arrangement
    }
    fn label(&self) -> u8 {
        self.label
    }
}

/// A scorer of labelled examples: everything a classifier task needs but its logits.
pub trait Classifier {
    /// The example type.
    type Example: Labelled;
    /// The labelled examples.
    fn examples(&self) -> &[Self::Example];
    /// Success logits `[B]` of examples `items`.
    fn logits(&self, items: &[usize]) -> Result<Tensor>;
}

impl<T: Classifier> Task for T {
    fn objective(&self) -> Objective {
        Objective::Classify
    }
    fn len(&self) -> usize {
        self.examples().len()
    }
    fn arrangement(&self, i: usize) -> usize {
        self.examples()[i].arrangement()
    }
    fn label(&self, i: usize) -> u8 {
        self.examples()[i].label()
    }
    fn loss(&self, items: &[usize], w: (f64, f64), _step: u64) -> Result<Tensor> {
        let labels: Vec<u8> = items.iter().map(|&i| self.examples()[i].label()).collect();
        weighted_bce(&self.logits(items)?, &labels, w)
    }
    fn eval(&self, items: &[usize]) -> Result<EvalOut> {
        Ok(EvalOut::Logits(self.logits(items)?.detach().to_dtype(DType::F32)?.to_vec1()?))
    }
}

/// The autoencoder on node grids.
pub struct AutoencoderTask<'a> {
    /// The network.
    pub net: &'a VoxelAutoencoder,
    /// (arrangement, grid) per example.
    pub grids: Vec<(usize, &'a SparseGrid)>,
}

impl AutoencoderTask<'_> {
    fn batch(&self, items: &[usize]) -> Vec<SparseGrid> {
        items.iter().map(|&i| self.grids[i].1.clone()).collect()
    }
}

impl Task for AutoencoderTask<'_> {
    fn objective(&self) -> Objective {
        Objective::Reconstruct
    }
    fn len(&self) -> usize {
        self.grids.len()
    }
    fn arrangement(&self, i: usize) -> usize {
        self.grids[i].0
    }
    fn label(&self, _i: usize) -> u8 {
        0
    }
    fn loss(&self, items: &[usize], _w: (f64, f64), _step: u64) -> Result<Tensor> {
        // The sparse path: equal to the dense one (tested), 20x faster to train.
        self.net.loss_sparse(&self.batch(items))
    }
    fn eval(&self, items: &[usize]) -> Result<EvalOut> {
        Ok(EvalOut::LossSum(self.net.loss_sparse(&self.batch(items))?.to_scalar::<f32>()? as f64 * items.len() as f64))
    }
}

/// Shape completion on object grids.
pub struct ShapeCompletionTask<'a> {
    /// The network.
    pub net: &'a ShapeCompletion,
    /// The objects.
    pub objects: &'a [ObjectExample],
}

impl ShapeCompletionTask<'_> {
    fn batch(&self, items: &[usize]) -> (Vec<SparseGrid>, Vec<SparseGrid>) {
        let p: Vec<SparseGrid> = items.iter().map(|&i| self.objects[i].partial.clone()).collect();
        let c: Vec<SparseGrid> = items.iter().map(|&i| self.objects[i].complete.clone()).collect();
        (p, c)
    }
}

impl Task for ShapeCompletionTask<'_> {
    fn objective(&self) -> Objective {
        Objective::Reconstruct
    }
    fn len(&self) -> usize {
        self.objects.len()
    }
    fn arrangement(&self, i: usize) -> usize {
        self.objects[i].arrangement
    }
    fn label(&self, _i: usize) -> u8 {
        0
    }
    fn loss(&self, items: &[usize], _w: (f64, f64), _step: u64) -> Result<Tensor> {
        // The sparse path: equal to the dense one (tested), 14x faster to train.
        let (p, c) = self.batch(items);
        self.net.loss_sparse(&p, &c)
    }
    fn eval(&self, items: &[usize]) -> Result<EvalOut> {
        let (p, c) = self.batch(items);
        Ok(EvalOut::LossSum(self.net.loss_sparse(&p, &c)?.to_scalar::<f32>()? as f64 * items.len() as f64))
    }
}

/// GSP on the target's grasp-frame grid.
pub struct GspTask<'a> {
    /// The network.
    pub net: &'a Gsp,
    /// The graphs (node 0 = target).
    pub graphs: &'a [GraphExample],
}

impl Classifier for GspTask<'_> {
    type Example = GraphExample;
    fn examples(&self) -> &[GraphExample] {
        self.graphs
    }
    fn logits(&self, items: &[usize]) -> Result<Tensor> {
        // The sparse trunk path: equal to the dense one (tested), 24x faster to train.
        let g: Vec<SparseGrid> = items.iter().map(|&i| self.graphs[i].nodes[0].clone()).collect();
        self.net.forward_sparse(&g)
    }
}

/// Node features of every graph, computed once with the frozen encoder: `[nodes, 128]` per
/// graph, row-major.
pub fn encode_nodes(encoder: &SparseEncoder, graphs: &[GraphExample]) -> Result<Vec<Vec<f32>>> {
    let mut out = Vec::with_capacity(graphs.len());
    // Batches of about 512 grids keep the encoder's scratch small.
    let mut start = 0;
    while start < graphs.len() {
        let mut end = start;
        let mut nodes = 0;
        while end < graphs.len() && (nodes < 512 || end == start) {
            nodes += graphs[end].nodes.len();
            end += 1;
        }
        let grids: Vec<SparseGrid> = graphs[start..end].iter().flat_map(|g| g.nodes.iter().cloned()).collect();
        let x: Vec<f32> = encoder.encode(&grids)?.to_dtype(DType::F32)?.flatten_all()?.to_vec1()?;
        let mut at = 0;
        for g in &graphs[start..end] {
            let n = g.nodes.len() * crate::nn::layers::FEATURES;
            out.push(x[at..at + n].to_vec());
            at += n;
        }
        start = end;
    }
    Ok(out)
}

/// A graph scorer on precomputed node features.
pub struct GraphTask<'a, N: GraphScorer> {
    /// The network.
    pub net: &'a N,
    /// The graphs.
    pub graphs: &'a [GraphExample],
    /// Their node features (see [`encode_nodes`]).
    pub features: &'a [Vec<f32>],
}

/// The batch of graphs `items` with their precomputed node features: the bridge from the
/// regenerated grasp graphs to a graph network, for training and for `evaluate`.
pub fn feature_batch(graphs: &[GraphExample], features: &[Vec<f32>], items: impl IntoIterator<Item = usize>) -> Result<GraphBatch> {
    let mut x = Vec::new();
    let mut centres = Vec::new();
    let mut counts = Vec::new();
    for i in items {
        x.extend_from_slice(&features[i]);
        centres.extend_from_slice(&graphs[i].centres);
        counts.push(graphs[i].nodes.len());
    }
    let n = centres.len();
    GraphBatch::fully_connected(Tensor::from_vec(x, (n, crate::nn::layers::FEATURES), &Device::Cpu)?, centres, &counts)
}

impl<N: GraphScorer> GraphTask<'_, N> {
    /// The batch of graphs `items` (see [`feature_batch`]).
    pub fn batch(&self, items: &[usize]) -> Result<GraphBatch> {
        feature_batch(self.graphs, self.features, items.iter().copied())
    }
}

impl<N: GraphScorer> Classifier for GraphTask<'_, N> {
    type Example = GraphExample;
    fn examples(&self) -> &[GraphExample] {
        self.graphs
    }
    fn logits(&self, items: &[usize]) -> Result<Tensor> {
        self.net.logits(&self.batch(items)?)
    }
}
