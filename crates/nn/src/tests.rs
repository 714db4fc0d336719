//! Network-level tests: GENConv by hand, both aggregations equal, every network overfits a tiny
//! batch with gradients reaching every parameter, sparse encoder = dense, save/load round trips.
use super::checkpoint::{self, Provenance, WeightsError};
use super::sparse::random_grids;
use super::*;
use candle_core::{DType, Device, Module, Result, Tensor};
use candle_nn::{AdamW, Optimizer, ParamsAdamW, VarBuilder, VarMap};
use std::collections::HashMap;

fn dev() -> Device {
    Device::Cpu
}

/// A created scratch folder and its guard (removed when dropped, also on a panic).
fn tmp(name: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let root = tempfile::tempdir().unwrap();
    let d = root.path().join(name);
    std::fs::create_dir_all(&d).unwrap();
    (root, d)
}

#[test]
fn genconv_matches_a_hand_computed_example() {
    // Widths equal, so no lin_src/lin_dst/lin_edge; the MLP is built to be the identity
    // (relu(v) - relu(-v)), leaving out = softmax-aggregate + x.
    let mut w = HashMap::new();
    let t = |v: &[f32], s: &[usize]| Tensor::from_slice(v, s, &dev()).unwrap();
    w.insert("aggr_module.t".to_string(), t(&[1.0, 2.0], &[2]));
    w.insert("mlp.lins.0.weight".to_string(), t(&[1., 0., 0., 1., -1., 0., 0., -1.], &[4, 2]));
    w.insert("mlp.lins.0.bias".to_string(), t(&[0.; 4], &[4]));
    w.insert("mlp.lins.1.weight".to_string(), t(&[1., 0., -1., 0., 0., 1., 0., -1.], &[2, 4]));
    w.insert("mlp.lins.1.bias".to_string(), t(&[0.; 2], &[2]));
    let conv = GenConv::new(VarBuilder::from_tensors(w, DType::F32, &dev()), 2, 2, 2, 0.0).unwrap();
    let x = t(&[1., 2., 0.5, -1., 2., 0.], &[3, 2]);
    let edges = vec![(1, 0), (2, 0), (0, 1)];
    let b = GraphBatch::new(x.clone(), vec![[0.0; 3]; 3], vec![0, 0, 0], 1, edges).unwrap();
    let y = t(&[0., 1., -1., 0.5, 0.5, 0.5], &[3, 2]);
    // Messages: 1->0 relu([0.5,-1]+[0,1]) = [0.5,0]; 2->0 relu([2,0]+[-1,.5]) = [1,.5];
    // 0->1 relu([1,2]+[.5,.5]) = [1.5,2.5]. Node 2 receives nothing.
    let e = std::f64::consts::E;
    let w0 = e.powf(0.5) / (e.powf(0.5) + e); // channel 0, t = 1, scores 0.5 and 1
    let a00 = w0 * 0.5 + (1.0 - w0) * 1.0;
    let v0 = 1.0 / (1.0 + e); // channel 1, t = 2, scores 0 and 1
    let a01 = (1.0 - v0) * 0.5;
    let want = [a00 + 1.0, a01 + 2.0, 1.5 + 0.5, 2.5 - 1.0, 2.0, 0.0];
    for mode in [Aggregation::Index, Aggregation::Dense] {
        let got: Vec<f32> = conv.forward(&x, &y, &b, mode).unwrap().flatten_all().unwrap().to_vec1().unwrap();
        for (g, w) in got.iter().zip(want) {
            assert!((*g as f64 - w).abs() < 1e-6, "{mode:?}: {got:?} vs {want:?}");
        }
    }
}

#[test]
fn index_and_dense_aggregation_agree_on_mixed_graphs() {
    let vm = VarMap::new();
    let net = G2N2::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &G2N2Config::default()).unwrap();
    let b = GraphBatch::random(&[1, 3, 6, 2, 9, 4], 128, 3, &dev()).unwrap();
    let a: Vec<f32> = net.with_aggregation(Aggregation::Index).logits(&b).unwrap().to_vec1().unwrap();
    let d: Vec<f32> = net.with_aggregation(Aggregation::Dense).logits(&b).unwrap().to_vec1().unwrap();
    assert_eq!(a.len(), 6);
    for (x, y) in a.iter().zip(&d) {
        assert!((x - y).abs() < 1e-5, "{a:?} vs {d:?}");
    }
}

#[test]
fn fused_softmax_aggregation_matches_composed_ops_values_and_gradients() {
    use candle_core::Var;
    let b = GraphBatch::random(&[1, 4, 3, 7], 8, 21, &dev()).unwrap();
    let e = b.edges.len();
    let m0 = (Tensor::rand(0f32, 3.0, (e, 6), &dev()).unwrap() + 1e-7).unwrap();
    let m = Var::from_tensor(&m0).unwrap();
    let t = Var::from_tensor(&Tensor::new(&[0.5f32, 1.0, 2.0, -1.0, 3.0, 0.1], &dev()).unwrap()).unwrap();
    let r = Tensor::rand(-1f32, 1.0, (b.num_nodes(), 6), &dev()).unwrap();
    let fused = g2n2::softmax_aggregate_index(m.as_tensor(), t.as_tensor(), &b).unwrap();
    let reference = g2n2::softmax_aggregate_reference(m.as_tensor(), t.as_tensor(), &b).unwrap();
    let max_diff = |a: &Tensor, c: &Tensor| (a - c).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
    assert!(max_diff(&fused, &reference) < 1e-5);
    let gf = (fused * &r).unwrap().sum_all().unwrap().backward().unwrap();
    let gr = (reference * &r).unwrap().sum_all().unwrap().backward().unwrap();
    assert!(max_diff(gf.get(&m).unwrap(), gr.get(&m).unwrap()) < 1e-5);
    assert!(max_diff(gf.get(&t).unwrap(), gr.get(&t).unwrap()) < 1e-4);
}

#[test]
fn fused_messages_equal_composed_ops_to_the_bit_and_their_gradients() {
    use candle_core::Var;
    let b = GraphBatch::random(&[1, 4, 3, 7, 2], 8, 22, &dev()).unwrap();
    let (n, e, h) = (b.num_nodes(), b.edges.len(), 6);
    // Pre-activations of both signs (the relu cuts some), a temperature of both signs.
    let xs = Var::from_tensor(&Tensor::rand(-1f32, 1.0, (n, h), &dev()).unwrap()).unwrap();
    let ye = Var::from_tensor(&Tensor::rand(-1f32, 2.0, (e, h), &dev()).unwrap()).unwrap();
    let t = Var::from_tensor(&Tensor::new(&[0.5f32, 1.0, 2.0, -1.0, 3.0, 0.1], &dev()).unwrap()).unwrap();
    let eps = 1e-7;
    let fused = g2n2::message_aggregate(xs.as_tensor(), ye.as_tensor(), t.as_tensor(), eps, &b).unwrap();
    let src: Vec<u32> = b.edges.iter().map(|p| p.0).collect();
    let src = Tensor::from_vec(src, e, &dev()).unwrap();
    let m = (xs.as_tensor().index_select(&src, 0).unwrap().add(ye.as_tensor()).unwrap().relu().unwrap() + eps).unwrap();
    let composed = g2n2::softmax_aggregate_index(&m, t.as_tensor(), &b).unwrap();
    let bits = |x: &Tensor| x.flatten_all().unwrap().to_vec1::<f32>().unwrap().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&fused), bits(&composed));
    let r = Tensor::rand(-1f32, 1.0, (n, h), &dev()).unwrap();
    let gf = (fused * &r).unwrap().sum_all().unwrap().backward().unwrap();
    let gc = (composed * &r).unwrap().sum_all().unwrap().backward().unwrap();
    let max_diff = |a: &Tensor, c: &Tensor| (a - c).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
    for (name, v) in [("xs", &xs), ("ye", &ye), ("t", &t)] {
        let (a, c) = (gf.get(v).unwrap(), gc.get(v).unwrap());
        assert!(c.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap() > 0.0, "{name}: zero gradient");
        assert!(max_diff(a, c) < 1e-5, "{name}: {}", max_diff(a, c));
    }
}

/// Every variable of `vm` has a gradient in both `want` and `got`, equal to `rel` of the
/// largest magnitude in `want`.
pub(super) fn assert_grads_match(vm: &VarMap, want: &candle_core::backprop::GradStore, got: &candle_core::backprop::GradStore, rel: f32) {
    assert_grads_match_across(vm, want, vm, got, rel)
}

/// [`assert_grads_match`] with the reference gradients of another copy of the weights (same
/// names), e.g. an f64 one from [`f64_copy`].
pub(super) fn assert_grads_match_across(want_vm: &VarMap, want: &candle_core::backprop::GradStore, got_vm: &VarMap, got: &candle_core::backprop::GradStore, rel: f32) {
    let vars = |vm: &VarMap| vm.data().lock().unwrap().iter().map(|(n, v)| (n.clone(), v.as_tensor().clone())).collect::<HashMap<_, _>>();
    let (wv, gv) = (vars(want_vm), vars(got_vm));
    assert!(!gv.is_empty());
    for (name, var) in &gv {
        let w = want.get(&wv[name]).unwrap_or_else(|| panic!("{name}: no reference gradient")).to_dtype(DType::F32).unwrap();
        let g = got.get(var).unwrap_or_else(|| panic!("{name}: no gradient"));
        let scale = w.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        let err = (&w - g).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        assert!(scale > 0.0, "{name}: zero reference gradient");
        assert!(err <= rel * scale, "{name}: max |diff| {err:e}, largest gradient {scale:e}");
    }
}

/// The same weights in f64 (for reference gradients without f32 summation error).
pub(super) fn f64_copy(vm: &VarMap) -> VarMap {
    let out = VarMap::new();
    let mut d = out.data().lock().unwrap();
    for (n, v) in vm.data().lock().unwrap().iter() {
        d.insert(n.clone(), candle_core::Var::from_tensor(&v.as_tensor().to_dtype(DType::F64).unwrap()).unwrap());
    }
    drop(d);
    out
}

/// Adam on `loss` until it is 10x below its first value; also checks that the first backward
/// pass reaches every parameter. Returns (first, best).
fn overfit(vm: &VarMap, lr: f64, max_steps: usize, loss: &dyn Fn() -> Result<Tensor>) -> (f32, f32) {
    let mut opt = AdamW::new(vm.all_vars(), ParamsAdamW { lr, weight_decay: 0.0, ..Default::default() }).unwrap();
    let l0 = loss().unwrap();
    let first = l0.to_scalar::<f32>().unwrap();
    let grads = l0.backward().unwrap();
    let data = vm.data().lock().unwrap();
    for (name, var) in data.iter() {
        let g = grads.get(var.as_tensor()).unwrap_or_else(|| panic!("no gradient reaches {name}"));
        let n = g.abs().unwrap().sum_all().unwrap().to_scalar::<f32>().unwrap();
        assert!(n > 0.0, "gradient of {name} is zero");
    }
    drop(data);
    opt.step(&grads).unwrap();
    let mut best = first;
    let t0 = std::time::Instant::now();
    let mut steps = 0;
    for _ in 0..max_steps {
        steps += 1;
        let l = loss().unwrap();
        best = best.min(l.to_scalar::<f32>().unwrap());
        if best < first / 10.0 {
            break;
        }
        opt.backward_step(&l).unwrap();
    }
    eprintln!("{steps} steps, {:.2} s", t0.elapsed().as_secs_f64());
    assert!(best < first / 10.0, "loss fell only from {first} to {best}");
    (first, best)
}

fn labels(v: &[f32]) -> Tensor {
    Tensor::from_slice(v, v.len(), &dev()).unwrap()
}

#[test]
fn graph_scorers_overfit_a_tiny_batch() {
    let b = GraphBatch::random(&[3, 5, 2, 6, 4, 1, 5, 3], 128, 11, &dev()).unwrap();
    let y = labels(&[1., 0., 0., 1., 1., 0., 1., 0.]);
    let run = |name: &str, vm: &VarMap, net: &dyn GraphScorer| {
        let (a, z) = overfit(vm, 1e-3, 300, &|| ops3d::bce_with_logits(&net.logits(&b)?, &y));
        eprintln!("{name}: loss {a} -> {z}");
    };
    let vm = VarMap::new();
    let net = G2N2::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &G2N2Config::default()).unwrap();
    run("g2n2", &vm, &net);
    let vm = VarMap::new();
    let net = NoMsg::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &NoMsgConfig::default()).unwrap();
    run("nomsg", &vm, &net);
    let vm = VarMap::new();
    let net = Fcn::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &FcnConfig::default()).unwrap();
    run("fcn", &vm, &net);
    let vm = VarMap::new();
    let net = Gcn::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &GcnConfig::default()).unwrap();
    run("gcn", &vm, &net);
}

#[test]
fn gsp_overfits_a_tiny_batch() {
    let grids = SparseGrid::batch_tensor(&random_grids(4, 0.03, 5), &dev()).unwrap();
    let y = labels(&[1., 0., 0., 1.]);
    let vm = VarMap::new();
    let net = Gsp::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &GspConfig::default()).unwrap();
    let (a, z) = overfit(&vm, 1e-3, 200, &|| ops3d::bce_with_logits(&net.forward(&grids)?, &y));
    eprintln!("gsp: loss {a} -> {z}");
}

#[test]
fn autoencoder_overfits_one_grid() {
    let grids = SparseGrid::batch_tensor(&random_grids(1, 0.10, 6), &dev()).unwrap();
    let vm = VarMap::new();
    let net = VoxelAutoencoder::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &AutoencoderConfig::default()).unwrap();
    let (a, z) = overfit(&vm, 3e-3, 200, &|| net.loss(&grids));
    eprintln!("autoencoder: loss {a} -> {z}");
}

#[test]
fn shape_completion_overfits_one_pair() {
    let complete = random_grids(1, 0.10, 7).remove(0);
    let partial = SparseGrid { occupied: complete.occupied.iter().copied().filter(|i| i % 3 != 0).collect() };
    let p = SparseGrid::batch_tensor(&[partial], &dev()).unwrap();
    let c = SparseGrid::batch_tensor(&[complete], &dev()).unwrap();
    let vm = VarMap::new();
    let net = ShapeCompletion::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &ShapeCompletionConfig::default()).unwrap();
    let (a, z) = overfit(&vm, 3e-3, 200, &|| net.loss(&p, &c));
    eprintln!("shape completion: loss {a} -> {z}");
}

#[test]
fn sparse_encoder_equals_dense_trunk() {
    let vm = VarMap::new();
    let trunk = ConvTrunk::new(VarBuilder::from_varmap(&vm, DType::F32, &dev())).unwrap();
    let mut grids = random_grids(5, 0.04, 8);
    grids.push(SparseGrid::default()); // empty
    grids.push(SparseGrid { occupied: vec![0, 31, 32 * 32 * 32 - 1] }); // corners
    let dense = trunk.forward(&SparseGrid::batch_tensor(&grids, &dev()).unwrap()).unwrap();
    let mut enc = SparseEncoder::new(&trunk).unwrap();
    enc.chunk = 3; // exercise chunking
    let sparse = enc.encode(&grids).unwrap();
    let diff = (dense - sparse).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
    assert!(diff < 1e-4, "max abs diff {diff}");
}

#[test]
fn gsp_and_autoencoder_sparse_paths_equal_dense_with_gradients() {
    let grids = random_grids(3, 0.04, 13);
    let x = SparseGrid::batch_tensor(&grids, &dev()).unwrap();
    let y = labels(&[1., 0., 1.]);
    let vm = VarMap::new();
    let gsp = Gsp::new(crate::init::SeededInit::var_builder(&vm, 11, &dev()), &GspConfig::default()).unwrap();
    let (dense, sparse) = (gsp.forward(&x).unwrap(), gsp.forward_sparse(&grids).unwrap());
    let diff = (&dense - &sparse).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
    assert!(diff < 1e-4, "gsp logits differ by {diff}");
    let gd = ops3d::bce_with_logits(&dense, &y).unwrap().backward().unwrap();
    let gs = ops3d::bce_with_logits(&sparse, &y).unwrap().backward().unwrap();
    assert_grads_match(&vm, &gd, &gs, 1e-4);
    let vm = VarMap::new();
    let ae = VoxelAutoencoder::new(crate::init::SeededInit::var_builder(&vm, 11, &dev()), &AutoencoderConfig::default()).unwrap();
    let (dense, sparse) = (ae.loss(&x).unwrap(), ae.loss_sparse(&grids).unwrap());
    let (a, b) = (dense.to_scalar::<f32>().unwrap(), sparse.to_scalar::<f32>().unwrap());
    assert!((a - b).abs() < 1e-5, "autoencoder loss {a} vs {b}");
    assert_grads_match(&vm, &dense.backward().unwrap(), &sparse.backward().unwrap(), 1e-4);
}

#[test]
fn save_then_load_gives_identical_outputs() {
    let (_dir_scratch, dir) = tmp("roundtrip");
    let b = GraphBatch::random(&[4, 2, 6], 128, 12, &dev()).unwrap();
    let prov = Provenance { training_examples: 3, epochs: 1, seed: 9, command: "test".into(), git_commit: "abc".into(), ..Default::default() };
    fn check<N: Network + GraphScorer>(dir: &std::path::Path, cfg: N::Config, b: &GraphBatch, prov: &Provenance) {
        let vm = VarMap::new();
        let net = N::build(VarBuilder::from_varmap(&vm, DType::F32, &Device::Cpu), &cfg).unwrap();
        let path = dir.join(format!("{}.safetensors", N::KIND));
        checkpoint::save::<N>(&vm, &cfg, prov, &path).unwrap();
        let (loaded, vm2, side) = checkpoint::load::<N>(&path, &Device::Cpu).unwrap();
        assert_eq!(side.provenance.seed, 9);
        assert_eq!(checkpoint::parameter_count(&vm), checkpoint::parameter_count(&vm2));
        let a: Vec<f32> = net.logits(b).unwrap().to_vec1().unwrap();
        let c: Vec<f32> = loaded.logits(b).unwrap().to_vec1().unwrap();
        assert_eq!(a, c, "{}", N::KIND);
        // For inference: the same checks and the same outputs, over plain tensors.
        let (frozen, _) = checkpoint::load_frozen::<N>(&path, &Device::Cpu).unwrap();
        let f: Vec<f32> = frozen.logits(b).unwrap().to_vec1().unwrap();
        assert_eq!(a, f, "{} frozen", N::KIND);
    }
    check::<G2N2>(&dir, G2N2Config::default(), &b, &prov);
    check::<NoMsg>(&dir, NoMsgConfig::default(), &b, &prov);
    check::<Fcn>(&dir, FcnConfig::default(), &b, &prov);
    check::<Gcn>(&dir, GcnConfig::default(), &b, &prov);
    // A conv network too.
    let vm = VarMap::new();
    let gsp = Gsp::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &GspConfig::default()).unwrap();
    let path = dir.join("gsp.safetensors");
    checkpoint::save::<Gsp>(&vm, &GspConfig::default(), &prov, &path).unwrap();
    let (gsp2, _, _) = checkpoint::load::<Gsp>(&path, &dev()).unwrap();
    let (gsp3, _) = checkpoint::load_frozen::<Gsp>(&path, &dev()).unwrap();
    let g = SparseGrid::batch_tensor(&random_grids(2, 0.03, 1), &dev()).unwrap();
    assert_eq!(gsp.score(&g).unwrap(), gsp2.score(&g).unwrap());
    assert_eq!(gsp.score(&g).unwrap(), gsp3.score(&g).unwrap());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_weight_files_are_clear_errors() {
    let (_dir_scratch, dir) = tmp("bad");
    let small = G2N2Config { hidden: 16, head_hidden: 8, ..Default::default() };
    let vm = VarMap::new();
    G2N2::new(VarBuilder::from_varmap(&vm, DType::F32, &dev()), &small).unwrap();
    let path = dir.join("g2n2.safetensors");
    checkpoint::save::<G2N2>(&vm, &small, &Provenance::default(), &path).unwrap();
    // Wrong shape: a network of another width asks for the same names.
    let vm_big = VarMap::new();
    G2N2::new(VarBuilder::from_varmap(&vm_big, DType::F32, &dev()), &G2N2Config::default()).unwrap();
    let err = checkpoint::load_into(&vm_big, &path, &dev()).unwrap_err();
    assert!(matches!(err, WeightsError::Shape { .. }), "{err}");
    assert!(err.to_string().contains("g2n2.safetensors"), "{err}");
    // Another network's weights.
    let err = checkpoint::load::<Gcn>(&path, &dev()).err().unwrap();
    assert!(matches!(err, WeightsError::Sidecar { .. }) && err.to_string().contains("g2n2"), "{err}");
    assert!(matches!(checkpoint::load_frozen::<Gcn>(&path, &dev()).err().unwrap(), WeightsError::Sidecar { .. }));
    // Corrupt: truncated file.
    let bytes = std::fs::read(&path).unwrap();
    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    let err = checkpoint::load::<G2N2>(&path, &dev()).err().unwrap();
    assert!(matches!(err, WeightsError::Corrupt { .. }), "{err}");
    assert!(err.to_string().contains("g2n2.safetensors"), "{err}");
    // Garbage.
    std::fs::write(&path, b"not a tensor file").unwrap();
    assert!(matches!(checkpoint::load::<G2N2>(&path, &dev()).err().unwrap(), WeightsError::Corrupt { .. }));
    // Missing file.
    let err = checkpoint::load_into(&vm, &dir.join("nope.safetensors"), &dev()).unwrap_err();
    assert!(matches!(err, WeightsError::Io { .. }) && err.to_string().contains("nope.safetensors"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn parameter_counts_are_as_designed() {
    let count = |f: &dyn Fn(VarBuilder)| {
        let vm = VarMap::new();
        f(VarBuilder::from_varmap(&vm, DType::F32, &dev()));
        checkpoint::parameter_count(&vm)
    };
    let trunk = count(&|vb| {
        ConvTrunk::new(vb).unwrap();
    });
    // conv1 32*125+32, conv2 32*32*27+32, fc 6912*128+128.
    assert_eq!(trunk, 4032 + 27680 + 884864);
    let g = count(&|vb| {
        G2N2::new(vb, &G2N2Config::default()).unwrap();
    });
    eprintln!("trunk {trunk}, g2n2 {g}");
    assert!(g > 3_000_000 && g < 5_000_000, "{g}");
}
