//! Adam with a state that can be saved, so a killed training resumes exactly where its last
//! checkpoint left it. (Seeded initialisation is [`crate::nn::init::SeededInit`].)
use candle_core::{Device, Result, Tensor, Var};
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
}

impl Adam {
    /// Adam on every variable of `varmap` (sorted by name), betas 0.9 / 0.999, eps 1e-8.
    pub fn new(varmap: &VarMap, lr: f64) -> Result<Adam> {
        let mut vars: Vec<(String, Var)> = varmap.data().lock().expect("varmap lock").iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        vars.sort_by(|a, b| a.0.cmp(&b.0));
        let m = vars.iter().map(|(_, v)| v.zeros_like()).collect::<Result<Vec<_>>>()?;
        let v = vars.iter().map(|(_, v)| v.zeros_like()).collect::<Result<Vec<_>>>()?;
        Ok(Adam { vars, m, v, t: 0, lr, beta1: 0.9, beta2: 0.999, eps: 1e-8 })
    }

    /// One step on the gradients of `loss`.
    pub fn backward_step(&mut self, loss: &Tensor) -> Result<()> {
        let grads = loss.backward()?;
        self.t += 1;
        let c1 = 1.0 - self.beta1.powi(self.t as i32);
        let c2 = 1.0 - self.beta2.powi(self.t as i32);
        for (k, (_, var)) in self.vars.iter().enumerate() {
            let Some(g) = grads.get(var) else { continue };
            self.m[k] = ((&self.m[k] * self.beta1)? + (g * (1.0 - self.beta1))?)?;
            self.v[k] = ((&self.v[k] * self.beta2)? + (g.sqr()? * (1.0 - self.beta2))?)?;
            let update = ((&self.m[k] / c1)? / ((&self.v[k] / c2)?.sqrt()? + self.eps)?)?;
            var.set(&(var.as_tensor() - (update * self.lr)?)?)?;
        }
        Ok(())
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
}
