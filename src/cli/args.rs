//! Flag groups several commands share: where objects come from, the camera, the collision
//! reflex, the training world, one scene.
use crate::harness::running::object_source::ObjectSource;
use crate::objects::ObjectKind;
use crate::sim::camera::CameraConfig;
use crate::sim::depth_noise::DepthNoise;
use crate::sim::reflex::{ReflexConfig, ReflexThresholds};
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// Where objects come from.
#[derive(Args, Debug, Clone)]
pub struct ObjectArgs {
    /// Object library root holding blocks/ and novel/ folders of URDF files; for the
    /// custom-normal, custom-medium and custom-dense scenarios, your own set: one URDF, or
    /// one subfolder holding a URDF and its meshes, per kind (README: your own objects).
    /// `collect` and the training commands work on blocks/, or on the set DIR names when it
    /// is a set folder (objects/household: the 6gn baseline's training objects).
    #[arg(long, value_name = "DIR")]
    pub objects: Option<PathBuf>,
    /// Only this kind is ever the target (default: drawn from every kind on the table).
    #[arg(long, value_name = "KIND")]
    pub target_kind: Option<String>,
    /// Refuse a non-convex collision mesh instead of decomposing it into convex parts.
    #[arg(long)]
    pub exact_collision: bool,
}

impl ObjectArgs {
    pub(super) fn source(&self) -> ObjectSource {
        let load = crate::objects::LoadOptions { exact_collision: self.exact_collision };
        ObjectSource { root: self.objects.clone(), target_kind: self.target_kind.clone(), load }
    }

    pub(super) fn load(&self, scenario: Scenario) -> Result<Vec<ObjectKind>> {
        self.source().load(scenario)
    }
}

/// Camera flags.
#[derive(Args, Debug, Clone)]
pub struct CameraArgs {
    /// Image width in pixels.
    #[arg(long, default_value_t = CameraConfig::default().width as u32, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = CameraConfig::default().height as u32, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub height: u32,
    /// Add depth noise (Gaussian growing with z^2, plus dropout at depth edges): the same as
    /// --noise-model d415.
    #[arg(long, conflicts_with = "noise_model")]
    pub noise: bool,
    /// Depth-noise model: none, d415 (as --noise) or giga (Dex-Net / GIGA: the image scaled by
    /// one Gamma(1000, 0.001) factor, plus spatially correlated noise of 5 mm).
    #[arg(long, value_name = "MODEL", value_parser = |s: &str| DepthNoise::by_name(s).map(NoiseArg).map_err(|e| e.to_string()))]
    pub noise_model: Option<NoiseArg>,
}

/// A parsed --noise-model (None: no noise).
#[derive(Clone, Debug)]
pub struct NoiseArg(Option<DepthNoise>);

impl CameraArgs {
    pub(super) fn config(&self) -> CameraConfig {
        let noise = match &self.noise_model {
            Some(NoiseArg(model)) => *model,
            None => self.noise.then(|| DepthNoise::D415(Default::default())),
        };
        CameraConfig { width: self.width as usize, height: self.height as usize, noise, ..CameraConfig::default() }
    }
}

/// The collision reflex's flags (`run`).
#[derive(Args, Debug, Clone)]
pub struct ReflexArgs {
    /// Turn the collision reflex off: the arm presses on through any contact (for comparison
    /// with runs made before the reflex; not the real robot).
    #[arg(long)]
    pub no_reflex: bool,
    /// Reflex thresholds on the external torque of joints 1-7, Nm (libfranka's defaults).
    #[arg(long, value_name = "T1,...,T7", value_delimiter = ',', num_args = 7, default_values_t = ReflexThresholds::default().joint_torque_nm)]
    pub reflex_joint_nm: Vec<f64>,
    /// Reflex thresholds on the end-effector wrench: force x, y, z (N), then torque x, y, z (Nm).
    #[arg(long, value_name = "FX,FY,FZ,TX,TY,TZ", value_delimiter = ',', num_args = 6, default_values_t = { let t = ReflexThresholds::default(); [t.force_n, t.torque_nm].concat() })]
    pub reflex_wrench: Vec<f64>,
}

impl ReflexArgs {
    pub(super) fn config(&self) -> Result<ReflexConfig> {
        let positive = |v: &[f64], flag: &str| -> Result<()> {
            match v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                Some(x) => anyhow::bail!("--{flag}: every threshold must be a positive number of Nm or N, got {x}"),
                None => Ok(()),
            }
        };
        positive(&self.reflex_joint_nm, "reflex-joint-nm")?;
        positive(&self.reflex_wrench, "reflex-wrench")?;
        let w = &self.reflex_wrench;
        let thresholds = ReflexThresholds { joint_torque_nm: std::array::from_fn(|i| self.reflex_joint_nm[i]), force_n: [w[0], w[1], w[2]], torque_nm: [w[3], w[4], w[5]] };
        Ok(ReflexConfig { enabled: !self.no_reflex, thresholds })
    }
}

/// The training blocks and the camera: what collection, training and evaluation share (a
/// dataset is regenerated in the world it was collected in).
#[derive(Args, Debug, Clone)]
pub struct TrainingWorldArgs {
    #[command(flatten)]
    pub objects: ObjectArgs,
    #[command(flatten)]
    pub camera: CameraArgs,
}

impl TrainingWorldArgs {
    pub(super) fn blocks(&self) -> Result<Vec<ObjectKind>> {
        self.objects.source().training_kinds()
    }

    pub(super) fn world(&self) -> crate::dataset::arrangement::World {
        crate::dataset::arrangement::World { camera: self.camera.config(), settle: SettleConfig::default(), exec: Default::default() }
    }
}

/// One scene: which, from which seed, written where.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// Scenario name (see `clutterbench scenarios`).
    #[arg(long)]
    pub scenario: Scenario,
    /// Scene seed.
    #[arg(long)]
    pub seed: u64,
    /// Output folder (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub objects: ObjectArgs,
    #[command(flatten)]
    pub camera: CameraArgs,
}

impl SceneArgs {
    pub(super) fn build(&self) -> Result<Scene> {
        Scene::build(self.scenario, self.seed, self.objects.load(self.scenario)?, &SettleConfig::default())
    }
}
