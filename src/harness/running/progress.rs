//! Progress for people: a bar with ETA and the running success rate on a terminal, plain
//! periodic lines otherwise (logs, CI).
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::Instant;

/// Reports finished trials.
pub struct Progress {
    bar: Option<ProgressBar>,
    label: String,
    total: u64,
    done: u64,
    successes: u64,
    start: Instant,
    last_line: Instant,
}

impl Progress {
    /// Starts for `total` trials of which `done` (with `successes`) are already finished.
    pub fn new(label: String, total: u64, done: u64, successes: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            b.set_style(ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg} ETA {eta}").expect("valid template").progress_chars("=> "));
            b.set_prefix(label.clone());
            b.set_position(done);
            b
        });
        Progress { bar, label, total, done, successes, start: Instant::now(), last_line: Instant::now() }
    }

    /// One more trial finished.
    pub fn finish_trial(&mut self, success: bool) {
        self.done += 1;
        self.successes += success as u64;
        let rate = 100.0 * self.successes as f64 / self.done.max(1) as f64;
        match &self.bar {
            Some(b) => {
                b.set_position(self.done);
                b.set_message(format!("success {rate:.1}%"));
            }
            None => {
                if self.last_line.elapsed().as_secs_f64() >= 10.0 || self.done == self.total {
                    self.last_line = Instant::now();
                    eprintln!("{}: {}/{} trials, success {:.1}%, {:.1} s elapsed", self.label, self.done, self.total, rate, self.start.elapsed().as_secs_f64());
                }
            }
        }
    }

    /// Ends the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}
