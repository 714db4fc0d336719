//! Suite files (TOML, under benchmarks/suites/): planners x scenarios under one protocol.
//! Every key is checked when the file is read, and a mistake is an error naming the file and
//! line: an unknown key, a planner outside the registry, an unknown scenario or noise model,
//! a value out of range, a label used twice. [`Suite::build_planners`] then builds every
//! planner (loading its weights), so a missing file fails before the first trial.
//!
//! ```toml
//! trials = 101                               # trials 0..101 of every (planner, scenario)
//! split = "test"                             # seed split: dev (debugging, tuning) or test
//! seed = 1                                   # base seed S0 within the split
//! candidates = 100                           # per target instance (default 100)
//! noise = "giga"                             # none (default), d415 or giga
//! width = 640                                # image size (default 640 x 480)
//! height = 480
//! sleep = true                               # MuJoCo's sleeping in settling and execution
//!                                            # (default false; it failed the sleeping study)
//! sleep_execution = true                     # ... in trial execution only: the settled
//!                                            # scenes stay those of a run without it (default
//!                                            # false; the published suites set it)
//! scenarios = ["block-dense", "novel-dense"]
//!
//! [[planners]]
//! spec = "g2n2"                              # as `run --planner` takes it
//!
//! [[planners]]
//! spec = "g2n2:weights=weights/round1/g2n2.safetensors"
//! label = "g2n2-round1"                      # row name and folder (default: the planner name)
//! ```
use crate::harness::running::split::{Split, TrialSeeds};
use crate::planner::{self, Planner, PlannerSpec};
use crate::provenance::sha256_hex;
use crate::sim::camera::CameraConfig;
use crate::sim::depth_noise::DepthNoise;
use crate::sim::scenario::Scenario;
use serde::Deserialize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// A mistake in a suite file, at a line.
#[derive(Debug, thiserror::Error)]
#[error("{}:{line}: {message}", file.display())]
pub struct SuiteError {
    /// The suite file.
    pub file: PathBuf,
    /// 1-based line of the offending key or value.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// The file as written (what serde reads, with the spans of values that are checked later).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SuiteToml {
    planners: Spanned<Vec<PlannerToml>>,
    scenarios: Spanned<Vec<Spanned<String>>>,
    trials: Spanned<u64>,
    split: Spanned<String>,
    seed: u64,
    candidates: Option<Spanned<u64>>,
    noise: Option<Spanned<String>>,
    width: Option<Spanned<u64>>,
    height: Option<Spanned<u64>>,
    sleep: Option<bool>,
    sleep_execution: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlannerToml {
    spec: Spanned<String>,
    label: Option<Spanned<String>>,
}

/// One planner of a suite.
#[derive(Clone, Debug, PartialEq)]
pub struct SuitePlanner {
    /// The planner spec, as `run --planner` takes it.
    pub spec: String,
    /// Its row name in tables and its folder under runs/.
    pub label: String,
    /// Line of its spec in the file.
    pub line: usize,
}

/// A checked suite.
#[derive(Clone, Debug)]
pub struct Suite {
    /// The file it was read from.
    pub path: PathBuf,
    /// The file's text (copied into a suite folder as suite.toml).
    pub text: String,
    /// sha256 of the text: shards of one suite carry the same.
    pub sha256: String,
    /// Planners, in table order.
    pub planners: Vec<SuitePlanner>,
    /// Scenarios, in file order.
    pub scenarios: Vec<Scenario>,
    /// Trials 0..n of every pair.
    pub trials: u64,
    /// Where the trial seeds come from: the split and the base seed S0.
    pub seeds: TrialSeeds,
    /// Candidates per target instance.
    pub candidates: usize,
    /// Camera: resolution and noise model.
    pub camera: CameraConfig,
    /// MuJoCo's sleeping in settling and in trial execution (the sleeping study).
    pub sleep: bool,
    /// MuJoCo's sleeping in trial execution only (implied by `sleep`).
    pub sleep_execution: bool,
}

/// 1-based line of byte offset `at`.
fn line_of(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].matches('\n').count() + 1
}

impl Suite {
    /// Reads and checks a suite file.
    pub fn load(path: &Path) -> anyhow::Result<Suite> {
        let text = std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("reading suite file {}: {e}", path.display()))?;
        Ok(Suite::parse(path, text)?)
    }

    /// Checks a suite file's text; `path` names it in errors.
    pub fn parse(path: &Path, text: String) -> Result<Suite, SuiteError> {
        let at = |span: Range<usize>, message: String| SuiteError { file: path.to_path_buf(), line: line_of(&text, span.start), message };
        let raw: SuiteToml = toml::from_str(&text).map_err(|e| at(e.span().unwrap_or(0..0), e.message().trim().to_string()))?;

        let mut planners: Vec<SuitePlanner> = Vec::new();
        if raw.planners.get_ref().is_empty() {
            return Err(at(raw.planners.span(), "planners: name at least one planner".into()));
        }
        for p in raw.planners.get_ref() {
            let spec = PlannerSpec::parse(p.spec.get_ref()).map_err(|e| at(p.spec.span(), format!("planner '{}': {e}", p.spec.get_ref())))?;
            if planner::registry::find(&spec.name).is_none() {
                return Err(at(p.spec.span(), format!("unknown planner '{}'; known: {}", spec.name, planner::registry::known_names())));
            }
            let (label, span) = match &p.label {
                Some(l) => (l.get_ref().clone(), l.span()),
                None => (spec.name.clone(), p.spec.span()),
            };
            if label.is_empty() || label.starts_with('.') || !label.chars().all(|c| c.is_ascii_alphanumeric() || "-_.+".contains(c)) {
                return Err(at(span, format!("label '{label}': use letters, digits and - _ . + only (it names a folder)")));
            }
            if planners.iter().any(|q| q.label == label) {
                return Err(at(span, format!("two planners are labelled '{label}'; give one a label = \"...\"")));
            }
            planners.push(SuitePlanner { spec: p.spec.get_ref().clone(), label, line: line_of(&text, p.spec.span().start) });
        }

        let mut scenarios = Vec::new();
        if raw.scenarios.get_ref().is_empty() {
            return Err(at(raw.scenarios.span(), "scenarios: name at least one scenario".into()));
        }
        for s in raw.scenarios.get_ref() {
            let scenario: Scenario = s.get_ref().parse().map_err(|e| at(s.span(), format!("{e}")))?;
            if scenarios.contains(&scenario) {
                return Err(at(s.span(), format!("scenario '{scenario}' is listed twice")));
            }
            scenarios.push(scenario);
        }

        let in_range = |v: &Option<Spanned<u64>>, key: &str, range: Range<u64>, default: u64| match v {
            None => Ok(default),
            Some(x) if range.contains(x.get_ref()) => Ok(*x.get_ref()),
            Some(x) => Err(at(x.span(), format!("{key} = {}: must be {} to {}", x.get_ref(), range.start, range.end - 1))),
        };
        let trials = in_range(&Some(raw.trials), "trials", 1..u64::MAX, 0)?;
        let candidates = in_range(&raw.candidates, "candidates", 1..100_001, 100)? as usize;
        let defaults = CameraConfig::default();
        let width = in_range(&raw.width, "width", 16..4097, defaults.width as u64)? as usize;
        let height = in_range(&raw.height, "height", 16..4097, defaults.height as u64)? as usize;
        let noise = match &raw.noise {
            None => None,
            Some(n) => DepthNoise::by_name(n.get_ref()).map_err(|e| at(n.span(), format!("noise: {e}")))?,
        };
        let split: Split = raw.split.get_ref().parse().map_err(|e: String| at(raw.split.span(), format!("split: {e}")))?;
        let sha256 = sha256_hex(text.as_bytes());
        Ok(Suite {
            path: path.to_path_buf(),
            text,
            sha256,
            planners,
            scenarios,
            trials,
            seeds: TrialSeeds { split, seed: raw.seed },
            candidates,
            camera: CameraConfig { width, height, noise, ..defaults },
            sleep: raw.sleep.unwrap_or(false),
            sleep_execution: raw.sleep_execution.unwrap_or(false),
        })
    }

    /// Builds every planner, in order, loading its weights; an error names the planner's line
    /// (the planner's own message names the planner and, for missing weights, the file).
    pub fn build_planners(&self) -> Result<Vec<Box<dyn Planner>>, SuiteError> {
        self.planners.iter().map(|p| planner::by_name(&p.spec).map_err(|e| SuiteError { file: self.path.clone(), line: p.line, message: format!("{e:#}") })).collect()
    }

    /// Planner labels in table order.
    pub fn labels(&self) -> Vec<String> {
        self.planners.iter().map(|p| p.label.clone()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Suite, SuiteError> {
        Suite::parse(Path::new("s.toml"), text.to_string())
    }

    const GOOD: &str = "trials = 3\nsplit = \"dev\"\nseed = 1\nscenarios = [\"block-normal\", \"novel-single\"]\nnoise = \"giga\"\nwidth = 160\nheight = 120\n\n[[planners]]\nspec = \"random\"\n\n[[planners]]\nspec = \"oracle\"\nlabel = \"ceiling\"\n";

    #[test]
    fn a_suite_reads_with_defaults_and_labels() {
        let s = parse(GOOD).unwrap();
        assert_eq!((s.trials, s.seeds, s.candidates, s.camera.width, s.camera.height), (3, TrialSeeds { split: Split::Dev, seed: 1 }, 100, 160, 120));
        assert_eq!(s.scenarios, [Scenario::BlockNormal, Scenario::NovelSingle]);
        assert_eq!(s.labels(), ["random", "ceiling"]);
        assert_eq!((s.planners[0].line, s.planners[1].line), (10, 13));
        assert!(matches!(s.camera.noise, Some(DepthNoise::Giga(_))));
        assert_eq!(s.sha256, sha256_hex(GOOD.as_bytes()));
        assert_eq!(s.build_planners().unwrap()[1].name(), "oracle");
        assert!(!s.sleep, "sleeping is off unless asked");
        assert!(parse(&format!("sleep = true\n{GOOD}")).unwrap().sleep);
        let exec_only = parse(&format!("sleep_execution = true\n{GOOD}")).unwrap();
        assert!(exec_only.sleep_execution && !exec_only.sleep);
        assert!(!s.sleep_execution);
    }

    #[test]
    fn mistakes_name_their_line() {
        let cases = [
            (GOOD.replace("seed = 1", "seed = 1\ntrails = 4"), 4, "unknown field `trails`"),
            (GOOD.replace("\"dev\"", "\"train\""), 2, "split: unknown split 'train' (dev or test)"),
            (GOOD.replace("split = \"dev\"\n", ""), 1, "missing field `split`"),
            (GOOD.replace("spec = \"oracle\"", "spec = \"orakel\""), 13, "unknown planner 'orakel'"),
            (GOOD.replace("label = \"ceiling\"", "label = \"ceiling\"\nweights = \"x\""), 15, "unknown field `weights`"),
            (GOOD.replace("\"novel-single\"", "\"novel-huge\""), 4, "unknown scenario 'novel-huge'"),
            (GOOD.replace("\"novel-single\"", "\"block-normal\""), 4, "listed twice"),
            (GOOD.replace("\"giga\"", "\"kinect\""), 5, "unknown noise model 'kinect'"),
            (GOOD.replace("width = 160", "width = 8"), 6, "width = 8: must be 16 to 4096"),
            (GOOD.replace("trials = 3", "trials = 0"), 1, "trials = 0"),
            (GOOD.replace("trials = 3", "trials = -3"), 1, "u64"),
            (GOOD.replace("label = \"ceiling\"", "label = \"random\""), 14, "two planners are labelled 'random'"),
            (GOOD.replace("label = \"ceiling\"", "label = \"../x\""), 14, "names a folder"),
            (GOOD.replace("spec = \"oracle\"", "spec = \"oracle:x\""), 13, "KEY=VALUE"),
        ];
        for (text, line, what) in cases {
            let e = parse(&text).err().unwrap_or_else(|| panic!("accepted:\n{text}"));
            assert!(e.to_string().starts_with(&format!("s.toml:{line}: ")) && e.to_string().contains(what), "{e}\n(wanted line {line}: {what})");
        }
        // A planner that parses but cannot be built names its line too.
        let s = parse(&GOOD.replace("spec = \"oracle\"", "spec = \"oracle:refine=3\"")).unwrap();
        let e = s.build_planners().err().unwrap().to_string();
        assert!(e.starts_with("s.toml:13: ") && e.contains("oracle: unknown option 'refine'"), "{e}");
    }

    #[test]
    fn the_committed_suites_parse_and_the_published_ones_run_on_the_test_split() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("benchmarks/suites");
        for name in ["paper-sim", "ablation", "noise", "quick", "memory", "sleep-study", "simd-study"] {
            let s = Suite::load(&dir.join(format!("{name}.toml"))).unwrap_or_else(|e| panic!("{name}: {e:#}"));
            let want = if matches!(name, "quick" | "memory" | "sleep-study" | "simd-study") { Split::Dev } else { Split::Test };
            assert_eq!(s.seeds.split, want, "{name}");
            // The sleeping study's rule was met by sleeping in execution alone, not in settling.
            if matches!(name, "paper-sim" | "ablation" | "noise" | "quick" | "simd-study") {
                assert!(s.sleep_execution && !s.sleep, "{name}: sleep_execution = true and no sleep in settling");
            }
        }
        let paper = Suite::load(&dir.join("paper-sim.toml")).unwrap();
        let specs: Vec<&str> = paper.planners.iter().map(|p| p.spec.as_str()).collect();
        assert!(specs.contains(&"6gn:refine=10") && specs.contains(&"6gn:refine=0"), "both 6gn rows: {specs:?}");
    }
}
