//! The wire format of the external-planner protocol (docs/planner-protocol.md): one JSON line
//! per message, followed by the `.npy` arrays its header lists. Builds the harness's messages
//! (hello, plan, bye) and checks the planner's replies (hello, candidates, error) down to each
//! number, so a fault is a clear message, never a wrong grasp.
use super::Candidate;
use crate::math::Pose;
use crate::observation::Observation;
use anyhow::{anyhow, bail, Context, Result};
use nalgebra::{Quaternion, Translation3, UnitQuaternion};
use serde_json::{json, Value};
use std::collections::BTreeSet;
use std::sync::Mutex;

/// The protocol version this harness speaks.
pub const PROTOCOL: u64 = 1;
/// How far a candidate's quaternion norm may be off 1 before it is refused.
pub const QUATERNION_TOLERANCE: f64 = 1e-3;
/// The widest opening a candidate may ask for, metres.
pub const MAX_WIDTH: f64 = 0.08;

/// Which trial an observation belongs to (sent with it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TrialInfo {
    /// Scenario name, e.g. `block-normal`.
    pub scenario: &'static str,
    /// Trial index.
    pub index: u64,
    /// The trial's seed.
    pub seed: u64,
}

/// One `.npy` array: NumPy format 1.0, little-endian, C order.
pub struct NpyArray<'a> {
    /// Its name in the message header.
    pub name: String,
    /// NumPy dtype string, e.g. `<f4`.
    pub dtype: &'static str,
    /// Shape.
    pub shape: Vec<usize>,
    /// The little-endian element bytes.
    pub data: std::borrow::Cow<'a, [u8]>,
}

impl NpyArray<'_> {
    /// The complete `.npy` file.
    pub fn to_npy(&self) -> Vec<u8> {
        let shape = match self.shape.len() {
            1 => format!("({},)", self.shape[0]),
            _ => format!("({})", self.shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
        };
        let mut header = format!("{{'descr': '{}', 'fortran_order': False, 'shape': {shape}, }}", self.dtype);
        // Magic (6) + version (2) + length (2) + header + '\n', padded to a multiple of 64.
        let unpadded = 10 + header.len() + 1;
        header.push_str(&" ".repeat((64 - unpadded % 64) % 64));
        header.push('\n');
        let mut out = Vec::with_capacity(10 + header.len() + self.data.len());
        out.extend_from_slice(b"\x93NUMPY\x01\x00");
        out.extend_from_slice(&(header.len() as u16).to_le_bytes());
        out.extend_from_slice(header.as_bytes());
        out.extend_from_slice(&self.data);
        out
    }
}

fn le_bytes<T: Copy, const N: usize>(values: &[T], to: impl Fn(T) -> [u8; N]) -> Vec<u8> {
    values.iter().flat_map(|&v| to(v)).collect()
}

/// A message: its header line and the arrays after it.
pub fn message(mut header: Value, arrays: &[NpyArray<'_>]) -> Vec<u8> {
    let files: Vec<Vec<u8>> = arrays.iter().map(NpyArray::to_npy).collect();
    header["arrays"] = Value::Array(arrays.iter().zip(&files).map(|(a, f)| json!({"name": a.name, "dtype": a.dtype, "shape": a.shape, "nbytes": f.len()})).collect());
    let mut out = serde_json::to_vec(&header).expect("a JSON value serialises");
    out.push(b'\n');
    for f in files {
        out.extend(f);
    }
    out
}

/// The harness's hello.
pub fn hello(worker: usize) -> Vec<u8> {
    message(json!({"type": "hello", "protocol": PROTOCOL, "harness": "clutterbench", "version": env!("CARGO_PKG_VERSION"), "commit": crate::provenance::GIT_COMMIT, "worker": worker}), &[])
}

/// The harness's goodbye.
pub fn bye() -> Vec<u8> {
    message(json!({"type": "bye"}), &[])
}

/// Row-major 4x4 of a pose.
fn matrix(p: &Pose) -> Vec<Vec<f64>> {
    let m = p.to_homogeneous();
    (0..4).map(|r| (0..4).map(|c| m[(r, c)]).collect()).collect()
}

/// The `plan` message of one trial: the observation exactly as built-in planners see it.
pub fn plan_message(obs: &Observation, trial: &TrialInfo, budget: usize) -> Vec<u8> {
    let k = &obs.intrinsics;
    let (h, w) = (k.height, k.width);
    let header = json!({
        "type": "plan", "protocol": PROTOCOL,
        "scenario": trial.scenario, "trial": trial.index, "seed": trial.seed, "budget": budget,
        "table_height": obs.table_height,
        "intrinsics": {"width": w, "height": h, "fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy},
        "world_from_camera": matrix(&obs.world_from_camera),
        "target_instances": obs.target_instances,
        "cloud_instances": obs.clouds.iter().map(|c| c.instance).collect::<Vec<_>>(),
    });
    let mut arrays = vec![
        NpyArray { name: "depth".into(), dtype: "<f4", shape: vec![h, w], data: le_bytes(&obs.depth, f32::to_le_bytes).into() },
        NpyArray { name: "rgb".into(), dtype: "|u1", shape: vec![h, w, 3], data: obs.rgb.as_slice().into() },
        NpyArray { name: "instance_mask".into(), dtype: "<i4", shape: vec![h, w], data: le_bytes(&obs.instance_mask, i32::to_le_bytes).into() },
    ];
    for c in &obs.clouds {
        let flat: Vec<f64> = c.points.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
        arrays.push(NpyArray { name: format!("cloud_{}", c.instance), dtype: "<f8", shape: vec![c.points.len(), 3], data: le_bytes(&flat, f64::to_le_bytes).into() });
    }
    message(header, &arrays)
}

/// Whether a reply line is an `error` message (one the planner sent on purpose).
pub fn is_error_reply(line: &str) -> bool {
    serde_json::from_str::<Value>(line.trim_end()).is_ok_and(|v| v["type"] == "error")
}

/// What a planner says of itself in its hello (recorded in run.json).
#[derive(Clone, Debug, PartialEq)]
pub struct Handshake {
    /// Its name.
    pub name: String,
    /// Its version.
    pub version: String,
    /// Its settings (any JSON).
    pub settings: Value,
}

fn parse_line(line: &str) -> Result<Value> {
    let v: Value = serde_json::from_str(line.trim_end()).map_err(|e| anyhow!("the reply is not JSON ({e}): {}", preview(line)))?;
    if !v.is_object() {
        bail!("the reply is not a JSON object: {}", preview(line));
    }
    Ok(v)
}

/// At most 200 characters of a reply, for messages.
pub fn preview(line: &str) -> String {
    let t = line.trim_end();
    match t.char_indices().nth(200) {
        Some((i, _)) => format!("{}...", &t[..i]),
        None => t.to_string(),
    }
}

fn error_reply(v: &Value) -> Option<String> {
    (v["type"] == "error").then(|| v["message"].as_str().unwrap_or("(no message)").to_string())
}

/// The planner's hello.
pub fn parse_hello(line: &str) -> Result<Handshake> {
    let v = parse_line(line)?;
    if let Some(m) = error_reply(&v) {
        bail!("the planner refused the handshake: {m}");
    }
    if v["type"] != "hello" {
        bail!("expected a hello reply, got: {}", preview(line));
    }
    match v["protocol"].as_u64() {
        Some(PROTOCOL) => {}
        other => bail!("the planner speaks protocol {}, this harness speaks {PROTOCOL}", other.map_or("(none)".to_string(), |p| p.to_string())),
    }
    let name = v["name"].as_str().ok_or_else(|| anyhow!("the planner's hello has no \"name\" string"))?.to_string();
    let version = match &v["version"] {
        Value::String(s) => s.clone(),
        Value::Null => String::new(),
        other => other.to_string(),
    };
    Ok(Handshake { name, version, settings: v["settings"].clone() })
}

/// Sampler labels of external planners, interned (a [`Candidate`] holds a `&'static str`).
fn intern(label: &str) -> &'static str {
    static LABELS: Mutex<BTreeSet<&'static str>> = Mutex::new(BTreeSet::new());
    let mut set = LABELS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(s) = set.get(label) {
        return s;
    }
    let s: &'static str = Box::leak(label.to_string().into_boxed_str());
    set.insert(s);
    s
}

fn numbers<const N: usize>(v: &Value, key: &str, i: usize) -> Result<[f64; N]> {
    let a = v[key].as_array().filter(|a| a.len() == N).ok_or_else(|| anyhow!("candidate {i}: \"{key}\" must be an array of {N} numbers"))?;
    let mut out = [0.0; N];
    for (k, x) in a.iter().enumerate() {
        out[k] = finite(x, &format!("{key}[{k}]"), i)?;
    }
    Ok(out)
}

fn finite(x: &Value, what: &str, i: usize) -> Result<f64> {
    let f = x.as_f64().ok_or_else(|| anyhow!("candidate {i}: {what} is not a number ({x})"))?;
    if !f.is_finite() {
        bail!("candidate {i}: {what} is not finite ({f})");
    }
    Ok(f)
}

/// The candidates of a `candidates` reply, checked: finite numbers, a unit quaternion, an
/// opening in [0, 0.08] m, a target instance. An `error` reply is an error with its message.
pub fn parse_candidates(line: &str, targets: &[usize]) -> Result<Vec<Candidate>> {
    let v = parse_line(line).map_err(|e| {
        // NaN and Infinity are not JSON: serde refuses them, which is the check we want, but
        // the message should say what was wrong.
        if line.contains("NaN") || line.contains("Infinity") {
            anyhow!("the reply holds a non-finite number (NaN or Infinity): {}", preview(line))
        } else {
            e
        }
    })?;
    if let Some(m) = error_reply(&v) {
        bail!("the planner reported an error: {m}");
    }
    if v["type"] != "candidates" {
        bail!("expected a candidates reply, got: {}", preview(line));
    }
    let list = v["candidates"].as_array().ok_or_else(|| anyhow!("the reply has no \"candidates\" array"))?;
    list.iter()
        .enumerate()
        .map(|(i, c)| {
            let p = numbers::<3>(c, "position", i)?;
            let q = numbers::<4>(c, "quaternion_wxyz", i)?;
            let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (norm - 1.0).abs() > QUATERNION_TOLERANCE {
                bail!("candidate {i}: quaternion_wxyz {q:?} has norm {norm}, not 1 (within {QUATERNION_TOLERANCE})");
            }
            let raw = Quaternion::new(q[0], q[1], q[2], q[3]);
            // A unit quaternion is taken as sent (bit for bit: a replayed grasp is the same
            // grasp); one off by rounding is normalised.
            let rotation = if (norm - 1.0).abs() <= 1e-12 { UnitQuaternion::new_unchecked(raw) } else { UnitQuaternion::new_normalize(raw) };
            let width = finite(&c["width"], "width", i)?;
            if !(0.0..=MAX_WIDTH).contains(&width) {
                bail!("candidate {i}: width {width} m is outside [0, {MAX_WIDTH}]");
            }
            let instance = c["instance"].as_u64().ok_or_else(|| anyhow!("candidate {i}: \"instance\" must be a whole number"))? as usize;
            if !targets.contains(&instance) {
                bail!("candidate {i}: instance {instance} is not a target instance (targets: {targets:?})");
            }
            let score = match &c["score"] {
                Value::Null => 0.0,
                s => finite(s, "score", i)?,
            };
            let sampler = match &c["sampler"] {
                Value::Null => "external",
                Value::String(s) => intern(s),
                other => bail!("candidate {i}: \"sampler\" must be a string, got {other}"),
            };
            Ok(Candidate { pose: Pose::from_parts(Translation3::new(p[0], p[1], p[2]), rotation), width, score, instance, sampler, collides: None })
        })
        .collect::<Result<Vec<_>>>()
        .context("refusing the planner's reply")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npy_headers_are_aligned_and_carry_dtype_and_shape() {
        let a = NpyArray { name: "x".into(), dtype: "<f4", shape: vec![2, 3], data: vec![0u8; 24].into() };
        let f = a.to_npy();
        assert_eq!(&f[..8], b"\x93NUMPY\x01\x00");
        let hl = u16::from_le_bytes([f[8], f[9]]) as usize;
        assert_eq!((10 + hl) % 64, 0);
        let h = std::str::from_utf8(&f[10..10 + hl]).unwrap();
        assert!(h.contains("'descr': '<f4'") && h.contains("'shape': (2, 3)") && h.ends_with('\n'), "{h}");
        assert_eq!(f.len(), 10 + hl + 24);
        let one = NpyArray { name: "y".into(), dtype: "<f8", shape: vec![5], data: vec![0u8; 40].into() }.to_npy();
        assert!(String::from_utf8_lossy(&one).contains("'shape': (5,)"));
    }

    #[test]
    fn a_message_lists_its_arrays_with_their_byte_counts() {
        let a = NpyArray { name: "depth".into(), dtype: "<f4", shape: vec![1, 2], data: le_bytes(&[1.0f32, 2.0], f32::to_le_bytes).into() };
        let m = message(json!({"type": "plan"}), &[a]);
        let nl = m.iter().position(|&b| b == b'\n').unwrap();
        let h: Value = serde_json::from_slice(&m[..nl]).unwrap();
        let n = h["arrays"][0]["nbytes"].as_u64().unwrap() as usize;
        assert_eq!(m.len(), nl + 1 + n);
        assert_eq!(&m[m.len() - 8..], &[0, 0, 128, 63, 0, 0, 0, 64]);
    }

    fn one(c: &str) -> String {
        format!(r#"{{"type": "candidates", "candidates": [{c}]}}"#)
    }

    #[test]
    fn candidates_are_checked_number_by_number() {
        let good = one(r#"{"position": [0.1, 0.2, 0.3], "quaternion_wxyz": [0, 1, 0, 0], "width": 0.05, "instance": 2, "score": 0.5, "sampler": "centroid"}"#);
        let c = parse_candidates(&good, &[2, 4]).unwrap();
        assert_eq!(c.len(), 1);
        assert_eq!((c[0].width, c[0].instance, c[0].score, c[0].sampler), (0.05, 2, 0.5, "centroid"));
        assert_eq!(c[0].pose.translation.vector.y, 0.2);
        let bad = [
            (one(r#"{"position": [NaN, 0, 0], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.05, "instance": 2}"#), "non-finite"),
            (one(r#"{"position": [0, 0, 0], "quaternion_wxyz": [2, 0, 0, 0], "width": 0.05, "instance": 2}"#), "norm 2"),
            (one(r#"{"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.2, "instance": 2}"#), "width 0.2"),
            (one(r#"{"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.05, "instance": 999}"#), "not a target"),
            (one(r#"{"position": [0, 0], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.05, "instance": 2}"#), "array of 3"),
            ("this is not json".to_string(), "not JSON"),
            (r#"{"type": "error", "message": "out of memory"}"#.to_string(), "out of memory"),
        ];
        for (reply, want) in bad {
            let e = format!("{:#}", parse_candidates(&reply, &[2]).unwrap_err());
            assert!(e.contains(want), "{reply}: {e}");
        }
    }

    #[test]
    fn a_unit_quaternion_is_kept_bit_for_bit() {
        let q = UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0);
        let c = q.quaternion();
        let reply = one(&format!(r#"{{"position": [0, 0, 0], "quaternion_wxyz": [{}, {}, {}, {}], "width": 0.05, "instance": 2}}"#, c.w, c.i, c.j, c.k));
        let got = parse_candidates(&reply, &[2]).unwrap()[0].pose.rotation;
        assert_eq!(got.quaternion().coords, c.coords);
    }

    #[test]
    fn the_hello_must_speak_this_protocol() {
        let h = parse_hello(r#"{"type": "hello", "protocol": 1, "name": "centroid", "version": "1", "settings": {"k": 3}}"#).unwrap();
        assert_eq!((h.name.as_str(), h.version.as_str()), ("centroid", "1"));
        assert!(parse_hello(r#"{"type": "hello", "protocol": 99, "name": "x"}"#).unwrap_err().to_string().contains("protocol 99"));
        assert!(parse_hello("garbage").is_err());
    }
}
