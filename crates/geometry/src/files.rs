//! Crash-safe file writing: a file is replaced whole by a rename or not at all, so a process
//! killed at any moment leaves the previous complete file or the new one, never half of one.
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Makes temporary names unique between threads of one process (the pid separates
/// processes).
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes `contents` to `path` atomically: into a temporary file in the same directory
/// (a rename is only atomic within one file system), flushed to disk, then renamed over
/// `path`. On error the temporary file is removed and `path` is untouched.
///
/// # Errors
/// The I/O error of creating, writing, syncing or renaming (e.g. the directory does not exist).
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path.file_name().ok_or_else(|| std::io::Error::other(format!("{} has no file name", path.display())))?;
    let tmp = dir.join(format!(".{}.tmp-{}-{}", name.to_string_lossy(), std::process::id(), TEMP_COUNTER.fetch_add(1, Ordering::Relaxed)));
    let attempt = || -> std::io::Result<()> {
        let mut file = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        file.write_all(contents)?;
        file.sync_all()?;
        drop(file);
        fs::rename(&tmp, path)
    };
    if let Err(e) = attempt() {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    // Make the rename itself durable; a failure here does not undo the write, so it is
    // not reported (some file systems cannot sync directories).
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    remove_stale_temporaries(dir, &name.to_string_lossy());
    Ok(())
}

/// Removes the temporaries of `name` that writers killed mid-write left behind (kill -9
/// between create and rename): those whose process no longer runs. Only where /proc tells
/// which processes run; a temporary of a live process is never touched.
fn remove_stale_temporaries(dir: &Path, name: &str) {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let prefix = format!(".{name}.tmp-");
    let Ok(entries) = fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else { continue };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else { continue };
        if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
            let _ = fs::remove_file(e.path());
        }
    }
}

/// The checkout this build was compiled in (the workspace root, two folders above this
/// crate): the data folders shipped with the code (objects/, mjcf/, weights/) are read from it.
pub fn checkout_dir() -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    crate_dir.parent().and_then(Path::parent).unwrap_or(crate_dir).to_path_buf()
}
