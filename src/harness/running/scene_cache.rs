//! Settled scenes shared by the pairs of a suite. Paired trials meet the same scene (trial
//! seeds depend only on scenario, base seed and index), so a suite settles each scene once,
//! the first time a planner meets it, and every later planner starts from that settled state
//! restored ([`Scene::restore_population`]): the same model, qpos, controls, target and
//! settling record, hence the same observation and the same physics as a scene settled again.
//! A scene whose settling failed (a [`SimError`]) fails the same way for every planner.
//!
//! The cache lives in memory for one `suite` command: every pair of a suite shares its
//! settling rules and, per scenario, its object set, so (scenario, seed) is the whole key.
//! A resumed suite settles again what it meets first.
use crate::objects::ObjectKind;
use crate::sim::error::SimError;
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig, SettleStats};
use anyhow::Result;
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// What settling one scene gave.
enum Settled {
    /// At rest (or re-dropped to rest): the state to restore.
    Ok { qpos: Vec<f64>, target_kind: String, target_instances: Vec<usize>, stats: SettleStats },
    /// The simulation failed.
    Failed(SimError),
}

/// Settled scenes by (scenario, seed).
#[derive(Default)]
pub struct SceneCache {
    scenes: Mutex<HashMap<(Scenario, u64), Arc<Settled>>>,
    /// Scenes restored for a later planner.
    restored: AtomicUsize,
}

impl SceneCache {
    fn scenes(&self) -> Result<MutexGuard<'_, HashMap<(Scenario, u64), Arc<Settled>>>> {
        self.scenes.lock().map_err(|_| anyhow::anyhow!("a worker panicked"))
    }

    /// The scene of `scenario` and `seed`: settled now if no pair met it before, else restored.
    pub fn scene(&self, scenario: Scenario, seed: u64, kinds: &[ObjectKind], settle: &SettleConfig) -> Result<Scene> {
        let known = self.scenes()?.get(&(scenario, seed)).cloned();
        let Some(settled) = known else {
            let built = Scene::build(scenario, seed, kinds.to_vec(), settle);
            let entry = match &built {
                Ok(s) => Settled::Ok { qpos: s.settled_qpos.clone(), target_kind: s.target_kind_name().to_string(), target_instances: s.target_instances.clone(), stats: s.stats.clone() },
                Err(e) => match e.downcast_ref::<SimError>() {
                    Some(sim) => Settled::Failed(sim.clone()),
                    None => return built,
                },
            };
            self.scenes()?.insert((scenario, seed), Arc::new(entry));
            return built;
        };
        self.restored.fetch_add(1, Ordering::Relaxed);
        match &*settled {
            Settled::Ok { qpos, target_kind, target_instances, stats } => {
                let mut scene = Scene::restore_population(Scene::population(scenario, kinds.len()), seed, kinds.to_vec(), qpos, target_kind, target_instances.clone())?;
                scene.stats = stats.clone();
                Ok(scene)
            }
            Settled::Failed(e) => Err(e.clone().into()),
        }
    }

    /// (scenes settled, scenes restored) so far.
    pub fn counts(&self) -> (usize, usize) {
        let settled = self.scenes.lock().map(|s| s.len()).unwrap_or_default();
        (settled, self.restored.load(Ordering::Relaxed))
    }
}
