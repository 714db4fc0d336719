//! The one table of planners: the built-in entries, and those a program of its own registers
//! before it hands over to the command line (a user's Rust planner: see
//! `examples/custom_planner.rs`). `clutterbench planners`, `run --planner`, suite files and
//! [`super::by_name`] all read it, so a planner is named in one place.
use super::external::ExternalPlanner;
use super::{G2N2Planner, GspPlanner, OraclePlanner, Planner, PlannerSpec, RandomPlanner, SixDofPlanner};
use crate::nn::NetKind;
use anyhow::{bail, Result};
use std::sync::RwLock;

/// One planner of the registry.
#[derive(Clone, Copy)]
pub struct PlannerEntry {
    /// The name `--planner` and suite files use (a spec's `NAME` before any `:`); the
    /// planner's own [`Planner::name`] is this name (a test checks the built-in ones).
    pub name: &'static str,
    /// One line for `clutterbench planners`.
    pub about: &'static str,
    /// Builds the planner from its spec (the options after the `:`).
    pub build: fn(&PlannerSpec) -> Result<Box<dyn Planner>>,
}

impl std::fmt::Debug for PlannerEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlannerEntry").field("name", &self.name).finish_non_exhaustive()
    }
}

fn random(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    spec.only(&[])?;
    Ok(Box::new(RandomPlanner))
}

fn oracle(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(OraclePlanner::from_spec(spec)?))
}

fn gsp(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(GspPlanner::from_spec(spec, false)?))
}

fn gsp_as(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(GspPlanner::from_spec(spec, true)?))
}

fn g2n2(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(G2N2Planner::from_spec(spec, NetKind::G2n2, true)?))
}

fn g2n2_nosc(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(G2N2Planner::from_spec(spec, NetKind::G2n2, false)?))
}

fn g2n2_nomsg(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(G2N2Planner::from_spec(spec, NetKind::G2n2NoMsg, true)?))
}

fn g2n2_fcn(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(G2N2Planner::from_spec(spec, NetKind::G2n2Fcn, true)?))
}

fn g2n2_gcn(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(G2N2Planner::from_spec(spec, NetKind::G2n2Gcn, true)?))
}

fn sixdof(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(SixDofPlanner::from_spec(spec)?))
}

fn external(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    Ok(Box::new(ExternalPlanner::from_spec(spec)?))
}

/// The built-in planners, in the order `clutterbench planners` lists them.
pub const BUILT_IN: &[PlannerEntry] = &[
    PlannerEntry { name: "random", about: "floor: uniform (GSP-sampler) 6-DoF candidates on the target clouds, one picked at random", build: random },
    PlannerEntry { name: "oracle", about: "ceiling: every sampler's candidates rehearsed in a copy of the simulation (PRIVILEGED)", build: oracle },
    PlannerEntry { name: "gsp", about: "GSP: uniform candidates, GSP score of the target's grasp-frame grid, best collision-free first", build: gsp },
    PlannerEntry { name: "gsp-as", about: "GSP+AS: the least cluttered target instance (analytic search), then gsp on it", build: gsp_as },
    PlannerEntry { name: "g2n2", about: "G2N2: shape-completion sampling, grasp graphs of target and neighbours, GENConv scores", build: g2n2 },
    PlannerEntry { name: "g2n2-nosc", about: "ablation noSC: g2n2 with the uniform sampler instead of shape completion", build: g2n2_nosc },
    PlannerEntry { name: "g2n2-nomsg", about: "ablation noMsg: g2n2 with message passing switched off", build: g2n2_nomsg },
    PlannerEntry { name: "g2n2-fcn", about: "ablation FCN: g2n2 with fully connected layers instead of the graph network", build: g2n2_fcn },
    PlannerEntry { name: "g2n2-gcn", about: "ablation GCN: g2n2 with GCN layers instead of GENConv", build: g2n2_gcn },
    PlannerEntry { name: "6gn", about: "6-DoF GraspNet-style: VAE samples on the target cloud, evaluator refinement of the best 10 (refine=K), best collision-free first", build: sixdof },
    PlannerEntry { name: "external", about: "any planner in another process: external:cmd=COMMAND[,timeout=SECONDS,name=LABEL] (docs/planner-protocol.md)", build: external },
];

/// Planners registered by the running program, after the built-in ones.
static REGISTERED: RwLock<Vec<PlannerEntry>> = RwLock::new(Vec::new());

/// Adds a planner of the program's own, so `run --planner NAME`, suite files and
/// `clutterbench planners` take it. Fails when the name is taken or is not a usable name
/// (letters, digits and `- _ .`; it names result folders).
pub fn register(entry: PlannerEntry) -> Result<()> {
    let name = entry.name;
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
        bail!("planner name '{name}': use letters, digits and - _ . only (it names result folders)");
    }
    if find(name).is_some() {
        bail!("planner name '{name}' is taken; choose another");
    }
    REGISTERED.write().expect("planner registry lock").push(entry);
    Ok(())
}

/// Every planner: the built-in ones, then the registered ones.
pub fn entries() -> Vec<PlannerEntry> {
    BUILT_IN.iter().copied().chain(REGISTERED.read().expect("planner registry lock").iter().copied()).collect()
}

/// The planner named `name`.
pub fn find(name: &str) -> Option<PlannerEntry> {
    entries().into_iter().find(|e| e.name == name)
}

/// The known names, comma-separated, for error messages.
pub fn known_names() -> String {
    entries().iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every built-in entry builds from its bare name (with the shipped weights) into a
    /// planner whose own name is the entry's key. `external` needs a command and is built
    /// through the binary in tests/external.rs; its name is the `name=` label, "external" by
    /// default.
    #[test]
    fn every_entry_builds_a_planner_of_its_own_name() {
        let mut seen = std::collections::BTreeSet::new();
        for e in BUILT_IN {
            assert!(seen.insert(e.name), "{} twice", e.name);
            if e.name == "external" {
                continue;
            }
            let p = (e.build)(&PlannerSpec::parse(e.name).unwrap()).unwrap_or_else(|err| panic!("{}: {err}", e.name));
            assert_eq!(p.name(), e.name);
        }
        assert!(find("g2n2").is_some() && find("nope").is_none());
    }

    #[test]
    fn registering_adds_a_planner_and_refuses_taken_or_bad_names() {
        let entry = PlannerEntry { name: "test-registered", about: "a test's", build: random };
        register(entry).unwrap();
        assert_eq!(find("test-registered").map(|e| e.about), Some("a test's"));
        assert!(register(entry).unwrap_err().to_string().contains("taken"));
        assert!(register(PlannerEntry { name: "gsp", ..entry }).unwrap_err().to_string().contains("taken"));
        assert!(register(PlannerEntry { name: "a/b", ..entry }).unwrap_err().to_string().contains("letters"));
        assert!(known_names().ends_with("test-registered"));
    }
}
