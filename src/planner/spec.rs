//! Planner specs: a planner is its name plus options, `NAME[:KEY=VALUE,...]`, e.g. `g2n2`
//! (the committed weights) or `g2n2:weights=runs/g2n2.safetensors,encoder=runs/ae.safetensors`.
//! Unknown keys are an error naming the keys the planner takes.
use crate::nn::checkpoint::{self, Network, WeightsError};
use crate::nn::NetKind;
use anyhow::{bail, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A parsed planner spec.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannerSpec {
    /// Planner name.
    pub name: String,
    /// Options, by key.
    pub options: BTreeMap<String, String>,
}

impl PlannerSpec {
    /// Parses `NAME[:KEY=VALUE,...]`.
    pub fn parse(s: &str) -> Result<PlannerSpec> {
        let (name, rest) = s.split_once(':').unwrap_or((s, ""));
        let name = name.trim();
        if name.is_empty() {
            bail!("--planner '{s}': no planner name (expected NAME[:KEY=VALUE,...], e.g. g2n2:weights=PATH)");
        }
        let mut options = BTreeMap::new();
        for part in split_options(rest).map_err(|e| anyhow::anyhow!("--planner '{s}': {e}"))?.iter().filter(|p| !p.trim().is_empty()) {
            let Some((k, v)) = part.split_once('=') else { bail!("--planner '{s}': option '{part}' is not KEY=VALUE") };
            if options.insert(k.trim().to_string(), unquote(v.trim()).to_string()).is_some() {
                bail!("--planner '{s}': option '{}' given twice", k.trim());
            }
        }
        Ok(PlannerSpec { name: name.to_string(), options })
    }

    /// Refuses options other than `allowed`.
    pub fn only(&self, allowed: &[&str]) -> Result<()> {
        for k in self.options.keys() {
            if !allowed.contains(&k.as_str()) {
                if allowed.is_empty() {
                    bail!("--planner {}: takes no options (got '{k}')", self.name);
                }
                bail!("--planner {}: unknown option '{k}'; it takes {}", self.name, allowed.join(", "));
            }
        }
        Ok(())
    }

    /// The weights file under `key`, or the committed default `weights/next/<default>.safetensors`.
    pub fn weights(&self, key: &str, default: NetKind) -> PathBuf {
        self.options.get(key).map(PathBuf::from).unwrap_or_else(|| committed_weights(default))
    }
}

/// Splits `KEY=VALUE,...` at the commas outside quotes (a value in "..." or '...' may hold
/// commas and `=`, e.g. `cmd="python3 p.py --k=3,4"`).
fn split_options(rest: &str) -> Result<Vec<String>, String> {
    let (mut parts, mut cur, mut quote) = (Vec::new(), String::new(), None);
    for c in rest.chars() {
        match (quote, c) {
            (None, ',') => parts.push(std::mem::take(&mut cur)),
            (None, '"' | '\'') => {
                quote = Some(c);
                cur.push(c);
            }
            (Some(q), c) if c == q => {
                quote = None;
                cur.push(c);
            }
            _ => cur.push(c),
        }
    }
    if let Some(q) = quote {
        return Err(format!("a {q} quote is not closed"));
    }
    parts.push(cur);
    Ok(parts)
}

/// A value without the quotes around it.
fn unquote(v: &str) -> &str {
    for q in ['"', '\''] {
        if v.len() >= 2 && v.starts_with(q) && v.ends_with(q) {
            return &v[1..v.len() - 1];
        }
    }
    v
}

/// The folder of the shipped weights files, relative to the working directory (or the checkout):
/// weights/next/, where the networks of the 3,000-arrangement round were trained beside the
/// earlier set (moving 74 MB of weights would add twice that to the history for good).
pub const WEIGHTS_DIR: &str = "weights/next";

/// Where `train` writes a network's weights by default, relative to the working directory:
/// `weights/next/<net>.safetensors`.
pub fn weights_file(net: NetKind) -> PathBuf {
    weights_file_in(Path::new(WEIGHTS_DIR), net)
}

/// A network's weights file in the folder `dir`: `dir/<net>.safetensors`.
pub fn weights_file_in(dir: &Path, net: NetKind) -> PathBuf {
    dir.join(format!("{net}.safetensors"))
}

/// The committed weights of a network: [`weights_file`] under the repository root (found
/// from the working directory, or from the crate's own folder when run elsewhere).
pub fn committed_weights(net: NetKind) -> PathBuf {
    let rel = weights_file(net);
    if rel.exists() {
        return rel;
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// Loads network weights for a planner; a missing or wrong file is an error naming the file
/// and the command that makes it.
pub fn load_weights<N: Network>(planner: &str, path: &Path, key: &str) -> Result<N> {
    let train_name = N::KIND;
    if !path.exists() {
        bail!("planner {planner}: {} does not exist; train it with `clutterbench train {train_name}` (or `make weights`), or name other weights with --planner {planner}:{key}=PATH", path.display());
    }
    match checkpoint::load_frozen::<N>(path, &candle_core::Device::Cpu) {
        Ok((net, _)) => Ok(net),
        Err(e @ WeightsError::Sidecar { .. }) => bail!("planner {planner}: {e} (are these the weights of `{train_name}`? make them with `clutterbench train {train_name}`)"),
        Err(e) => bail!("planner {planner}: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_and_bad_ones_say_what_to_fix() {
        let s = PlannerSpec::parse("g2n2:weights=a/b.safetensors, encoder=c.safetensors").unwrap();
        assert_eq!(s.name, "g2n2");
        assert_eq!(s.weights("weights", NetKind::G2n2), PathBuf::from("a/b.safetensors"));
        assert_eq!(s.options["encoder"], "c.safetensors");
        assert!(s.only(&["weights", "encoder"]).is_ok());
        assert!(s.only(&["weights"]).unwrap_err().to_string().contains("unknown option 'encoder'"));
        assert_eq!(PlannerSpec::parse("random").unwrap().options.len(), 0);
        assert!(PlannerSpec::parse("g2n2:weights").unwrap_err().to_string().contains("KEY=VALUE"));
        assert!(PlannerSpec::parse(":x=1").is_err());
        assert!(PlannerSpec::parse("g:a=1,a=2").unwrap_err().to_string().contains("twice"));
        let err = load_weights::<crate::nn::Gsp>("gsp", Path::new("/nonexistent/gsp.safetensors"), "weights").unwrap_err().to_string();
        assert!(err.contains("/nonexistent/gsp.safetensors") && err.contains("clutterbench train gsp"), "{err}");
    }

    #[test]
    fn quoted_values_keep_their_commas_and_equals_signs() {
        let s = PlannerSpec::parse(r#"external:cmd="python3 p.py --k=3,4",timeout=30,name=mine"#).unwrap();
        assert_eq!(s.options["cmd"], "python3 p.py --k=3,4");
        assert_eq!((s.options["timeout"].as_str(), s.options["name"].as_str()), ("30", "mine"));
        assert_eq!(PlannerSpec::parse("external:cmd='a, b'").unwrap().options["cmd"], "a, b");
        assert!(PlannerSpec::parse(r#"external:cmd="python3 p.py"#).unwrap_err().to_string().contains("not closed"));
    }
}
