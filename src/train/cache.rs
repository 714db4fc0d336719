//! The examples cache: one binary file per arrangement under `<dataset>/.examples/` (ignored
//! by git), so the grids and graphs that `train` and `evaluate` regenerate are built once,
//! not on every call (regenerating costs a rebuild and settle, about 2.3 worker-seconds an
//! arrangement). A file is used only when its key matches: the sha256 of the format version,
//! the world and collection settings, the arrangement record and its candidate rows. Change
//! any of those, or the regeneration code (bump [`FORMAT`]), and the entry is rebuilt.
//! Delete the folder to start over; nothing else reads it.
use super::items::{CloudExample, Examples, GraphExample, ObjectExample};
use crate::dataset::store::{ArrangementRecord, CandidateRecord};
use crate::nn::SparseGrid;
use anyhow::{bail, Context, Result};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// Version of what the cache holds; bump it when the regenerated examples change.
/// 2: target clouds (6gn) added.
pub const FORMAT: u32 = 2;
/// Version of the node-features files (their graphs are keyed themselves, so they outlive
/// changes to the rest of the cache).
const FEATURES_FORMAT: u32 = 1;
const MAGIC: &[u8; 4] = b"CBEX";

/// The cache folder of a dataset folder.
pub fn dir_of(dataset: &Path) -> PathBuf {
    dataset.join(".examples")
}

/// The key of one arrangement's examples.
pub fn key(world: &serde_json::Value, record: &ArrangementRecord, candidates: &[&CandidateRecord]) -> Result<[u8; 32]> {
    let mut h = Sha256::new();
    h.update(FORMAT.to_le_bytes());
    h.update(serde_json::to_vec(world)?);
    h.update([0]);
    h.update(serde_json::to_vec(record)?);
    for c in candidates {
        h.update([0]);
        h.update(serde_json::to_vec(c)?);
    }
    Ok(h.finalize().into())
}

/// The node features of `graphs` under the frozen encoder whose weights file is `encoder`:
/// read from `dir` when an earlier call stored them for the same weights and the same graphs,
/// else computed with `compute` and stored (the graph networks and `evaluate` each need
/// them, and encoding every node grid is minutes of CPU).
pub fn node_features(dir: &Path, encoder: &Path, graphs: &[GraphExample], compute: impl FnOnce() -> Result<Vec<Vec<f32>>>) -> Result<Vec<Vec<f32>>> {
    let mut h = Sha256::new();
    h.update(FEATURES_FORMAT.to_le_bytes());
    h.update(std::fs::read(encoder).with_context(|| format!("reading {}", encoder.display()))?);
    h.update((graphs.len() as u64).to_le_bytes());
    for g in graphs {
        h.update((g.nodes.len() as u32).to_le_bytes());
        for n in &g.nodes {
            h.update((n.occupied.len() as u32).to_le_bytes());
            for v in &n.occupied {
                h.update(v.to_le_bytes());
            }
        }
    }
    let key: [u8; 32] = h.finalize().into();
    let hex: String = key[..8].iter().map(|b| format!("{b:02x}")).collect();
    let path = dir.join(format!("features-{hex}.bin"));
    let width = crate::nn::layers::FEATURES;
    if let Ok(bytes) = std::fs::read(&path) {
        let rows: usize = graphs.iter().map(|g| g.nodes.len()).sum();
        if bytes.len() == 36 + 4 * rows * width && bytes[..4] == *MAGIC && bytes[4..36] == key {
            let all: Vec<f32> = bytes[36..].chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
            let mut at = 0;
            return Ok(graphs
                .iter()
                .map(|g| {
                    let n = g.nodes.len() * width;
                    at += n;
                    all[at - n..at].to_vec()
                })
                .collect());
        }
    }
    let features = compute()?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut b = Vec::with_capacity(36 + 4 * features.iter().map(Vec::len).sum::<usize>());
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&key);
    for f in &features {
        for v in f {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    crate::report::write_atomic(&path, &b)?;
    Ok(features)
}

fn path_of(dir: &Path, index: usize) -> PathBuf {
    dir.join(format!("{index:06}.bin"))
}

/// Writes one arrangement's examples (atomically: a killed write leaves no half file).
pub fn store(dir: &Path, index: usize, key: &[u8; 32], ex: &Examples) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut b = Vec::with_capacity(1 << 16);
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&FORMAT.to_le_bytes());
    b.extend_from_slice(key);
    put_u32(&mut b, ex.graphs.len());
    for g in &ex.graphs {
        put_u32(&mut b, g.arrangement);
        put_u32(&mut b, g.n_objects);
        put_u32(&mut b, g.sampler.len());
        b.extend_from_slice(g.sampler.as_bytes());
        b.push(g.label);
        put_u32(&mut b, g.nodes.len());
        for (grid, c) in g.nodes.iter().zip(&g.centres) {
            for v in c {
                b.extend_from_slice(&v.to_le_bytes());
            }
            put_grid(&mut b, grid);
        }
    }
    put_u32(&mut b, ex.objects.len());
    for o in &ex.objects {
        put_u32(&mut b, o.arrangement);
        put_grid(&mut b, &o.partial);
        put_grid(&mut b, &o.complete);
    }
    put_u32(&mut b, ex.clouds.len());
    for c in &ex.clouds {
        put_u32(&mut b, c.arrangement);
        put_u32(&mut b, c.instance);
        for v in c.mean {
            b.extend_from_slice(&v.to_le_bytes());
        }
        put_u32(&mut b, c.points.len());
        for p in &c.points {
            for v in p {
                b.extend_from_slice(&v.to_le_bytes());
            }
        }
    }
    Ok(crate::report::write_atomic(&path_of(dir, index), &b)?)
}

/// One arrangement's examples when the cache holds them under `key`; `None` when it does not
/// (absent, another key, another format, or a damaged file).
pub fn load(dir: &Path, index: usize, key: &[u8; 32]) -> Option<Examples> {
    let bytes = std::fs::read(path_of(dir, index)).ok()?;
    parse(&bytes, key).ok()
}

fn parse(bytes: &[u8], key: &[u8; 32]) -> Result<Examples> {
    let mut r = Reader { b: bytes, at: 0 };
    if r.take(4)? != MAGIC || r.u32()? != FORMAT as usize || r.take(32)? != key {
        bail!("another key or format");
    }
    let mut ex = Examples { arrangements: 1, ..Default::default() };
    for _ in 0..r.u32()? {
        let arrangement = r.u32()?;
        let n_objects = r.u32()?;
        let len = r.u32()?;
        let sampler = String::from_utf8(r.take(len)?.to_vec())?;
        let label = r.take(1)?[0];
        let n = r.u32()?;
        let (mut nodes, mut centres) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for _ in 0..n {
            centres.push([r.f32()?, r.f32()?, r.f32()?]);
            nodes.push(r.grid()?);
        }
        ex.graphs.push(GraphExample { arrangement, n_objects, sampler, label, nodes, centres });
    }
    for _ in 0..r.u32()? {
        let arrangement = r.u32()?;
        ex.objects.push(ObjectExample { arrangement, partial: r.grid()?, complete: r.grid()? });
    }
    for _ in 0..r.u32()? {
        let (arrangement, instance) = (r.u32()?, r.u32()?);
        let mean = [r.f64()?, r.f64()?, r.f64()?];
        let n = r.u32()?;
        let points = (0..n).map(|_| Ok([r.f32()?, r.f32()?, r.f32()?])).collect::<Result<Vec<_>>>()?;
        ex.clouds.push(CloudExample { arrangement, instance, mean, points });
    }
    if r.at != bytes.len() {
        bail!("trailing bytes");
    }
    Ok(ex)
}

fn put_u32(b: &mut Vec<u8>, v: usize) {
    b.extend_from_slice(&(v as u32).to_le_bytes());
}

/// Voxel indices fit 16 bits (32^3 = 2^15).
fn put_grid(b: &mut Vec<u8>, g: &SparseGrid) {
    put_u32(b, g.occupied.len());
    for &v in &g.occupied {
        b.extend_from_slice(&(v as u16).to_le_bytes());
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8]> {
        let Some(s) = self.b.get(self.at..self.at + n) else { bail!("truncated") };
        self.at += n;
        Ok(s)
    }
    fn u32(&mut self) -> Result<usize> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into()?) as usize)
    }
    fn f32(&mut self) -> Result<f32> {
        Ok(f32::from_le_bytes(self.take(4)?.try_into()?))
    }
    fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into()?))
    }
    fn grid(&mut self) -> Result<SparseGrid> {
        let n = self.u32()?;
        let s = self.take(2 * n)?;
        let occupied = s.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]]) as u32).collect();
        Ok(SparseGrid { occupied })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stored_arrangement_loads_back_equal_and_only_under_its_key() {
        let grid = |v: &[u32]| SparseGrid { occupied: v.to_vec() };
        let ex = Examples {
            graphs: vec![GraphExample {
                arrangement: 7,
                n_objects: 12,
                sampler: "normal_truth".into(),
                label: 1,
                nodes: vec![grid(&[0, 5, 32767]), grid(&[])],
                centres: vec![[0.0, 0.0, 0.0], [0.01, -0.02, 0.125]],
            }],
            objects: vec![ObjectExample { arrangement: 7, partial: grid(&[3]), complete: grid(&[3, 4, 100]) }],
            clouds: vec![CloudExample { arrangement: 7, instance: 2, mean: [0.5, -0.25, 0.0625], points: vec![[0.01, -0.02, 0.03]; 3] }],
            arrangements: 1,
        };
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("cb_cache");
        let _ = std::fs::remove_dir_all(&dir);
        let k = [9u8; 32];
        store(&dir, 7, &k, &ex).unwrap();
        let back = load(&dir, 7, &k).expect("a hit");
        assert_eq!(back.graphs.len(), 1);
        let (a, b) = (&ex.graphs[0], &back.graphs[0]);
        assert_eq!((a.arrangement, a.n_objects, &a.sampler, a.label, &a.nodes, &a.centres), (b.arrangement, b.n_objects, &b.sampler, b.label, &b.nodes, &b.centres));
        assert_eq!((back.objects[0].partial.clone(), back.objects[0].complete.clone()), (ex.objects[0].partial.clone(), ex.objects[0].complete.clone()));
        assert_eq!(back.clouds, ex.clouds);
        assert!(load(&dir, 7, &[8u8; 32]).is_none(), "another key is a miss");
        assert!(load(&dir, 8, &k).is_none(), "another arrangement is a miss");
        // A damaged file is a miss, not an error.
        let p = path_of(&dir, 7);
        let bytes = std::fs::read(&p).unwrap();
        std::fs::write(&p, &bytes[..bytes.len() - 3]).unwrap();
        assert!(load(&dir, 7, &k).is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn node_features_are_computed_once_per_encoder_and_graphs() {
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("cb_features");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let encoder = dir.join("encoder.safetensors");
        std::fs::write(&encoder, b"weights one").unwrap();
        let graph = |nodes: usize, v: u32| GraphExample {
            arrangement: 0,
            n_objects: 3,
            sampler: "uniform".into(),
            label: 0,
            nodes: vec![SparseGrid { occupied: vec![v] }; nodes],
            centres: vec![[0.0; 3]; nodes],
        };
        let graphs = vec![graph(2, 1), graph(1, 2)];
        let w = crate::nn::layers::FEATURES;
        let calls = std::cell::Cell::new(0);
        let compute = |gs: &[GraphExample]| {
            calls.set(calls.get() + 1);
            Ok(gs.iter().enumerate().map(|(i, g)| (0..g.nodes.len() * w).map(|k| (i * 1000 + k) as f32 * 0.5).collect()).collect())
        };
        let first = node_features(&dir, &encoder, &graphs, || compute(&graphs)).unwrap();
        let again = node_features(&dir, &encoder, &graphs, || compute(&graphs)).unwrap();
        assert_eq!((calls.get(), &first), (1, &again), "the second call reads the cache");
        let other = vec![graph(2, 1), graph(1, 3)];
        node_features(&dir, &encoder, &other, || compute(&other)).unwrap();
        assert_eq!(calls.get(), 2, "other graphs are encoded anew");
        std::fs::write(&encoder, b"weights two").unwrap();
        node_features(&dir, &encoder, &graphs, || compute(&graphs)).unwrap();
        assert_eq!(calls.get(), 3, "another encoder is encoded anew");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
