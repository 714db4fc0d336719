//! `external:cmd=COMMAND[,timeout=SECONDS,name=LABEL]`: a planner in another process, in any
//! language, speaking docs/planner-protocol.md over its standard input and output.
//!
//! The harness keeps a pool of running processes: a trial takes one (starting a new one when
//! none is free, so there is one per worker), sends the observation and waits for the reply
//! at most `timeout`. A process that exits, hangs or replies with something malformed is
//! killed and dropped (the next trial starts a fresh one), and the trial fails: a
//! `planner_error` row. The command is started once when the
//! planner is built, so a command that cannot start or fails the handshake is an error before
//! the first trial (that process is stopped when the run starts, and each worker's
//! process keeps its stderr in OUT/external/worker-K.stderr); its handshake goes into run.json, and so does the sha256 of every file the
//! command names ([`Planner::weights`]), so a resume with a changed script is refused.
use super::protocol::{self, Handshake};
use super::{Candidate, PlanInput, Planner, PlannerSpec};
use anyhow::{anyhow, bail, Context, Result};
use rand_chacha::ChaCha8Rng;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::Mutex;
use std::time::Duration;

/// Reply timeout unless the spec sets one, seconds.
pub const DEFAULT_TIMEOUT_S: f64 = 120.0;

/// One running planner process.
struct Process {
    child: Child,
    stdin: ChildStdin,
    /// Lines of its standard output; closed when it exits.
    lines: Receiver<std::io::Result<String>>,
    /// Where its standard error goes.
    stderr_path: PathBuf,
}

impl Process {
    fn send(&mut self, bytes: &[u8]) -> Result<()> {
        self.stdin.write_all(bytes).and_then(|_| self.stdin.flush()).map_err(|e| anyhow!("writing to the planner failed ({e}): it has probably exited"))
    }

    /// The next line, waiting at most `timeout`.
    fn reply(&mut self, timeout: Duration) -> Result<String> {
        match self.lines.recv_timeout(timeout) {
            Ok(Ok(line)) => Ok(line),
            Ok(Err(e)) => bail!("reading the planner's reply failed: {e}"),
            Err(RecvTimeoutError::Timeout) => bail!("no reply within {:.0} s (timeout=SECONDS sets the limit)", timeout.as_secs_f64()),
            Err(RecvTimeoutError::Disconnected) => {
                let status = self.child.wait().map(|s| s.to_string()).unwrap_or_else(|e| format!("status unknown: {e}"));
                bail!("the planner exited ({status})")
            }
        }
    }

    fn kill(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The last `n` bytes of a file, for error messages.
fn tail(path: &Path, n: usize) -> String {
    let bytes = std::fs::read(path).unwrap_or_default();
    let start = bytes.len().saturating_sub(n);
    String::from_utf8_lossy(&bytes[start..]).trim().to_string()
}

/// A planner served by another process.
pub struct ExternalPlanner {
    label: String,
    cmd: String,
    timeout: Duration,
    handshake: Handshake,
    /// Files the command names (the script): their sha256 goes into run.json.
    files: Vec<PathBuf>,
    /// Idle processes.
    pool: Mutex<Vec<Process>>,
    /// Processes started so far (numbers the workers' stderr files).
    started: AtomicUsize,
    /// Where the processes' standard error goes.
    stderr_dir: Mutex<PathBuf>,
}

impl ExternalPlanner {
    /// From a spec: `cmd` (required), `timeout` (seconds), `name` (the label). Starts the
    /// command once and shakes hands, so a command that cannot start fails here.
    pub fn from_spec(spec: &PlannerSpec) -> Result<Self> {
        spec.only(&["cmd", "timeout", "name"])?;
        let cmd = spec
            .options
            .get("cmd")
            .filter(|c| !c.trim().is_empty())
            .cloned()
            .ok_or_else(|| anyhow!("--planner external: needs cmd=COMMAND, e.g. 'external:cmd=\"python3 my_planner.py\",timeout=60' (docs/planner-protocol.md)"))?;
        let timeout = match spec.options.get("timeout") {
            None => DEFAULT_TIMEOUT_S,
            Some(t) => match t.parse::<f64>() {
                Ok(s) if s > 0.0 && s.is_finite() => s,
                _ => bail!("--planner external: timeout={t} must be a positive number of seconds"),
            },
        };
        let label = spec.options.get("name").cloned().unwrap_or_else(|| "external".to_string());
        if label.is_empty() || label.contains(['/', ',', ' ']) {
            bail!("--planner external: name={label} must be a non-empty label without '/', ',' or spaces (it names result folders and table rows)");
        }
        let files = named_files(&cmd);
        let stderr_dir = std::env::temp_dir().join(format!("clutterbench-external-{}", std::process::id()));
        let mut planner = ExternalPlanner {
            label,
            cmd,
            timeout: Duration::from_secs_f64(timeout),
            handshake: Handshake { name: String::new(), version: String::new(), settings: serde_json::Value::Null },
            files,
            pool: Mutex::new(Vec::new()),
            started: AtomicUsize::new(0),
            stderr_dir: Mutex::new(stderr_dir),
        };
        let (process, handshake) = planner.start().with_context(|| format!("--planner external: the command `{}` did not start as a planner", planner.cmd))?;
        planner.handshake = handshake;
        planner.pool.get_mut().unwrap_or_else(|e| e.into_inner()).push(process);
        Ok(planner)
    }

    /// The handshake the planner gave.
    pub fn handshake(&self) -> &Handshake {
        &self.handshake
    }

    /// Starts a process and shakes hands.
    fn start(&self) -> Result<(Process, Handshake)> {
        let worker = self.started.fetch_add(1, Ordering::Relaxed);
        let dir = self.stderr_dir.lock().unwrap_or_else(|e| e.into_inner()).clone();
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let stderr_path = dir.join(format!("worker-{worker}.stderr"));
        let stderr = std::fs::OpenOptions::new().create(true).append(true).open(&stderr_path).with_context(|| format!("opening {}", stderr_path.display()))?;
        let mut child = Command::new("sh").arg("-c").arg(&self.cmd).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(stderr).spawn().with_context(|| format!("starting `sh -c {}`", self.cmd))?;
        let stdin = child.stdin.take().ok_or_else(|| anyhow!("no stdin pipe"))?;
        let stdout = child.stdout.take().ok_or_else(|| anyhow!("no stdout pipe"))?;
        let (tx, lines) = mpsc::channel();
        std::thread::spawn(move || {
            let mut r = BufReader::new(stdout);
            loop {
                let mut line = String::new();
                match r.read_line(&mut line) {
                    Ok(0) => break,
                    Ok(_) => {
                        if tx.send(Ok(line)).is_err() {
                            break;
                        }
                    }
                    Err(e) => {
                        let _ = tx.send(Err(e));
                        break;
                    }
                }
            }
        });
        let mut p = Process { child, stdin, lines, stderr_path };
        let shake = (|| {
            p.send(&protocol::hello(worker))?;
            protocol::parse_hello(&p.reply(self.timeout)?)
        })();
        match shake {
            Ok(h) => Ok((p, h)),
            Err(e) => {
                let path = p.stderr_path.clone();
                p.kill();
                Err(with_stderr(e.context("the handshake failed"), &path))
            }
        }
    }

    /// One trial on a process of the pool (or a new one).
    fn ask(&self, input: &PlanInput<'_>) -> Result<Vec<Candidate>> {
        let idle = self.pool.lock().unwrap_or_else(|e| e.into_inner()).pop();
        let mut p = match idle {
            Some(p) => p,
            None => {
                let (p, h) = self.start()?;
                if h != self.handshake {
                    let path = p.stderr_path.clone();
                    p.kill();
                    bail!("a restarted planner gave another handshake ({h:?}) than the first ({:?}); see {}", self.handshake, path.display());
                }
                p
            }
        };
        let message = protocol::plan_message(input.obs, &input.trial, input.config.candidates_per_instance);
        let reply = p.send(&message).and_then(|_| p.reply(self.timeout));
        // Ok(result): the process is in step (a reply of candidates, or an error it sent on
        // purpose) and goes back to the pool; Err: it exited, hung or sent something
        // malformed, and is restarted.
        let parsed: Result<Result<Vec<Candidate>>> = reply.and_then(|line| match protocol::parse_candidates(&line, &input.obs.target_instances) {
            Ok(c) => Ok(Ok(c)),
            Err(e) if protocol::is_error_reply(&line) => Ok(Err(e)),
            Err(e) => Err(e),
        });
        match parsed {
            Ok(outcome) => {
                self.pool.lock().unwrap_or_else(|e| e.into_inner()).push(p);
                outcome
            }
            Err(e) => {
                let path = p.stderr_path.clone();
                p.kill();
                Err(with_stderr(e.context("the planner process is restarted for the next trial"), &path))
            }
        }
    }
}

/// `e` with the tail of the process's standard error.
fn with_stderr(e: anyhow::Error, path: &Path) -> anyhow::Error {
    let t = tail(path, 1500);
    if t.is_empty() {
        e.context(format!("its stderr ({}) is empty", path.display()))
    } else {
        e.context(format!("its stderr ({}) ends with:\n{t}", path.display()))
    }
}

/// The words of a command that name existing files (the script and its data), without quotes.
fn named_files(cmd: &str) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = Vec::new();
    for w in cmd.split_whitespace() {
        let w = w.trim_matches(|c| c == '"' || c == '\'');
        let p = Path::new(w);
        // The interpreter (python3, a venv's python) is the environment, not the planner.
        let interpreter = p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("python") || n == "sh" || n == "bash" || n == "env");
        if !interpreter && p.is_file() && !out.iter().any(|o| o.file_name() == p.file_name()) {
            out.push(p.to_path_buf());
        }
    }
    out
}

impl Drop for ExternalPlanner {
    fn drop(&mut self) {
        for mut p in self.pool.get_mut().unwrap_or_else(|e| e.into_inner()).drain(..) {
            let _ = p.send(&protocol::bye());
            drop(p.stdin);
            // Give it a moment to exit on its own, then make sure.
            for _ in 0..20 {
                if matches!(p.child.try_wait(), Ok(Some(_))) {
                    break;
                }
                std::thread::sleep(Duration::from_millis(10));
            }
            let _ = p.child.kill();
            let _ = p.child.wait();
        }
    }
}

impl Planner for ExternalPlanner {
    fn name(&self) -> &str {
        &self.label
    }

    fn plan(&self, input: PlanInput<'_>, _rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        // The trial turns any planner error into a planner_error row.
        self.ask(&input)
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({
            "cmd": self.cmd,
            "timeout_s": self.timeout.as_secs_f64(),
            "protocol": protocol::PROTOCOL,
            "handshake": {"name": self.handshake.name, "version": self.handshake.version, "settings": self.handshake.settings},
        })
    }

    fn weights(&self) -> Vec<PathBuf> {
        self.files.clone()
    }

    fn set_output_dir(&self, dir: &Path) {
        *self.stderr_dir.lock().unwrap_or_else(|e| e.into_inner()) = dir.join("external");
        self.started.store(0, Ordering::Relaxed);
        // Processes started before (the handshake's) log elsewhere: the run's trials start
        // their own, so every trial's stderr is kept in the run's folder.
        for p in self.pool.lock().unwrap_or_else(|e| e.into_inner()).drain(..) {
            p.kill();
        }
    }
}
