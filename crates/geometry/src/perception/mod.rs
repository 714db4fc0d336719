//! Perception and geometry: everything a planner computes from an [`Observation`] without the
//! simulator.
//!
//! - [`cloud`]: back-projection of masked depth, and instance clouds with bounds (once per scene).
//! - [`graph`]: grasp graphs per candidate and a flat batch of them for the network.
//! - [`tsdf`]: depth fusion into a truncated signed distance field over the workspace.
//! - [`mesh`]: the TSDF's isosurface as a closed, outward-wound triangle mesh.
//! - [`collision`]: the Franka hand against a scene mesh (parry): pose, approach, table.
//! - [`exact`]: the exact scene from known primitives (ground truth; MuJoCo's twin).
//! - [`clutter`]: the clutteredness count of GSP+AS.
//! - [`overlay`]: pictures for people: hand outlines over the image, grid slices.
//! - [`synthetic`]: analytic sphere views (depth + masks) for tests and benchmarks.
//!
//! [`Observation`]: crate::observation::Observation
pub mod cloud;
pub mod clutter;
pub mod collision;
pub mod exact;
pub mod graph;
pub mod mesh;
pub mod overlay;
pub mod synthetic;
pub mod tsdf;

pub use cloud::{back_project, ObjectCloud, SceneClouds};
pub use clutter::{clutteredness, least_cluttered, ClutterConfig, Clutteredness};
pub use collision::{CollisionConfig, CollisionReport, HandModel, SceneCollider};
pub use exact::{ExactScene, Primitive};
pub use graph::{GraspGraph, GraspGraphs};
pub use mesh::{MeshError, SceneMesh};
pub use tsdf::{Tsdf, TsdfConfig};
