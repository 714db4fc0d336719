//! Finished runs read back:
//! - [`tables`]: the success tables of a folder of runs; [`cells`]: per-cell outcome counts,
//!   planning time, disturbance and paired comparisons; [`compare`]: McNemar on two runs;
//! - [`origins`]: which code and weights made each run; [`assumptions`]: what the numbers
//!   assume, in words;
//! - [`recorded`]: a run folder's records and scenes rebuilt; [`replay`]: one trial filmed;
//!   [`report_page`]: the browsable report;
//! - [`find_summaries`]: the run folders below a folder; [`refuse_unfinished`]: what none of
//!   them reads (a folder a merge has not finished).
pub mod assumptions;
pub mod cells;
pub mod compare;
pub mod origins;
pub mod recorded;
pub mod replay;
pub mod report_page;
pub mod tables;

use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// The marker file of a merge that has not finished: `merge` writes it into its `--out`
/// before anything else and removes it when the merge is whole, so the same merge may finish
/// a killed one.
pub const MERGING: &str = "merge-unfinished";

/// Refuses a folder (a suite folder or the runs/ folder in it) that an unfinished merge left.
pub fn refuse_unfinished(dir: &Path) -> Result<()> {
    for d in [Some(dir), dir.parent()].into_iter().flatten() {
        if d.join(MERGING).exists() {
            bail!("{} is an unfinished merge (it holds {MERGING}): run the same merge command again to finish it", d.display());
        }
    }
    Ok(())
}

/// Every run folder's summary.csv below `root` (any depth), in sorted path order. A run
/// folder holds trials.csv beside it; other summary.csv files (a suite folder's table,
/// sample-quality's) are not runs.
pub fn find_summaries(root: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let entries = std::fs::read_dir(&dir).with_context(|| format!("reading folder {}", dir.display()))?;
        for e in entries {
            let p = e?.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|n| n == "summary.csv") && p.with_file_name("trials.csv").exists() {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}
