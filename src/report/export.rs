//! The [`Exporter`] trait and crash-safe writing of every table format.
//!
//! The runner can call [`write_all`] after every finished cell: each file is replaced by a
//! rename, so a crash at any moment leaves either the previous complete table or the new
//! complete table on disk, never a half-written one.
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::csv_export::CsvExporter;
use super::latex::LatexExporter;
use super::markdown::MarkdownExporter;
use super::{ReportError, ResultTable};

/// Turns a result table into the text of one file format.
pub trait Exporter {
    /// File extension of the format, without the dot (`md`, `tex`, `csv`).
    fn extension(&self) -> &'static str;

    /// Renders the whole table.
    ///
    /// # Errors
    /// Only formats with a fallible serialiser fail ([`ReportError::Csv`]).
    fn render(&self, table: &ResultTable) -> Result<String, ReportError>;
}

/// Makes temporary names unique between threads of one process (the pid separates
/// processes).
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes `contents` to `path` atomically: into a temporary file in the same directory
/// (a rename is only atomic within one file system), flushed to disk, then renamed over
/// `path`. On error the temporary file is removed and `path` is untouched.
///
/// # Errors
/// [`ReportError::Io`] naming the file when creating, writing, syncing or renaming fails
/// (e.g. the directory does not exist).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), ReportError> {
    let io_err = |source| ReportError::Io { path: path.to_path_buf(), source };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path.file_name().ok_or_else(|| io_err(std::io::Error::other("path has no file name")))?;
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
        return Err(io_err(e));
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

/// Renders `table` in every format (CSV, Markdown, LaTeX) and writes `dir/stem.csv`,
/// `dir/stem.md` and `dir/stem.tex`, each with [`write_atomic`]. Everything is rendered
/// before anything is written, so a rendering error leaves all files as they were.
/// Returns the written paths in that order.
///
/// # Errors
/// [`ReportError::Csv`] when rendering fails, [`ReportError::Io`] naming the file that could
/// not be written.
pub fn write_all(table: &ResultTable, dir: &Path, stem: &str) -> Result<Vec<PathBuf>, ReportError> {
    write_all_named(table, |ext| dir.join(format!("{stem}.{ext}")))
}

/// [`write_all`] into the path `path_of(extension)` gives each format (a suite folder names
/// its CSV summary.csv beside table.md and table.tex).
///
/// # Errors
/// As [`write_all`].
pub fn write_all_named(table: &ResultTable, path_of: impl Fn(&str) -> PathBuf) -> Result<Vec<PathBuf>, ReportError> {
    let exporters: [&dyn Exporter; 3] = [&CsvExporter, &MarkdownExporter, &LatexExporter];
    let rendered = exporters.iter().map(|e| Ok((path_of(e.extension()), e.render(table)?))).collect::<Result<Vec<_>, ReportError>>()?;
    for (path, text) in &rendered {
        write_atomic(path, text.as_bytes())?;
    }
    Ok(rendered.into_iter().map(|(p, _)| p).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::table::tests::sample_table;

    /// A fresh, empty directory under the system temp dir, removed on drop.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new(label: &str) -> Self {
            let dir = std::env::temp_dir().join(format!("clutterbench-report-{label}-{}-{}", std::process::id(), TEMP_COUNTER.fetch_add(1, Ordering::Relaxed)));
            let _ = fs::remove_dir_all(&dir);
            fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = fs::remove_dir_all(&self.0);
        }
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        names.sort();
        names
    }

    #[test]
    fn write_atomic_replaces_whole_file_and_leaves_no_temp() {
        let dir = TempDir::new("atomic");
        let path = dir.0.join("t.md");
        write_atomic(&path, b"old table, quite long\n").unwrap();
        write_atomic(&path, b"new\n").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new\n");
        assert_eq!(entries(&dir.0), ["t.md"]);
    }

    #[test]
    fn a_killed_writers_temporary_is_removed_by_the_next_write() {
        let dir = TempDir::new("atomic-stale");
        let path = dir.0.join("t.md");
        // pid_max is at most 2^22 on Linux: this pid runs nowhere. Our own temporary (a live
        // writer) and another file's are left alone.
        fs::write(dir.0.join(".t.md.tmp-4294967295-0"), b"half").unwrap();
        let ours = format!(".t.md.tmp-{}-999999", std::process::id());
        fs::write(dir.0.join(&ours), b"mine").unwrap();
        fs::write(dir.0.join(".u.md.tmp-4294967295-0"), b"other").unwrap();
        write_atomic(&path, b"new\n").unwrap();
        let mut want = vec![ours, ".u.md.tmp-4294967295-0".to_string(), "t.md".to_string()];
        want.sort();
        assert_eq!(entries(&dir.0), want);
    }

    #[test]
    fn failed_write_keeps_old_file_and_cleans_up() {
        let dir = TempDir::new("atomic-fail");
        // The destination is a non-empty directory: the rename fails after the temporary
        // file was fully written.
        let target = dir.0.join("table.csv");
        fs::create_dir(&target).unwrap();
        fs::write(target.join("keep"), b"x").unwrap();
        let err = write_atomic(&target, b"data").unwrap_err();
        assert!(matches!(&err, ReportError::Io { path, .. } if *path == target));
        assert!(err.to_string().contains("table.csv"));
        assert_eq!(entries(&dir.0), ["table.csv"]);
        assert_eq!(entries(&target), ["keep"]);
        // A missing directory is reported with the file's name.
        let missing = dir.0.join("no-such-dir").join("t.tex");
        assert!(matches!(write_atomic(&missing, b"x"), Err(ReportError::Io { .. })));
    }

    #[test]
    fn write_all_writes_every_format() {
        let dir = TempDir::new("all");
        let table = sample_table();
        let paths = write_all(&table, &dir.0, "block").unwrap();
        assert_eq!(entries(&dir.0), ["block.csv", "block.md", "block.tex"]);
        assert_eq!(paths[0], dir.0.join("block.csv"));
        let exporters: [&dyn Exporter; 3] = [&CsvExporter, &MarkdownExporter, &LatexExporter];
        for (path, e) in paths.iter().zip(exporters) {
            assert_eq!(fs::read_to_string(path).unwrap(), e.render(&table).unwrap());
        }
        // Rewriting after another finished cell replaces the files in place.
        write_all(&table, &dir.0, "block").unwrap();
        assert_eq!(entries(&dir.0), ["block.csv", "block.md", "block.tex"]);
    }
}
