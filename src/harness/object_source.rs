//! Where a run's objects come from: the shipped library or another folder (`--objects`),
//! loaded by scenario, and recorded in run.json relative to the shipped library when it is
//! the shipped one, so a run folder resumes from any clone.
use crate::objects::ObjectKind;
use crate::sim::scenario::Scenario;
use anyhow::{Context, Result};
use std::path::PathBuf;

/// An object library root holding blocks/ and novel/ folders of URDF files.
#[derive(Clone, Debug, Default)]
pub struct ObjectSource {
    /// The library root; None: the shipped `objects/`.
    pub root: Option<PathBuf>,
}

impl ObjectSource {
    /// The set folder as recorded in run manifests.
    pub fn manifest_dir(&self, scenario: Scenario) -> PathBuf {
        match &self.root {
            None => PathBuf::from("objects").join(scenario.object_set()),
            Some(root) => std::path::absolute(root).unwrap_or_else(|_| root.clone()).join(scenario.object_set()),
        }
    }

    /// The kinds of the scenario's object set.
    pub fn load(&self, scenario: Scenario) -> Result<Vec<ObjectKind>> {
        let root = self.root.clone().unwrap_or_else(crate::objects::library_dir);
        let dir = root.join(scenario.object_set());
        crate::objects::load_set(&dir).with_context(|| format!("loading the '{}' object set (--objects)", scenario.object_set()))
    }
}
