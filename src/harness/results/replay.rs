//! `clutterbench replay`: one recorded trial simulated again, with pictures. The scene is
//! rebuilt and settled from the recorded seed, then the recorded executed grasp (pose and
//! opening from trials.csv, not a new plan) goes through the trial's own execution path
//! ([`crate::harness::running::trial::execute_recorded`]) with the run's execution settings, while an observer
//! renders the planner's camera and a side view every few steps. replay.json puts the
//! replayed outcome and disturbance beside the recorded ones.
use super::recorded::RecordedRun;
use crate::harness::running::records::TrialRecord;
use crate::harness::running::trial::execute_recorded;
use crate::imaging;
use crate::math::{look_at, Pose};
use crate::observation::intrinsics_from_fovy;
use crate::outcome::Outcome;
use crate::sim::camera::{camera_pose, render_view, CameraConfig};
use crate::sim::execute::Phase;
use crate::sim::rehearsal::Rehearsal;
use crate::workspace::FOOTPRINT_CENTRE;
use crate::workspace::TABLE_HEIGHT;
use anyhow::{bail, Context, Result};
use mujoco_rs::prelude::{MjData, MjModel};
use nalgebra::Point3;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A frame every this many simulation steps by default (20 steps of 2 ms: 25 frames per
/// simulated second).
pub const DEFAULT_EVERY: u64 = 20;

/// What to replay and how to film it.
#[derive(Clone, Debug)]
pub struct ReplayRequest {
    /// The run folder (run.json, trials.csv).
    pub run_dir: PathBuf,
    /// Trial index.
    pub trial: u64,
    /// Output folder.
    pub out: PathBuf,
    /// A frame every this many simulation steps.
    pub every: usize,
    /// Frame width in pixels [default: the run's camera width]; the height keeps its aspect.
    pub width: Option<usize>,
}

/// The columns of a trial row that an execution determines, compared between the record
/// and the replay.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Executed {
    /// Outcome.
    pub outcome: Outcome,
    /// Object held at the end.
    pub held_instance: Option<usize>,
    /// Simulation steps of the execution.
    pub exec_steps: usize,
    /// Executed TCP orientation (w, x, y, z): the pose or its roll twin.
    pub exec_quat: [Option<f64>; 4],
    /// TCP position error when closing started, mm.
    pub tcp_error_mm: Option<f64>,
    /// 1 when the arm arrived within tolerance.
    pub arrived: Option<u8>,
    /// Mean bystander displacement, mm.
    pub disturb_mean_mm: Option<f64>,
    /// Largest bystander displacement, mm.
    pub disturb_max_mm: Option<f64>,
    /// Bystanders moved more than 1 cm.
    pub disturb_moved: Option<usize>,
    /// Fastest finger speed per phase, m/s (`move=0.0490;...`).
    pub finger_speed_by_phase: Option<String>,
    /// The phase and axis where the collision reflex tripped.
    pub reflex: Option<(String, String)>,
}

impl Executed {
    fn of(r: &TrialRecord) -> Executed {
        Executed {
            outcome: r.outcome,
            held_instance: r.held_instance,
            exec_steps: r.exec_steps,
            exec_quat: [r.exec_qw, r.exec_qx, r.exec_qy, r.exec_qz],
            tcp_error_mm: r.tcp_error_mm,
            arrived: r.arrived,
            disturb_mean_mm: r.disturb_mean_mm,
            disturb_max_mm: r.disturb_max_mm,
            disturb_moved: r.disturb_moved,
            finger_speed_by_phase: r.finger_speed_by_phase.clone(),
            reflex: r.reflex_phase.clone().zip(r.reflex_axis.clone()),
        }
    }
}

/// replay.json.
#[derive(Clone, Debug, Serialize)]
pub struct ReplayReport {
    /// The run folder.
    pub run: String,
    /// Planner of the run.
    pub planner: String,
    /// Scenario.
    pub scenario: String,
    /// Trial index.
    pub trial: u64,
    /// Trial seed.
    pub seed: u64,
    /// Steps between frames.
    pub every_steps: usize,
    /// Simulated seconds between frames.
    pub frame_seconds: f64,
    /// Frames per view (frames/camera_NNNN.png, frames/side_NNNN.png).
    pub frames: usize,
    /// The MP4 files written (none without ffmpeg).
    pub videos: Vec<String>,
    /// What trials.csv recorded.
    pub recorded: Executed,
    /// What the replay measured.
    pub replayed: Executed,
    /// True when the two agree exactly.
    pub reproduced: bool,
}

/// The side view: from the robot's right, far enough back to see the arm lift.
fn side_view() -> Pose {
    let (cx, cy) = (FOOTPRINT_CENTRE[0] - 0.05, FOOTPRINT_CENTRE[1]);
    look_at(Point3::new(cx, cy - 1.3, TABLE_HEIGHT + 0.55), Point3::new(cx, cy, TABLE_HEIGHT + 0.25))
}

/// Replays the trial and writes OUT/frames/*.png, OUT/{camera,side}.mp4 (with ffmpeg) and
/// OUT/replay.json. The report says whether the replay reproduced the record.
pub fn replay(req: &ReplayRequest) -> Result<ReplayReport> {
    if req.every == 0 {
        bail!("--every must be at least 1");
    }
    let run = RecordedRun::open(&req.run_dir)?;
    let row = run.trial(req.trial)?;
    let Some((grasp, instance)) = row.executed_grasp() else {
        bail!("trial {} of {} executed no grasp (outcome {}); there is nothing to replay", req.trial, req.run_dir.display(), row.outcome);
    };
    let kinds = run.load_kinds()?;
    eprintln!("replay: settling the scene of trial {} (seed {}), {} objects", req.trial, row.seed, row.n_objects);
    let scene = run.scene(row, &kinds)?;
    let frames_dir = req.out.join("frames");
    std::fs::create_dir_all(&frames_dir).with_context(|| format!("creating {}", frames_dir.display()))?;

    let w = req.width.unwrap_or(run.camera.width).max(16);
    let h = (w * run.camera.height / run.camera.width.max(1)).max(16);
    let cfg = CameraConfig { width: w, height: h, noise: None, ..run.camera };
    let settled = scene.settled_data();
    let (cam_pose, cam_k) = camera_pose(&settled, &scene.layout, &cfg)?;
    let views = [("camera", cam_pose, cam_k), ("side", side_view(), intrinsics_from_fovy(50.0, w, h))];
    let mut rehearsal = Rehearsal::new(&scene, run.exec)?;

    // Rendering only reads the state (ray casts use MuJoCo's scratch stack), so the filmed
    // execution is the unfilmed one.
    let mut frames = 0usize;
    let mut failed: Option<anyhow::Error> = None;
    // Progress about once a second: the recorded trial says how many steps it ran.
    let expected = row.exec_steps.div_ceil(req.every).max(1);
    let mut last_note = std::time::Instant::now();
    let mut film = |data: &mut MjData<Arc<MjModel>>, step: usize, _phase: Phase| {
        if !step.is_multiple_of(req.every) || failed.is_some() {
            return;
        }
        if last_note.elapsed().as_secs_f64() >= 1.0 {
            eprintln!("replay: frame {frames} of about {expected} (step {step} of {})", row.exec_steps);
            last_note = std::time::Instant::now();
        }
        for (name, pose, k) in &views {
            let f = render_view(data, &scene.layout, pose, k, &cfg, &mut crate::rng::stream(0));
            let path = frames_dir.join(format!("{name}_{frames:04}.png"));
            if let Err(e) = imaging::write_rgb(&path, f.intrinsics.width, f.intrinsics.height, &f.rgb) {
                failed = Some(e);
            }
        }
        frames += 1;
    };
    let mut rec = TrialRecord::new(&row.scenario, &row.planner, row.trial, row.seed);
    let reached = execute_recorded(&mut rehearsal, &grasp.pose, grasp.width, instance, &mut rec, &mut film);
    if !rec.exec_steps.is_multiple_of(req.every) {
        // The end of the hold, where the outcome was judged.
        film(rehearsal.data_mut(), 0, Phase::Hold);
    }
    if let Some(e) = failed {
        return Err(e);
    }
    if !reached {
        rec.set_outcome(Outcome::IkFailed);
    }
    let dt = scene.model.opt().timestep;
    let frame_seconds = req.every as f64 * dt;
    let videos = encode_videos(&req.out, &views.map(|v| v.0), frame_seconds)?;
    let (recorded, replayed) = (Executed::of(row), Executed::of(&rec));
    let report = ReplayReport {
        run: req.run_dir.display().to_string(),
        planner: row.planner.clone(),
        scenario: row.scenario.clone(),
        trial: row.trial,
        seed: row.seed,
        every_steps: req.every,
        frame_seconds,
        frames,
        videos,
        reproduced: recorded == replayed,
        recorded,
        replayed,
    };
    let path = req.out.join("replay.json");
    crate::report::write_atomic(&path, (serde_json::to_string_pretty(&report)? + "\n").as_bytes())?;
    Ok(report)
}

/// One MP4 per view from its frames, in real time, when ffmpeg is on PATH; otherwise says
/// so and writes none.
fn encode_videos(out: &Path, views: &[&str], frame_seconds: f64) -> Result<Vec<String>> {
    let fps = format!("{:.3}", 1.0 / frame_seconds);
    let mut written = Vec::new();
    for view in views {
        let file = format!("{view}.mp4");
        let status = std::process::Command::new("ffmpeg")
            .args(["-y", "-loglevel", "error", "-framerate", &fps, "-i"])
            .arg(out.join("frames").join(format!("{view}_%04d.png")))
            // H.264 in yuv420p wants even sides.
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"])
            .arg(out.join(&file))
            .status();
        match status {
            Ok(s) if s.success() => written.push(file),
            Ok(s) => bail!("ffmpeg failed ({s}) encoding {}", out.join(&file).display()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                eprintln!("ffmpeg is not on PATH: no MP4 written (the frames are in {})", out.join("frames").display());
                return Ok(written);
            }
            Err(e) => return Err(e).context("running ffmpeg"),
        }
    }
    Ok(written)
}
