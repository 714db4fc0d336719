//! MuJoCo's own per-stage timers (`mjData.timer`), summed over executions: where simulation
//! time goes (collision, constraint solver, ...). MuJoCo records durations only when a
//! clock callback (`mjcb_time`) is installed; [`enable`] installs one for the process.
use mujoco_rs::mujoco_c::{mjcb_time, mjtNum, mjtTimer};
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use std::sync::{Once, OnceLock};
use std::time::Instant;

static CLOCK_START: OnceLock<Instant> = OnceLock::new();
static INSTALL: Once = Once::new();

unsafe extern "C" fn seconds_since_start() -> mjtNum {
    CLOCK_START.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// Installs the clock callback so MuJoCo fills its timers (seconds). Idempotent; costs two
/// clock reads per timed stage.
pub fn enable() {
    INSTALL.call_once(|| {
        CLOCK_START.get_or_init(Instant::now);
        // SAFETY: written once, before any caller reads the timers; the callback only reads
        // a monotonic clock and is safe to call from every thread.
        unsafe { mjcb_time = Some(seconds_since_start) };
    });
}

/// The stages reported, in order, with their timer.
pub const STAGES: [(&str, mjtTimer); 8] = [
    ("step", mjtTimer::mjTIMER_STEP),
    ("kinematics", mjtTimer::mjTIMER_POS_KINEMATICS),
    ("inertia", mjtTimer::mjTIMER_POS_INERTIA),
    ("collision", mjtTimer::mjTIMER_POS_COLLISION),
    ("constraint_build", mjtTimer::mjTIMER_POS_MAKE),
    ("solver", mjtTimer::mjTIMER_CONSTRAINT),
    ("actuation", mjtTimer::mjTIMER_ACTUATION),
    ("integration", mjtTimer::mjTIMER_ADVANCE),
];

/// Seconds per stage of [`STAGES`], and the number of steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MjTimes {
    /// Seconds per stage, in the order of [`STAGES`].
    pub seconds: [f64; 8],
    /// Steps timed.
    pub steps: u64,
}

impl MjTimes {
    /// Adds what `data`'s timers hold (they restart at every `mj_resetData`).
    pub fn add<M: ModelType>(&mut self, data: &MjData<M>) {
        let t = data.timer();
        for (k, (_, which)) in STAGES.iter().enumerate() {
            self.seconds[k] += t[*which as usize].duration;
        }
        self.steps += t[mjtTimer::mjTIMER_STEP as usize].number.max(0) as u64;
    }

    /// Sums two.
    pub fn merge(&mut self, other: &MjTimes) {
        for k in 0..self.seconds.len() {
            self.seconds[k] += other.seconds[k];
        }
        self.steps += other.steps;
    }
}
