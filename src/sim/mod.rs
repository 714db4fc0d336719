//! The only code that touches MuJoCo (mujoco-rs).
