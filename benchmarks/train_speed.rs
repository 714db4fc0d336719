//! Training speed of the trunk-based networks (GSP, the autoencoder, shape completion), and of
//! the graph networks on precomputed features, on this machine: samples/s of one AdamW step
//! (forward + backward + update, `candle_nn::Optimizer::backward_step`) on the dense path
//! against the sparse path (`forward_sparse` / `loss_sparse`), same batches, same run. The
//! dense reference is timed on a few steps only (it is slow).
//!
//! `cargo bench --bench train_speed [-- BATCH STEPS FILL DENSE_STEPS [graph]]` (defaults: batch 32,
//! 20 sparse steps, 3 % occupied, 2 dense steps; 0 dense steps skips the dense rows, for
//! profiling the sparse ones; `graph` times only the graph networks).
use candle_core::{DType, Device, Module, Tensor};
use candle_nn::{AdamW, Optimizer, ParamsAdamW, VarBuilder, VarMap};
use clutterbench::nn::ops3d::{bce_with_logits, conv_transpose3d, upsample3d_2};
use clutterbench::nn::sparse::random_grids;
use clutterbench::nn::{AutoencoderConfig, Fcn, G2N2Config, Gcn, GraphBatch, GraphScorer, Gsp, GspConfig, NoMsg, ShapeCompletion, ShapeCompletionConfig, SparseGrid, VoxelAutoencoder, G2N2};
use clutterbench::train::tasks::weighted_bce;

#[path = "common.rs"]
mod common;
use common::{cpu_secs, load_average, secs};

/// Wall and CPU throughput of `steps` calls of `step` (after one warm-up call), in samples/s.
fn rate(steps: usize, batch: usize, mut step: impl FnMut(usize) -> anyhow::Result<()>) -> anyhow::Result<(f64, f64)> {
    if steps == 0 {
        return Ok((f64::NAN, f64::NAN));
    }
    step(0)?;
    let c0 = cpu_secs();
    let (r, wall) = secs(|| (1..=steps).try_for_each(&mut step));
    r?;
    let n = (steps * batch) as f64;
    Ok((n / wall, n / (cpu_secs() - c0)))
}

/// The autoencoder's loss composed as before the folded decoder (dense encoder, upsampling,
/// then transposed convs on the fine grid): the reference the others are compared with.
fn autoencoder_reference_loss(ae: &VoxelAutoencoder, vm: &VarMap, x: &Tensor) -> candle_core::Result<Tensor> {
    let w = |name: &str| vm.data().lock().unwrap()[&format!("decoder.{name}")].as_tensor().clone();
    let z = ae.encoder.forward(x)?;
    let h = z.broadcast_matmul(&w("fc.weight").t()?)?.broadcast_add(&w("fc.bias"))?.elu(1.0)?.reshape((x.dim(0)?, 32, 6, 6, 6))?;
    let h = conv_transpose3d(&upsample3d_2(&h)?, &w("deconv1.weight"), Some(&w("deconv1.bias")), 0)?.elu(1.0)?;
    let y = conv_transpose3d(&upsample3d_2(&h)?, &w("deconv2.weight"), Some(&w("deconv2.bias")), 0)?;
    bce_with_logits(&y, x)
}

fn adamw(vm: &VarMap) -> candle_core::Result<AdamW> {
    AdamW::new(vm.all_vars(), ParamsAdamW { lr: 1e-4, ..Default::default() })
}

fn report(name: &str, steps: usize, (wall, cpu): (f64, f64), reference: Option<f64>) {
    if steps == 0 {
        return;
    }
    let reference = reference.filter(|r| r.is_finite());
    let ratio = reference.map(|r| format!(", {:.1}x the dense reference", wall / r)).unwrap_or_default();
    println!("{name:<22}: {wall:7.1} samples/s ({cpu:6.1} per CPU-second), {steps} steps{ratio}");
}

fn main() -> anyhow::Result<()> {
    // `cargo bench` passes `--bench`; positional arguments are batch, steps and fill.
    let args: Vec<String> = std::env::args().filter(|a| !a.starts_with("--")).collect();
    let batch: usize = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(32);
    let steps: usize = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(20);
    let fill: f64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(0.03);
    let dense_steps: usize = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(2);
    // `graph` times the graph networks only.
    let trunks = args.get(5).map(String::as_str) != Some("graph");
    // As the `clutterbench` binary does (`CB_PLAIN_MALLOC=1` leaves malloc as it is).
    if std::env::var_os("CB_PLAIN_MALLOC").is_none() {
        clutterbench::alloc::keep_freed_memory();
    }
    let dev = Device::Cpu;
    // Distinct batches per step (cycled), labels half positive.
    let batches: Vec<Vec<SparseGrid>> = (0..steps.min(8) + 1).map(|i| random_grids(batch, fill, 100 + i as u64)).collect();
    let dense: Vec<Tensor> = batches.iter().map(|b| SparseGrid::batch_tensor(b, &dev)).collect::<candle_core::Result<_>>()?;
    let labels = Tensor::from_vec((0..batch).map(|i| (i % 2) as f32).collect::<Vec<_>>(), batch, &dev)?;
    let occ = batches.iter().flatten().map(|g| g.occupied.len()).sum::<usize>() as f64 / (batches.len() * batch * 32768) as f64;
    println!("threads: {}, batch {batch}, mean occupancy {:.2} %, load average {}", rayon::current_num_threads(), 100.0 * occ, load_average());

    if trunks {
        trunk_steps(batch, steps, dense_steps, &batches, &dense, &labels)?;
    }
    graph_steps(batch, steps)
}

/// GSP, the autoencoder and shape completion, dense against sparse.
fn trunk_steps(batch: usize, steps: usize, dense_steps: usize, batches: &[Vec<SparseGrid>], dense: &[Tensor], labels: &Tensor) -> anyhow::Result<()> {
    let dev = Device::Cpu;
    let vm = VarMap::new();
    let gsp = Gsp::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &GspConfig::default())?;
    let mut opt = adamw(&vm)?;
    let d = rate(dense_steps, batch, |i| Ok(opt.backward_step(&bce_with_logits(&gsp.forward(&dense[i % dense.len()])?, labels)?)?))?;
    report("gsp dense step", dense_steps, d, None);
    let s = rate(steps, batch, |i| Ok(opt.backward_step(&bce_with_logits(&gsp.forward_sparse(&batches[i % batches.len()])?, labels)?)?))?;
    report("gsp sparse step", steps, s, Some(d.0));

    let vm = VarMap::new();
    let ae = VoxelAutoencoder::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &AutoencoderConfig::default())?;
    let mut opt = adamw(&vm)?;
    let r = rate(dense_steps, batch, |i| Ok(opt.backward_step(&autoencoder_reference_loss(&ae, &vm, &dense[i % dense.len()])?)?))?;
    report("ae dense, unfolded", dense_steps, r, None);
    let d = rate(dense_steps, batch, |i| Ok(opt.backward_step(&ae.loss(&dense[i % dense.len()])?)?))?;
    report("ae dense", dense_steps, d, Some(r.0));
    let s = rate(steps, batch, |i| Ok(opt.backward_step(&ae.loss_sparse(&batches[i % batches.len()])?)?))?;
    report("ae sparse", steps, s, Some(r.0));

    // Shape completion: the partial grids are the batches, the complete grids the next batch.
    let vm = VarMap::new();
    let sc = ShapeCompletion::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &ShapeCompletionConfig::default())?;
    let mut opt = adamw(&vm)?;
    let next = |i: usize| (i + 1) % batches.len();
    let d = rate(dense_steps, batch, |i| {
        let i = i % dense.len();
        Ok(opt.backward_step(&sc.loss(&dense[i], &dense[next(i)])?)?)
    })?;
    report("sc dense", dense_steps, d, None);
    let s = rate(steps, batch, |i| {
        let i = i % batches.len();
        Ok(opt.backward_step(&sc.loss_sparse(&batches[i], &batches[next(i)])?)?)
    })?;
    report("sc sparse", steps, s, Some(d.0));
    Ok(())
}

/// The graph networks' training steps.
fn graph_steps(batch: usize, steps: usize) -> anyhow::Result<()> {
    let dev = Device::Cpu;
    // The graph networks on precomputed node features (what `train g2n2` runs): 1 to 21
    // nodes per graph, fully connected, the training loop's own Adam.
    let graphs: Vec<GraphBatch> =
        (0..steps.min(8) + 1).map(|i| GraphBatch::random(&(0..batch).map(|k| 1 + (k * 7 + i) % 21).collect::<Vec<_>>(), 128, 200 + i as u64, &dev)).collect::<candle_core::Result<_>>()?;
    let glabels: Vec<u8> = (0..batch).map(|i| (i % 2) as u8).collect();
    fn graph_step<N: GraphScorer>(name: &str, net: &N, vm: &VarMap, graphs: &[GraphBatch], labels: &[u8], steps: usize, batch: usize) -> anyhow::Result<()> {
        let mut opt = clutterbench::train::optim::Adam::new(vm, 1e-3)?;
        let r = rate(steps, batch, |i| {
            opt.backward_step(&weighted_bce(&net.logits(&graphs[i % graphs.len()])?, labels, (1.0, 1.0))?)?;
            Ok(())
        })?;
        report(name, steps, r, None);
        Ok(())
    }
    let vm = VarMap::new();
    graph_step("g2n2 step", &G2N2::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &G2N2Config::default())?, &vm, &graphs, &glabels, steps, batch)?;
    let vm = VarMap::new();
    graph_step("g2n2-nomsg step", &NoMsg::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &Default::default())?, &vm, &graphs, &glabels, steps, batch)?;
    let vm = VarMap::new();
    graph_step("g2n2-fcn step", &Fcn::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &Default::default())?, &vm, &graphs, &glabels, steps, batch)?;
    let vm = VarMap::new();
    graph_step("g2n2-gcn step", &Gcn::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &Default::default())?, &vm, &graphs, &glabels, steps, batch)?;
    Ok(())
}
