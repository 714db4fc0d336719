//! Embeds an rpath to MuJoCo's library so binaries and tests run without LD_LIBRARY_PATH, and
//! the git commit of the code (CLUTTERBENCH_GIT_COMMIT, CLUTTERBENCH_GIT_DIRTY) so every run
//! records what made it. Without git the commit is "unknown"; that never fails the build.
use std::path::Path;
use std::process::Command;

/// What decides a run's results: the dirty flag looks at these, and they trigger a rerun.
/// README and results/ are left out: writing a run into results/ must not make the next
/// build "dirty".
const CODE_PATHS: [&str; 11] = ["src", "crates", "tests", "benchmarks", "examples", "mjcf", "objects", "Cargo.toml", "Cargo.lock", "build.rs", ".cargo"];

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    let dir = std::env::var("MUJOCO_DYNAMIC_LINK_DIR").unwrap_or_default();
    if dir.is_empty() || !Path::new(&dir).join("libmujoco.so").exists() {
        panic!(
            "MuJoCo 3.17.0 not found at MUJOCO_DYNAMIC_LINK_DIR='{dir}'. \
             Run `make build` (or scripts/fetch-mujoco.sh) once to fetch it, \
             or point MUJOCO_DYNAMIC_LINK_DIR at your own MuJoCo 3.17.0 lib/ folder."
        );
    }
    println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    embed_git_state();
}

/// Runs git in the crate folder; None when git is missing or this is not a checkout. The
/// folder is read when the script runs, not when it was compiled: a build folder copied to
/// another checkout must describe that checkout.
fn git(args: &[&str]) -> Option<String> {
    let dir = std::env::var("CARGO_MANIFEST_DIR").ok()?;
    let out = Command::new("git").args(args).current_dir(dir).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim_end().to_string())
}

fn embed_git_state() {
    for p in CODE_PATHS {
        if Path::new(p).exists() {
            println!("cargo:rerun-if-changed={p}");
        }
    }
    // HEAD, the branch it points to and the index: a commit, checkout or `git add` changes
    // one of them. --git-path finds them in a linked worktree too (where .git is a file).
    let branch = git(&["symbolic-ref", "-q", "HEAD"]);
    for name in ["HEAD", "index", "packed-refs"].into_iter().map(String::from).chain(branch) {
        if let Some(p) = git(&["rev-parse", "--git-path", &name]) {
            if Path::new(&p).exists() {
                println!("cargo:rerun-if-changed={p}");
            }
        }
    }
    let commit = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let mut status = vec!["status", "--porcelain", "--"];
    status.extend(CODE_PATHS);
    let dirty = match git(&status) {
        Some(s) if commit != "unknown" => {
            if s.is_empty() {
                "false"
            } else {
                "true"
            }
        }
        _ => "unknown",
    };
    println!("cargo:rustc-env=CLUTTERBENCH_GIT_COMMIT={commit}");
    println!("cargo:rustc-env=CLUTTERBENCH_GIT_DIRTY={dirty}");
}
