//! Files for `benchmarks/torch_parity.py`: a G2N2 with random weights, random graph batches
//! and our outputs and timings on them, so PyTorch + PyG can be checked against us.
use super::checkpoint::{self, Provenance};
use super::g2n2::{Aggregation, G2N2Config, G2N2};
use super::graph::{GraphBatch, GraphScorer};
use anyhow::Context;
use candle_core::{DType, Device, Tensor};
use candle_nn::{VarBuilder, VarMap};
use rand::{Rng, SeedableRng};
use std::path::Path;
use std::time::Instant;

/// Writes `g2n2.safetensors` (+ sidecar), `mixed.safetensors` (40 graphs of 1-9 nodes) and
/// `bench.safetensors` (100 graphs of 6 nodes), each with inputs, edge index and our logits
/// (index and dense aggregation), and `timing.json` (median forward time on `bench`).
pub fn dump(out: &Path, seed: u64) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let dev = Device::Cpu;
    let varmap = VarMap::new();
    let cfg = G2N2Config::default();
    let net = G2N2::new(VarBuilder::from_varmap(&varmap, DType::F32, &dev), &cfg)?;
    // Temperatures away from 1 so that the per-channel softmax is exercised, and weights
    // scaled to He-uniform (x sqrt 6) so that the logits vary by O(1) between graphs (with
    // PyTorch's default bounds they shrink layer by layer to a near-constant output).
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut names: Vec<String> = varmap.data().lock().unwrap().keys().cloned().collect();
    names.sort();
    for name in names {
        let var = varmap.data().lock().unwrap()[&name].clone();
        if name.ends_with("aggr_module.t") {
            let t: Vec<f32> = (0..var.elem_count()).map(|_| rng.gen_range(0.2..3.0)).collect();
            var.set(&Tensor::from_vec(t, var.dims(), &dev)?)?;
        } else if name.ends_with(".weight") {
            var.set(&(var.as_tensor() * 6f64.sqrt())?)?;
        }
    }
    let prov = Provenance { command: "clutterbench nn-parity-dump".into(), seed, ..Default::default() };
    checkpoint::save::<G2N2>(&varmap, &cfg, &prov, &out.join("g2n2.safetensors"))?;
    let sizes: Vec<usize> = (0..40).map(|_| rng.gen_range(1..10)).collect();
    let mixed = GraphBatch::random(&sizes, cfg.node_dim, seed + 1, &dev)?;
    write_batch(&net, &mixed, &out.join("mixed.safetensors"))?;
    let bench = GraphBatch::random(&[6; 100], cfg.node_dim, seed + 2, &dev)?;
    write_batch(&net, &bench, &out.join("bench.safetensors"))?;
    let mut timing = serde_json::Map::new();
    for (name, mode) in [("index", Aggregation::Index), ("dense", Aggregation::Dense)] {
        let ms = median_ms(&net.with_aggregation(mode), &bench, 20)?;
        timing.insert(format!("candle_{name}_ms"), ms.into());
    }
    timing.insert("rayon_threads".into(), rayon::current_num_threads().into());
    std::fs::write(out.join("timing.json"), serde_json::to_string_pretty(&timing)?)?;
    Ok(())
}

/// Median wall time in ms of `reps` forward passes (after one warm-up).
pub fn median_ms(net: &dyn GraphScorer, b: &GraphBatch, reps: usize) -> candle_core::Result<f64> {
    net.logits(b)?;
    let mut v: Vec<f64> = (0..reps)
        .map(|_| {
            let t = Instant::now();
            net.logits(b).map(|_| t.elapsed().as_secs_f64() * 1e3)
        })
        .collect::<candle_core::Result<_>>()?;
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    Ok(v[v.len() / 2])
}

fn write_batch(net: &G2N2, b: &GraphBatch, path: &Path) -> anyhow::Result<()> {
    let dev = Device::Cpu;
    let e = b.edges.len();
    let mut ei: Vec<i64> = b.edges.iter().map(|p| p.0 as i64).collect();
    ei.extend(b.edges.iter().map(|p| p.1 as i64));
    let batch: Vec<i64> = b.graph_of_node.iter().map(|&g| g as i64).collect();
    let tensors = [
        ("x", b.x.clone()),
        ("centres", b.centres_tensor()?),
        ("edge_attr", b.edge_attr().clone()),
        ("edge_index", Tensor::from_vec(ei, (2, e), &dev)?),
        ("batch", Tensor::from_vec(batch, b.num_nodes(), &dev)?),
        ("logits_index", net.with_aggregation(Aggregation::Index).logits(b)?),
        ("logits_dense", net.with_aggregation(Aggregation::Dense).logits(b)?),
    ];
    let map: std::collections::HashMap<String, Tensor> = tensors.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
    candle_core::safetensors::save(&map, path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
