//! The only code that touches MuJoCo (mujoco-rs): model assembly, scenes, the Panda's IK and
//! grasp execution, and the ray-cast camera.
#![warn(missing_docs)]
pub mod camera;
pub mod depth_noise;
pub mod disturbance;
pub mod error;
pub mod execute;
pub mod export;
pub mod grip;
pub mod ground_truth;
pub mod hand_probe;
pub mod ik;
pub mod mjcf;
pub mod phase;
pub mod reflex;
pub mod rehearsal;
pub mod scenario;
pub mod scene;
pub mod step_profile;
pub mod timers;
pub mod world;
