//! The assumptions behind a table's numbers, in words, from the run.json files of its runs:
//! what the planners were given (perfect instance masks), the depth noise, the camera, the
//! trials per cell and the seed split. Captions of the tables, the LaTeX and the report carry
//! it, so a number is never read without them.
use anyhow::{Context, Result};
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// One sentence of assumptions for the runs whose folders are `run_dirs`, with `trials` the
/// trials counted per cell (the summaries' counts). Where runs differ, every value is listed.
pub fn describe(run_dirs: &[PathBuf], trials: &[u64]) -> Result<String> {
    let (mut noise, mut camera, mut seeds) = (BTreeSet::new(), BTreeSet::new(), BTreeSet::new());
    for dir in run_dirs {
        let m = read(dir)?;
        let cam = &m["camera"];
        noise.insert(noise_words(&cam["noise"]));
        camera.insert(format!("{}x{}", cam["width"].as_u64().unwrap_or(0), cam["height"].as_u64().unwrap_or(0)));
        // Runs made before splits existed drew dev seeds.
        let split = m["split"].as_str().unwrap_or("dev").to_string();
        seeds.insert(format!("{split} split, seed {}", m["seed"]));
    }
    let trials: BTreeSet<u64> = trials.iter().copied().collect();
    let list = |s: &BTreeSet<String>| s.iter().cloned().collect::<Vec<_>>().join(" / ");
    let trials_text = trials.iter().map(u64::to_string).collect::<Vec<_>>().join(" / ");
    Ok(format!(
        "Assumptions: perfect instance masks (ground-truth segmentation of the rendered scene); depth {}; one static {} RGB-D camera; {} paired trials per cell; trial seeds from the {}.",
        list(&noise),
        list(&camera),
        trials_text,
        list(&seeds)
    ))
}

/// The depth noise of run.json's `camera.noise`, in words.
fn noise_words(noise: &Value) -> String {
    match noise {
        Value::Null => "noise-free".to_string(),
        Value::Object(o) => {
            let model = o.get("model").and_then(Value::as_str).unwrap_or("unknown");
            let params: Vec<String> = o.iter().filter(|(k, _)| k.as_str() != "model").map(|(k, v)| format!("{k} {v}")).collect();
            if params.is_empty() {
                format!("with {model} noise")
            } else {
                format!("with {model} noise ({})", params.join(", "))
            }
        }
        other => format!("with noise {other}"),
    }
}

fn read(dir: &Path) -> Result<Value> {
    let path = dir.join("run.json");
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {} (a table states each run's protocol)", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("{} is not a run manifest", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn run_dir(tag: &str, manifest: Value) -> (tempfile::TempDir, PathBuf) {
        let root = tempfile::tempdir().unwrap();
        let d = root.path().join(tag);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("run.json"), manifest.to_string()).unwrap();
        (root, d)
    }

    #[test]
    fn the_caption_states_masks_noise_camera_trials_and_split() {
        let (_a_scratch, a) = run_dir("a", json!({"camera": {"width": 640, "height": 480, "noise": null}, "split": "test", "seed": 1}));
        let text = describe(std::slice::from_ref(&a), &[101]).unwrap();
        assert_eq!(text, "Assumptions: perfect instance masks (ground-truth segmentation of the rendered scene); depth noise-free; one static 640x480 RGB-D camera; 101 paired trials per cell; trial seeds from the test split, seed 1.");
        // An older run (no split) with noise, beside it: both are listed.
        let (_b_scratch, b) = run_dir("b", json!({"camera": {"width": 640, "height": 480, "noise": {"model": "giga", "sigma": 0.005}}, "seed": 1}));
        let text = describe(&[a.clone(), b.clone()], &[101, 20]).unwrap();
        assert!(text.contains("depth noise-free / with giga noise (sigma 0.005)") && text.contains("20 / 101 paired trials") && text.contains("dev split, seed 1 / test split, seed 1"), "{text}");
        let missing = describe(&[a.join("nothing")], &[1]).unwrap_err().to_string();
        assert!(missing.contains("run.json"), "{missing}");
        for d in [a, b] {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}
