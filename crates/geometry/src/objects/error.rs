//! Errors of the object library. Every variant names the file to fix.
use std::path::PathBuf;
use thiserror::Error;

/// What went wrong reading, checking or writing an object file.
#[derive(Debug, Error)]
pub enum ObjectError {
    /// A file or folder could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// The URDF is not well-formed or not plain URDF (urdf-rs refused it).
    #[error("{path}: not a readable URDF: {message}")]
    Urdf {
        /// The URDF file.
        path: PathBuf,
        /// urdf-rs's message.
        message: String,
    },
    /// The URDF is readable but breaks a rule of the object library.
    #[error("{path}: {message}")]
    Invalid {
        /// The URDF file.
        path: PathBuf,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A mesh file named by a URDF does not exist.
    #[error("{path}: mesh file {mesh} not found")]
    MissingMesh {
        /// The URDF file.
        path: PathBuf,
        /// The resolved mesh path.
        mesh: PathBuf,
    },
    /// A line of an OBJ file could not be parsed.
    #[error("{path}:{line}: {message}")]
    Obj {
        /// The OBJ file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong on that line.
        message: String,
    },
    /// A collision mesh is not convex (MuJoCo would silently use its hull).
    #[error("{path}: collision mesh {mesh} is not convex (a vertex lies {violation_mm:.3} mm outside a face plane); split it into convex parts, one <collision> each, or load without --exact-collision to have it decomposed")]
    NonConvex {
        /// The URDF file.
        path: PathBuf,
        /// The collision mesh file.
        mesh: PathBuf,
        /// Worst distance outside a face plane, millimetres.
        violation_mm: f64,
    },
}
