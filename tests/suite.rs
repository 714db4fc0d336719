//! Suites, shards and merge through the command line, on a tiny suite (random and oracle,
//! 3 trials, small images): a few seconds per run.
mod common;

use common::{bin, err, ok, outcome_columns, temp_dir};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const PLANNERS: [&str; 2] = ["random", "oracle"];
const SCENARIOS: [&str; 2] = ["block-normal", "novel-single"];

/// The tiny suite: both planners on both scenarios, 3 trials, with the GIGA noise model.
const TINY: &str = r#"# Tests' tiny suite.
trials = 3
split = "dev"
seed = 1
candidates = 10
noise = "giga"
width = 160
height = 120
scenarios = ["block-normal", "novel-single"]

[[planners]]
spec = "random"

[[planners]]
spec = "oracle"
"#;

/// A scratch folder holding `tiny.toml`.
fn suite_file(tag: &str, text: &str) -> (common::Scratch, PathBuf) {
    let dir = temp_dir(tag);
    std::fs::create_dir_all(&*dir).unwrap();
    let file = dir.join("tiny.toml");
    std::fs::write(&file, text).unwrap();
    (dir, file)
}

fn suite(file: &Path, out: &Path, extra: &[&str]) -> std::process::Command {
    let mut c = bin();
    c.arg("suite").arg(file).arg("--out").arg(out).args(["--jobs", "2"]).args(extra);
    c
}

/// The tiny suite run whole, once for every test of this file: (suite file, suite folder).
/// Its scratch folder lives in the static, so it stays for every test of the process (a
/// static is never dropped: this one folder is left behind).
fn whole() -> (&'static PathBuf, &'static PathBuf) {
    static WHOLE: OnceLock<(common::Scratch, PathBuf, PathBuf)> = OnceLock::new();
    let (_, file, out) = WHOLE.get_or_init(|| {
        let (dir, file) = suite_file("suite-whole", TINY);
        let out = dir.join("out");
        ok(suite(&file, &out, &[]).output().unwrap());
        (dir, file, out)
    });
    (file, out)
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// summary.csv rows as string fields.
fn summary_rows(path: &Path) -> Vec<Vec<String>> {
    csv::Reader::from_path(path).unwrap().records().map(|r| r.unwrap().iter().map(str::to_string).collect()).collect()
}

/// A run folder's trial rows as (header, rows).
fn trial_rows(dir: &Path) -> (csv::StringRecord, Vec<csv::StringRecord>) {
    let mut rdr = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    (rdr.headers().unwrap().clone(), rdr.records().map(Result::unwrap).collect())
}

/// Asserts that run folder `suite_run` (a suite's pair) holds the rows of `alone` (a run of
/// that pair by itself) in every column but the wall-clock times (`*_ms`); `what` names the
/// pair in the failure. Returns the header and both folders' rows in trial order.
fn same_rows_but_timings(suite_run: &Path, alone: &Path, what: &str) -> (csv::StringRecord, Vec<csv::StringRecord>, Vec<csv::StringRecord>) {
    let (h, mut a) = trial_rows(suite_run);
    let (hb, mut b) = trial_rows(alone);
    assert_eq!(h, hb);
    for rows in [&mut a, &mut b] {
        rows.sort_by_key(|r| r[2].parse::<u64>().unwrap());
    }
    let kept: Vec<usize> = (0..h.len()).filter(|&i| !h[i].ends_with("_ms")).collect();
    let strip = |rows: &[csv::StringRecord]| rows.iter().map(|r| kept.iter().map(|&i| r[i].to_string()).collect::<Vec<_>>()).collect::<Vec<_>>();
    assert_eq!(strip(&a), strip(&b), "{what}: the suite's rows differ from a run of the pair alone");
    (h, a, b)
}

#[test]
fn a_tiny_suite_runs_every_pair_and_its_summary_is_its_trials() {
    let (file, out) = whole();
    for f in ["table.md", "table.tex", "summary.csv", "table-cells.csv", "table-details.md", "index.html", "plots/success.svg"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    assert_eq!(std::fs::read_to_string(out.join("suite.toml")).unwrap(), TINY, "suite.toml is a copy of the suite file");
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(page.contains("run folders under runs/;"), "the page names its runs relative to itself, so a copied report stays true");
    let record = json(&out.join("suite.json"));
    let sha = clutterbench::provenance::sha256_hex(TINY.as_bytes());
    assert_eq!(record["suite_sha256"], sha.as_str());
    assert!(record.get("shard").is_none());
    let table = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert!(table.contains("| random |") && table.contains("| oracle |") && table.contains("novel-single"), "{table}");

    // Every pair's folder is a run folder, and the suite's summary.csv is exactly what its
    // trials give: counts, Wilson interval, mean planning time.
    let rows = summary_rows(&out.join("summary.csv"));
    assert_eq!(rows.len(), 4);
    for p in PLANNERS {
        for s in SCENARIOS {
            let run = out.join("runs").join(p).join(s);
            let m = json(&run.join("run.json"));
            assert_eq!((m["planner"].as_str(), m["scenario"].as_str(), m["seed"].as_u64(), m["candidates"].as_u64()), (Some(p), Some(s), Some(1), Some(10)));
            assert_eq!(m["camera"]["noise"]["model"], "giga", "run.json records the noise model");
            assert_eq!(m["camera"]["noise"]["sigma"], 0.005);
            assert!(m.get("shard").is_none() && m.get("label").is_none(), "a whole run's run.json is `run`'s");
            let (h, trials) = trial_rows(&run);
            let col = |name: &str| h.iter().position(|x| x == name).unwrap();
            assert_eq!(trials.len(), 3);
            let successes = trials.iter().filter(|r| &r[col("outcome")] == "success").count() as u64;
            let mean_plan = trials.iter().map(|r| r[col("plan_ms")].parse::<f64>().unwrap()).sum::<f64>() / 3.0;
            let want = clutterbench::report::SummaryRow::from_counts(s, p, successes, 3, mean_plan);
            let row = rows.iter().find(|r| r[0] == s && r[1] == p).unwrap_or_else(|| panic!("no summary row for {p} on {s}"));
            let got: Vec<f64> = row[2..].iter().map(|x| x.parse().unwrap()).collect();
            let expect = [want.trials as f64, want.successes as f64, want.success_pct, want.ci95_low, want.ci95_high, want.mean_plan_ms];
            assert!(got.iter().zip(expect).all(|(a, b)| (a - b).abs() <= 1e-9 * b.abs().max(1.0)), "{p} on {s}: summary {got:?}, trials give {expect:?}");
            assert_eq!(summary_rows(&run.join("summary.csv"))[0], *row, "the suite's summary.csv and the run's disagree");
        }
    }
    // The same command again resumes: nothing is added.
    let before = outcome_columns(&out.join("runs/oracle/novel-single"));
    ok(suite(file, out, &[]).output().unwrap());
    assert_eq!(outcome_columns(&out.join("runs/oracle/novel-single")), before);
    // Two planners' folders compare scenario by scenario, Holm-adjusted across the two.
    let cmp = ok(bin().arg("compare").arg(out.join("runs/oracle")).arg(out.join("runs/random")).output().unwrap());
    let lines: Vec<&str> = cmp.lines().collect();
    assert_eq!(lines.len(), 2, "{cmp}");
    assert!(lines[0].starts_with("block-normal: oracle vs random on 3 paired trials") && lines[1].starts_with("novel-single: oracle vs random"), "{cmp}");
    assert!(lines.iter().all(|l| l.contains("Holm-adjusted over 2 scenarios")), "{cmp}");
}

#[test]
fn a_suite_settles_each_scene_once_and_its_pairs_equal_separate_runs() {
    // The suite settled every scene for random (its first planner) and restored it for the
    // oracle: each pair's rows must be those of a `run` of that pair alone, which settles
    // every scene itself, in every column but the wall-clock times.
    let (file, _) = whole();
    let dir = temp_dir("suite-vs-runs");
    let out = dir.join("suite");
    let o = suite(file, &out, &[]).output().unwrap();
    let log = String::from_utf8_lossy(&o.stderr).to_string();
    ok(o);
    assert!(log.contains("6 scenes settled once and restored 6 times"), "{log}");
    for p in PLANNERS {
        for s in SCENARIOS {
            let alone = dir.join(p).join(s);
            let args = ["run", "--planner", p, "--scenario", s, "--trials", "3", "--seed", "1", "--candidates", "10", "--noise-model", "giga", "--width", "160", "--height", "120", "--jobs", "2"];
            ok(bin().args(args).arg("--out").arg(&alone).output().unwrap());
            same_rows_but_timings(&out.join("runs").join(p).join(s), &alone, &format!("{p} on {s}"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Two pairs of planners that share a stage: 6gn's rows (their samples and first scores)
/// and two g2n2 scorers (their node features).
const SHARING: &str = r#"# Tests' sharing suite.
trials = 2
split = "dev"
seed = 3
candidates = 10
width = 160
height = 120
scenarios = ["block-normal"]

[[planners]]
spec = "6gn:refine=2"
label = "6gn-a"

[[planners]]
spec = "6gn:refine=0"
label = "6gn-b"

[[planners]]
spec = "g2n2-fcn"

[[planners]]
spec = "g2n2-gcn"
"#;

#[test]
fn rows_that_share_a_stage_equal_separate_runs_and_book_its_time() {
    // The second planner of each pair takes the first's result from the suite's memo: its
    // rows must be those of a `run` of it alone (which computes everything itself) in every
    // column but the wall-clock times, and its planning time must still hold the stage's.
    let (dir, file) = suite_file("suite-sharing", SHARING);
    let out = dir.join("suite");
    let o = suite(&file, &out, &[]).output().unwrap();
    let log = String::from_utf8_lossy(&o.stderr).to_string();
    ok(o);
    assert!(log.contains("6gn-a, 6gn-b share their 6gn samples and first scores"), "{log}");
    assert!(log.contains("g2n2-fcn, g2n2-gcn share their node features"), "{log}");
    for (spec, label, first) in [("6gn:refine=2", "6gn-a", true), ("6gn:refine=0", "6gn-b", false), ("g2n2-fcn", "g2n2-fcn", true), ("g2n2-gcn", "g2n2-gcn", false)] {
        let alone = dir.join(label);
        let args = [
            "run",
            "--planner",
            spec,
            "--label",
            label,
            "--scenario",
            "block-normal",
            "--trials",
            "2",
            "--split",
            "dev",
            "--seed",
            "3",
            "--candidates",
            "10",
            "--width",
            "160",
            "--height",
            "120",
            "--jobs",
            "2",
        ];
        ok(bin().args(args).arg("--out").arg(&alone).output().unwrap());
        let (h, a, b) = same_rows_but_timings(&out.join("runs").join(label).join("block-normal"), &alone, label);
        let col = |name: &str| h.iter().position(|c| c == name).unwrap();
        let (plan, reused) = (col("plan_ms"), col("plan_reused_ms"));
        for (r, alone) in a.iter().zip(&b) {
            let (p, u): (f64, f64) = (r[plan].parse().unwrap(), r[reused].parse().unwrap());
            assert_eq!(alone[reused].parse::<f64>().unwrap(), 0.0, "{label}: a run alone reuses nothing");
            if first {
                assert_eq!(u, 0.0, "{label} computes the stage itself");
            } else {
                assert!(u > 0.0 && p > u, "{label}: plan_ms {p} must hold the reused stage's {u} ms and its own time");
            }
        }
    }
}

#[test]
fn shards_merged_equal_the_whole_run() {
    let (file, whole) = whole();
    let dir = temp_dir("suite-shards");
    let shards: Vec<PathBuf> = (1..=2).map(|k| dir.join(format!("shard{k}"))).collect();
    for (k, out) in shards.iter().enumerate() {
        ok(suite(file, out, &["--shard", &format!("{}/2", k + 1)]).output().unwrap());
        assert!(!out.join("table.md").exists(), "a shard writes no tables");
        assert_eq!(json(&out.join("runs/random/block-normal/run.json"))["shard"], format!("{}/2", k + 1));
    }
    // Trial i ran in shard i mod 2 + 1.
    let trials_of = |d: &Path| outcome_columns(&d.join("runs/oracle/block-normal")).iter().map(|r| r[0].clone()).collect::<Vec<_>>();
    assert_eq!((trials_of(&shards[0]), trials_of(&shards[1])), (vec!["0".to_string(), "2".into()], vec!["1".to_string()]));

    let merged = dir.join("merged");
    ok(bin().arg("merge").arg(&shards[1]).arg(&shards[0]).arg("--out").arg(&merged).output().unwrap());
    for p in PLANNERS {
        for s in SCENARIOS {
            let (a, b) = (whole.join("runs").join(p).join(s), merged.join("runs").join(p).join(s));
            assert_eq!(outcome_columns(&a), outcome_columns(&b), "{p} on {s}: merged shards differ from the whole run");
            let (_, rows) = trial_rows(&b);
            assert!(rows.windows(2).all(|w| w[0][2].parse::<u64>().unwrap() < w[1][2].parse::<u64>().unwrap()), "{p} on {s}: merged rows not sorted by trial");
            // run.json: the whole run's, plus the record of the merged shards.
            let (mut ja, mut jb) = (json(&a.join("run.json")), json(&b.join("run.json")));
            let record = jb.as_object_mut().unwrap().remove("merged_shards").expect("merged_shards recorded");
            assert_eq!(record.as_array().unwrap().iter().map(|m| m["shard"].as_str().unwrap()).collect::<Vec<_>>(), ["1/2", "2/2"]);
            ja.as_object_mut().unwrap().remove("merged_shards");
            assert_eq!(ja, jb, "{p} on {s}: run.json differs beyond merged_shards");
        }
    }
    // summary.csv: every column equal but the planning time (wall clock, never the same twice),
    // which is the merged trials' own mean.
    let (sa, sb) = (summary_rows(&whole.join("summary.csv")), summary_rows(&merged.join("summary.csv")));
    let outcomes = |rows: &[Vec<String>]| rows.iter().map(|r| r[..7].to_vec()).collect::<Vec<_>>();
    assert_eq!(outcomes(&sa), outcomes(&sb));
    for row in &sb {
        let (h, rows) = trial_rows(&merged.join("runs").join(&row[1]).join(&row[0]));
        let col = h.iter().position(|x| x == "plan_ms").unwrap();
        let mean = rows.iter().map(|r| r[col].parse::<f64>().unwrap()).sum::<f64>() / rows.len() as f64;
        assert!((row[7].parse::<f64>().unwrap() - mean).abs() < 1e-9 * mean.max(1.0), "{row:?}");
    }
    for f in ["table.md", "table.tex", "suite.toml"] {
        assert!(merged.join(f).exists(), "{f} missing");
    }
    assert_eq!(std::fs::read_to_string(merged.join("table.md")).unwrap(), std::fs::read_to_string(whole.join("table.md")).unwrap());
    assert_eq!(json(&merged.join("suite.json"))["suite_sha256"], json(&whole.join("suite.json"))["suite_sha256"]);
    assert!(!merged.join("merge-unfinished").exists(), "a whole merge leaves no marker");
    // A merge killed part-way (its marker there, suite.json not yet written): tables refuse
    // the folder, and the same merge command finishes it.
    let sha = json(&whole.join("suite.json"))["suite_sha256"].as_str().unwrap().to_string();
    std::fs::write(merged.join("merge-unfinished"), format!("{sha}\n")).unwrap();
    std::fs::remove_file(merged.join("suite.json")).unwrap();
    std::fs::remove_dir_all(merged.join("runs").join("oracle")).unwrap();
    let e = err(bin().arg("table").arg("--runs").arg(merged.join("runs")).arg("--out").arg(dir.join("t")).output().unwrap());
    assert!(e.contains("unfinished merge"), "{e}");
    ok(bin().arg("merge").arg(&shards[0]).arg(&shards[1]).arg("--out").arg(&merged).output().unwrap());
    assert!(!merged.join("merge-unfinished").exists() && merged.join("suite.json").exists());
    assert_eq!(std::fs::read_to_string(merged.join("table.md")).unwrap(), std::fs::read_to_string(whole.join("table.md")).unwrap());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_suite_file_names_its_line_and_runs_nothing() {
    let cases = [
        (TINY.replace("seed = 1", "seed = 1\ntrails = 3"), "tiny.toml:5:", "unknown field `trails`"),
        (TINY.replace("split = \"dev\"", "split = \"val\""), "tiny.toml:3:", "split: unknown split 'val' (dev or test)"),
        (TINY.replace("spec = \"oracle\"", "spec = \"orakel\""), "tiny.toml:15:", "unknown planner 'orakel'"),
        (TINY.replace("spec = \"oracle\"", "spec = \"6gn:sampler=/nonexistent/s.safetensors\""), "tiny.toml:15:", "/nonexistent/s.safetensors does not exist"),
    ];
    for (k, (text, line, what)) in cases.iter().enumerate() {
        let (dir, file) = suite_file(&format!("suite-bad{k}"), text);
        let out = dir.join("out");
        let e = err(suite(&file, &out, &[]).output().unwrap());
        assert!(e.contains(&format!("{}", file.display()).replace("tiny.toml", line)) && e.contains(what), "{e}\n(wanted {line} {what})");
        assert!(!out.exists(), "a bad suite must fail before it writes anything");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn merge_refuses_shards_of_two_suites_and_missing_shards() {
    let one = "trials = 2\nsplit = \"dev\"\nseed = 1\ncandidates = 10\nwidth = 160\nheight = 120\nscenarios = [\"block-normal\"]\n\n[[planners]]\nspec = \"random\"\n";
    let (dir, a) = suite_file("suite-two", one);
    let b = dir.join("other.toml");
    std::fs::write(&b, one.replace("seed = 1", "seed = 2")).unwrap();
    ok(suite(&a, &dir.join("a1"), &["--shard", "1/2"]).output().unwrap());
    ok(suite(&b, &dir.join("b2"), &["--shard", "2/2"]).output().unwrap());
    let merge = |shards: &[&str]| {
        let mut c = bin();
        c.arg("merge");
        for s in shards {
            c.arg(dir.join(s));
        }
        c.arg("--out").arg(dir.join("merged"));
        err(c.output().unwrap())
    };
    let e = merge(&["a1", "b2"]);
    assert!(e.contains("different suites") && e.contains("a1") && e.contains("b2"), "{e}");
    let e = merge(&["a1"]);
    assert!(e.contains("shard 2/2") && e.contains("missing"), "{e}");
    let e = merge(&["a1", "a1"]);
    assert!(e.contains("given twice"), "{e}");
    // Shards of one suite made by other code are refused, naming the field; so are
    // unfinished ones.
    ok(suite(&a, &dir.join("a2"), &["--shard", "2/2"]).output().unwrap());
    let run_json = dir.join("a2/runs/random/block-normal/run.json");
    let mut m = json(&run_json);
    m["commit"] = "0000000000000000000000000000000000000000".into();
    std::fs::write(&run_json, serde_json::to_string_pretty(&m).unwrap()).unwrap();
    let e = merge(&["a2", "a1"]);
    assert!(e.contains("random on block-normal") && e.contains("commit: shard 1/2") && e.contains("\"0000000000000000000000000000000000000000\""), "{e}");
    ok(suite(&a, &dir.join("a2"), &["--shard", "2/2", "--force-resume"]).output().unwrap());
    let trials = dir.join("a2/runs/random/block-normal/trials.csv");
    let text = std::fs::read_to_string(&trials).unwrap();
    std::fs::write(&trials, text.lines().next().unwrap().to_string() + "\n").unwrap();
    let e = merge(&["a1", "a2"]);
    assert!(e.contains("1 of 2 trials are in no shard: 1 (shard 2/2)"), "{e}");
    assert!(!dir.join("merged").exists());
    // A shard folder resumed as another shard is refused, naming both.
    let e = err(suite(&a, &dir.join("a1"), &["--shard", "2/2"]).output().unwrap());
    assert!(e.contains("shard: folder has 1/2, command asks 2/2"), "{e}");
    // merge never overwrites a folder that is not an earlier merge of the same suite.
    let busy = dir.join("busy");
    std::fs::create_dir_all(&busy).unwrap();
    std::fs::write(busy.join("summary.csv"), "mine\n").unwrap();
    let e = err(bin().arg("merge").arg(dir.join("a1")).arg(dir.join("a2")).arg("--out").arg(&busy).output().unwrap());
    assert!(e.contains("is not empty") && e.contains("summary.csv"), "{e}");
    assert_eq!(std::fs::read_to_string(busy.join("summary.csv")).unwrap(), "mine\n");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `make publish`'s check (scripts/publish-check.py) on fabricated run folders: a run of
/// HEAD's committed code whose weights are committed passes; one built dirty, one whose weights
/// no committed file has, and one of a commit this checkout lacks are refused, each naming its
/// run.json. Needs the git checkout (CI's clean clone) and python3.
#[test]
fn publish_check_wants_committed_code_and_weights() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let head = std::process::Command::new("git").args(["rev-parse", "HEAD"]).current_dir(root).output().unwrap();
    assert!(head.status.success(), "the test needs the git checkout");
    let head = String::from_utf8(head.stdout).unwrap().trim().to_string();
    let weights = clutterbench::planner::spec::committed_weights(clutterbench::nn::NetKind::Gsp);
    let sha = clutterbench::provenance::sha256_hex(&std::fs::read(&weights).unwrap());
    let check = |tag: &str, manifest: serde_json::Value| {
        let dir = temp_dir(tag);
        std::fs::create_dir_all(dir.join("gsp/block-normal")).unwrap();
        std::fs::write(dir.join("gsp/block-normal/run.json"), manifest.to_string()).unwrap();
        let out = std::process::Command::new("python3").arg("scripts/publish-check.py").arg(&*dir).current_dir(root).output().unwrap();
        (out.status.success(), String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr))
    };
    let (passed, said) = check("pub-ok", serde_json::json!({"commit": head, "dirty": false, "weights": {"gsp.safetensors": sha}}));
    assert!(passed, "{said}");
    let (passed, said) = check("pub-dirty", serde_json::json!({"commit": head, "dirty": true, "weights": {}}));
    assert!(!passed && said.contains("run.json") && said.contains("uncommitted code"), "{said}");
    let (passed, said) = check("pub-weights", serde_json::json!({"commit": head, "dirty": false, "weights": {"gsp.safetensors": "0".repeat(64)}}));
    assert!(!passed && said.contains("gsp.safetensors") && said.contains("no committed"), "{said}");
    let (passed, said) = check("pub-commit", serde_json::json!({"commit": "f".repeat(40), "dirty": false, "weights": {}}));
    assert!(!passed && said.contains("does not have"), "{said}");
}
