//! The slip study (`clutterbench slip-study`): why held objects slip. Each recorded trial's
//! executed grasp is executed again from its rebuilt settled scene, as a replay does, while
//! an observer measures the grip on the instance aimed at: where its centre of mass sat in
//! the hand's frame when the fingers began to close (the grasp's position on the object),
//! the force and contacts of each pad once closed, the friction coefficient that force would
//! need to carry the object's weight, and, while lifting and holding, the weakest squeeze,
//! how far the object slid and turned in the hand, and when it lost a pad. The execution
//! does not read any of it, so the replayed outcome is the recorded one whenever the code
//! and settings are (grip.csv has both). With moves to try (`--deeper`, `--centred`), each
//! grasp is also executed moved in its own frame, nothing else changed: a centimetre or two
//! deeper into the hand, or across the pads' width until the target's centre of mass lies
//! in the plane the fingers close in. Whether a slipped grasp then holds tells the choice of
//! grasp from the physics. Writes OUT/grip.csv (one row per trial and move) and
//! OUT/summary.md (per target kind and replayed outcome; per kind, recorded outcome and move).
use super::super::results::recorded::RecordedRun;
use crate::harness::running::records::TrialRecord;
use crate::harness::running::trial::execute_recorded;
use crate::outcome::Outcome;
use crate::report::stats::median;
use crate::sim::execute::Phase;
use crate::sim::grip::{self, PadContact};
use crate::sim::rehearsal::Rehearsal;
use anyhow::{anyhow, bail, Context, Result};
use mujoco_rs::prelude::{MjData, MjModel};
use nalgebra::{UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Arc;

/// Gravity the object's weight is computed with, m/s^2 (the scenes' MuJoCo default).
const GRAVITY: f64 = 9.81;

/// What to study.
#[derive(Clone, Debug)]
pub struct SlipRequest {
    /// Run folders (run.json, trials.csv).
    pub runs: Vec<PathBuf>,
    /// Only trials whose recorded outcome is one of these (all executed trials when empty).
    pub outcomes: Vec<Outcome>,
    /// At most this many trials per run folder, in trial order.
    pub max_per_run: Option<usize>,
    /// Worker threads.
    pub jobs: usize,
    /// Output folder.
    pub out: PathBuf,
    /// Besides each grasp as recorded, the same grasp moved so, each its own execution.
    pub moves: Vec<Move>,
}

/// How a recorded grasp is moved, in its own frame, for one of the study's executions; the
/// orientation, opening and scene stay as recorded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Move {
    /// As recorded.
    None,
    /// Along its approach (TCP +z), metres; positive: deeper into the hand, so the object
    /// sits that much further up the pads.
    Deeper(f64),
    /// Along the pads' width (TCP x) until the target's settled centre of mass lies in the
    /// TCP's y-z plane, the plane the fingers close in.
    Centred,
}

impl Move {
    /// The move's name in grip.csv and summary.md.
    pub fn label(&self) -> String {
        match self {
            Move::None => "as recorded".into(),
            Move::Deeper(d) => format!("deeper {:+.1} mm", d * 1e3),
            Move::Centred => "centred across the pads".into(),
        }
    }

    /// The shift in the grasp's frame, metres, given the target's settled centre of mass in
    /// that frame.
    fn shift(&self, com_in_grasp: &Vector3<f64>) -> Vector3<f64> {
        match self {
            Move::None => Vector3::zeros(),
            Move::Deeper(d) => Vector3::new(0.0, 0.0, *d),
            Move::Centred => Vector3::new(com_in_grasp.x, 0.0, 0.0),
        }
    }
}

/// The grip on the instance aimed at, over one execution.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GripTrace {
    /// Centre of mass in the TCP frame when closing began, metres.
    pub com_at_close: Option<Vector3<f64>>,
    /// Each pad's contact over the last [`WINDOW`] steps of closing (means; contacts: the most).
    pub closed: Option<[PadContact; 2]>,
    /// The mean total pad normal force while lifting and holding, up to a lost pad, N.
    pub lift_normal_n: Option<f64>,
    /// The phase, and the seconds after the lift began, when the object first lost a pad.
    pub lost: Option<(Phase, f64)>,
    /// Largest displacement of the centre of mass in the hand since closing ended, metres.
    pub slide_m: f64,
    /// Largest rotation of the object in the hand since closing ended, radians.
    pub turn_rad: f64,
    /// Each pad's contact over the last [`WINDOW`] steps of the hold (as `closed`).
    pub end: Option<[PadContact; 2]>,
}

/// Steps a pad measurement is averaged over: the squeeze's force chatters from step to step
/// (a single step can read 0 N while the object sits still between the pads), so single
/// steps are not what the pads do.
pub const WINDOW: usize = 25;

/// The mean of some pad measurements (the most contacts any of them had).
fn mean_pads(samples: &std::collections::VecDeque<[PadContact; 2]>) -> Option<[PadContact; 2]> {
    if samples.is_empty() {
        return None;
    }
    let n = samples.len() as f64;
    Some(std::array::from_fn(|k| {
        let mut m = PadContact::default();
        for s in samples {
            let p = &s[k];
            m.contacts = m.contacts.max(p.contacts);
            m.normal_n += p.normal_n / n;
            m.tangential_n += p.tangential_n / n;
            for a in 0..3 {
                m.force_tcp[a] += p.force_tcp[a] / n;
                // Points weighted by force, as within one step.
                m.point_tcp[a] += p.point_tcp[a] * p.normal_n;
            }
        }
        if m.normal_n > 0.0 {
            m.point_tcp = m.point_tcp.map(|v| v / (m.normal_n * n));
        }
        m
    }))
}

/// Follows the grip through the steps of one execution (an execution observer's state);
/// [`Tracker::finish`] gives the trace.
struct Tracker {
    instance: usize,
    dt: f64,
    trace: GripTrace,
    /// The centre of mass and rotation in the hand at the latest closing step.
    closed_pose: Option<(Vector3<f64>, UnitQuaternion<f64>)>,
    /// The latest [`WINDOW`] pad measurements of the current phase group (closing, then
    /// lifting and holding).
    recent: std::collections::VecDeque<[PadContact; 2]>,
    lift_steps: usize,
    lift_normal_sum: f64,
    lift_normal_steps: usize,
}

impl Tracker {
    fn new(instance: usize, dt: f64) -> Tracker {
        Tracker { instance, dt, trace: GripTrace::default(), closed_pose: None, recent: Default::default(), lift_steps: 0, lift_normal_sum: 0.0, lift_normal_steps: 0 }
    }

    fn remember(&mut self, pads: [PadContact; 2]) {
        if self.recent.len() == WINDOW {
            self.recent.pop_front();
        }
        self.recent.push_back(pads);
    }

    fn observe(&mut self, data: &MjData<Arc<MjModel>>, layout: &crate::sim::world::Layout, phase: Phase) {
        let i = self.instance;
        match phase {
            Phase::Close => {
                let com = grip::com_in_tcp(data, layout, i);
                self.trace.com_at_close.get_or_insert(com);
                self.remember(grip::pad_contacts(data, layout, i));
                self.closed_pose = Some((com, grip::pose_in_tcp(data, layout, i).rotation));
            }
            Phase::Lift | Phase::Hold => {
                if self.lift_steps == 0 {
                    // Closing is over: its last steps are what the pads did once closed.
                    self.trace.closed = mean_pads(&self.recent);
                    self.recent.clear();
                }
                self.lift_steps += 1;
                let pads = grip::pad_contacts(data, layout, i);
                if pads.iter().any(|p| p.contacts == 0) {
                    self.trace.lost.get_or_insert((phase, self.lift_steps as f64 * self.dt));
                } else if self.trace.lost.is_none() {
                    self.lift_normal_sum += pads[0].normal_n + pads[1].normal_n;
                    self.lift_normal_steps += 1;
                }
                if let Some((com0, rot0)) = self.closed_pose {
                    self.trace.slide_m = self.trace.slide_m.max((grip::com_in_tcp(data, layout, i) - com0).norm());
                    self.trace.turn_rad = self.trace.turn_rad.max(grip::pose_in_tcp(data, layout, i).rotation.angle_to(&rot0));
                }
                self.remember(pads);
            }
            _ => {}
        }
    }

    /// The trace, once the execution is over (it may have ended while closing).
    fn finish(mut self) -> GripTrace {
        if self.lift_steps == 0 {
            self.trace.closed = mean_pads(&self.recent);
        } else {
            self.trace.end = mean_pads(&self.recent);
        }
        if self.lift_normal_steps > 0 {
            self.trace.lift_normal_n = Some(self.lift_normal_sum / self.lift_normal_steps as f64);
        }
        self.trace
    }
}

/// One row of grip.csv.
#[derive(Clone, Debug)]
pub struct GripRow {
    /// The run folder.
    pub run: String,
    /// Planner of the trial.
    pub planner: String,
    /// Scenario.
    pub scenario: String,
    /// Trial index.
    pub trial: u64,
    /// Trial seed.
    pub seed: u64,
    /// Target kind.
    pub kind: String,
    /// The instance aimed at.
    pub instance: usize,
    /// How the recorded grasp was moved for this execution.
    pub moved: Move,
    /// The shift that move made, in the grasp's frame, metres.
    pub shift_m: Vector3<f64>,
    /// Its mass, kg.
    pub mass_kg: f64,
    /// The recorded outcome.
    pub recorded: Outcome,
    /// The outcome of the execution measured here.
    pub replayed: Outcome,
    /// What the grip did.
    pub trace: GripTrace,
}

impl GripRow {
    /// The share of the closed pads' force along the closing axis, |F_y| / |F| summed over
    /// both pads: near 1 a squeeze, near 0 fingertips pushing on the object.
    pub fn squeeze_share(&self) -> Option<f64> {
        let c = self.trace.closed?;
        let norm = |f: [f64; 3]| (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        let total = norm(c[0].force_tcp) + norm(c[1].force_tcp);
        (total > 0.0).then(|| (c[0].force_tcp[1].abs() + c[1].force_tcp[1].abs()) / total)
    }

    /// The friction coefficient two pads squeezing with the closed force would need to carry
    /// the object's weight by friction alone (the pads' own is 1.0): far below 1 means force
    /// was not what let it go.
    pub fn friction_needed(&self) -> Option<f64> {
        let c = self.trace.closed?;
        let n = c[0].normal_n + c[1].normal_n;
        (c[0].contacts > 0 && c[1].contacts > 0 && n > 0.0).then(|| self.mass_kg * GRAVITY / n)
    }
}

/// The trials of `run` the request selects.
fn selected<'r>(run: &'r RecordedRun, req: &SlipRequest) -> Vec<&'r TrialRecord> {
    let rows = run.rows.iter().filter(|r| r.executed_grasp().is_some() && (req.outcomes.is_empty() || req.outcomes.contains(&r.outcome)));
    rows.take(req.max_per_run.unwrap_or(usize::MAX)).collect()
}

/// Executes one recorded trial's grasp again, once per move, each from the trial's settled
/// scene (rebuilt once), and measures the grip.
fn study_trial(run: &RecordedRun, kinds: &[crate::objects::ObjectKind], row: &TrialRecord, moves: &[Move]) -> Result<Vec<GripRow>> {
    let scene = run.scene(row, kinds)?;
    moves.iter().map(|&m| execute_moved(run, &scene, row, m).with_context(|| m.label())).collect()
}

/// One execution of `row`'s grasp, moved so, from `scene`'s settled state.
fn execute_moved(run: &RecordedRun, scene: &crate::sim::scene::Scene, row: &TrialRecord, moved: Move) -> Result<GripRow> {
    let (grasp, instance) = row.executed_grasp().ok_or_else(|| anyhow!("trial {} executed no grasp", row.trial))?;
    let mut rehearsal = Rehearsal::new(scene, run.exec)?;
    let mut tracker = Tracker::new(instance, scene.model.opt().timestep);
    let layout = &scene.layout;
    let mut rec = TrialRecord::new(&row.scenario, &row.planner, row.trial, row.seed);
    // The rehearsal starts from the settled scene, its kinematics computed.
    let com = rehearsal.data().xipos()[layout.object_body[instance]];
    let shift_m = moved.shift(&grasp.pose.inverse_transform_point(&nalgebra::Point3::new(com[0], com[1], com[2])).coords);
    let pose = shifted(&grasp.pose, &shift_m);
    let reached = execute_recorded(&mut rehearsal, &pose, grasp.width, instance, &mut rec, &mut |data, _, phase| tracker.observe(data, layout, phase));
    let replayed = if reached { rec.outcome } else { Outcome::IkFailed };
    Ok(GripRow {
        run: run.dir.display().to_string(),
        planner: row.planner.clone(),
        scenario: row.scenario.clone(),
        trial: row.trial,
        seed: row.seed,
        kind: row.target_kind.clone(),
        instance,
        moved,
        shift_m,
        mass_kg: grip::mass(&scene.model, layout, instance),
        recorded: row.outcome,
        replayed,
        trace: tracker.finish(),
    })
}

/// `pose` moved by `shift`, given in its own frame, its orientation kept.
fn shifted(pose: &crate::math::Pose, shift: &Vector3<f64>) -> crate::math::Pose {
    let mut p = *pose;
    p.translation.vector += pose.rotation * shift;
    p
}

/// Runs the study: OUT/grip.csv and OUT/summary.md.
pub fn run(req: &SlipRequest) -> Result<Vec<GripRow>> {
    if req.runs.is_empty() {
        bail!("name at least one run folder");
    }
    let runs: Vec<RecordedRun> = req.runs.iter().map(|d| RecordedRun::open(d)).collect::<Result<_>>()?;
    let kinds: Vec<_> = runs.iter().map(|r| r.load_kinds()).collect::<Result<_>>()?;
    let moves: Vec<Move> = std::iter::once(Move::None).chain(req.moves.iter().copied().filter(|m| *m != Move::None && *m != Move::Deeper(0.0))).collect();
    let jobs: Vec<(usize, &TrialRecord)> = runs.iter().enumerate().flat_map(|(k, r)| selected(r, req).into_iter().map(move |row| (k, row))).collect();
    if jobs.is_empty() {
        bail!("no trial of {} executed a grasp with a recorded outcome in --outcomes", req.runs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", "));
    }
    std::fs::create_dir_all(&req.out).with_context(|| format!("creating {}", req.out.display()))?;
    eprintln!("slip-study: {} executions ({} trials x {} moves) from {} run folders", jobs.len() * moves.len(), jobs.len(), moves.len(), runs.len());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(req.jobs.max(1)).build().map_err(|e| anyhow!("{e}"))?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let per_trial: Vec<Vec<GripRow>> = pool.install(|| {
        jobs.par_iter()
            .map(|&(k, row)| {
                let r = study_trial(&runs[k], &kinds[k], row, &moves).with_context(|| format!("{}: trial {}", runs[k].dir.display(), row.trial));
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if n.is_multiple_of(10) {
                    eprintln!("slip-study: {n} of {}", jobs.len());
                }
                r
            })
            .collect::<Result<_>>()
    })?;
    let rows: Vec<GripRow> = per_trial.into_iter().flatten().collect();
    crate::report::write_atomic(&req.out.join("grip.csv"), grip_csv(&rows).as_bytes())?;
    crate::report::write_atomic(&req.out.join("summary.md"), summary_md(&rows).as_bytes())?;
    Ok(rows)
}

fn opt(v: Option<f64>, scale: f64) -> String {
    v.map(|x| format!("{:.2}", x * scale)).unwrap_or_default()
}

/// grip.csv: one row per trial; lengths in mm, angles in degrees, forces in N; `closed_*`,
/// the forces and points: the last [`WINDOW`] steps of closing; `hold_*`: of the hold.
pub fn grip_csv(rows: &[GripRow]) -> String {
    let mut s = String::from(
        "run,planner,scenario,trial,seed,target_kind,instance,move,shift_x_mm,shift_z_mm,mass_g,recorded,replayed,com_x_mm,com_y_mm,com_z_mm,closed_left_n,closed_right_n,closed_left_contacts,closed_right_contacts,\
         left_fx_n,left_fy_n,left_fz_n,right_fx_n,right_fy_n,right_fz_n,left_px_mm,left_py_mm,left_pz_mm,right_px_mm,right_py_mm,right_pz_mm,squeeze_share,\
         friction_needed,lift_normal_n,lost_phase,lost_after_s,slide_mm,turn_deg,hold_left_n,hold_right_n\n",
    );
    for r in rows {
        let t = &r.trace;
        let com = |k: usize| opt(t.com_at_close.map(|c| c[k]), 1e3);
        let pad = |p: Option<[PadContact; 2]>, k: usize| opt(p.map(|p| p[k].normal_n), 1.0);
        let contacts = |k: usize| t.closed.map(|p| p[k].contacts.to_string()).unwrap_or_default();
        let vectors: Vec<String> = (0..2)
            .flat_map(|k| (0..3).map(move |a| (k, a, true)))
            .chain((0..2).flat_map(|k| (0..3).map(move |a| (k, a, false))))
            .map(|(k, a, force)| opt(t.closed.map(|p| if force { p[k].force_tcp[a] } else { p[k].point_tcp[a] }), if force { 1.0 } else { 1e3 }))
            .collect();
        let (lost_phase, lost_s) = t.lost.map(|(p, s)| (p.name().to_string(), format!("{s:.3}"))).unwrap_or_default();
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{:.1},{:.1},{:.1},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.2},{:.2},{},{}",
            r.run,
            r.planner,
            r.scenario,
            r.trial,
            r.seed,
            r.kind,
            r.instance,
            r.moved.label(),
            r.shift_m.x * 1e3,
            r.shift_m.z * 1e3,
            r.mass_kg * 1e3,
            r.recorded,
            r.replayed,
            com(0),
            com(1),
            com(2),
            pad(t.closed, 0),
            pad(t.closed, 1),
            contacts(0),
            contacts(1),
            vectors.join(","),
            opt(r.squeeze_share(), 1.0),
            r.friction_needed().map(|f| format!("{f:.4}")).unwrap_or_default(),
            opt(t.lift_normal_n, 1.0),
            lost_phase,
            lost_s,
            t.slide_m * 1e3,
            t.turn_rad.to_degrees(),
            pad(t.end, 0),
            pad(t.end, 1),
        );
    }
    s
}

/// The finger pads' extent along the approach in the TCP frame, for the summary's text.
fn pad_span() -> String {
    let (z0, z1) = crate::grasp::hand::HandGeometry::default().pad_z_range_tcp();
    format!("z {:.0} to {:.0} mm", z0 * 1e3, z1 * 1e3)
}

/// summary.md: per target kind and replayed outcome, the medians of the grip's measures.
pub fn summary_md(all: &[GripRow]) -> String {
    let rows: Vec<&GripRow> = all.iter().filter(|r| r.moved == Move::None).collect();
    let mut groups: BTreeMap<(String, String), Vec<&GripRow>> = BTreeMap::new();
    for &r in &rows {
        groups.entry((r.kind.clone(), r.replayed.to_string())).or_default().push(r);
        groups.entry(("(all)".into(), r.replayed.to_string())).or_default().push(r);
    }
    let agree = rows.iter().filter(|r| r.recorded == r.replayed).count();
    let mut s = format!(
        "# Slip study: the grip on the instance aimed at\n\n{} trials; the replayed outcome equals the recorded one in {agree}. Medians per target kind and replayed outcome. \
         Centre of mass in the TCP frame when closing began (x across the pads' width, y the closing direction, z the approach: positive is beyond the TCP, away from the palm), mm; \
         closed: both pads' summed normal force, N; squeeze share: the share of the pads' force along the closing axis (1: a squeeze; 0: fingertips pushing along the approach); contact z: the pads' contact points along the approach, mm (the pads span {pads}); friction needed: the object's weight over that force (the pads' friction is 1.0); slide and turn: the object's largest displacement and rotation in the hand while lifting and holding; \
         lost a pad: trials where a pad lost all contact with the object after closing.\n\n",
        rows.len(),
        pads = pad_span()
    );
    s.push_str("| kind | outcome | trials | mass g | abs com x | abs com y | com z | closed N | squeeze share | contact z | friction needed | slide mm | turn deg | lost a pad |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    let f = |v: Option<f64>| v.map(|x| format!("{x:.1}")).unwrap_or_else(|| "-".into());
    for ((kind, outcome), rs) in &groups {
        let m = |g: &dyn Fn(&GripRow) -> Option<f64>| median(rs.iter().filter_map(|r| g(r)).collect());
        let _ = writeln!(
            s,
            "| {kind} | {outcome} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            rs.len(),
            f(m(&|r| Some(r.mass_kg * 1e3))),
            f(m(&|r| r.trace.com_at_close.map(|c| c.x.abs() * 1e3))),
            f(m(&|r| r.trace.com_at_close.map(|c| c.y.abs() * 1e3))),
            f(m(&|r| r.trace.com_at_close.map(|c| c.z * 1e3))),
            f(m(&|r| r.trace.closed.map(|c| c[0].normal_n + c[1].normal_n))),
            m(&|r| r.squeeze_share()).map(|x| format!("{x:.2}")).unwrap_or_else(|| "-".into()),
            f(m(&|r| r.trace.closed.map(|c| 0.5 * (c[0].point_tcp[2] + c[1].point_tcp[2]) * 1e3))),
            m(&|r| r.friction_needed()).map(|x| format!("{x:.3}")).unwrap_or_else(|| "-".into()),
            f(m(&|r| Some(r.trace.slide_m * 1e3))),
            f(m(&|r| Some(r.trace.turn_rad.to_degrees()))),
            rs.iter().filter(|r| r.trace.lost.is_some()).count(),
        );
    }
    s.push_str(&moves_md(all));
    s
}

/// summary.md's second part, when grasps were also executed moved: per target kind,
/// recorded outcome and move (in the order first met), how the executions ended.
fn moves_md(rows: &[GripRow]) -> String {
    if rows.iter().all(|r| r.moved == Move::None) {
        return String::new();
    }
    let mut order: Vec<String> = Vec::new();
    let mut groups: BTreeMap<(String, String, usize), Vec<&GripRow>> = BTreeMap::new();
    for r in rows {
        let label = r.moved.label();
        let m = order.iter().position(|l| *l == label).unwrap_or_else(|| {
            order.push(label);
            order.len() - 1
        });
        groups.entry((r.kind.clone(), r.recorded.to_string(), m)).or_default().push(r);
        groups.entry(("(all)".into(), r.recorded.to_string(), m)).or_default().push(r);
    }
    let mut s = String::from(
        "\n## The same grasps moved\n\nEach trial's executed grasp executed again moved in its own frame, the orientation, opening and scene unchanged: \
         `deeper` along its approach (positive: deeper into the hand, so the object sits that much further up the pads); `centred across the pads` along the pads' width \
         until the target's settled centre of mass lies in the plane the fingers close in (grip.csv gives each shift). \
         A slipped grasp that holds when moved was lost to where it took the object, not to the contact's friction or the hand's force.\n\n\
         | kind | recorded | move | trials | success | slipped | collision | empty | wrong object | other |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for ((kind, recorded, m), rs) in &groups {
        let n = |o: Outcome| rs.iter().filter(|r| r.replayed == o).count();
        let named = [Outcome::Success, Outcome::Slipped, Outcome::Collision, Outcome::Empty, Outcome::WrongObject].map(n);
        let other = rs.len() - named.iter().sum::<usize>();
        let _ = writeln!(s, "| {kind} | {recorded} | {} | {} | {} | {} | {} | {} | {} | {other} |", order[*m], rs.len(), named[0], named[1], named[2], named[3], named[4]);
    }
    s
}

/// Parses `--outcomes a,b` (outcome names as trials.csv writes them).
pub fn parse_outcomes(text: &str) -> Result<Vec<Outcome>> {
    let names = || Outcome::ALL.map(Outcome::name).join(", ");
    text.split(',').map(str::trim).filter(|t| !t.is_empty()).map(|t| Outcome::parse(t).ok_or_else(|| anyhow!("--outcomes: '{t}' is not an outcome (one of {})", names()))).collect()
}

/// The longest move `--deeper` takes, mm: the pads are 54 mm long, so a grasp moved further
/// would put the object beyond them or the palm into it.
pub const MAX_DEPTH_MM: f64 = 40.0;

/// Parses `--deeper 10,20` (mm) into metres.
pub fn parse_depths(text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(|t| match t.parse::<f64>() {
            Ok(mm) if mm.is_finite() && mm.abs() <= MAX_DEPTH_MM => Ok(mm * 1e-3),
            _ => Err(anyhow!("--deeper: '{t}' is not a distance in mm within +-{MAX_DEPTH_MM} (e.g. --deeper 10,20)")),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_needed_is_weight_over_squeeze_and_needs_both_pads() {
        let pad = |contacts, normal_n| PadContact { contacts, normal_n, force_tcp: [0.0, normal_n, 0.0], ..Default::default() };
        let mut row = GripRow {
            run: String::new(),
            planner: String::new(),
            scenario: String::new(),
            trial: 0,
            seed: 0,
            kind: "can".into(),
            instance: 0,
            mass_kg: 0.5,
            recorded: Outcome::Slipped,
            replayed: Outcome::Slipped,
            moved: Move::None,
            shift_m: Vector3::zeros(),
            trace: GripTrace { closed: Some([pad(2, 60.0), pad(1, 40.0)]), ..Default::default() },
        };
        assert!((row.friction_needed().unwrap() - 0.5 * GRAVITY / 100.0).abs() < 1e-12);
        assert_eq!(row.squeeze_share(), Some(1.0));
        row.trace.closed = Some([pad(2, 60.0), pad(0, 0.0)]);
        assert_eq!(row.friction_needed(), None);
    }

    #[test]
    fn pad_means_average_forces_and_weight_points_by_force() {
        let at = |normal_n, z| PadContact { contacts: 1, normal_n, force_tcp: [0.0, normal_n, 0.0], point_tcp: [0.0, 0.0, z], ..Default::default() };
        let samples: std::collections::VecDeque<_> = [[at(60.0, 0.004), at(10.0, 0.0)], [at(0.0, 0.0), at(30.0, 0.008)]].into_iter().collect();
        let m = mean_pads(&samples).unwrap();
        assert!((m[0].normal_n - 30.0).abs() < 1e-12 && (m[0].force_tcp[1] - 30.0).abs() < 1e-12);
        // A step that read 0 N does not pull the contact point to the origin.
        assert!((m[0].point_tcp[2] - 0.004).abs() < 1e-12, "{:?}", m[0].point_tcp);
        assert!((m[1].point_tcp[2] - 0.006).abs() < 1e-12, "{:?}", m[1].point_tcp);
        assert_eq!(mean_pads(&Default::default()), None);
    }

    #[test]
    fn depths_parse_to_metres_and_a_moved_grasp_keeps_its_orientation() {
        assert_eq!(parse_depths("").unwrap(), Vec::<f64>::new());
        assert_eq!(parse_depths("10, -5").unwrap(), vec![0.01, -0.005]);
        for bad in ["x", "41", "nan"] {
            assert!(parse_depths(bad).unwrap_err().to_string().contains("--deeper"), "{bad}");
        }
        // Approach along world -z (a top-down grasp): 2 cm deeper is 2 cm lower.
        let pose = crate::math::Pose::from_parts(nalgebra::Translation3::new(0.1, 0.2, 0.3), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI));
        let com = Vector3::new(0.007, -0.003, 0.015);
        let moved = shifted(&pose, &Move::Deeper(0.02).shift(&com));
        assert!((moved.translation.vector - Vector3::new(0.1, 0.2, 0.28)).norm() < 1e-12, "{moved:?}");
        assert_eq!(moved.rotation, pose.rotation);
        // Centred: only along the pads' width (TCP x, here world x), by the centre of mass's offset.
        assert_eq!(Move::Centred.shift(&com), Vector3::new(0.007, 0.0, 0.0));
        let centred = shifted(&pose, &Move::Centred.shift(&com));
        assert!((centred.translation.vector - Vector3::new(0.107, 0.2, 0.3)).norm() < 1e-12, "{centred:?}");
        assert_eq!(Move::None.shift(&com), Vector3::zeros());
    }

    #[test]
    fn outcome_lists_parse_and_name_a_bad_one() {
        assert_eq!(parse_outcomes("slipped,success").unwrap(), vec![Outcome::Slipped, Outcome::Success]);
        let e = parse_outcomes("slipped,flew").unwrap_err().to_string();
        assert!(e.contains("--outcomes"), "{e}");
    }
}
