//! Embeds an rpath to MuJoCo's library so this crate's tests run without LD_LIBRARY_PATH
//! (mujoco-rs links it from MUJOCO_DYNAMIC_LINK_DIR, which .cargo/config.toml sets).
use std::path::Path;

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    let dir = std::env::var("MUJOCO_DYNAMIC_LINK_DIR").unwrap_or_default();
    if dir.is_empty() || !Path::new(&dir).join("libmujoco.so").exists() {
        panic!(
            "MuJoCo 3.17.0 not found at MUJOCO_DYNAMIC_LINK_DIR='{dir}'. \
             Run `make build` (or scripts/fetch-mujoco.sh) once to fetch it, \
             or point MUJOCO_DYNAMIC_LINK_DIR at your own MuJoCo 3.17.0 lib/ folder."
        );
    }
    println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
}
