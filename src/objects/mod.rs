//! The object library: generated meshes, URDF files, and their loader.
