//! Stages that two rows of a suite compute alike, computed once. Paired trials meet the same
//! observation, and each trial's planner stream depends only on the trial's seed, so two
//! planners that differ only after an expensive stage compute that stage to the same bits:
//! `6gn` and `6gn-norefine` decode and first score the same samples (they differ in
//! refinement), and `g2n2` and its scorer ablations encode the same node grids (they differ in
//! the graph network). A suite whose planners share a stage ([`Planner::shared_stage`]) gives
//! them one [`StageMemo`]; the first to meet an input computes it, the others take its result.
//!
//! Exact by construction: an entry's key is a sha256 of everything the stage's result depends
//! on (the stage's name with its weights' sha256, and the stage's input bits), so a hit is
//! the value the planner would have computed, and a miss (another input, an evicted entry, a
//! resumed suite) computes it. Its time is the planner's all the same: a hit books the seconds
//! the stage took when it was computed ([`PlanTimes::reused`]), so a row's planning time is
//! what the planner costs on its own, and trials.csv's `plan_reused_ms` says how much of it
//! was measured in another row's trial.
//!
//! [`Planner::shared_stage`]: super::Planner::shared_stage
//! [`PlanTimes::reused`]: super::PlanTimes::reused
use sha2::{Digest, Sha256};
use std::collections::{HashMap, HashSet, VecDeque};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// A stage's key: the sha256 of its name and inputs.
pub type StageKey = [u8; 32];

/// Builds a [`StageKey`] from the stage's name and its inputs' bits.
pub struct KeyBuilder(Sha256);

impl KeyBuilder {
    /// A key of stage `stage` (its name and weights, as [`super::Planner::shared_stage`]).
    pub fn new(stage: &str) -> KeyBuilder {
        let mut h = Sha256::new();
        Self::framed(&mut h, stage.as_bytes());
        KeyBuilder(h)
    }

    fn framed(h: &mut Sha256, bytes: &[u8]) {
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(bytes);
    }

    /// Adds a number.
    pub fn u64(mut self, v: u64) -> KeyBuilder {
        self.0.update(v.to_le_bytes());
        self
    }

    /// Adds floats by their bits (length-framed).
    pub fn f32s(mut self, v: impl IntoIterator<Item = f32>) -> KeyBuilder {
        let bytes: Vec<u8> = v.into_iter().flat_map(f32::to_le_bytes).collect();
        Self::framed(&mut self.0, &bytes);
        self
    }

    /// Adds integers (length-framed).
    pub fn u32s(mut self, v: &[u32]) -> KeyBuilder {
        let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
        Self::framed(&mut self.0, &bytes);
        self
    }

    /// The key.
    pub fn finish(self) -> StageKey {
        self.0.finalize().into()
    }
}

/// The sha256 of a weights file and of its sidecar (the network's config), hex, for a
/// stage's name: a stage computed with other weights is another stage.
pub fn weights_digest(path: &Path) -> anyhow::Result<String> {
    let mut bytes = std::fs::read(path).map_err(|e| anyhow::anyhow!("reading {}: {e}", path.display()))?;
    let sidecar = crate::nn::checkpoint::sidecar_path(path);
    bytes.extend(std::fs::read(&sidecar).map_err(|e| anyhow::anyhow!("reading {}: {e}", sidecar.display()))?);
    Ok(crate::provenance::sha256_hex(&bytes))
}

/// A stored result and the seconds its stage took when it was computed.
struct Entry {
    value: Arc<dyn std::any::Any + Send + Sync>,
    seconds: f64,
    bytes: usize,
}

#[derive(Default)]
struct Store {
    entries: HashMap<StageKey, Entry>,
    /// Keys, oldest first: the first to go when the budget is full.
    order: VecDeque<StageKey>,
    bytes: usize,
    hits: u64,
    misses: u64,
}

/// Results of shared stages, for the planners of one suite. Only the stages it was made for
/// are kept (a stage no other row shares would only hold memory); at most `budget` bytes,
/// the oldest entries leaving first.
pub struct StageMemo {
    stages: HashSet<String>,
    budget: usize,
    store: Mutex<Store>,
}

/// What a suite's memo may hold: block-dense's node features are about 3 MB a trial, so the
/// ablation suite's shared cell (101 trials) fits.
pub const DEFAULT_BUDGET: usize = 1 << 30;

impl StageMemo {
    /// A memo for `stages` (names as [`super::Planner::shared_stage`] gives them).
    pub fn new(stages: impl IntoIterator<Item = String>, budget: usize) -> StageMemo {
        StageMemo { stages: stages.into_iter().collect(), budget, store: Mutex::new(Store::default()) }
    }

    /// The stages that `stages` (one entry per planner) name at least twice: the ones worth
    /// keeping.
    pub fn shared<'a>(stages: impl IntoIterator<Item = &'a str>) -> Vec<String> {
        let mut count: HashMap<&str, usize> = HashMap::new();
        for s in stages {
            *count.entry(s).or_default() += 1;
        }
        let mut out: Vec<String> = count.into_iter().filter(|&(_, n)| n > 1).map(|(s, _)| s.to_string()).collect();
        out.sort();
        out
    }

    /// Whether this memo keeps `stage`.
    pub fn keeps(&self, stage: &str) -> bool {
        self.stages.contains(stage)
    }

    fn store(&self) -> std::sync::MutexGuard<'_, Store> {
        // A worker that panicked holding the lock left a consistent map (every change is
        // one insert or remove): keep using it.
        self.store.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The stored result of `key` and the seconds it took, if any.
    pub fn get<V: Send + Sync + 'static>(&self, key: &StageKey) -> Option<(Arc<V>, f64)> {
        let mut s = self.store();
        let found = s.entries.get(key).and_then(|e| e.value.clone().downcast::<V>().ok().map(|v| (v, e.seconds)));
        if found.is_some() {
            s.hits += 1;
        } else {
            s.misses += 1;
        }
        found
    }

    /// Keeps `value` (about `bytes` of memory), computed in `seconds`. A value larger than
    /// the whole budget is not kept.
    pub fn put<V: Send + Sync + 'static>(&self, key: StageKey, value: V, bytes: usize, seconds: f64) {
        if bytes > self.budget {
            return;
        }
        let mut s = self.store();
        if s.entries.contains_key(&key) {
            return;
        }
        while s.bytes + bytes > self.budget {
            let Some(old) = s.order.pop_front() else { break };
            if let Some(e) = s.entries.remove(&old) {
                s.bytes -= e.bytes;
            }
        }
        s.entries.insert(key, Entry { value: Arc::new(value), seconds, bytes });
        s.order.push_back(key);
        s.bytes += bytes;
    }

    /// (hits, misses) so far.
    pub fn counts(&self) -> (u64, u64) {
        let s = self.store();
        (s.hits, s.misses)
    }
}

/// The memo a planner may use for `stage` in this trial: the suite's, if it keeps the stage.
pub fn for_stage<'a>(memo: Option<&'a StageMemo>, stage: &str) -> Option<&'a StageMemo> {
    memo.filter(|m| m.keeps(stage))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_tell_inputs_and_stages_apart() {
        let k = |stage: &str, a: &[f32], n: u64| KeyBuilder::new(stage).f32s(a.iter().copied()).u64(n).finish();
        assert_eq!(k("s", &[1.0, 2.0], 3), k("s", &[1.0, 2.0], 3));
        assert_ne!(k("s", &[1.0, 2.0], 3), k("t", &[1.0, 2.0], 3));
        assert_ne!(k("s", &[1.0, 2.0], 3), k("s", &[1.0, 2.5], 3));
        assert_ne!(k("s", &[1.0, 2.0], 3), k("s", &[1.0, 2.0], 4));
        // -0.0 and 0.0 are other bits, so other inputs.
        assert_ne!(k("s", &[0.0], 3), k("s", &[-0.0], 3));
        // Framing: the same bytes split otherwise are another input.
        let a = KeyBuilder::new("s").u32s(&[1, 2]).u32s(&[3]).finish();
        let b = KeyBuilder::new("s").u32s(&[1]).u32s(&[2, 3]).finish();
        assert_ne!(a, b);
    }

    #[test]
    fn keeps_only_its_stages_and_the_budget() {
        assert_eq!(StageMemo::shared(["a", "b", "a", "c", "b", "a"]), vec!["a".to_string(), "b".to_string()]);
        let m = StageMemo::new(["a".to_string()], 100);
        assert!(m.keeps("a") && !m.keeps("b"));
        assert!(for_stage(Some(&m), "a").is_some());
        assert!(for_stage(Some(&m), "b").is_none() && for_stage(None, "a").is_none());
        let key = |i: u64| KeyBuilder::new("a").u64(i).finish();
        m.put(key(1), vec![1u8], 60, 0.5);
        assert_eq!(m.get::<Vec<u8>>(&key(1)).map(|(v, s)| (v.to_vec(), s)), Some((vec![1u8], 0.5)));
        // Another type under the key is a miss, not a wrong value.
        assert!(m.get::<Vec<f32>>(&key(1)).is_none());
        // Full: the oldest leaves.
        m.put(key(2), vec![2u8], 60, 0.25);
        assert!(m.get::<Vec<u8>>(&key(1)).is_none());
        assert_eq!(m.get::<Vec<u8>>(&key(2)).map(|(v, _)| v[0]), Some(2));
        // Larger than the budget: not kept, and nothing else evicted for it.
        m.put(key(3), vec![3u8], 101, 0.1);
        assert!(m.get::<Vec<u8>>(&key(3)).is_none());
        assert!(m.get::<Vec<u8>>(&key(2)).is_some());
        assert_eq!(m.counts(), (3, 3));
    }
}
