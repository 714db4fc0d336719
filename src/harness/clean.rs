//! Clean successes and co-lifts counted over a set of trial rows, with "unknown" kept apart
//! from 0: rows of a trials.csv made before the `clean_success` and `co_lifted` columns read
//! as empty, and a count that took them for 0 would be wrong, not small. summary.csv, the
//! tables, the details and the report all count through here.
use super::records::TrialRecord;
use crate::outcome::Outcome;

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
mod tests {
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
