//! Speed of the 6gn networks on this machine: the evaluator's forward pass (what the planner
//! runs per candidate and per refinement step, with a backward pass for refinement) and one
//! AdamW training step of the evaluator and of the sampler, in samples/s, beside the machine's
//! matrix-multiply rate measured in the same run on a product of the first level's shape. The
//! ratio says how far each path is from what the FLOPs allow. The FLOPs are PointNet++'s
//! nominal count, every group full: since 303da11 the network skips the groups' padding, so
//! on clouds whose groups are short of `nsample` the rates are nominal (a ratio above 1 is
//! skipped work). The clouds here fill a 6 cm cube, denser than a one-view surface cloud.
//!
//! `cargo bench --bench graspnet_speed [-- BATCH STEPS]` (defaults 8 and 3).
use candle_core::{DType, Device, Tensor};
use candle_nn::{AdamW, Optimizer, ParamsAdamW, VarMap};
use clutterbench::nn::graspnet::{grasp_tensors, GraspEvaluator, GraspNetConfig, GraspVae, RefineConfig};
use clutterbench::nn::ops3d::bce_with_logits;
use clutterbench::nn::pointnet::{points_tensor, PointNetConfig};
use rand::{Rng, SeedableRng};

#[path = "common.rs"]
mod common;
use common::{cpu_secs, load_average, secs};

fn main() -> anyhow::Result<()> {
    clutterbench::alloc::keep_freed_memory();
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let (batch, steps) = (args.first().copied().unwrap_or(8), args.get(1).copied().unwrap_or(3));
    let dev = Device::Cpu;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let n = clutterbench::nn::graspnet::CLOUD_POINTS;
    let clouds: Vec<Vec<[f32; 3]>> = (0..batch).map(|_| (0..n).map(|_| [rng.gen_range(-0.03..0.03), rng.gen_range(-0.03..0.03), rng.gen_range(-0.03..0.03)]).collect()).collect();
    let xyz = points_tensor(&clouds, &dev)?;
    let grasps: Vec<_> = (0..batch).map(|i| ([[1f32, 0., 0.], [0., -1., 0.], [0., 0., -1.]], [0.001 * i as f32, 0.0, 0.02])).collect();
    let (r, t) = grasp_tensors(&grasps, &dev)?;
    let labels = Tensor::from_iter((0..batch).map(|i| (i % 2) as f32), &dev)?;
    let cfg = GraspNetConfig::default();
    let hand_points = clutterbench::grasp::gripper_points::surface_points(&Default::default()).len();
    let eval_macs = PointNetConfig { in_features: 4, ..cfg.backbone.clone() }.macs(n + hand_points) as f64;
    let vae_macs = (PointNetConfig { in_features: 19, ..cfg.backbone.clone() }.macs(n) + PointNetConfig { in_features: 5, ..cfg.backbone.clone() }.macs(n)) as f64;

    // Reference: the first level's biggest product, [B*128*64, 64] x [64, 128], as one matmul.
    let a = Tensor::randn(0f32, 1.0, (batch * 128 * 64, 64), &dev)?;
    let w = Tensor::randn(0f32, 1.0, (64, 128), &dev)?;
    a.matmul(&w)?;
    let ((), s) = secs(|| (0..steps).for_each(|_| drop(a.matmul(&w))));
    let gemm = 2.0 * (batch * 128 * 64 * 64 * 128 * steps) as f64 / s;

    let vm = VarMap::new();
    let ev = GraspEvaluator::new(clutterbench::nn::init::SeededInit::var_builder(&vm, 1, &dev), &cfg)?;
    let mut opt = AdamW::new(vm.all_vars(), ParamsAdamW { lr: 2e-4, weight_decay: 0.0, ..Default::default() })?;
    ev.logits(&xyz, &r, &t)?;
    let c0 = cpu_secs();
    let (res, fwd_s) = secs(|| (0..steps).try_for_each(|_| ev.logits(&xyz, &r, &t).map(drop)));
    res?;
    let fwd_cpu = cpu_secs() - c0;
    let (res, step_s) = secs(|| (0..steps).try_for_each(|_| opt.backward_step(&bce_with_logits(&ev.logits(&xyz, &r, &t)?, &labels)?)));
    res?;

    // Refinement steps (forward and backward to the grasp) with the weights as variables
    // (candle's matmul, computing every weight's gradient too) and as loaded plain tensors (the
    // planner's case: the input's gradient alone); the same bits, alternating, best of 2.
    let loaded = GraspEvaluator::new(clutterbench::nn::checkpoint::frozen(&vm, &dev), &cfg)?;
    // The planner's forward: loaded weights take the exact AVX-512 chain kernel where the CPU
    // has it (crates/nn/src/chain_matmul.rs), against the variables' forward above.
    loaded.logits(&xyz, &r, &t)?;
    let (res, loaded_fwd_s) = secs(|| (0..steps).try_for_each(|_| loaded.logits(&xyz, &r, &t).map(drop)));
    res?;
    let refine_cfg = RefineConfig { steps, max_translation_step: 0.01 };
    let mut refine_s = [f64::INFINITY; 2];
    for _ in 0..2 {
        for (i, net) in [&ev, &loaded].into_iter().enumerate() {
            let (res, s) = secs(|| net.refine(&xyz, &grasps, &refine_cfg).map(drop));
            res?;
            refine_s[i] = refine_s[i].min(s);
        }
    }

    let vm2 = VarMap::new();
    let vae = GraspVae::new(clutterbench::nn::init::SeededInit::var_builder(&vm2, 2, &dev), &cfg)?;
    let mut opt2 = AdamW::new(vm2.all_vars(), ParamsAdamW { lr: 2e-4, weight_decay: 0.0, ..Default::default() })?;
    let eps = Tensor::zeros((batch, cfg.latent), DType::F32, &dev)?;
    let (res, vae_s) = secs(|| (0..steps).try_for_each(|_| opt2.backward_step(&vae.loss(&xyz, &r, &t, &eps, clutterbench::nn::graspnet::KL_WEIGHT)?)));
    res?;

    let per = |s: f64| (batch * steps) as f64 / s;
    println!("# graspnet_speed: batch {batch}, {steps} steps, {n} object points (+{hand_points} hand points for the evaluator), load average {}", load_average());
    println!("reference matmul: {:.1} GFLOP/s", gemm / 1e9);
    println!(
        "evaluator forward: {:.1} samples/s ({:.2} GFLOP each, {:.1} GFLOP/s = {:.2} of the reference; {:.2} CPU-s per sample)",
        per(fwd_s),
        2.0 * eval_macs / 1e9,
        per(fwd_s) * 2.0 * eval_macs / 1e9,
        per(fwd_s) * 2.0 * eval_macs / gemm,
        fwd_cpu / (batch * steps) as f64
    );
    println!(
        "evaluator forward, loaded weights (chain kernel: {}): {:.1} samples/s, {:.2}x the variables' forward",
        if clutterbench::nn::chain_matmul::available() { "AVX-512" } else { "not on this CPU" },
        per(loaded_fwd_s),
        fwd_s / loaded_fwd_s
    );
    println!(
        "evaluator training step: {:.1} samples/s ({:.1} GFLOP/s counting backward as 2x forward = {:.2} of the reference)",
        per(step_s),
        per(step_s) * 6.0 * eval_macs / 1e9,
        per(step_s) * 6.0 * eval_macs / gemm
    );
    println!(
        "refinement ({steps} steps): {:.1} grasps/s with the weights as variables, {:.1} as loaded tensors (no weight gradients): {:.2}x",
        batch as f64 / refine_s[0],
        batch as f64 / refine_s[1],
        refine_s[0] / refine_s[1]
    );
    println!("sampler training step: {:.1} samples/s ({:.1} GFLOP/s = {:.2} of the reference)", per(vae_s), per(vae_s) * 6.0 * vae_macs / 1e9, per(vae_s) * 6.0 * vae_macs / gemm);
    Ok(())
}
