//! Files for `benchmarks/torch_parity.py` (a G2N2 with random weights, random graph batches
//! and our outputs and timings on them, so PyTorch + PyG can be checked against us) and for
//! `benchmarks/torch_graspnet.py` (the same for the 6gn networks, see [`dump_graspnet`]).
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
    median_ms_of(reps, || net.logits(b).map(drop))
}

/// Median wall time in ms of `reps` calls of `f` (after one warm-up call).
pub fn median_ms_of(reps: usize, f: impl Fn() -> candle_core::Result<()>) -> candle_core::Result<f64> {
    f()?;
    let mut v: Vec<f64> = (0..reps)
        .map(|_| {
            let t = Instant::now();
            f().map(|_| t.elapsed().as_secs_f64() * 1e3)
        })
        .collect::<candle_core::Result<_>>()?;
    v.sort_by(|a, b| a.total_cmp(b));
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

/// Files for `benchmarks/torch_graspnet.py`: the 6gn evaluator and sampler with seeded random
/// weights (`6gn-evaluator.safetensors`, `6gn-sampler.safetensors`, sidecars), one one-view
/// cloud of a box with grasps and latents, our outputs on them (`graspnet.safetensors`) and
/// our median times of the planner's passes (`graspnet-timing.json`): the evaluator's forward
/// pass on `batch` grasps, its forward and backward pass to the grasps' translations (one
/// refinement step), and the sampler's decoder on `batch` latents.
pub fn dump_graspnet(out: &Path, seed: u64, batch: usize, reps: usize) -> anyhow::Result<()> {
    use super::graspnet::{grasp_tensors, standard_normal, GraspEvaluator, GraspNetConfig, GraspVae, CLOUD_POINTS};
    use super::pointnet::points_tensor;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let dev = Device::Cpu;
    let cfg = GraspNetConfig::default();
    let (ev_vars, vae_vars) = (VarMap::new(), VarMap::new());
    let ev = GraspEvaluator::new(super::init::SeededInit::var_builder(&ev_vars, seed, &dev), &cfg)?;
    let vae = GraspVae::new(super::init::SeededInit::var_builder(&vae_vars, seed + 1, &dev), &cfg)?;
    let prov = Provenance { command: "clutterbench nn-parity-dump".into(), seed, ..Default::default() };
    checkpoint::save::<GraspEvaluator>(&ev_vars, &cfg, &prov, &out.join("6gn-evaluator.safetensors"))?;
    checkpoint::save::<GraspVae>(&vae_vars, &cfg, &prov, &out.join("6gn-sampler.safetensors"))?;
    // A 5 x 7 x 10 cm box seen from one side (its top and two faces, area-weighted), centred.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed + 2);
    let (sx, sy, sz) = (0.05f32, 0.07f32, 0.10f32);
    let faces = [sx * sy, sy * sz, sx * sz];
    let mut cloud: Vec<[f32; 3]> = (0..CLOUD_POINTS)
        .map(|_| {
            let (u, v): (f32, f32) = (rng.gen(), rng.gen());
            let pick = rng.gen::<f32>() * faces.iter().sum::<f32>();
            if pick < faces[0] {
                [u * sx, v * sy, sz]
            } else if pick < faces[0] + faces[1] {
                [sx, u * sy, v * sz]
            } else {
                [u * sx, sy, v * sz]
            }
        })
        .collect();
    let mean = [0, 1, 2].map(|k| cloud.iter().map(|p| p[k]).sum::<f32>() / cloud.len() as f32);
    cloud.iter_mut().for_each(|p| (0..3).for_each(|k| p[k] -= mean[k]));
    // Top-down grasps around the box's top, turned about the approach.
    let grasps: Vec<([[f32; 3]; 3], [f32; 3])> = (0..batch)
        .map(|i| {
            let a = i as f32 * 0.3;
            let (c, s) = (a.cos(), a.sin());
            ([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]], [rng.gen_range(-0.02..0.02), rng.gen_range(-0.02..0.02), sz - mean[2] + 0.02])
        })
        .collect();
    let xyz = points_tensor(&vec![cloud; batch], &dev)?;
    let (r, t) = grasp_tensors(&grasps, &dev)?;
    let z = standard_normal(seed + 3, batch, cfg.latent)?;
    let logits = ev.logits(&xyz, &r, &t)?;
    let tv = candle_core::Var::from_tensor(&t)?;
    let refine_step = || -> candle_core::Result<Tensor> {
        let p = candle_nn::ops::sigmoid(&ev.logits(&xyz, &r, tv.as_tensor())?)?;
        let grads = p.sum_all()?.backward()?;
        Ok(grads.get(tv.as_tensor()).cloned().unwrap_or(tv.as_tensor().zeros_like()?))
    };
    let grad_t = refine_step()?;
    let (dr, dt) = vae.decode(&xyz, &z)?;
    let hand = geometry::grasp::gripper_points::surface_points(&Default::default());
    let tensors = [
        ("cloud", xyz.narrow(0, 0, 1)?.squeeze(0)?),
        ("hand_points", Tensor::from_iter(hand.iter().flatten().copied(), &dev)?.reshape((hand.len(), 3))?),
        ("rotation", r.clone()),
        ("translation", t.clone()),
        ("z", z.clone()),
        ("evaluator_logits", logits),
        ("evaluator_grad_translation", grad_t),
        ("decoder_rotation", dr),
        ("decoder_translation", dt),
    ];
    let map: std::collections::HashMap<String, Tensor> = tensors.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
    let path = out.join("graspnet.safetensors");
    candle_core::safetensors::save(&map, &path).with_context(|| format!("writing {}", path.display()))?;
    let mut timing = serde_json::Map::new();
    timing.insert("batch".into(), batch.into());
    timing.insert("reps".into(), reps.into());
    timing.insert("candle_evaluator_forward_ms".into(), median_ms_of(reps, || ev.logits(&xyz, &r, &t).map(drop))?.into());
    timing.insert("candle_evaluator_refine_step_ms".into(), median_ms_of(reps, || refine_step().map(drop))?.into());
    timing.insert("candle_decoder_forward_ms".into(), median_ms_of(reps, || vae.decode(&xyz, &z).map(drop))?.into());
    timing.insert("rayon_threads".into(), rayon::current_num_threads().into());
    std::fs::write(out.join("graspnet-timing.json"), serde_json::to_string_pretty(&timing)?)?;
    Ok(())
}
