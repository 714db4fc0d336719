//! What made a result: the git commit this binary was built from, sha256 fingerprints of the
//! files a run read (weights, objects), and the field-by-field differences between two
//! manifests. Every run folder, dataset and checkpoint records these.
use anyhow::{Context, Result};
use serde_json::Value;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Fields of a run manifest that are history, not configuration: never compared.
const HISTORY: [&str; 3] = ["forced_resumes", "adopted_by", "merged_shards"];

/// The git commit the binary was built from ("unknown" without git).
pub const GIT_COMMIT: &str = env!("CLUTTERBENCH_GIT_COMMIT");

/// Whether the code (src, tests, mjcf, objects, Cargo files...) had uncommitted changes at
/// build time; None without git.
pub fn git_dirty() -> Option<bool> {
    match env!("CLUTTERBENCH_GIT_DIRTY") {
        "true" => Some(true),
        "false" => Some(false),
        _ => None,
    }
}

/// The field-by-field differences between the folder's manifest and the command's, nested
/// objects compared key by key ("exec.t_close: folder has 0.5, command asks 0.8").
/// `forced_resumes`, `adopted_by` and `merged_shards` are history, not configuration, and are
/// skipped.
pub fn differences(folder: &Value, command: &Value) -> Vec<String> {
    differences_between(folder, command, ("folder has", "command asks"))
}

/// [`differences`] worded with other names for the two sides, e.g. ("shard 1/2 has",
/// "shard 2/2 has"): "seed: shard 1/2 has 1, shard 2/2 has 2".
pub fn differences_between(a: &Value, b: &Value, words: (&str, &str)) -> Vec<String> {
    let mut out = Vec::new();
    diff_into("", a, b, words, &mut out);
    out
}

fn diff_into(at: &str, a: &Value, b: &Value, words: (&str, &str), out: &mut Vec<String>) {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            // Keys in the command's order first (the struct's field order), then the folder's extras.
            let mut ordered: Vec<&String> = y.keys().collect();
            ordered.extend(keys.into_iter().filter(|k| !y.contains_key(*k)));
            for k in ordered {
                if at.is_empty() && HISTORY.contains(&k.as_str()) {
                    continue;
                }
                let path = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
                match (x.get(k), y.get(k)) {
                    (Some(va), Some(vb)) => diff_into(&path, va, vb, words, out),
                    (va, vb) => out.push(format!("{path}: {} {}, {} {}", words.0, shown(va), words.1, shown(vb))),
                }
            }
        }
        _ if a != b => out.push(format!("{at}: {} {a}, {} {b}", words.0, words.1)),
        _ => {}
    }
}

fn shown(v: Option<&Value>) -> String {
    v.map_or_else(|| "nothing".to_string(), |v| v.to_string())
}

/// sha256 (lowercase hex) of each file, by file name. Two files with the same name are an
/// error: the name is the key, so a run folder resumes from any clone.
pub fn weights_sha256(paths: &[PathBuf]) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    for p in paths {
        let name = p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| p.display().to_string());
        let bytes = std::fs::read(p).with_context(|| format!("reading weights file {}", p.display()))?;
        if out.insert(name.clone(), sha256_hex(&bytes)).is_some() {
            anyhow::bail!("two weights files are named '{name}'; rename one so run.json can tell them apart");
        }
    }
    Ok(out)
}

/// sha256 of every file the kinds are made from ([`crate::objects::source_files`]), keyed by
/// the path below the set folder's parent (`blocks/arch.urdf`, `novel/meshes/mug.obj`), so a
/// folder resumes from any clone.
pub fn object_files_sha256(kinds: &[crate::objects::ObjectKind]) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    // Kinds built in code (tests) have no files: their code is the commit's.
    for k in kinds.iter().filter(|k| !k.urdf_path.as_os_str().is_empty()) {
        let library = k.urdf_path.parent().and_then(Path::parent).unwrap_or(Path::new(""));
        for f in crate::objects::source_files(&k.urdf_path)? {
            let bytes = std::fs::read(&f).with_context(|| format!("reading object file {}", f.display()))?;
            let key = f.strip_prefix(library).unwrap_or(&f).to_string_lossy().replace('\\', "/");
            out.insert(key, sha256_hex(&bytes));
        }
    }
    Ok(out)
}

/// sha256 of `bytes`, lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// Now, UTC, as RFC 3339 with seconds ("2025-01-31T12:00:00Z").
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0);
    utc_from_unix(secs)
}

/// Seconds since 1970 as RFC 3339 UTC (Hinnant's days-to-civil; no calendar crate needed).
fn utc_from_unix(secs: u64) -> String {
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + (m <= 2) as i64;
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem / 60 % 60, rem % 60)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn differences_name_nested_fields() {
        let a = json!({"seed": 1, "exec": {"t_close": 0.5, "t_lift": 1.0}, "forced_resumes": [1], "width": 640});
        let b = json!({"seed": 1, "exec": {"t_close": 0.8, "t_lift": 1.0, "t_new": 2.0}, "forced_resumes": []});
        assert_eq!(
            differences(&a, &b),
            vec![
                "exec.t_close: folder has 0.5, command asks 0.8".to_string(),
                "exec.t_new: folder has nothing, command asks 2.0".to_string(),
                "width: folder has 640, command asks nothing".to_string(),
            ]
        );
        assert!(differences(&a, &a).is_empty());
    }

    #[test]
    fn sha256_and_utc_match_known_values() {
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("cb_manifest");
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("w.safetensors");
        std::fs::write(&f, b"abc").unwrap();
        let w = weights_sha256(std::slice::from_ref(&f)).unwrap();
        assert_eq!(w["w.safetensors"], "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        assert!(weights_sha256(&[f.clone(), f]).unwrap_err().to_string().contains("w.safetensors"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(utc_from_unix(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_from_unix(951_782_400 + 3661), "2000-02-29T01:01:01Z");
        assert_eq!(utc_from_unix(1_735_689_599), "2024-12-31T23:59:59Z");
    }
}
