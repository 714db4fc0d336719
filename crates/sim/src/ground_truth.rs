//! Privileged ground truth from the simulator, for training targets and evaluation only (never
//! for a planner): complete occupancy grids of objects at their rest poses.
use super::scene::Scene;
use anyhow::{anyhow, Result};
use geometry::math::Pose;
use geometry::voxel::OccupancyGrid;
use geometry::voxel::{linear_index, voxel_centre, voxel_from_index, GRID_N};
use nalgebra::Point3;
use parry3d::query::PointQuery;
use parry3d::shape::{TriMesh, TriMeshFlags};

/// The complete grid of `instance` in the grid frame `world_from_grid`: a voxel is occupied
/// when its centre lies inside the object's closed visual surface. A visual mesh that parry
/// cannot build as an oriented mesh is an error naming the kind (an empty grid would pass for
/// an object outside the grid).
pub fn complete_grid(scene: &Scene, instance: usize, world_from_grid: Pose) -> Result<OccupancyGrid> {
    let kind = &scene.kinds[scene.instances[instance].kind];
    let pose = scene.rest_poses[instance];
    let vertices: Vec<Point3<f32>> = kind.visual.vertices.iter().map(|v| (pose * Point3::new(v[0], v[1], v[2])).cast::<f32>()).collect();
    let mut grid = OccupancyGrid::empty(world_from_grid);
    let mesh = TriMesh::with_flags(vertices, kind.visual.faces.clone(), TriMeshFlags::ORIENTED)
        .map_err(|e| anyhow!("the visual mesh of object kind '{}' ({}) is not a closed oriented mesh: {e}", kind.name, kind.urdf_path.display()))?;
    let aabb = mesh.local_aabb();
    let id = nalgebra::Isometry3::identity();
    for i in 0..GRID_N * GRID_N * GRID_N {
        let p = (world_from_grid * voxel_centre(voxel_from_index(i))).cast::<f32>();
        if p.iter().zip(aabb.mins.iter().zip(aabb.maxs.iter())).any(|(c, (lo, hi))| c < lo || c > hi) {
            continue;
        }
        if mesh.contains_point(&id, &p) {
            grid.cells[linear_index(voxel_from_index(i))] = 1;
        }
    }
    Ok(grid)
}
