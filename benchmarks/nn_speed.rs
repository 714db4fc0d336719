//! Speed of the networks on this machine: dense vs sparse node encoding (grids/s) and the
//! G2N2 forward for 100 candidate graphs of 6 nodes (index vs dense aggregation, ablations).
//!
//! `cargo bench --bench nn_speed [-- GRIDS FILL]` (defaults: 1000 grids, 3 % occupied).
use candle_core::{DType, Device, Module, Tensor};
use candle_nn::{VarBuilder, VarMap};
use clutterbench::nn::sparse::random_grids;
use clutterbench::nn::{parity::median_ms, Aggregation, ConvTrunk, Fcn, FcnConfig, G2N2Config, Gcn, GcnConfig, GraphBatch, GraphScorer, NoMsg, NoMsgConfig, SparseEncoder, SparseGrid, G2N2};
#[path = "common.rs"]
mod common;
use common::{cpu_secs, load_average, secs};

fn print_parameter_counts() -> anyhow::Result<()> {
    use clutterbench::nn::*;
    let count = |f: &dyn Fn(VarBuilder) -> candle_core::Result<()>| -> anyhow::Result<usize> {
        let vm = VarMap::new();
        f(VarBuilder::from_varmap(&vm, DType::F32, &Device::Cpu))?;
        Ok(checkpoint::parameter_count(&vm))
    };
    println!(
        "parameters: encoder {}, autoencoder {}, shape completion {}, gsp {}, g2n2 {}, nomsg {}, fcn {}, gcn {}",
        count(&|vb| ConvTrunk::new(vb).map(drop))?,
        count(&|vb| VoxelAutoencoder::new(vb, &AutoencoderConfig::default()).map(drop))?,
        count(&|vb| ShapeCompletion::new(vb, &ShapeCompletionConfig::default()).map(drop))?,
        count(&|vb| Gsp::new(vb, &GspConfig::default()).map(drop))?,
        count(&|vb| G2N2::new(vb, &G2N2Config::default()).map(drop))?,
        count(&|vb| NoMsg::new(vb, &NoMsgConfig::default()).map(drop))?,
        count(&|vb| Fcn::new(vb, &FcnConfig::default()).map(drop))?,
        count(&|vb| Gcn::new(vb, &GcnConfig::default()).map(drop))?,
    );
    Ok(())
}

fn main() -> anyhow::Result<()> {
    // `cargo bench` passes `--bench`; positional arguments are the grid count and fill.
    let args: Vec<String> = std::env::args().filter(|a| !a.starts_with("--")).collect();
    let n: usize = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let fill: f64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(0.03);
    let dev = Device::Cpu;
    println!("threads: {}", rayon::current_num_threads());
    print_parameter_counts()?;
    let vm = VarMap::new();
    let trunk = ConvTrunk::new(VarBuilder::from_varmap(&vm, DType::F32, &dev))?;
    let grids = random_grids(n, fill, 1);
    let occ = grids.iter().map(|g| g.occupied.len()).sum::<usize>() as f64 / (n * 32768) as f64;
    println!("grids: {n}, mean occupancy {:.2} %", 100.0 * occ);

    // Dense (the differentiable training path), batches of 25, on the first 200 grids at most
    // (it is slow); outputs detached so that the autograd graph does not keep every batch alive.
    let nd = n.min(200);
    let (dense, t_dense) = secs(|| -> anyhow::Result<Tensor> {
        let mut out = Vec::new();
        for c in grids[..nd].chunks(25) {
            out.push(trunk.forward(&SparseGrid::batch_tensor(c, &dev)?)?.detach());
        }
        Ok(Tensor::cat(&out, 0)?)
    });
    let dense = dense?;
    let enc = SparseEncoder::new(&trunk)?;
    enc.encode(&grids[..enc.chunk.min(n)])?; // warm-up
    let mut t_sparse = f64::INFINITY;
    let mut sparse = None;
    let c0 = cpu_secs();
    for _ in 0..3 {
        let (s, t) = secs(|| enc.encode(&grids));
        sparse = Some(s?);
        t_sparse = t_sparse.min(t);
    }
    let cpu_sparse = (cpu_secs() - c0) / 3.0;
    let diff = (dense - sparse.unwrap().narrow(0, 0, nd)?)?.abs()?.max_all()?.to_scalar::<f32>()?;
    let t_dense = t_dense * n as f64 / nd as f64;
    println!("encode dense : {t_dense:.3} s  ({:.0} grids/s; timed on {nd} grids, scaled)", n as f64 / t_dense);
    println!("encode sparse: {t_sparse:.3} s  ({:.0} grids/s), best of 3", n as f64 / t_sparse);
    println!("encode sparse CPU time: {cpu_sparse:.3} CPU-s per {n} grids ({:.0} grids per CPU-second; load average {})", n as f64 / cpu_sparse, load_average());
    println!("sparse speed-up: {:.1}x, max |dense - sparse| = {diff:.2e}", t_dense / t_sparse);
    // The sparse kernels' AVX-512 build against their AVX2 build, alternating, best of 3 each
    // (on a CPU without AVX-512 both are the AVX2 build).
    let (mut best, mut same) = ([f64::INFINITY; 2], true);
    for _ in 0..3 {
        let mut bits = Vec::new();
        for (i, avx512) in [false, true].into_iter().enumerate() {
            clutterbench::nn::allow_avx512(avx512);
            let (f, t) = secs(|| enc.encode(&grids));
            bits.push(f?.flatten_all()?.to_vec1::<f32>()?.into_iter().map(f32::to_bits).collect::<Vec<_>>());
            best[i] = best[i].min(t);
        }
        same &= bits[0] == bits[1];
    }
    clutterbench::nn::allow_avx512(true);
    println!("encode sparse, AVX2 kernels {:.3} s, AVX-512 kernels {:.3} s: {:.2}x, the same bits: {same}", best[0], best[1], best[0] / best[1]);

    // Graph networks on 100 graphs x 6 nodes.
    let batch = GraphBatch::random(&[6; 100], 128, 2, &dev)?;
    let vm = VarMap::new();
    let g2n2 = G2N2::new(VarBuilder::from_varmap(&vm, DType::F32, &dev), &G2N2Config::default())?;
    let ti = median_ms(&g2n2.with_aggregation(Aggregation::Index), &batch, 20)?;
    let td = median_ms(&g2n2.with_aggregation(Aggregation::Dense), &batch, 20)?;
    println!("g2n2 forward, 100 graphs x 6 nodes: index {ti:.1} ms, dense {td:.1} ms (median of 20)");
    let vm = VarMap::new();
    let vb = VarBuilder::from_varmap(&vm, DType::F32, &dev);
    let nomsg = NoMsg::new(vb.pp("a"), &NoMsgConfig::default())?;
    let fcn = Fcn::new(vb.pp("b"), &FcnConfig::default())?;
    let gcn = Gcn::new(vb.pp("c"), &GcnConfig::default())?;
    println!("ablations forward: nomsg {:.1} ms, fcn {:.1} ms, gcn {:.1} ms", median_ms(&nomsg, &batch, 20)?, median_ms(&fcn, &batch, 20)?, median_ms(&gcn, &batch, 20)?);
    // End to end: encode 600 node grids, build the batch, score.
    let node_grids = random_grids(600, fill, 3);
    let centres = batch.centres.clone();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let (_, t) = secs(|| -> anyhow::Result<Vec<f32>> {
            let b = GraphBatch::fully_connected(enc.encode(&node_grids)?, centres.clone(), &[6; 100])?;
            Ok(g2n2.score_graphs(&b)?)
        });
        best = best.min(t);
    }
    println!("end to end (encode 600 grids + g2n2 on 100 graphs): {:.3} s, best of 3", best);
    Ok(())
}
