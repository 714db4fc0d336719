//! The planners' parry collision model against MuJoCo's own contact detection: the Franka
//! hand placed at random candidates in a block-dense scene. With the ground-truth object
//! meshes the verdicts must agree on at least 95% of candidates; with the mesh reconstructed
//! from the single depth view the disagreement is measured and reported (occluded space is
//! unknown to the planner: that is the paper's point).
use clutterbench::grasp::{Grasp, HandGeometry, UniformSampler, UniformSamplerConfig};
use clutterbench::objects::{library_dir, load_set};
use clutterbench::perception::collision::HandModel;
use clutterbench::perception::{CollisionConfig, SceneCollider, SceneMesh, Tsdf, TsdfConfig};
use clutterbench::sim::camera::{self, CameraConfig};
use clutterbench::sim::hand_probe::HandProbe;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use clutterbench::workspace::TABLE_HEIGHT;
use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use parry3d::shape::{TriMesh, TriMeshFlags};
use rand::Rng;

/// The ground truth as one parry mesh: every object's visual surface at its rest pose.
fn ground_truth_mesh(scene: &Scene) -> TriMesh {
    let (mut vertices, mut faces) = (Vec::new(), Vec::new());
    for inst in &scene.instances {
        let kind = &scene.kinds[inst.kind];
        let pose = scene.rest_poses[inst.id];
        let base = vertices.len() as u32;
        for v in &kind.visual.vertices {
            let p = pose * Point3::new(v[0], v[1], v[2]);
            vertices.push(Point3::new(p.x as f32, p.y as f32, p.z as f32));
        }
        faces.extend(kind.visual.faces.iter().map(|f| [f[0] + base, f[1] + base, f[2] + base]));
    }
    TriMesh::with_flags(vertices, faces, TriMeshFlags::ORIENTED).expect("ground-truth mesh")
}

#[test]
fn parry_agrees_with_mujoco_contacts_on_random_candidates() {
    let kinds = load_set(&library_dir().join("blocks")).unwrap();
    let scene = Scene::build(Scenario::BlockDense, 1, kinds, &SettleConfig::default()).unwrap();
    let mut data = scene.settled_data();
    let frame = camera::render(&mut data, &scene.layout, &CameraConfig::default(), &mut clutterbench::rng::stream(0)).unwrap();
    let all: Vec<usize> = scene.instances.iter().map(|i| i.id).collect();
    let obs = camera::observation(&frame, &all, TABLE_HEIGHT);
    let hand = HandGeometry::default();
    // Candidates on every visible object: 8 per instance, a mix of free and colliding poses.
    let sampler = UniformSampler::new(UniformSamplerConfig { k: 8, ..Default::default() }, hand.clone());
    let mut grasps: Vec<Grasp> = obs.clouds.iter().flat_map(|c| sampler.sample(&obs, c.instance, 100 + c.instance as u64).grasps).collect();
    // Plus hand poses anywhere over the pile (approach from the upper hemisphere), mostly free.
    let mut rng = clutterbench::rng::stream(5);
    for _ in 0..200 {
        let p = Vector3::new(rng.gen_range(0.35..0.65), rng.gen_range(-0.15..0.15), rng.gen_range(0.03..0.2));
        let approach = clutterbench::grasp::sampler_uniform::uniform_hemisphere(&mut rng, &-Vector3::z());
        let rot = clutterbench::grasp::grasp_rotation(&approach, rng.gen_range(0.0..std::f64::consts::TAU));
        grasps.push(Grasp { pose: Isometry3::from_parts(Translation3::from(p), rot), width: rng.gen_range(0.01..0.08) });
    }
    assert!(grasps.len() >= 200, "only {} candidates", grasps.len());

    let probe = HandProbe::new(&scene).unwrap();
    let cfg = CollisionConfig::default();
    let truth = SceneCollider::new(Some(ground_truth_mesh(&scene)), TABLE_HEIGHT, cfg);
    let tsdf = Tsdf::from_observation(&obs, TsdfConfig::over_table(0.5, 0.0, TABLE_HEIGHT));
    let recon = SceneCollider::from_scene_mesh(&SceneMesh::from_tsdf(&tsdf), TABLE_HEIGHT, cfg).unwrap();
    let (mut agree_truth, mut agree_recon, mut mujoco_hits) = (0, 0, 0);
    let (mut recon_missed, mut recon_false) = (0, 0);
    for g in &grasps {
        let verdict = probe.check(&g.pose, g.width);
        let mj = verdict.objects;
        let model = HandModel::new(&hand, g.width, cfg.approach_distance);
        let t = truth.hand_collides_at(&model, &g.pose);
        let r = recon.hand_collides_at(&model, &g.pose);
        mujoco_hits += mj as usize;
        if t != mj {
            eprintln!("disagree: parry {t} mujoco {mj} (MuJoCo depth {:.5} m) at {:?}", verdict.depth, g.pose.translation.vector);
        }
        agree_truth += (t == mj) as usize;
        agree_recon += (r == mj) as usize;
        recon_missed += (mj && !r) as usize;
        recon_false += (!mj && r) as usize;
    }
    let n = grasps.len() as f64;
    eprintln!(
        "{} candidates, MuJoCo says {} collide; parry on ground truth agrees on {:.1}%; on the reconstructed mesh {:.1}% \
         (missed collisions {}, false collisions {})",
        grasps.len(),
        mujoco_hits,
        100.0 * agree_truth as f64 / n,
        100.0 * agree_recon as f64 / n,
        recon_missed,
        recon_false
    );
    assert!(mujoco_hits > grasps.len() / 10 && mujoco_hits < grasps.len() * 9 / 10, "the candidate set should mix free and colliding poses");
    assert!(agree_truth as f64 / n >= 0.95, "ground-truth agreement {:.3} below 95%", agree_truth as f64 / n);
    assert!(agree_recon as f64 / n >= 0.5, "reconstructed-mesh agreement {:.3} is implausibly low", agree_recon as f64 / n);
}
