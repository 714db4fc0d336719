//! One writer per output folder: an advisory lock (`flock` through `File::try_lock`) on
//! `DIR/.clutterbench.lock`, held for the whole command. A second `run`, `collect` or suite
//! cell writing into the same folder (a resubmitted Slurm job, a second terminal) fails at
//! once naming the holder's PID, host and command, instead of interleaving rows. The
//! operating system releases the lock when its holder exits, however it exits, so a lock left
//! by a killed process never blocks a resume.
use anyhow::{bail, Context, Result};
use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// The lock file's name inside a folder.
pub const LOCK_FILE: &str = ".clutterbench.lock";

/// Held while it lives.
#[derive(Debug)]
pub struct FolderLock {
    file: File,
    path: PathBuf,
}

/// The entries of `dir` other than its lock file, sorted by name (none when `dir` is
/// missing): what says whether a folder is empty, for the commands that refuse to write into
/// a folder holding something else.
pub fn contents_besides_lock(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut names: Vec<String> = entries.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n != LOCK_FILE).collect();
    names.sort();
    names
}

fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|h| h.trim().to_string())
        .ok()
        .filter(|h| !h.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown host".to_string())
}

impl FolderLock {
    /// Locks `dir` (created if missing) for `what` (e.g. "run"), or fails naming the holder.
    pub fn acquire(dir: &Path, what: &str) -> Result<FolderLock> {
        std::fs::create_dir_all(dir).with_context(|| format!("creating output folder {}", dir.display()))?;
        let path = dir.join(LOCK_FILE);
        let mut file = OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).with_context(|| format!("opening {}", path.display()))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                bail!(
                    "{} is in use by another clutterbench process ({}); two writers would mix their rows. Wait for it to finish, or write elsewhere with --out",
                    dir.display(),
                    if holder.is_empty() { "holder unknown" } else { holder }
                );
            }
            Err(TryLockError::Error(e)) => return Err(e).with_context(|| format!("locking {}", path.display())),
        }
        let args: Vec<String> = std::env::args().collect();
        let who = format!("PID {} on {}, `{what}` since {}: {}", std::process::id(), host(), crate::provenance::utc_now(), args.join(" "));
        file.set_len(0).and_then(|_| file.seek(SeekFrom::Start(0))).and_then(|_| file.write_all(who.as_bytes())).and_then(|_| file.flush()).with_context(|| format!("writing {}", path.display()))?;
        Ok(FolderLock { file, path })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = self.file.set_len(0);
        let _ = self.file.unlock();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_writer_is_refused_with_the_holders_pid_and_a_released_lock_is_taken_again() {
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("clutterbench-lock");
        let _ = std::fs::remove_dir_all(&dir);
        let first = FolderLock::acquire(&dir, "run").unwrap();
        let e = FolderLock::acquire(&dir, "run").unwrap_err().to_string();
        assert!(e.contains(&format!("PID {}", std::process::id())) && e.contains("in use"), "{e}");
        drop(first);
        let again = FolderLock::acquire(&dir, "run").unwrap();
        assert!(again.path().exists());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
