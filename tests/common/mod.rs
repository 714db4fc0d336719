//! Helpers of the command-line tests: the binary, scratch folders, exit checks, and the
//! columns of trials.csv that must not depend on jobs, reruns or shards.
#![allow(dead_code)]
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The clutterbench binary of this build.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_clutterbench"))
}

/// A scratch folder's path that does not exist yet (`<tag>` inside a fresh temporary folder),
/// removed with that folder when this is dropped, also when the test panics.
pub struct Scratch {
    _root: tempfile::TempDir,
    path: PathBuf,
}

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.path
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.path
    }
}

impl AsRef<std::ffi::OsStr> for Scratch {
    fn as_ref(&self) -> &std::ffi::OsStr {
        self.path.as_os_str()
    }
}

/// A fresh scratch folder path for `tag` (not created).
pub fn temp_dir(tag: &str) -> Scratch {
    let root = tempfile::Builder::new().prefix(&format!("clutterbench-{tag}-")).tempdir().expect("a temporary folder");
    let path = root.path().join(tag);
    Scratch { _root: root, path }
}

/// The stdout of a command that must succeed.
pub fn ok(out: Output) -> String {
    assert!(out.status.success(), "command failed: {}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// The stderr of a command that must fail.
pub fn err(out: Output) -> String {
    assert!(!out.status.success(), "command should have failed");
    String::from_utf8(out.stderr).unwrap()
}

/// The columns that must not depend on --jobs or on reruns, per row, sorted by trial.
pub fn outcome_columns(dir: &Path) -> Vec<Vec<String>> {
    let mut rdr = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    let headers = rdr.headers().unwrap().clone();
    let idx: Vec<usize> = [
        "trial",
        "seed",
        "target_kind",
        "n_objects",
        "chosen_instance",
        "success",
        "outcome",
        "x",
        "qw",
        "width",
        "scene_at_rest",
        "still_moving",
        "redrops",
        "off_table",
        "disturb_mean_mm",
        "disturb_max_mm",
        "disturb_moved",
    ]
    .iter()
    .map(|c| headers.iter().position(|h| h == *c).unwrap())
    .collect();
    let mut rows: Vec<Vec<String>> = rdr
        .records()
        .map(|r| {
            let r = r.unwrap();
            idx.iter().map(|&i| r[i].to_string()).collect()
        })
        .collect();
    rows.sort_by_key(|r| r[0].parse::<u64>().unwrap());
    rows
}
