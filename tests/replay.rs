//! `clutterbench replay` reproduces recorded trials: two random trials on block-normal, each
//! replayed from its run folder, must give the recorded outcome and disturbance exactly; so
//! must `slip-study`'s executions of the same trials.
mod common;
use std::path::Path;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_clutterbench"))
}

use common::temp_dir;

fn ok(out: Output) -> (String, String) {
    let (o, e) = (String::from_utf8_lossy(&out.stdout).to_string(), String::from_utf8_lossy(&out.stderr).to_string());
    assert!(out.status.success(), "command failed:\n{o}\n{e}");
    (o, e)
}

/// Every row of a CSV file, its columns by name.
fn csv_rows(path: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let mut rdr = csv::Reader::from_path(path).unwrap();
    let h = rdr.headers().unwrap().clone();
    rdr.records().map(|r| h.iter().zip(r.unwrap().iter()).map(|(k, v)| (k.to_string(), v.to_string())).collect()).collect()
}

/// The recorded columns of every row of a run's trials.csv, by name.
fn rows(run: &Path) -> Vec<std::collections::HashMap<String, String>> {
    csv_rows(&run.join("trials.csv"))
}

/// `trials` trials of `planner` on block-normal (dev seed 1, small images) into `out`.
fn record(planner: &str, trials: &str, candidates: &str, out: &Path) {
    ok(bin()
        .args(["run", "--planner", planner, "--scenario", "block-normal", "--trials", trials, "--seed", "1", "--candidates", candidates, "--width", "160", "--height", "120", "--out"])
        .arg(out)
        .output()
        .unwrap());
}

fn replay_json(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("replay.json")).unwrap()).unwrap()
}

/// A number of replay.json against the same column of trials.csv (empty = null).
fn same(json: &serde_json::Value, csv: &str) -> bool {
    match json.as_f64() {
        Some(x) => csv.parse::<f64>().ok() == Some(x),
        None => json.is_null() && csv.is_empty(),
    }
}

#[test]
fn replays_reproduce_the_recorded_outcomes_and_disturbance() {
    let root = temp_dir("two");
    let run = root.join("run");
    record("random", "2", "20", &run);
    let recorded = rows(&run);
    assert_eq!(recorded.len(), 2);
    let has_ffmpeg = Command::new("ffmpeg").arg("-version").output().is_ok_and(|o| o.status.success());
    for row in &recorded {
        let t = &row["trial"];
        assert!(!row["x"].is_empty(), "trial {t} executed no grasp: nothing to replay, the test tests nothing");
        let out = root.join(format!("replay{t}"));
        let mut cmd = bin();
        cmd.args(["replay"]).arg(&run).args(["--trial", t, "--every", "50", "--width", "64", "--out"]).arg(&out);
        // The second replay runs without ffmpeg on PATH: frames, no MP4, and it says so.
        let without_ffmpeg = t == "1";
        if without_ffmpeg {
            cmd.env("PATH", "");
        }
        let (stdout, stderr) = ok(cmd.output().unwrap());
        let j = replay_json(&out);
        assert_eq!(j["reproduced"], true, "{stdout}{}", serde_json::to_string_pretty(&j).unwrap());
        let rep = &j["replayed"];
        assert_eq!(rep["outcome"], row["outcome"].as_str(), "trial {t}");
        for col in ["disturb_mean_mm", "disturb_max_mm", "disturb_moved", "exec_steps", "held_instance", "tcp_error_mm"] {
            assert!(same(&rep[col], &row[col]), "trial {t} {col}: replayed {}, recorded '{}'", rep[col], row[col]);
        }
        let frames = j["frames"].as_u64().unwrap();
        assert!(frames >= 10, "{frames} frames");
        for view in ["camera", "side"] {
            assert!(out.join(format!("frames/{view}_0000.png")).exists() && out.join(format!("frames/{view}_{:04}.png", frames - 1)).exists(), "{view} frames");
            let mp4 = out.join(format!("{view}.mp4"));
            if without_ffmpeg {
                assert!(!mp4.exists() && stderr.contains("ffmpeg is not on PATH"), "{stderr}");
            } else if has_ffmpeg {
                assert!(std::fs::metadata(&mp4).unwrap().len() > 0, "{view}.mp4 empty");
            }
        }
    }
    // The slip study measures the grip while executing the same grasps: its observer must not
    // change them, so its replayed outcomes are the recorded ones. The random trials collide
    // before closing; an oracle trial closes on its target and lifts it.
    let oracle = root.join("oracle");
    record("oracle", "1", "5", &oracle);
    let slip = root.join("slip");
    ok(bin().args(["slip-study"]).arg(&run).arg(&oracle).args(["--out"]).arg(&slip).output().unwrap());
    let grip = csv_rows(&slip.join("grip.csv"));
    let mut all = recorded.clone();
    all.extend(rows(&oracle));
    assert_eq!(grip.len(), all.len());
    for (g, row) in grip.iter().zip(&all) {
        assert_eq!((&g["trial"], &g["recorded"], &g["replayed"]), (&row["trial"], &row["outcome"], &row["outcome"]), "{g:?}");
        assert!(g["mass_g"].parse::<f64>().unwrap() > 0.0);
    }
    let held = grip.last().unwrap();
    assert_eq!(held["replayed"], "success", "the oracle's trial failed: nothing closed, the study's measures go untested");
    for c in ["closed_left_contacts", "closed_right_contacts"] {
        assert!(held[c].parse::<usize>().unwrap() >= 1, "{c}: {held:?}");
    }
    // Held at the end: both pads still squeeze it; the squeeze needs far less friction than the pads' 1.0.
    assert!(held["lost_phase"].is_empty() && held["hold_left_n"].parse::<f64>().unwrap() > 1.0 && held["hold_right_n"].parse::<f64>().unwrap() > 1.0, "{held:?}");
    assert!(held["friction_needed"].parse::<f64>().unwrap() < 0.5, "{held:?}");
    // A held object is squeezed between the pads, not pushed by the fingertips.
    assert!(held["squeeze_share"].parse::<f64>().unwrap() > 0.5, "{held:?}");
    assert!(held["slide_mm"].parse::<f64>().unwrap() < 20.0, "{held:?}");
    assert!(std::fs::read_to_string(slip.join("summary.md")).unwrap().contains("| (all) | success | 1 |"));
    let bad = bin().args(["slip-study"]).arg(&run).args(["--outcomes", "slipped,flew", "--out"]).arg(root.join("bad")).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("'flew' is not an outcome"), "{}", String::from_utf8_lossy(&bad.stderr));
    // Moved along its approach, the oracle's grasp is a second execution of its own: the
    // as-recorded row is still the recorded trial, the moved one a new grasp 1 cm shallower
    // (its centre of mass 1 cm further beyond the TCP; deeper, this top-down grasp meets the table).
    let deeper = root.join("deeper");
    ok(bin().args(["slip-study"]).arg(&oracle).args(["--deeper=-10", "--centred", "--out"]).arg(&deeper).output().unwrap());
    let moved = csv_rows(&deeper.join("grip.csv"));
    assert_eq!(moved.iter().map(|g| g["move"].as_str()).collect::<Vec<_>>(), ["as recorded", "deeper -10.0 mm", "centred across the pads"], "{moved:?}");
    assert_eq!((moved[1]["shift_x_mm"].as_str(), moved[1]["shift_z_mm"].as_str()), ("0.0", "-10.0"));
    assert_eq!(moved[0]["replayed"], held["replayed"]);
    let com = |g: &std::collections::HashMap<String, String>, c: &str| g[c].parse::<f64>().unwrap();
    assert!((com(&moved[1], "com_z_mm") - com(&moved[0], "com_z_mm") - 10.0).abs() < 2.0, "{moved:?}");
    // Centred: moved across the pads by the centre of mass's offset from their mid-line (the
    // execution may turn the hand 180 degrees about its approach, which flips x's sign;
    // here the centred grasp meets a neighbour before closing).
    assert!((com(&moved[2], "shift_x_mm").abs() - com(&moved[0], "com_x_mm").abs()).abs() < 2.0 && com(&moved[0], "com_x_mm").abs() > 5.0, "{moved:?}");
    assert_eq!(moved[2]["shift_z_mm"], "0.0");
    let summary = std::fs::read_to_string(deeper.join("summary.md")).unwrap();
    assert!(summary.contains("| (all) | success | deeper -10.0 mm | 1 |") && summary.contains("| (all) | success | centred across the pads | 1 |"), "{summary}");
    let bad = bin().args(["slip-study"]).arg(&oracle).args(["--deeper", "99", "--out"]).arg(root.join("bad")).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--deeper: '99'"), "{}", String::from_utf8_lossy(&bad.stderr));

    // A record the execution cannot give (the grasp moved 2 cm) is caught, not passed off.
    let text = std::fs::read_to_string(run.join("trials.csv")).unwrap();
    let x = &recorded[0]["x"];
    let moved = format!("{}", x.parse::<f64>().unwrap() + 0.02);
    std::fs::write(run.join("trials.csv"), text.replacen(&format!(",{x},"), &format!(",{moved},"), 1)).unwrap();
    let out = bin().args(["replay"]).arg(&run).args(["--trial", "0", "--every", "1000", "--width", "32", "--out"]).arg(root.join("edited")).output().unwrap();
    assert!(!out.status.success(), "a replay of an edited record passed");
    assert!(String::from_utf8_lossy(&out.stderr).contains("differs from its record"), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(replay_json(&root.join("edited"))["reproduced"], false);
    let _ = std::fs::remove_dir_all(&root);
}
