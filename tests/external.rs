//! External planners through the command line: the Python client's examples in `run` and a
//! suite, faults as `planner_error` rows, provenance on resume, and the same grasps executed
//! through the protocol as by the built-in planner that saved them. The Python environment
//! (a venv with numpy and ./python) is set up by scripts/python-env.sh on first use.
mod common;

use common::{bin, err, ok, temp_dir};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The venv's python (scripts/python-env.sh makes it once).
fn python() -> &'static str {
    static PY: OnceLock<String> = OnceLock::new();
    PY.get_or_init(|| {
        let out = std::process::Command::new(root().join("scripts/python-env.sh")).current_dir(root()).output().expect("running scripts/python-env.sh");
        assert!(out.status.success(), "scripts/python-env.sh failed:\n{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap().lines().last().expect("python-env.sh prints the venv's python").trim().to_string()
    })
}

fn example(name: &str) -> PathBuf {
    root().join("examples/python").join(name)
}

fn spec(script: &Path, args: &str, extra: &str) -> String {
    format!("external:cmd=\"{} {} {args}\"{extra}", python(), script.display())
}

fn run(planner: &str, trials: u64, out: &Path, extra: &[&str]) -> std::process::Output {
    bin()
        .arg("run")
        .args(["--planner", planner, "--scenario", "block-normal", "--trials", &trials.to_string(), "--seed", "3", "--width", "160", "--height", "120", "--candidates", "20"])
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

/// (trial, outcome) of each row, sorted.
fn outcomes(dir: &Path) -> Vec<(u64, String)> {
    let mut rdr = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    let h = rdr.headers().unwrap().clone();
    let (t, o) = (h.iter().position(|c| c == "trial").unwrap(), h.iter().position(|c| c == "outcome").unwrap());
    let mut v: Vec<(u64, String)> = rdr.records().map(|r| r.unwrap()).map(|r| (r[t].parse().unwrap(), r[o].to_string())).collect();
    v.sort();
    v
}

#[test]
fn the_python_heuristic_runs_trials_and_a_suite() {
    let dir = temp_dir("ext-heuristic");
    let planner = spec(&example("centroid_planner.py"), "", ",name=centroid");
    ok(run(&planner, 2, &dir.join("run"), &[]));
    let rows = outcomes(&dir.join("run"));
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|(_, o)| o != "planner_error"), "{rows:?}");
    let manifest = std::fs::read_to_string(dir.join("run/run.json")).unwrap();
    assert!(manifest.contains("\"centroid_planner.py\"") && manifest.contains("\"handshake\""), "{manifest}");
    assert!(dir.join("run/external/worker-0.stderr").exists());

    let suite = dir.join("tiny.toml");
    let text = format!(
        "trials = 2\nsplit = \"dev\"\nseed = 3\ncandidates = 20\nnoise = \"none\"\nwidth = 160\nheight = 120\nscenarios = [\"block-normal\"]\n\n[[planners]]\nspec = '{planner}'\nlabel = \"centroid\"\n"
    );
    std::fs::write(&suite, text).unwrap();
    ok(bin().arg("suite").arg(&suite).arg("--out").arg(dir.join("suite")).args(["--jobs", "2"]).output().unwrap());
    let cell = dir.join("suite/runs/centroid/block-normal");
    assert_eq!(outcomes(&cell), rows, "the suite's cell and the run give the same outcomes");
    assert!(dir.join("suite/index.html").exists() && dir.join("suite/table.md").exists(), "the suite's report and tables");
    // Shards of the external suite merge into the whole suite's cell; compare pairs them.
    for k in ["1/2", "2/2"] {
        ok(bin().arg("suite").arg(&suite).arg("--out").arg(dir.join(format!("shard{}", &k[..1]))).args(["--shard", k]).output().unwrap());
    }
    ok(bin().arg("merge").arg(dir.join("shard1")).arg(dir.join("shard2")).arg("--out").arg(dir.join("merged")).output().unwrap());
    assert_eq!(outcomes(&dir.join("merged/runs/centroid/block-normal")), rows, "merged shards equal the whole suite");
    let cmp = ok(bin().arg("compare").arg(&cell).arg(dir.join("run")).output().unwrap());
    assert!(cmp.contains("on 2 paired trials") && cmp.contains("p = 1.0000"), "{cmp}");
}

#[test]
fn faults_are_planner_error_rows_and_the_run_goes_on() {
    for (mode, extra, want_errors) in
        [("crash-second", "", vec![1]), ("garbage", "", vec![0, 1, 2]), ("hang", ",timeout=2", vec![0, 1, 2]), ("nan", "", vec![0, 1, 2]), ("unknown-instance", "", vec![0, 1, 2])]
    {
        let dir = temp_dir(&format!("ext-fault-{mode}"));
        ok(run(&spec(&example("faulty_planner.py"), mode, extra), 3, &dir, &[]));
        let rows = outcomes(&dir);
        assert_eq!(rows.len(), 3, "{mode}: {rows:?}");
        let errors: Vec<u64> = rows.iter().filter(|(_, o)| o == "planner_error").map(|(t, _)| *t).collect();
        assert_eq!(errors, want_errors, "{mode}: {rows:?}");
        let log = std::fs::read_to_string(dir.join("errors.log")).unwrap();
        let expect = match mode {
            "crash-second" => "exited",
            "garbage" => "not JSON",
            "hang" => "no reply within 2 s",
            "nan" => "non-finite",
            _ => "not a target instance",
        };
        assert!(log.contains(expect), "{mode}: errors.log lacks '{expect}':\n{log}");
    }
}

#[test]
fn a_planner_that_fails_its_handshake_is_an_error_before_the_first_trial() {
    let dir = temp_dir("ext-hello");
    let e = err(run(&spec(&example("faulty_planner.py"), "bad-hello", ""), 2, &dir, &[]));
    assert!(e.contains("protocol 99"), "{e}");
    assert!(!dir.join("trials.csv").exists() || outcomes(&dir).is_empty());
    let e = err(run("external:cmd=/nonexistent/planner", 1, &temp_dir("ext-missing"), &[]));
    assert!(e.contains("did not start as a planner"), "{e}");
}

#[test]
fn a_changed_script_is_refused_on_resume() {
    let dir = temp_dir("ext-resume");
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("centroid_planner.py");
    std::fs::copy(example("centroid_planner.py"), &script).unwrap();
    let planner = spec(&script, "", "");
    ok(run(&planner, 1, &dir.join("run"), &[]));
    ok(run(&planner, 2, &dir.join("run"), &[]));
    std::fs::write(&script, std::fs::read_to_string(&script).unwrap() + "\n# changed\n").unwrap();
    let e = err(run(&planner, 3, &dir.join("run"), &[]));
    assert!(e.contains("centroid_planner.py"), "{e}");
    ok(run(&planner, 3, &dir.join("run"), &["--force-resume"]));
    assert_eq!(outcomes(&dir.join("run")).len(), 3);
}

#[test]
fn the_protocol_executes_exactly_what_the_built_in_planner_does() {
    let dir = temp_dir("ext-saved");
    ok(run("gsp", 3, &dir.join("gsp"), &["--save-candidates"]));
    let saved = dir.join("gsp/candidates");
    ok(run(&spec(&example("saved_candidates.py"), &saved.display().to_string(), ",name=gsp"), 3, &dir.join("ext"), &[]));
    let cols = [
        "trial",
        "seed",
        "outcome",
        "chosen_instance",
        "held_instance",
        "x",
        "y",
        "z",
        "qw",
        "qx",
        "qy",
        "qz",
        "width",
        "exec_qw",
        "exec_qx",
        "exec_qy",
        "exec_qz",
        "exec_steps",
        "ik_tried",
        "tcp_error_mm",
        "disturb_max_mm",
        "peak_finger_speed",
    ];
    let read = |d: &Path| -> Vec<Vec<String>> {
        let mut rdr = csv::Reader::from_path(d.join("trials.csv")).unwrap();
        let h = rdr.headers().unwrap().clone();
        let idx: Vec<usize> = cols.iter().map(|c| h.iter().position(|x| x == *c).unwrap_or_else(|| panic!("no column {c}"))).collect();
        let mut rows: Vec<Vec<String>> = rdr.records().map(|r| r.unwrap()).map(|r| idx.iter().map(|&i| r[i].to_string()).collect()).collect();
        rows.sort_by_key(|r| r[0].parse::<u64>().unwrap());
        rows
    };
    let (a, b) = (read(&dir.join("gsp")), read(&dir.join("ext")));
    assert_eq!(a.len(), 3);
    assert_eq!(a, b, "built-in gsp and its saved candidates through the protocol");
}

#[test]
fn the_python_clients_own_tests_pass() {
    let out = std::process::Command::new(python()).args(["-m", "unittest", "discover", "-s", "python/tests"]).current_dir(root()).output().unwrap();
    assert!(out.status.success(), "python/tests failed:\n{}", String::from_utf8_lossy(&out.stderr));
}
