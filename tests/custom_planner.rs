//! A user's own Rust planner (examples/custom_planner.rs, built by `cargo test` with the other
//! examples) run through the full command line: listed, run by name, in a suite beside a
//! built-in planner, and refused where its name is misspelt.
mod common;
use common::{err, ok, temp_dir};
use std::path::PathBuf;
use std::process::Command;

/// The example's binary, beside this test's (target/<profile>/examples/).
fn example() -> Command {
    let deps = std::env::current_exe().unwrap().parent().unwrap().to_path_buf();
    let exe: PathBuf = deps.parent().unwrap().join("examples").join("custom_planner");
    assert!(exe.exists(), "{} missing: cargo test builds the examples", exe.display());
    Command::new(exe)
}

fn rows(dir: &std::path::Path) -> Vec<csv::StringRecord> {
    csv::Reader::from_path(dir.join("trials.csv")).unwrap().records().map(|r| r.unwrap()).collect()
}

#[test]
fn a_registered_rust_planner_runs_by_name_and_in_suites() {
    let listed = ok(example().arg("planners").output().unwrap());
    assert!(listed.contains("topmost") && listed.contains("g2n2"), "{listed}");

    let dir = temp_dir("custom-planner");
    let run = dir.join("run");
    let args = ["--scenario", "block-normal", "--trials", "2", "--width", "160", "--height", "120"];
    ok(example().args(["run", "--planner", "topmost"]).args(args).arg("--out").arg(&run).output().unwrap());
    let r = rows(&run);
    assert_eq!(r.len(), 2);
    assert!(r.iter().all(|row| &row[1] == "topmost" && !row[9].is_empty()), "{r:?}");

    let suite = dir.join("mine.toml");
    std::fs::write(&suite, "trials = 1\nsplit = \"dev\"\nseed = 1\ncandidates = 10\nnoise = \"none\"\nwidth = 160\nheight = 120\nscenarios = [\"block-normal\"]\n\n[[planners]]\nspec = \"topmost\"\n\n[[planners]]\nspec = \"random\"\n").unwrap();
    ok(example().arg("suite").arg(&suite).arg("--out").arg(dir.join("suite")).output().unwrap());
    assert_eq!(rows(&dir.join("suite/runs/topmost/block-normal")).len(), 1);
    assert_eq!(rows(&dir.join("suite/runs/random/block-normal")).len(), 1);

    // The stock binary does not know it, and says which planners it knows.
    let e = err(common::bin().args(["run", "--planner", "topmost"]).args(args).arg("--out").arg(dir.join("stock")).output().unwrap());
    assert!(e.contains("unknown planner 'topmost'") && e.contains("g2n2"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
