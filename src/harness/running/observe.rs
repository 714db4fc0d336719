//! `clutterbench observe`: one trial's observation written exactly as an external planner
//! receives it (docs/planner-protocol.md), for developing a planner offline.
use super::split::TrialSeeds;
use crate::objects::ObjectKind;
use crate::planner::{protocol, TrialInfo};
use crate::sim::camera::CameraConfig;
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use anyhow::{Context, Result};
use std::path::{Path, PathBuf};

/// Which trial, as `run` would meet it.
pub struct ObservationRequest {
    /// Scenario.
    pub scenario: Scenario,
    /// Split and base seed, as `run`'s.
    pub seeds: TrialSeeds,
    /// Trial index.
    pub trial: u64,
    /// Candidates per target instance (the message's budget).
    pub candidates: usize,
    /// The scenario's object kinds.
    pub kinds: Vec<ObjectKind>,
    /// Camera.
    pub camera: CameraConfig,
}

/// What was written.
pub struct WrittenObservation {
    /// The trial's scene seed.
    pub seed: u64,
    /// Target instances in the scene.
    pub targets: usize,
    /// Instances the camera saw.
    pub instances: usize,
    /// `OUT/observation.msg`.
    pub path: PathBuf,
    /// Its size.
    pub bytes: usize,
}

/// Builds and settles the trial's scene, renders it and writes `out/observation.msg`.
pub fn write_observation(req: ObservationRequest, out: &Path) -> Result<WrittenObservation> {
    let seed = req.seeds.trial(req.scenario, req.trial);
    let scene = Scene::build(req.scenario, seed, req.kinds, &SettleConfig::default())?;
    let mut rehearsal = crate::sim::rehearsal::Rehearsal::new(&scene, Default::default())?;
    let (_, obs) = scene.observe(rehearsal.data_mut(), &req.camera)?;
    let info = TrialInfo { scenario: req.scenario.name(), index: req.trial, seed };
    let bytes = protocol::plan_message(&obs, &info, req.candidates);
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let path = out.join("observation.msg");
    crate::report::write_atomic(&path, &bytes)?;
    Ok(WrittenObservation { seed, targets: obs.target_instances.len(), instances: obs.clouds.len(), path, bytes: bytes.len() })
}
