//! Training examples regenerated from a dataset folder. The dataset stores what costs physics
//! (settled states, labels); everything a network sees is a deterministic function of the
//! arrangement and the candidate, so it is rebuilt here: the scene from its seed (its settled
//! state checked bit for bit against the record), the observation (its hash checked against
//! the one labelled), then per candidate the grasp graph, and per visible object its partial
//! and complete object-centred grids.
use super::cache;
pub use super::items::{CloudExample, Examples, GraphExample, ObjectExample};
use crate::dataset::arrangement::World;
use crate::dataset::collect::rebuild;
use crate::dataset::store::{self, ArrangementRecord, CandidateRecord, DatasetManifest};
use crate::grasp::Grasp;
use crate::nn::bridge::sparse_grid as sparse;
use crate::nn::graspnet::CLOUD_POINTS;
use crate::objects::ObjectKind;
use crate::observation::Observation;
use crate::perception::cloud::{subsample_centred, SceneClouds};
use crate::perception::graph::GraspGraphs as PerceptionGraphs;
use crate::sim::ground_truth::complete_grid;
use crate::sim::scene::Scene;
use crate::voxel::OccupancyGrid;
use anyhow::{anyhow, bail, Context, Result};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

/// What to regenerate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Needs {
    /// Grasp graphs of the candidates.
    pub graphs: bool,
    /// Partial / complete object grids.
    pub objects: bool,
    /// Target clouds (6gn).
    pub clouds: bool,
}

impl Needs {
    /// Only the grasp graphs.
    pub const GRAPHS: Needs = Needs { graphs: true, objects: false, clouds: false };
}

/// A dataset read from disk.
pub struct DatasetFiles {
    /// Its folder.
    pub dir: std::path::PathBuf,
    /// Its manifest.
    pub manifest: DatasetManifest,
    /// Finished arrangements, by index.
    pub arrangements: Vec<ArrangementRecord>,
    /// Their candidates.
    pub candidates: Vec<CandidateRecord>,
}

impl DatasetFiles {
    /// Reads `dir` and checks that it was collected in `world` (the settings that decide the
    /// observation), naming what differs.
    pub fn read(dir: &Path, world: &World) -> Result<DatasetFiles> {
        let (manifest, mut arrangements, candidates) = store::read(dir)?;
        let want = serde_json::to_value(world)?;
        if manifest.world != want {
            let diffs = crate::provenance::differences(&manifest.world, &want);
            bail!("{} was collected with other world settings ({}); pass the camera flags it was collected with", dir.display(), diffs.join("; "));
        }
        if arrangements.is_empty() {
            bail!("{} holds no finished arrangement; run `clutterbench collect --out {}` first", dir.display(), dir.display());
        }
        arrangements.sort_by_key(|a| a.index);
        Ok(DatasetFiles { dir: dir.to_path_buf(), manifest, arrangements, candidates })
    }
}

/// The candidate's grasp as recorded.
pub fn grasp_of(c: &CandidateRecord) -> Grasp {
    let q = UnitQuaternion::from_quaternion(Quaternion::new(c.qw, c.qx, c.qy, c.qz));
    Grasp { pose: Isometry3::from_parts(Translation3::new(c.x, c.y, c.z), q), width: c.width }
}

/// One arrangement's examples from its scene and the observation that was labelled: every
/// candidate's grasp graph and every visible object's partial and complete grids.
pub fn examples_of(scene: &Scene, obs: &Observation, record: &ArrangementRecord, candidates: &[&CandidateRecord]) -> Result<Examples> {
    let mut out = Examples { arrangements: 1, ..Default::default() };
    let clouds = SceneClouds::from_observation(obs);
    let pairs: Vec<(Grasp, usize)> = candidates.iter().map(|c| (grasp_of(c), c.instance)).collect();
    let batch = PerceptionGraphs::build(&clouds, &pairs);
    for (g, c) in candidates.iter().enumerate() {
        let view = batch.graph(g);
        out.graphs.push(GraphExample {
            arrangement: record.index,
            n_objects: record.n_objects,
            sampler: c.sampler.clone(),
            label: c.label,
            nodes: (0..view.num_nodes()).map(|i| sparse(view.grid(i))).collect(),
            centres: (0..view.num_nodes()).map(|i| view.centre(i)).collect(),
        });
    }
    for cloud in &obs.clouds {
        let Some(partial) = OccupancyGrid::object_centred(&cloud.points) else { continue };
        let complete = complete_grid(scene, cloud.instance, partial.world_from_grid)?;
        out.objects.push(ObjectExample { arrangement: record.index, partial: sparse(&partial.cells), complete: sparse(&complete.cells) });
        if record.target_instances.contains(&cloud.instance) {
            let (mean, points) = subsample_centred(&cloud.points, CLOUD_POINTS, crate::rng::derive_index(record.seed, cloud.instance as u64));
            out.clouds.push(CloudExample { arrangement: record.index, instance: cloud.instance, mean, points });
        }
    }
    Ok(out)
}

/// One arrangement's examples: from the cache when it holds them under this record's key,
/// else rebuilt (settled state and observation checked against the record) and cached.
pub fn arrangement_examples(files: &DatasetFiles, world: &World, blocks: &[ObjectKind], record: &ArrangementRecord, candidates: &[&CandidateRecord]) -> Result<Examples> {
    let dir = cache::dir_of(&files.dir);
    let key = cache::key(&files.manifest.world, record, candidates)?;
    if let Some(ex) = cache::load(&dir, record.index, &key) {
        return Ok(ex);
    }
    let (scene, obs) = rebuild(&files.manifest.collect, world, blocks, record)?;
    let ex = examples_of(&scene, &obs, record, candidates)?;
    cache::store(&dir, record.index, &key, &ex)?;
    Ok(ex)
}

/// Caches the examples of an arrangement just collected into `dataset` (the scene and the
/// observation in hand, so nothing is rebuilt): `collect`'s hook.
pub fn cache_collected(dataset: &Path, world: &World, scene: &Scene, obs: &Observation, record: &ArrangementRecord, candidates: &[CandidateRecord]) -> Result<()> {
    let refs: Vec<&CandidateRecord> = candidates.iter().collect();
    let key = cache::key(&serde_json::to_value(world)?, record, &refs)?;
    cache::store(&cache::dir_of(dataset), record.index, &key, &examples_of(scene, obs, record, &refs)?)
}

/// Regenerates (or reads from the cache) the examples of the first `limit` arrangements (all
/// when `None`) with `jobs` worker threads. The result does not depend on `jobs`.
pub fn regenerate(files: &DatasetFiles, world: &World, blocks: &[ObjectKind], needs: Needs, limit: Option<usize>, jobs: usize) -> Result<Examples> {
    let mut by_arrangement: BTreeMap<usize, Vec<&CandidateRecord>> = BTreeMap::new();
    for c in &files.candidates {
        by_arrangement.entry(c.arrangement).or_default().push(c);
    }
    for v in by_arrangement.values_mut() {
        v.sort_by_key(|c| c.attempt);
    }
    // Skipped arrangements (never at rest) have no scene to rebuild and no attempts.
    let records: Vec<&ArrangementRecord> = files.arrangements.iter().take(limit.unwrap_or(usize::MAX)).filter(|a| a.skipped.is_none()).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs.max(1)).build().map_err(|e| anyhow!("starting {jobs} worker threads: {e}"))?;
    let parts: Vec<Examples> = pool.install(|| {
        records
            .par_iter()
            .with_max_len(1)
            .map(|r| {
                let cands = by_arrangement.get(&r.index).map(Vec::as_slice).unwrap_or(&[]);
                let mut ex = arrangement_examples(files, world, blocks, r, cands).with_context(|| format!("regenerating arrangement {}", r.index))?;
                if !needs.graphs {
                    ex.graphs = Vec::new();
                }
                if !needs.objects {
                    ex.objects = Vec::new();
                }
                if !needs.clouds {
                    ex.clouds = Vec::new();
                }
                Ok(ex)
            })
            .collect::<Result<Vec<_>>>()
    })?;
    let mut all = Examples::default();
    for p in parts {
        all.append(p);
    }
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::{collect, CollectConfig};
    use crate::shard::Shard;
    use crate::sim::camera::CameraConfig;
    use crate::sim::execute::ExecConfig;
    use crate::sim::scene::{test_kinds, SettleConfig};

    #[test]
    fn examples_cached_while_collecting_equal_the_rebuilt_ones() {
        let blocks = test_kinds::three();
        let world = World { camera: CameraConfig { width: 160, height: 120, ..Default::default() }, settle: SettleConfig::default(), exec: ExecConfig::default() };
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_examples");
        let _ = std::fs::remove_dir_all(&tmp);
        let data = tmp.join("data");
        let config = CollectConfig { arrangements: 2, attempts: 4, min_objects: 4, max_objects: 7, ..Default::default() };
        let hook = |scene: &Scene, obs: &Observation, record: &ArrangementRecord, cands: &[CandidateRecord]| cache_collected(&data, &world, scene, obs, record, cands);
        collect::run(&collect::CollectRequest { config, shard: Shard::ALL, out: data.clone(), jobs: 2, blocks: &blocks, world: world.clone(), on_collected: Some(&hook), completion: None }).unwrap();
        let files = DatasetFiles::read(&data, &world).unwrap();
        let dir = cache::dir_of(&data);
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2, "one cache file per arrangement");
        let all = Needs { graphs: true, objects: true, clouds: true };
        let from_collect = regenerate(&files, &world, &blocks, all, None, 2).unwrap();
        assert_eq!(from_collect.graphs.len(), files.candidates.len());
        assert!(!from_collect.objects.is_empty());
        // A cloud per visible target instance, of the networks' size.
        let visible: usize = files.arrangements.iter().map(|a| a.visible_targets).sum();
        assert_eq!(from_collect.clouds.len(), visible);
        assert!(from_collect.clouds.iter().all(|c| c.points.len() == CLOUD_POINTS));
        // The same examples rebuilt from the seeds (no cache), and cached again by regenerate.
        std::fs::remove_dir_all(&dir).unwrap();
        let rebuilt = regenerate(&files, &world, &blocks, all, None, 1).unwrap();
        assert_eq!(rebuilt, from_collect);
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2, "regenerate fills the cache");
        assert_eq!(regenerate(&files, &world, &blocks, all, None, 2).unwrap(), from_collect);
        let only_graphs = regenerate(&files, &world, &blocks, Needs::GRAPHS, None, 2).unwrap();
        assert!(only_graphs.objects.is_empty() && only_graphs.clouds.is_empty() && only_graphs.graphs == from_collect.graphs);
        let _ = std::fs::remove_dir_all(&tmp);
    }
}
