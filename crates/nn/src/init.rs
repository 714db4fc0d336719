//! Seeded weight initialisation. candle's CPU random generator cannot be seeded, so
//! [`SeededInit`] is a VarBuilder backend that draws each new variable from its init hint with
//! a stream of our own, derived from (seed, variable name): the same seed gives the same
//! network whatever the build order.
use candle_core::{DType, Device, Result, Shape, Tensor, Var};
use candle_nn::{Init, VarBuilder, VarMap};
use geometry::rng;
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// A VarBuilder backend over a VarMap whose new variables are drawn from seeded streams.
pub struct SeededInit {
    varmap: VarMap,
    seed: u64,
}

impl SeededInit {
    /// A builder that creates variables in `varmap` from `seed`.
    pub fn var_builder(varmap: &VarMap, seed: u64, dev: &Device) -> VarBuilder<'static> {
        VarBuilder::from_backend(Box::new(SeededInit { varmap: varmap.clone(), seed }), DType::F32, dev.clone())
    }
}

impl candle_nn::var_builder::SimpleBackend for SeededInit {
    fn get(&self, s: Shape, name: &str, h: Init, dtype: DType, dev: &Device) -> Result<Tensor> {
        let mut data = self.varmap.data().lock().expect("varmap lock");
        if let Some(v) = data.get(name) {
            if v.shape() != &s {
                candle_core::bail!("variable {name}: shape {:?} requested, {:?} exists", s.dims(), v.dims());
            }
            return Ok(v.as_tensor().clone());
        }
        let n = s.elem_count();
        let mut r = rng::stream(rng::derive(self.seed, name));
        let values: Vec<f32> = match h {
            Init::Const(c) => vec![c as f32; n],
            Init::Uniform { lo, up } => (0..n).map(|_| r.gen_range(lo..up) as f32).collect(),
            Init::Randn { mean, stdev } => {
                let d = Normal::new(mean, stdev).map_err(|e| candle_core::Error::Msg(format!("variable {name}: {e}")))?;
                (0..n).map(|_| d.sample(&mut r) as f32).collect()
            }
            other => candle_core::bail!("variable {name}: init {other:?} has no seeded version here"),
        };
        let var = Var::from_tensor(&Tensor::from_vec(values, s, dev)?.to_dtype(dtype)?)?;
        let t = var.as_tensor().clone();
        data.insert(name.to_string(), var);
        Ok(t)
    }

    fn get_unchecked(&self, name: &str, _dtype: DType, _dev: &Device) -> Result<Tensor> {
        candle_core::bail!("variable {name}: a seeded builder creates variables from their shape; use get")
    }

    fn contains_tensor(&self, name: &str) -> bool {
        self.varmap.data().lock().expect("varmap lock").contains_key(name)
    }
}
