//! trials.csv rows, errors.log lines and summary.csv. One row per trial, appended and flushed
//! as each trial finishes; summary.csv is derived from the rows and rewritten after every trial.
use super::trial_set::TrialSet;
use crate::grasp::Grasp;
use crate::math::Pose;
use crate::outcome::Outcome;
use crate::report::table::SummaryRow;
use anyhow::{bail, Context, Result};
use nalgebra::{Quaternion, Translation3, UnitQuaternion};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::io::{BufRead, Write};
use std::path::Path;

/// One trial's result (a row of trials.csv). Empty optional fields mean "not known": no
/// candidate executed (`no_grasp`), or the simulation failed before the scene settled
/// (`sim_error`, explained in errors.log). New columns go at the end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// Scenario name.
    pub scenario: String,
    /// Planner name.
    pub planner: String,
    /// Trial index i.
    pub trial: u64,
    /// Trial seed, derived from (split, S0, scenario, i).
    pub seed: u64,
    /// Target kind.
    pub target_kind: String,
    /// Objects in the scene.
    pub n_objects: usize,
    /// Instances of the target kind.
    pub n_target_instances: usize,
    /// Target instance the executed candidate aimed at.
    pub chosen_instance: Option<usize>,
    /// 1 when the outcome is success (kept for readers of the CSV; must agree with `outcome`).
    pub success: u8,
    /// success, wrong_object, empty, ik_failed, slipped, sim_error, no_grasp, collision or
    /// planner_error.
    pub outcome: Outcome,
    /// Planner score of the executed candidate.
    pub score: Option<f64>,
    /// Executed TCP position x (world, m).
    pub x: Option<f64>,
    /// Executed TCP position y.
    pub y: Option<f64>,
    /// Executed TCP position z.
    pub z: Option<f64>,
    /// Executed TCP orientation, quaternion w.
    pub qw: Option<f64>,
    /// Quaternion x.
    pub qx: Option<f64>,
    /// Quaternion y.
    pub qy: Option<f64>,
    /// Quaternion z.
    pub qz: Option<f64>,
    /// Planned opening, m.
    pub width: Option<f64>,
    /// Planning time, ms: the planner's wall time, with the time of any stage it took from
    /// another row of the suite (`plan_reused_ms`) as it was measured there.
    pub plan_ms: f64,
    /// IK + grasp execution wall time, ms.
    pub sim_ms: f64,
    /// Scene build + settle + render wall time, ms.
    pub settle_ms: f64,
    /// mj_step calls while settling.
    pub settle_steps: usize,
    /// mj_step calls while executing.
    pub exec_steps: usize,
    /// Candidates the planner returned.
    pub candidates: usize,
    /// Candidates offered to IK until one was reachable.
    pub ik_tried: usize,
    /// Target instances with at least one visible pixel.
    pub visible_targets: usize,
    /// Object held at the end, if any (target or not).
    pub held_instance: Option<usize>,
    /// 1 when every object met the settling thresholds; 0 when the time limit ended settling.
    pub scene_at_rest: Option<u8>,
    /// Objects still above the settling thresholds when the time limit ended settling.
    pub still_moving: Option<usize>,
    /// Re-drops of objects that fell off the table while settling.
    pub redrops: Option<usize>,
    /// Objects off the table after their re-drops ran out (never targets).
    pub off_table: Option<usize>,
    /// TCP orientation the arm executed (the planned pose or its 180-degree roll twin),
    /// quaternion w.
    pub exec_qw: Option<f64>,
    /// Executed quaternion x.
    pub exec_qx: Option<f64>,
    /// Executed quaternion y.
    pub exec_qy: Option<f64>,
    /// Executed quaternion z.
    pub exec_qz: Option<f64>,
    /// Distance of the actual TCP from the executed pose when closing starts, mm.
    pub tcp_error_mm: Option<f64>,
    /// Rotation of the actual TCP from the executed pose when closing starts, degrees.
    pub tcp_error_deg: Option<f64>,
    /// 1 when the arm reached the grasp within tolerance before closing.
    pub arrived: Option<u8>,
    /// The sampler that proposed the executed candidate.
    pub sampler: Option<String>,
    /// Planning time drawing candidates, ms (see [`crate::planner::PlanTimes`]).
    pub plan_sampling_ms: Option<f64>,
    /// Planning time in shape completion, ms.
    pub plan_completion_ms: Option<f64>,
    /// Planning time building grasp graphs and grasp-frame grids, ms.
    pub plan_graphs_ms: Option<f64>,
    /// Planning time in network forward passes, ms.
    pub plan_network_ms: Option<f64>,
    /// Planning time in collision checking, ms.
    pub plan_collision_ms: Option<f64>,
    /// Mean displacement of the bystanders (every object but the one aimed at and the one
    /// held) from settled to the end of the hold, mm (see [`crate::sim::disturbance`]).
    pub disturb_mean_mm: Option<f64>,
    /// Largest bystander displacement, mm.
    pub disturb_max_mm: Option<f64>,
    /// Bystanders displaced more than 1 cm.
    pub disturb_moved: Option<usize>,
    /// Largest |external joint torque| / reflex threshold over the arm joints and the
    /// execution (the load averaged over the reflex's 10 ms window, as the reflex sees it;
    /// see [`crate::sim::reflex`]).
    pub peak_torque_ratio: Option<f64>,
    /// Largest estimated end-effector force over the execution, N.
    pub peak_force_n: Option<f64>,
    /// Largest load / threshold over the joints and the end-effector wrench; the reflex
    /// trips above 1 (when it is on).
    pub peak_load_ratio: Option<f64>,
    /// Fastest finger speed over every phase, m/s.
    pub peak_finger_speed: Option<f64>,
    /// Fastest finger speed in each phase, m/s: `move=..;pregrasp_wait=..;approach=..;
    /// grasp_wait=..;close=..;lift=..;hold=..` (phases the execution did not reach are left out).
    pub finger_speed_by_phase: Option<String>,
    /// Phase in which the collision reflex stopped the arm (outcome `collision`).
    pub reflex_phase: Option<String>,
    /// The quantity that tripped the reflex: joint1..joint7, force_x.., torque_x..
    pub reflex_axis: Option<String>,
    /// Its value when it tripped, Nm or N (signed).
    pub reflex_value: Option<f64>,
    /// Times the pile was dropped again while settling because it had not come to rest.
    pub settle_rebuilds: Option<usize>,
    /// 1: a success in which nothing came up with the held target and no other object moved
    /// more than 10 cm (`sim::disturbance::LiftCleanliness`); 0 otherwise.
    pub clean_success: Option<u8>,
    /// 1: another object ended 5 cm or more above its settled height while something was held.
    pub co_lifted: Option<u8>,
    /// Of `plan_ms`, the time of stages another row of the suite computed for the same
    /// observation and this planner took from it (the planner's own cost, measured in that
    /// row's trial; see [`crate::planner::memo`]); 0 when it computed everything itself. The
    /// worker time the trial took is `plan_ms - plan_reused_ms`.
    pub plan_reused_ms: Option<f64>,
    /// The git commit of the code that computed the trial (the build's, as run.json's
    /// `commit`; its `dirty` flag is in run.json): an adopted or force-resumed folder keeps
    /// each row's own.
    pub commit: Option<String>,
}

impl TrialRecord {
    /// A record with identity fields set and everything else empty.
    pub fn new(scenario: &str, planner: &str, trial: u64, seed: u64) -> TrialRecord {
        TrialRecord {
            scenario: scenario.into(),
            planner: planner.into(),
            trial,
            seed,
            target_kind: String::new(),
            n_objects: 0,
            n_target_instances: 0,
            chosen_instance: None,
            success: 0,
            outcome: Outcome::NoGrasp,
            score: None,
            x: None,
            y: None,
            z: None,
            qw: None,
            qx: None,
            qy: None,
            qz: None,
            width: None,
            plan_ms: 0.0,
            sim_ms: 0.0,
            settle_ms: 0.0,
            settle_steps: 0,
            exec_steps: 0,
            candidates: 0,
            ik_tried: 0,
            visible_targets: 0,
            held_instance: None,
            scene_at_rest: None,
            still_moving: None,
            redrops: None,
            off_table: None,
            exec_qw: None,
            exec_qx: None,
            exec_qy: None,
            exec_qz: None,
            tcp_error_mm: None,
            tcp_error_deg: None,
            arrived: None,
            sampler: None,
            plan_sampling_ms: None,
            plan_completion_ms: None,
            plan_graphs_ms: None,
            plan_network_ms: None,
            plan_collision_ms: None,
            disturb_mean_mm: None,
            disturb_max_mm: None,
            disturb_moved: None,
            peak_torque_ratio: None,
            peak_force_n: None,
            peak_load_ratio: None,
            peak_finger_speed: None,
            finger_speed_by_phase: None,
            reflex_phase: None,
            reflex_axis: None,
            reflex_value: None,
            settle_rebuilds: None,
            clean_success: None,
            co_lifted: None,
            plan_reused_ms: None,
            commit: None,
        }
    }

    /// The executed grasp exactly as recorded (the quaternion not renormalised, so the pose
    /// is the executed one bit for bit) and the instance it aimed at; None when no grasp was
    /// executed.
    pub fn executed_grasp(&self) -> Option<(Grasp, usize)> {
        let q = UnitQuaternion::new_unchecked(Quaternion::new(self.qw?, self.qx?, self.qy?, self.qz?));
        let pose = Pose::from_parts(Translation3::new(self.x?, self.y?, self.z?), q);
        Some((Grasp { pose, width: self.width? }, self.chosen_instance?))
    }

    /// Sets the outcome and the success flag together, so they cannot disagree.
    pub fn set_outcome(&mut self, outcome: Outcome) {
        self.outcome = outcome;
        self.success = (outcome == Outcome::Success) as u8;
    }
}

/// The header line of trials.csv, as this version writes it.
pub fn trials_header() -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.serialize(TrialRecord::new("", "", 0, 0)).expect("a record serializes");
    let bytes = w.into_inner().expect("writing to memory");
    String::from_utf8_lossy(&bytes).lines().next().unwrap_or_default().to_string()
}

/// Reads the finished rows of an existing trials.csv. A last line cut short by a crash (no
/// final newline) is dropped from the file; any other malformed row is an error naming the
/// line, and so is a row whose success flag disagrees with its outcome. Duplicate trial
/// indices are an error. Files from older versions still read (the optional columns they
/// lack are empty), so `compare` and `table` work on them.
pub fn read_trials(path: &Path) -> Result<Vec<TrialRecord>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let mut text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    // An unfinished last line (a run killed mid-write, or one being written now) is not a
    // row yet: readers skip it; only the run that resumes the folder drops it.
    text.truncate(finished_len(&text));
    let mut rdr = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let mut rows = Vec::new();
    let mut seen = BTreeSet::new();
    for (k, row) in rdr.deserialize::<TrialRecord>().enumerate() {
        let row = row.with_context(|| format!("{}: line {} is not a valid trial row", path.display(), k + 2))?;
        if row.success != (row.outcome == Outcome::Success) as u8 {
            bail!("{}: line {} has success {} but outcome {}; the file is corrupt", path.display(), k + 2, row.success, row.outcome);
        }
        if !seen.insert(row.trial) {
            bail!("{}: trial {} appears twice (line {}); the file is corrupt", path.display(), row.trial, k + 2);
        }
        rows.push(row);
    }
    Ok(rows)
}

/// Bytes of `text` up to and including its last newline.
fn finished_len(text: &str) -> usize {
    text.rfind('\n').map(|i| i + 1).unwrap_or(0)
}

/// Drops an unfinished last line of trials.csv (a run killed mid-write) and returns it, so
/// the resuming run can say so; its trial runs again. Call only while holding the folder's
/// lock: a line being written by a live run looks the same.
pub fn drop_torn_tail(path: &Path) -> Result<Option<String>> {
    let Ok(text) = std::fs::read_to_string(path) else { return Ok(None) };
    let keep = finished_len(&text);
    if keep == text.len() {
        return Ok(None);
    }
    let torn = text[keep..].to_string();
    let file = std::fs::OpenOptions::new().write(true).open(path).with_context(|| format!("opening {}", path.display()))?;
    file.set_len(keep as u64).with_context(|| format!("dropping the unfinished last line of {}", path.display()))?;
    Ok(Some(torn))
}

/// Appends rows to trials.csv, one flushed line per trial.
pub struct TrialWriter {
    inner: csv::Writer<std::fs::File>,
}

impl TrialWriter {
    /// Opens for appending, writing the header when the file is new or empty. A file with
    /// other columns (written by another version) is refused: rows would not line up.
    pub fn open(path: &Path) -> Result<TrialWriter> {
        let fresh = std::fs::metadata(path).map(|m| m.len() == 0).unwrap_or(true);
        if !fresh {
            let mut first = String::new();
            std::io::BufReader::new(std::fs::File::open(path).with_context(|| format!("opening {}", path.display()))?).read_line(&mut first)?;
            if first.trim_end() != trials_header() {
                bail!("{} has other columns than this clutterbench writes (an older version made it); rerun into a new --out", path.display());
            }
        }
        let file = std::fs::OpenOptions::new().create(true).append(true).open(path).with_context(|| format!("opening {}", path.display()))?;
        let inner = csv::WriterBuilder::new().has_headers(fresh).from_writer(file);
        Ok(TrialWriter { inner })
    }

    /// Appends one row and flushes it to the file.
    pub fn append(&mut self, rec: &TrialRecord) -> Result<()> {
        self.inner.serialize(rec)?;
        self.inner.flush()?;
        Ok(())
    }
}

/// The summary of the trials in `set` of one scenario and planner (other rows, e.g. from a
/// longer earlier run into the same folder, are left out): Wilson 95% intervals in percent,
/// of success and of clean success (unknown for rows made before it was recorded). The
/// runner and `merge` both summarise with it, so a merged summary equals a whole run's.
pub fn summarize(scenario: &str, planner: &str, rows: &[TrialRecord], set: &TrialSet) -> SummaryRow {
    let rows: Vec<&TrialRecord> = rows.iter().filter(|r| set.contains(r.trial)).collect();
    let successes = rows.iter().filter(|r| r.outcome == Outcome::Success).count() as u64;
    let mean_plan = if rows.is_empty() { 0.0 } else { rows.iter().map(|r| r.plan_ms).sum::<f64>() / rows.len() as f64 };
    let clean = CleanCounts::of(rows.iter().copied());
    SummaryRow::from_counts(scenario, planner, successes, rows.len() as u64, mean_plan).with_clean(clean.clean_successes, clean.co_lifted)
}

/// Writes summary.csv atomically.
pub fn write_summary(path: &Path, row: &SummaryRow) -> Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.serialize(row)?;
    let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    crate::report::write_atomic(path, &bytes)?;
    Ok(())
}

/// Writes a whole trials.csv atomically, rows in the order given: the bytes [`TrialWriter`]
/// would have appended for them (`merge` writes its joined runs with it).
pub fn write_trials(path: &Path, rows: &[TrialRecord]) -> Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r)?;
    }
    let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    crate::report::write_atomic(path, &bytes)?;
    Ok(())
}

/// The lines of an errors.log (header dropped), each with its trial index; none when the
/// file does not exist.
pub fn read_errors(path: &Path) -> Result<Vec<(u64, String)>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate().skip(1) {
        let trial = line.split('\t').next().and_then(|t| t.parse().ok());
        let trial = trial.with_context(|| format!("{}: line {} does not start with a trial index", path.display(), k + 1))?;
        out.push((trial, line.to_string()));
    }
    Ok(out)
}

/// Writes a whole errors.log atomically from lines [`read_errors`] returned.
pub fn write_errors(path: &Path, lines: &[(u64, String)]) -> Result<()> {
    let mut text = String::from("trial\tseed\tmessage\n");
    for (_, line) in lines {
        text.push_str(line);
        text.push('\n');
    }
    crate::report::write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// Appends one line per trial that failed in simulation to errors.log (tab-separated trial,
/// seed, message; the message on one line), flushed before the trial's row is written.
pub fn append_error(path: &Path, trial: u64, seed: u64, message: &str) -> Result<()> {
    let fresh = std::fs::metadata(path).map(|m| m.len() == 0).unwrap_or(true);
    let mut f = std::fs::OpenOptions::new().create(true).append(true).open(path).with_context(|| format!("opening {}", path.display()))?;
    let one_line: String = message.chars().map(|c| if c == '\n' || c == '\t' { ' ' } else { c }).collect();
    let header = if fresh { "trial\tseed\tmessage\n" } else { "" };
    f.write_all(format!("{header}{trial}\t{seed}\t{one_line}\n").as_bytes()).with_context(|| format!("writing {}", path.display()))?;
    f.sync_data()?;
    Ok(())
}

// Clean successes and co-lifts are counted with "unknown" kept apart from 0: rows of a
// trials.csv made before the `clean_success` and `co_lifted` columns read as empty, and a
// count that took them for 0 would be wrong, not small. summary.csv, the tables, the details
// and the report all count through CleanCounts.
/// Clean successes and co-lifts of a set of rows; None where unknown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CleanCounts {
    /// Successes in which nothing else came up with the target and nothing else moved more
    /// than 10 cm.
    pub clean_successes: Option<u64>,
    /// Trials in which another object came up with the lift.
    pub co_lifted: Option<u64>,
}

impl CleanCounts {
    /// The counts of `rows`. Each is known only when the rows come from a version that
    /// records it (some row has it) and every row it could count has it: for clean
    /// successes every success (a failure is never a clean success, so a failure without
    /// the field, e.g. a `planner_error` row, counts 0), for co-lifts every row that
    /// executed a grasp (nothing executed, nothing lifted).
    pub fn of<'a>(rows: impl IntoIterator<Item = &'a TrialRecord>) -> CleanCounts {
        let rows: Vec<&TrialRecord> = rows.into_iter().collect();
        let known = |field: fn(&TrialRecord) -> Option<u8>, needed: fn(&TrialRecord) -> bool| {
            let recorded = rows.iter().any(|r| field(r).is_some());
            let complete = rows.iter().filter(|r| needed(r)).all(|r| field(r).is_some());
            (recorded && complete).then(|| rows.iter().filter(|r| field(r) == Some(1)).count() as u64)
        };
        CleanCounts { clean_successes: known(|r| r.clean_success, |r| r.outcome == Outcome::Success), co_lifted: known(|r| r.co_lifted, |r| r.chosen_instance.is_some()) }
    }
}

#[cfg(test)]
mod clean_tests {
    use super::*;

    fn row(trial: u64, outcome: Outcome, clean: Option<u8>, co: Option<u8>) -> TrialRecord {
        let mut r = TrialRecord::new("block-dense", "g2n2", trial, trial);
        r.set_outcome(outcome);
        r.chosen_instance = (outcome != Outcome::NoGrasp && outcome != Outcome::PlannerError).then_some(0);
        (r.clean_success, r.co_lifted) = (clean, co);
        r
    }

    #[test]
    fn known_counts_and_unknown_kept_apart_from_zero() {
        // 3 successes (2 clean, 1 with a co-lift), a slip with a co-lift, a planner error that
        // records nothing: 2 clean successes, 2 co-lifts.
        let rows = [
            row(0, Outcome::Success, Some(1), Some(0)),
            row(1, Outcome::Success, Some(1), Some(0)),
            row(2, Outcome::Success, Some(0), Some(1)),
            row(3, Outcome::Slipped, Some(0), Some(1)),
            row(4, Outcome::PlannerError, None, None),
        ];
        assert_eq!(CleanCounts::of(&rows), CleanCounts { clean_successes: Some(2), co_lifted: Some(2) });
        // An old file: no row records either: unknown, not 0.
        let old: Vec<TrialRecord> = rows.iter().map(|r| TrialRecord { clean_success: None, co_lifted: None, ..r.clone() }).collect();
        assert_eq!(CleanCounts::of(&old), CleanCounts { clean_successes: None, co_lifted: None });
        // A success without the field among rows with it: the count would be a guess.
        let mut partial = rows.to_vec();
        partial[1].clean_success = None;
        partial[3].co_lifted = None;
        assert_eq!(CleanCounts::of(&partial), CleanCounts { clean_successes: None, co_lifted: None });
        // No rows, nothing known.
        assert_eq!(CleanCounts::of(&[]), CleanCounts::default());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A created scratch folder and its guard (removed when dropped, also on a panic).
    fn temp(tag: &str) -> (tempfile::TempDir, std::path::PathBuf) {
        let root = tempfile::tempdir().unwrap();
        let d = root.path().join(tag);
        std::fs::create_dir_all(&d).unwrap();
        (root, d)
    }

    #[test]
    fn rows_round_trip_and_a_success_flag_must_match_the_outcome() {
        let (_dir_scratch, dir) = temp("flag");
        let path = dir.join("trials.csv");
        let mut rec = TrialRecord::new("block-dense", "random", 0, 11);
        rec.set_outcome(Outcome::WrongObject);
        let mut w = TrialWriter::open(&path).unwrap();
        w.append(&rec).unwrap();
        rec.trial = 1;
        rec.set_outcome(Outcome::Success);
        w.append(&rec).unwrap();
        drop(w);
        let rows = read_trials(&path).unwrap();
        assert_eq!((rows[0].outcome, rows[0].success, rows[1].outcome, rows[1].success), (Outcome::WrongObject, 0, Outcome::Success, 1));
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains(",0,wrong_object,"), "{text}");
        std::fs::write(&path, text.replace(",0,wrong_object,", ",1,wrong_object,")).unwrap();
        let err = format!("{:#}", read_trials(&path).unwrap_err());
        assert!(err.contains("trials.csv: line 2 has success 1 but outcome wrong_object"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_summary_counts_clean_successes_over_the_trial_set_and_keeps_unknown_apart() {
        // Trials 0..4 of the set: 3 successes, 2 of them clean, one co-lift (on a slip);
        // trial 5 is outside the set and is not counted.
        let mut rows = Vec::new();
        for (trial, outcome, clean, co) in [(0, Outcome::Success, 1, 0), (1, Outcome::Success, 0, 0), (2, Outcome::Success, 1, 0), (3, Outcome::Slipped, 0, 1), (5, Outcome::Success, 1, 1)] {
            let mut r = TrialRecord::new("block-dense", "g2n2", trial, trial);
            r.set_outcome(outcome);
            (r.chosen_instance, r.clean_success, r.co_lifted) = (Some(0), Some(clean), Some(co));
            rows.push(r);
        }
        let set = TrialSet::all(4);
        let s = summarize("block-dense", "g2n2", &rows, &set);
        assert_eq!((s.trials, s.successes, s.clean_successes, s.co_lifted), (4, 3, Some(2), Some(1)));
        assert_eq!(s.clean_pct, Some(50.0));
        // Wilson 2 of 4 (see report::table's hand computation): [15.0, 85.0] %.
        assert!((s.clean_ci95_low.unwrap() - 15.0039).abs() < 1e-3 && (s.clean_ci95_high.unwrap() - 84.9961).abs() < 1e-3, "{s:?}");
        // The success figures are as before the clean columns.
        let plain = SummaryRow::from_counts("block-dense", "g2n2", 3, 4, 0.0);
        assert_eq!((s.success_pct, s.ci95_low, s.ci95_high), (plain.success_pct, plain.ci95_low, plain.ci95_high));
        // Rows of an older file (no clean columns): unknown, written as empty fields.
        for r in &mut rows {
            (r.clean_success, r.co_lifted) = (None, None);
        }
        let old = summarize("block-dense", "g2n2", &rows, &set);
        assert_eq!((old.successes, old.clean_successes, old.clean_pct, old.co_lifted), (3, None, None, None));
        let (_dir_scratch, dir) = temp("summary");
        write_summary(&dir.join("summary.csv"), &old).unwrap();
        let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
        assert!(
            text.starts_with("scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted\n")
                && text.ends_with(",,,,,\n"),
            "{text}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn older_files_read_but_are_never_appended_to() {
        let (_dir_scratch, dir) = temp("old");
        let path = dir.join("trials.csv");
        let header = "scenario,planner,trial,seed,target_kind,n_objects,n_target_instances,chosen_instance,success,outcome,score,x,y,z,qw,qx,qy,qz,width,plan_ms,sim_ms,settle_ms,settle_steps,exec_steps,candidates,ik_tried,visible_targets,held_instance";
        std::fs::write(&path, format!("{header}\nblock-dense,random,0,5,cube,35,5,,0,no_grasp,,,,,,,,,,1.0,2.0,3.0,100,0,0,0,5,\n")).unwrap();
        let rows = read_trials(&path).unwrap();
        assert_eq!((rows[0].outcome, rows[0].scene_at_rest, rows[0].arrived), (Outcome::NoGrasp, None, None));
        // Columns added since (clean success, the commit) read as unknown, and clean success
        // stays unknown in the summary.
        assert_eq!((rows[0].clean_success, rows[0].co_lifted, rows[0].commit.as_deref()), (None, None, None));
        let s = summarize("block-dense", "random", &rows, &TrialSet::all(1));
        assert_eq!((s.trials, s.successes, s.clean_successes, s.co_lifted), (1, 0, None, None));
        let err = TrialWriter::open(&path).err().expect("an old header is refused").to_string();
        assert!(err.contains("older version") && err.contains("--out"), "{err}");
        assert!(trials_header().ends_with("held_instance,scene_at_rest,still_moving,redrops,off_table,exec_qw,exec_qx,exec_qy,exec_qz,tcp_error_mm,tcp_error_deg,arrived,sampler,plan_sampling_ms,plan_completion_ms,plan_graphs_ms,plan_network_ms,plan_collision_ms,disturb_mean_mm,disturb_max_mm,disturb_moved,peak_torque_ratio,peak_force_n,peak_load_ratio,peak_finger_speed,finger_speed_by_phase,reflex_phase,reflex_axis,reflex_value,settle_rebuilds,clean_success,co_lifted,plan_reused_ms,commit"));
        let log = dir.join("errors.log");
        append_error(&log, 3, 99, "settling\ndiverged").unwrap();
        append_error(&log, 4, 100, "again").unwrap();
        assert_eq!(std::fs::read_to_string(&log).unwrap(), "trial\tseed\tmessage\n3\t99\tsettling diverged\n4\t100\tagain\n");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
