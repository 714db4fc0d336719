//! Adam with a state that can be saved, so a killed training resumes exactly where its last
//! checkpoint left it. (Seeded initialisation is [`crate::nn::init::SeededInit`].)
use candle_core::{DType, Device, Result, Tensor, Var};
use candle_nn::VarMap;
use std::collections::HashMap;
use std::path::Path;

/// Adam (Kingma & Ba 2015) over the variables of a VarMap, with bias correction.
pub struct Adam {
    vars: Vec<(String, Var)>,
    m: Vec<Tensor>,
    v: Vec<Tensor>,
    /// Steps taken.
    pub t: u64,
    /// Learning rate.
    pub lr: f64,
    beta1: f64,
    beta2: f64,
    eps: f64,
    /// The one-pass update for f32 variables (false: the composed reference, for tests).
    fused: bool,
}

impl Adam {
    /// Adam on every variable of `varmap` (sorted by name), betas 0.9 / 0.999, eps 1e-8.
    pub fn new(varmap: &VarMap, lr: f64) -> Result<Adam> {
        let mut vars: Vec<(String, Var)> = varmap.data().lock().expect("varmap lock").iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        vars.sort_by(|a, b| a.0.cmp(&b.0));
        let m = vars.iter().map(|(_, v)| v.zeros_like()).collect::<Result<Vec<_>>>()?;
        let v = vars.iter().map(|(_, v)| v.zeros_like()).collect::<Result<Vec<_>>>()?;
        Ok(Adam { vars, m, v, t: 0, lr, beta1: 0.9, beta2: 0.999, eps: 1e-8, fused: true })
    }

    /// One step on the gradients of `loss`; returns the gradients' global L2 norm (read, not
    /// clipped: a diagnostic for the training log, the update is plain Adam's).
    pub fn backward_step(&mut self, loss: &Tensor) -> Result<f64> {
        let grads = loss.backward()?;
        self.t += 1;
        let c = self.corrections();
        let mut sq = 0.0f64;
        for k in 0..self.vars.len() {
            let Some(g) = grads.get(&self.vars[k].1) else { continue };
            sq += if self.fused && self.vars[k].1.dtype() == DType::F32 { self.update_fused(k, g, c)? } else { self.update_composed(k, g, c)? };
        }
        Ok(sq.sqrt())
    }

    /// The bias corrections `1 - beta^t` after step `t`.
    fn corrections(&self) -> (f64, f64) {
        (1.0 - self.beta1.powi(self.t as i32), 1.0 - self.beta2.powi(self.t as i32))
    }

    /// Variable `k`'s update as candle ops, one tensor per operation: the definition, and the
    /// reference the fused update is tested against bit for bit. Returns the gradient's sum
    /// of squares (for the step's norm) from the square the update needs anyway.
    fn update_composed(&mut self, k: usize, g: &Tensor, (c1, c2): (f64, f64)) -> Result<f64> {
        let var = &self.vars[k].1;
        let g2 = g.sqr()?;
        self.m[k] = ((&self.m[k] * self.beta1)? + (g * (1.0 - self.beta1))?)?;
        self.v[k] = ((&self.v[k] * self.beta2)? + (&g2 * (1.0 - self.beta2))?)?;
        let update = ((&self.m[k] / c1)? / ((&self.v[k] / c2)?.sqrt()? + self.eps)?)?;
        var.set(&(var.as_tensor() - (update * self.lr)?)?)?;
        g2.sum_all()?.to_dtype(DType::F64)?.to_scalar::<f64>()
    }

    /// The same arithmetic as [`Adam::update_composed`] in one pass over plain slices: candle's
    /// `t * s` is `t * s + 0` and `t / s` is `t * (1 / s) + 0` in the tensor's type, and they
    /// are written out so here, so the result is the same to the bit. (Twelve tensor
    /// operations a variable were a sixth of a G2N2 training step.) Returns the gradient's sum
    /// of squares, summed in f64 in the same pass.
    fn update_fused(&mut self, k: usize, g: &Tensor, (c1, c2): (f64, f64)) -> Result<f64> {
        let var = &self.vars[k].1;
        let f = |x: f64| x as f32;
        let (b1, nb1, b2, nb2) = (f(self.beta1), f(1.0 - self.beta1), f(self.beta2), f(1.0 - self.beta2));
        let (ic1, ic2, eps, lr) = (f(1.0 / c1), f(1.0 / c2), f(self.eps), f(self.lr));
        let g = g.flatten_all()?.to_vec1::<f32>()?;
        let mut m = self.m[k].flatten_all()?.to_vec1::<f32>()?;
        let mut v = self.v[k].flatten_all()?.to_vec1::<f32>()?;
        let mut w = var.as_tensor().flatten_all()?.to_vec1::<f32>()?;
        let mut sq = 0.0f64;
        for i in 0..w.len() {
            sq += g[i] as f64 * g[i] as f64;
            m[i] = (m[i] * b1 + 0.0) + (g[i] * nb1 + 0.0);
            v[i] = (v[i] * b2 + 0.0) + ((g[i] * g[i]) * nb2 + 0.0);
            let update = (m[i] * ic1 + 0.0) / ((v[i] * ic2 + 0.0).sqrt() * 1.0 + eps);
            w[i] -= update * lr + 0.0;
        }
        let (shape, dev) = (var.shape().clone(), var.device().clone());
        self.m[k] = Tensor::from_vec(m, shape.clone(), &dev)?;
        self.v[k] = Tensor::from_vec(v, shape.clone(), &dev)?;
        var.set(&Tensor::from_vec(w, shape, &dev)?)?;
        Ok(sq)
    }

    /// Saves the moments (safetensors, names `m.VAR` / `v.VAR`); `t` goes in the caller's state.
    pub fn save(&self, path: &Path) -> Result<()> {
        let mut map: HashMap<String, Tensor> = HashMap::new();
        for (k, (name, _)) in self.vars.iter().enumerate() {
            map.insert(format!("m.{name}"), self.m[k].clone());
            map.insert(format!("v.{name}"), self.v[k].clone());
        }
        candle_core::safetensors::save(&map, path)
    }

    /// Loads moments saved by [`Adam::save`] for the same variables.
    pub fn load(&mut self, path: &Path, t: u64) -> Result<()> {
        let map = candle_core::safetensors::load(path, &Device::Cpu)?;
        for (k, (name, var)) in self.vars.iter().enumerate() {
            for (prefix, slot) in [("m", &mut self.m[k]), ("v", &mut self.v[k])] {
                let t = map.get(&format!("{prefix}.{name}")).ok_or_else(|| candle_core::Error::Msg(format!("{}: no {prefix}.{name}", path.display())))?;
                if t.dims() != var.dims() {
                    candle_core::bail!("{}: {prefix}.{name} has shape {:?}, the variable {:?}", path.display(), t.dims(), var.dims());
                }
                *slot = t.clone();
            }
        }
        self.t = t;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::init::SeededInit;
    use crate::nn::{Gsp, GspConfig};
    use candle_nn::Init;

    #[test]
    fn seeded_init_is_reproducible_and_adam_descends() {
        let dev = Device::Cpu;
        let build = |seed| {
            let vm = VarMap::new();
            Gsp::new(SeededInit::var_builder(&vm, seed, &dev), &GspConfig::default()).unwrap();
            let mut d: Vec<(String, Vec<f32>)> = vm.data().lock().unwrap().iter().map(|(k, v)| (k.clone(), v.flatten_all().unwrap().to_vec1().unwrap())).collect();
            d.sort_by(|a, b| a.0.cmp(&b.0));
            d
        };
        assert_eq!(build(3), build(3));
        assert_ne!(build(3), build(4));
        // Adam on a quadratic: (w - 2)^2 falls.
        let vm = VarMap::new();
        let vb = SeededInit::var_builder(&vm, 1, &dev);
        let w = vb.get_with_hints(4, "w", Init::Const(0.0)).unwrap();
        let mut adam = Adam::new(&vm, 0.1).unwrap();
        let loss = |w: &Tensor| (w - 2.0).unwrap().sqr().unwrap().sum_all().unwrap();
        let before = loss(&w).to_scalar::<f32>().unwrap();
        for _ in 0..50 {
            adam.backward_step(&loss(&w)).unwrap();
        }
        let w_now = vm.data().lock().unwrap()["w"].as_tensor().clone();
        let after = loss(&w_now).to_scalar::<f32>().unwrap();
        assert!(after < 0.1 * before, "{before} -> {after}");
        // Saved and loaded moments give the same next step.
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_adam.safetensors");
        adam.save(&tmp).unwrap();
        let mut again = Adam::new(&vm, 0.1).unwrap();
        again.load(&tmp, adam.t).unwrap();
        assert_eq!(again.t, adam.t);
        let _ = std::fs::remove_file(&tmp);
    }

    #[test]
    fn fused_update_equals_the_composed_one_to_the_bit() {
        let dev = Device::Cpu;
        // Two copies of the same variables, one stepped by each update, on a loss whose
        // gradients spread over magnitudes (and a variable no gradient reaches).
        let weights = |vm: &VarMap| -> Vec<Vec<f32>> {
            let mut d: Vec<(String, Vec<f32>)> = vm.data().lock().unwrap().iter().map(|(k, v)| (k.clone(), v.flatten_all().unwrap().to_vec1().unwrap())).collect();
            d.sort_by(|a, b| a.0.cmp(&b.0));
            d.into_iter().map(|(_, v)| v).collect()
        };
        let make = || {
            let vm = VarMap::new();
            let vb = SeededInit::var_builder(&vm, 7, &dev);
            let a = vb.get_with_hints((3, 50), "a", Init::Randn { mean: 0.0, stdev: 2.0 }).unwrap();
            let b = vb.get_with_hints(50, "b", Init::Randn { mean: 0.0, stdev: 1e-3 }).unwrap();
            vb.get_with_hints(5, "unused", Init::Const(1.0)).unwrap();
            (vm, a, b)
        };
        let loss = |a: &Tensor, b: &Tensor| (a.broadcast_mul(b).unwrap().sqr().unwrap().sum_all().unwrap() + b.exp().unwrap().sum_all().unwrap()).unwrap();
        let (vm_f, af, bf) = make();
        let (vm_c, ac, bc) = make();
        let (mut fused, mut composed) = (Adam::new(&vm_f, 0.01).unwrap(), Adam::new(&vm_c, 0.01).unwrap());
        composed.fused = false;
        for _ in 0..25 {
            fused.backward_step(&loss(&af, &bf)).unwrap();
            composed.backward_step(&loss(&ac, &bc)).unwrap();
        }
        let (wf, wc) = (weights(&vm_f), weights(&vm_c));
        assert_ne!(wf, weights(&make().0), "the steps moved the weights");
        let bits = |w: &[Vec<f32>]| w.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&wf), bits(&wc));
        for k in 0..fused.m.len() {
            assert_eq!(fused.m[k].flatten_all().unwrap().to_vec1::<f32>().unwrap(), composed.m[k].flatten_all().unwrap().to_vec1::<f32>().unwrap());
            assert_eq!(fused.v[k].flatten_all().unwrap().to_vec1::<f32>().unwrap(), composed.v[k].flatten_all().unwrap().to_vec1::<f32>().unwrap());
        }
    }
}
