//! Crash-safe writing of every table format (each through its [`Exporter`]).
//!
//! The runner can call [`write_all`] after every finished cell: each file is replaced by a
//! rename, so a crash at any moment leaves either the previous complete table or the new
//! complete table on disk, never a half-written one.
use std::path::{Path, PathBuf};

use super::csv_export::CsvExporter;
use super::latex::LatexExporter;
use super::markdown::MarkdownExporter;
use super::{ReportError, ResultTable};

pub use crate::exporter::Exporter;

/// [`geometry::files::write_atomic`] with the file named in the error.
///
/// # Errors
/// [`ReportError::Io`] naming the file when creating, writing, syncing or renaming fails
/// (e.g. the directory does not exist).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), ReportError> {
    geometry::files::write_atomic(path, contents).map_err(|source| ReportError::Io { path: path.to_path_buf(), source })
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
    use crate::table::tests::sample_table;

    use std::fs;

    /// A fresh, empty directory, removed on drop (also when a test panics).
    struct TempDir(PathBuf, #[allow(dead_code)] tempfile::TempDir);

    impl TempDir {
        fn new(label: &str) -> Self {
            let t = tempfile::Builder::new().prefix(&format!("clutterbench-report-{label}-")).tempdir().unwrap();
            TempDir(t.path().to_path_buf(), t)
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
