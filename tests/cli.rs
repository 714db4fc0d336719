//! The command line, end to end, on tiny runs.
mod common;

use common::{bin, err, ok, outcome_columns, temp_dir};
use std::path::Path;

const HEADER: &str = "scenario,planner,trial,seed,target_kind,n_objects,n_target_instances,chosen_instance,success,outcome,score,x,y,z,qw,qx,qy,qz,width,plan_ms,sim_ms,\
settle_ms,settle_steps,exec_steps,candidates,ik_tried,visible_targets,held_instance,\
scene_at_rest,still_moving,redrops,off_table,exec_qw,exec_qx,exec_qy,exec_qz,tcp_error_mm,tcp_error_deg,arrived,sampler,\
plan_sampling_ms,plan_completion_ms,plan_graphs_ms,plan_network_ms,plan_collision_ms,disturb_mean_mm,disturb_max_mm,disturb_moved,\
peak_torque_ratio,peak_force_n,peak_load_ratio,peak_finger_speed,finger_speed_by_phase,reflex_phase,reflex_axis,reflex_value,settle_rebuilds,clean_success,co_lifted,plan_reused_ms,commit";
const OUTCOMES: [&str; 8] = ["success", "wrong_object", "empty", "ik_failed", "slipped", "sim_error", "no_grasp", "collision"];

/// Trial `t`'s saved candidates file of run `out`: the indices of the columns `names` and the
/// rows in the planner's order.
fn saved_candidates<const N: usize>(out: &Path, t: usize, names: [&str; N]) -> ([usize; N], Vec<csv::StringRecord>) {
    let text = std::fs::read_to_string(out.join(format!("candidates/trial_{t:04}.csv"))).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let h = rdr.headers().unwrap().clone();
    (names.map(|name| h.iter().position(|x| x == name).unwrap()), rdr.records().map(Result::unwrap).collect())
}

#[test]
fn scenarios_lists_six_with_counts() {
    let text = ok(bin().arg("scenarios").output().unwrap());
    for (name, n) in [("block-normal", 14), ("block-medium", 21), ("block-dense", 35), ("novel-single", 8), ("novel-medium", 16), ("novel-dense", 24)] {
        let line = text.lines().find(|l| l.starts_with(name)).unwrap_or_else(|| panic!("{name} missing:\n{text}"));
        assert!(line.trim_end().ends_with(&n.to_string()), "{line}");
    }
}

#[test]
fn scene_writes_every_file_and_the_same_seed_gives_the_same_scene() {
    let (a, b) = (temp_dir("scene-a"), temp_dir("scene-b"));
    for d in [&a, &b] {
        ok(bin().args(["scene", "--scenario", "block-dense", "--seed", "3", "--width", "160", "--height", "120", "--out"]).arg(d).output().unwrap());
    }
    for f in ["scene.xml", "rgb.png", "depth.png", "mask.png", "mask_vis.png", "scene.json"] {
        assert!(a.join(f).exists(), "{f} missing");
    }
    let ja = std::fs::read_to_string(a.join("scene.json")).unwrap();
    assert_eq!(ja, std::fs::read_to_string(b.join("scene.json")).unwrap(), "same seed, different scene.json");
    assert_eq!(std::fs::read(a.join("depth.png")).unwrap(), std::fs::read(b.join("depth.png")).unwrap());
    let v: serde_json::Value = serde_json::from_str(&ja).unwrap();
    assert_eq!(v["objects"].as_array().unwrap().len(), 35);
    let targets = v["target_instances"].as_array().unwrap();
    assert_eq!(targets.len(), 5, "every instance of the target kind is a target");
    assert_eq!(v["camera"]["intrinsics"]["width"], 160);
    // scene.xml is a complete model that stays at rest under MuJoCo's own simulation.
    let xml = std::fs::read_to_string(a.join("scene.xml")).unwrap();
    let (d, r) = clutterbench::sim::scene::drift_of_saved_scene(&xml, 35, 1.0).unwrap();
    assert!(d < 0.003 && r < 2f64.to_radians(), "settled scene drifted {d} m / {r} rad in 1 s");
    // Another seed gives another scene.
    let c = temp_dir("scene-c");
    ok(bin().args(["scene", "--scenario", "block-dense", "--seed", "4", "--width", "160", "--height", "120", "--out"]).arg(&c).output().unwrap());
    assert_ne!(ja, std::fs::read_to_string(c.join("scene.json")).unwrap());
    for d in [a, b, c] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn tiny_runs_write_wellformed_csvs_and_repeat_exactly() {
    let (a, b, c) = (temp_dir("run-a"), temp_dir("run-b"), temp_dir("run-c"));
    let args = |d: &Path, jobs: &str| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", "block-dense", "--trials", "3", "--seed", "1", "--candidates", "20", "--width", "160", "--height", "120", "--jobs", jobs, "--out"]).arg(d);
        c
    };
    ok(args(&a, "1").output().unwrap());
    ok(args(&b, "2").output().unwrap());
    ok(args(&c, "1").output().unwrap());
    let trials = std::fs::read_to_string(a.join("trials.csv")).unwrap();
    assert_eq!(trials.lines().next().unwrap(), HEADER, "trials.csv header");
    let rows = outcome_columns(&a);
    assert_eq!(rows.len(), 3);
    for r in &rows {
        assert!(OUTCOMES.contains(&r[6].as_str()), "outcome {}", r[6]);
        assert_eq!(r[5] == "1", r[6] == "success");
        assert_eq!(r[3], "35");
        assert!(r[10] == "0" || r[10] == "1", "scene_at_rest {}", r[10]);
    }
    assert_eq!(rows, outcome_columns(&c), "the same command twice gives different outcomes");
    assert_eq!(rows, outcome_columns(&b), "--jobs 1 and --jobs 2 differ");
    let summary = std::fs::read_to_string(a.join("summary.csv")).unwrap();
    let mut lines = summary.lines();
    assert_eq!(lines.next().unwrap(), "scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted");
    assert!(lines.next().unwrap().starts_with("block-dense,random,3,"));
    // A paired comparison of two identical runs: every trial paired, nothing discordant.
    let cmp = ok(bin().arg("compare").arg(&a).arg(&b).output().unwrap());
    assert!(cmp.contains("on 3 paired trials") && cmp.contains("p = 1.0000"), "{cmp}");
    // The same command again resumes a finished run: nothing added.
    ok(args(&a, "2").output().unwrap());
    assert_eq!(outcome_columns(&a), rows);
    // run.json says which code made the run.
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(a.join("run.json")).unwrap()).unwrap();
    let commit = manifest["commit"].as_str().unwrap();
    assert!(commit == "unknown" || commit.len() == 40, "commit {commit}");
    assert_eq!(manifest["exec"]["t_lift"], 1.0);
    // Fewer trials than the folder holds: the summary counts only those asked for.
    ok(bin()
        .args(["run", "--planner", "random", "--scenario", "block-dense", "--trials", "2", "--seed", "1", "--candidates", "20", "--width", "160", "--height", "120", "--out"])
        .arg(&a)
        .output()
        .unwrap());
    assert!(std::fs::read_to_string(a.join("summary.csv")).unwrap().lines().nth(1).unwrap().starts_with("block-dense,random,2,"));
    // Different settings into the same folder are refused, naming what differs; --force-resume
    // goes on and says so in run.json (another seed is another run: refused even then).
    let other = |d: &Path, seed: &str| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", "block-dense", "--trials", "3", "--seed", seed, "--candidates", "30", "--width", "160", "--height", "120", "--out"]).arg(d);
        c
    };
    let e = err(other(&a, "1").output().unwrap());
    assert!(e.contains("candidates: folder has 20, command asks 30") && e.contains("--force-resume"), "{e}");
    let e = err(other(&a, "2").arg("--force-resume").output().unwrap());
    assert!(e.contains("seed: folder has 1, command asks 2") && e.contains("never changes"), "{e}");
    ok(other(&a, "1").arg("--force-resume").output().unwrap());
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(a.join("run.json")).unwrap()).unwrap();
    assert_eq!(manifest["candidates"], 30);
    assert_eq!(manifest["forced_resumes"][0]["differences"][0], "candidates: folder has 20, command asks 30");
    assert_eq!(manifest["forced_resumes"][0]["kept_trials"], 3);
    for d in [a, b, c] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn bad_input_names_what_to_fix() {
    let e = err(bin().args(["run", "--planner", "nope", "--scenario", "block-dense", "--out", "/tmp/x"]).output().unwrap());
    assert!(e.contains("--planner") && e.contains("random"), "{e}");
    let e = err(bin().args(["scene", "--scenario", "block-huge", "--seed", "1", "--out", "/tmp/x"]).output().unwrap());
    assert!(e.contains("--scenario") && e.contains("block-dense"), "{e}");
    let e = err(bin().args(["scene", "--scenario", "block-dense", "--seed", "1", "--objects", "/nonexistent", "--out", "/tmp/x"]).output().unwrap());
    assert!(e.contains("--objects") && e.contains("/nonexistent"), "{e}");
    let e = err(bin().args(["train", "gsp", "--kl-warmup-steps", "10", "--out", "/tmp/x"]).output().unwrap());
    assert!(e.contains("--kl-warmup-steps") && e.contains("6gn-sampler"), "{e}");
    // collect counts its shards from 1, as suite does; nothing is written for a bad one.
    let out = temp_dir("bad-shard");
    let e = err(bin().args(["collect", "--arrangements", "2", "--shard", "0/2", "--out"]).arg(&out).output().unwrap());
    assert!(e.contains("--shard '0/2'") && e.contains("1 <= K <= N"), "{e}");
    assert!(!out.exists(), "a refused collection writes nothing");
    let planners = ok(bin().arg("planners").output().unwrap());
    assert!(planners.contains("random") && planners.contains("oracle"));
    let e = err(bin().args(["train", "gsp", "--hard-negatives", "2", "--out", "/tmp/x"]).output().unwrap());
    assert!(e.contains("--hard-negatives") && e.contains("6gn-evaluator"), "{e}");
    let out = temp_dir("bad-parity");
    let e = err(bin().args(["nn-parity-dump", "--graspnet-batch", "0", "--out"]).arg(&out).output().unwrap());
    assert!(e.contains("--graspnet-batch"), "{e}");
    assert!(!out.exists(), "a refused dump writes nothing");
}

/// `nn-parity-dump` writes what benchmarks/torch_parity.py and torch_graspnet.py read, the
/// 6gn timings as positive medians.
#[test]
fn nn_parity_dump_writes_both_scripts_files() {
    let out = temp_dir("parity");
    ok(bin().args(["nn-parity-dump", "--graspnet-batch", "2", "--graspnet-reps", "1", "--out"]).arg(&out).output().unwrap());
    for f in ["g2n2.safetensors", "bench.safetensors", "timing.json", "6gn-evaluator.safetensors", "6gn-evaluator.safetensors.json", "6gn-sampler.safetensors", "graspnet.safetensors"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let t: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("graspnet-timing.json")).unwrap()).unwrap();
    assert_eq!(t["batch"], 2);
    for k in ["candle_evaluator_forward_ms", "candle_evaluator_refine_step_ms", "candle_decoder_forward_ms"] {
        assert!(t[k].as_f64().is_some_and(|v| v > 0.0), "{k}: {}", t[k]);
    }
    let _ = std::fs::remove_dir_all(out);
}

/// `evaluate-6gn` with the committed 6gn weights on a tiny collection: the held-out clouds'
/// samples executed with the arm as sampled and as refined, the counts consistent, and the
/// same files giving the same figures.
#[test]
fn evaluate_6gn_executes_samples_before_and_after_refinement() {
    let dir = temp_dir("eval-6gn");
    let data = dir.join("data");
    let collect = ["collect", "--arrangements", "6", "--attempts", "8", "--objects-per-scene", "4-6", "--samplers", "normal_truth=1", "--width", "160", "--height", "120", "--jobs", "2", "--out"];
    ok(bin().args(collect).arg(&data).output().unwrap());
    let eval = |out: &std::path::Path| {
        let args = ["--val-fraction", "0.5", "--max-clouds", "2", "--samples", "4", "--refine-clouds", "2", "--execute", "3", "--width", "160", "--height", "120", "--out"];
        ok(bin().arg("evaluate-6gn").arg("--data").arg(&data).args(args).arg(out).output().unwrap());
        let text = std::fs::read_to_string(out).unwrap();
        text.lines().skip(1).map(|l| l.split_once(',').map(|(k, v)| (k.to_string(), v.to_string())).unwrap()).collect::<std::collections::BTreeMap<_, _>>()
    };
    let m = eval(&dir.join("a.csv"));
    let n = |k: &str| m[k].parse::<f64>().unwrap_or_else(|_| panic!("{k}: {}", m[k]));
    let refined = n("refine_clouds");
    assert!(refined >= 1.0, "no held-out cloud with a success: {m:?}");
    assert_eq!(n("executed_grasps"), 3.0 * refined, "{m:?}");
    for side in ["before", "after"] {
        assert!(n(&format!("executed_success_{side}")) + n(&format!("executed_unreachable_{side}")) <= n("executed_grasps"), "{m:?}");
    }
    assert_eq!(n("executed_success_after") - n("executed_success_before"), n("executed_only_after") - n("executed_only_before"), "{m:?}");
    let p = n("executed_mcnemar_p");
    assert!((0.0..=1.0).contains(&p), "{m:?}");
    assert_eq!(m, eval(&dir.join("b.csv")), "the same data, the same figures");
}

/// Every learned planner with the committed weights, 3 trials of block-normal through the CLI
/// (small images and 10 candidates per instance, so it takes seconds): the rows are
/// well formed, the candidates file ranks as the planner says (g2n2 family: by score; gsp
/// family: collision-free first, then by score), and every g2n2 candidate but g2n2-nosc's was
/// drawn on the completed shape.
#[test]
fn every_learned_planner_runs_on_block_normal_with_the_committed_weights() {
    let root = temp_dir("learned");
    for planner in ["gsp", "gsp-as", "g2n2", "g2n2-nosc", "g2n2-nomsg", "g2n2-fcn", "g2n2-gcn"] {
        let out = root.join(planner);
        ok(bin()
            .args(["run", "--planner", planner, "--scenario", "block-normal", "--trials", "3", "--candidates", "10", "--width", "160", "--height", "120", "--jobs", "2", "--save-candidates", "--out"])
            .arg(&out)
            .output()
            .unwrap());
        let rows = outcome_columns(&out);
        assert_eq!(rows.len(), 3, "{planner}");
        let run_json = std::fs::read_to_string(out.join("run.json")).unwrap();
        assert!(run_json.contains(".safetensors"), "{planner}: run.json records no weights");
        for t in 0..3 {
            let ([score, collides, sampler], cands) = saved_candidates(&out, t, ["score", "collides", "sampler"]);
            assert!(!cands.is_empty(), "{planner} trial {t}: no candidates");
            // The key a planner sorts by: (collides, -score) for gsp, -score for g2n2.
            let key = |r: &csv::StringRecord| ((&r[collides] == "1") as u8, -r[score].parse::<f64>().unwrap());
            assert!(cands.windows(2).all(|w| key(&w[0]) <= key(&w[1])), "{planner} trial {t}: candidates are not in the planner's order");
            if planner.starts_with("gsp") {
                assert!(cands.iter().all(|r| !r[collides].is_empty()), "{planner}: a candidate without a collision verdict");
            }
            let want = if planner.starts_with("gsp") || planner == "g2n2-nosc" { "uniform" } else { "normal_completed" };
            assert!(cands.iter().all(|r| &r[sampler] == want), "{planner}: candidates not from {want}");
        }
    }
    let _ = std::fs::remove_dir_all(&root);
}

/// `6gn` through the CLI on block-normal (3 trials), on seeded small networks (the committed
/// weights come with the 6gn training): rows are well formed, every candidate was sampled by
/// the VAE and checked for collisions, and the ranking puts collision-free candidates scoring
/// at least 0.8 first, then the other collision-free ones, then the colliding ones, each tier
/// best first.
#[test]
fn sixdof_graspnet_runs_on_block_normal() {
    use clutterbench::nn::checkpoint::{save, Provenance};
    use clutterbench::nn::graspnet::{GraspEvaluator, GraspNetConfig, GraspVae};
    use clutterbench::nn::pointnet::{PointNetConfig, SaConfig};
    let root = temp_dir("sixdof");
    std::fs::create_dir_all(&root).unwrap();
    let cfg = GraspNetConfig {
        latent: 2,
        backbone: PointNetConfig {
            in_features: 0,
            levels: vec![SaConfig { npoint: Some(8), radius: 0.03, nsample: 8, mlp: vec![16] }, SaConfig { npoint: None, radius: 0.0, nsample: 0, mlp: vec![32] }],
            fc: vec![32],
        },
        ..Default::default()
    };
    let dev = candle_core::Device::Cpu;
    let (vm1, vm2) = (candle_nn::VarMap::new(), candle_nn::VarMap::new());
    GraspVae::new(clutterbench::nn::init::SeededInit::var_builder(&vm1, 1, &dev), &cfg).unwrap();
    GraspEvaluator::new(clutterbench::nn::init::SeededInit::var_builder(&vm2, 2, &dev), &cfg).unwrap();
    save::<GraspVae>(&vm1, &cfg, &Provenance::default(), &root.join("s.safetensors")).unwrap();
    save::<GraspEvaluator>(&vm2, &cfg, &Provenance::default(), &root.join("e.safetensors")).unwrap();
    let spec = format!("6gn:sampler={},evaluator={},refine=3", root.join("s.safetensors").display(), root.join("e.safetensors").display());
    let out = root.join("run");
    ok(bin()
        .args(["run", "--planner", &spec, "--scenario", "block-normal", "--trials", "3", "--candidates", "6", "--width", "160", "--height", "120", "--save-candidates", "--out"])
        .arg(&out)
        .output()
        .unwrap());
    assert_eq!(outcome_columns(&out).len(), 3);
    for t in 0..3 {
        let ([score, collides, sampler], cands) = saved_candidates(&out, t, ["score", "collides", "sampler"]);
        assert!(!cands.is_empty());
        let key = |r: &csv::StringRecord| {
            let s: f64 = r[score].parse().unwrap();
            let free = &r[collides] == "0";
            (
                if free && s >= 0.8 {
                    0
                } else if free {
                    1
                } else {
                    2
                },
                -s,
            )
        };
        assert!(cands.windows(2).all(|w| key(&w[0]) <= key(&w[1])), "trial {t}: not in 6gn's order");
        assert!(cands.iter().all(|r| &r[sampler] == "6gn_vae" && !r[collides].is_empty()));
    }
    // refine=0 keeps every decoded sample as it is; refine=3 moves at most the 3 best, so the
    // two runs' candidates of a trial differ in at most 3 poses (here all 3 move: refinement
    // with these seeded weights raises each one's score).
    let plain = root.join("plain");
    let spec0 = spec.replace("refine=3", "refine=0");
    ok(bin()
        .args(["run", "--planner", &spec0, "--scenario", "block-normal", "--trials", "1", "--candidates", "6", "--width", "160", "--height", "120", "--save-candidates", "--out"])
        .arg(&plain)
        .output()
        .unwrap());
    let poses = |dir: &Path| {
        let (cols, rows) = saved_candidates(dir, 0, ["instance", "x", "y", "z", "qw", "qx", "qy", "qz"]);
        let mut v: Vec<String> = rows.iter().map(|r| cols.map(|c| &r[c]).join(",")).collect();
        v.sort();
        v
    };
    let (refined, unrefined) = (poses(&out), poses(&plain));
    assert_eq!(refined.len(), unrefined.len());
    let moved = refined.iter().filter(|p| !unrefined.contains(p)).count();
    assert!((1..=3).contains(&moved), "refine=3 moved {moved} candidates");
    let e = err(bin().args(["run", "--planner", "6gn:refine=some", "--scenario", "block-normal", "--out"]).arg(root.join("bad")).output().unwrap());
    assert!(e.contains("6gn") && e.contains("refine=some"), "{e}");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_second_writer_into_a_run_folder_is_refused_at_once() {
    let dir = temp_dir("second-writer");
    let held = clutterbench::folder_lock::FolderLock::acquire(&dir, "run").unwrap();
    let e = err(bin().args(["run", "--planner", "random", "--scenario", "block-normal", "--trials", "1", "--width", "160", "--height", "120", "--out"]).arg(&dir).output().unwrap());
    assert!(e.contains("in use by another clutterbench process") && e.contains(&format!("PID {}", std::process::id())), "{e}");
    assert!(!dir.join("trials.csv").exists(), "the refused writer wrote nothing");
    drop(held);
    ok(bin().args(["run", "--planner", "random", "--scenario", "block-normal", "--trials", "1", "--width", "160", "--height", "120", "--out"]).arg(&dir).output().unwrap());
}

/// The run-folder defects an outside audit found (issue 27), through the binary: each is now
/// refused or reported, and the refused command writes nothing.
#[test]
fn a_run_folder_is_never_mixed_silently() {
    let dir = temp_dir("identity");
    let run = |out: &Path, trials: &str| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", "block-normal", "--trials", trials, "--width", "160", "--height", "120", "--candidates", "10", "--out"]).arg(out);
        c.output().unwrap()
    };
    let a = dir.join("a");
    ok(run(&a, "2"));
    let rows = std::fs::read_to_string(a.join("trials.csv")).unwrap();
    // --trials 0 is refused.
    let e = err(run(&dir.join("zero"), "0"));
    assert!(e.contains("'0' for '--trials"), "{e}");
    assert!(!dir.join("zero").exists());
    // A folder with trials.csv but no run.json is not adopted by another planner.
    let bare = dir.join("bare");
    std::fs::create_dir_all(&bare).unwrap();
    std::fs::copy(a.join("trials.csv"), bare.join("trials.csv")).unwrap();
    let e = err(bin().args(["run", "--planner", "gsp", "--scenario", "block-normal", "--trials", "1", "--out"]).arg(&bare).output().unwrap());
    assert!(e.contains("no run.json") && e.contains("trials.csv"), "{e}");
    assert_eq!(std::fs::read_to_string(bare.join("trials.csv")).unwrap(), rows);
    // --force-resume accepts other settings, never another scenario, split or seed.
    for extra in [&["--scenario", "block-medium"][..], &["--split", "test"], &["--seed", "2"]] {
        let mut args = vec!["--force-resume"];
        args.extend_from_slice(extra);
        let mut c = bin();
        c.args(["run", "--planner", "random", "--trials", "2", "--width", "160", "--height", "120", "--candidates", "10", "--out"]).arg(&a).args(&args);
        if !extra.contains(&"--scenario") {
            c.args(["--scenario", "block-normal"]);
        }
        let e = err(c.output().unwrap());
        assert!(e.contains("never changes") && e.contains(&extra[0][2..]), "{extra:?}: {e}");
        assert_eq!(std::fs::read_to_string(a.join("trials.csv")).unwrap(), rows, "{extra:?} wrote");
    }
    // A torn last row is reported when it is dropped, and its trial runs again.
    std::fs::write(a.join("trials.csv"), format!("{rows}block-normal,random,2,9")).unwrap();
    let out = run(&a, "3");
    let e = String::from_utf8_lossy(&out.stderr).to_string();
    ok(out);
    assert!(e.contains("unfinished line") && e.contains("block-normal,random,2,9"), "{e}");
    let now = std::fs::read_to_string(a.join("trials.csv")).unwrap();
    assert!(now.starts_with(&rows) && now.lines().count() == 4, "{now}");
    // A table that cannot be made names the file and writes nothing.
    let runs = dir.join("runs");
    std::fs::create_dir_all(runs.join("x")).unwrap();
    std::fs::copy(a.join("trials.csv"), runs.join("x/trials.csv")).unwrap();
    std::fs::write(runs.join("x/summary.csv"), "scenario,planner\nblock-normal\n").unwrap();
    let tables = dir.join("tables");
    let e = err(bin().args(["table", "--runs"]).arg(&runs).arg("--out").arg(&tables).output().unwrap());
    assert!(e.contains("x/summary.csv"), "{e}");
    assert!(!tables.exists(), "a failed table writes nothing");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Object files are part of a run's provenance: run.json holds the sha256 of every URDF and
/// mesh of the set, and a run whose objects were edited since is refused on resume.
#[test]
fn an_edited_object_file_refuses_a_resume() {
    let dir = temp_dir("object-files");
    let lib = dir.join("objects");
    std::fs::create_dir_all(lib.join("blocks/meshes")).unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("objects/blocks");
    for e in std::fs::read_dir(&src).unwrap().chain(std::fs::read_dir(src.join("meshes")).unwrap()) {
        let p = e.unwrap().path();
        if p.is_file() {
            let rel = p.strip_prefix(&src).unwrap();
            std::fs::copy(&p, lib.join("blocks").join(rel)).unwrap();
        }
    }
    let out = dir.join("run");
    let run = || {
        bin()
            .args(["run", "--planner", "random", "--scenario", "block-normal", "--trials", "1", "--width", "160", "--height", "120", "--candidates", "10", "--objects"])
            .arg(&lib)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap()
    };
    ok(run());
    let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    let files = m["object_files"].as_object().unwrap();
    assert!(files.contains_key("blocks/cube.urdf") && files.keys().any(|k| k.starts_with("blocks/meshes/")), "{files:?}");
    assert!(files.values().all(|v| v.as_str().unwrap().len() == 64));
    // Ten times the mass of the cube: another object, refused on resume.
    let cube = lib.join("blocks/cube.urdf");
    let text = std::fs::read_to_string(&cube).unwrap();
    let edited = with_mass_times_ten(&text);
    assert_ne!(edited, text);
    std::fs::write(&cube, edited).unwrap();
    let e = err(run());
    assert!(e.contains("object_files.blocks/cube.urdf: folder has"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The URDF with its `<mass value="M"/>` times ten.
fn with_mass_times_ten(urdf: &str) -> String {
    let at = urdf.find("<mass value=\"").unwrap() + "<mass value=\"".len();
    let end = at + urdf[at..].find('"').unwrap();
    let mass: f64 = urdf[at..end].parse().unwrap();
    format!("{}{}{}", &urdf[..at], mass * 10.0, &urdf[end..])
}

/// The rows of a CSV file as (header, rows).
fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut rdr = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = rdr.headers().unwrap().iter().map(str::to_string).collect();
    (header, rdr.records().map(|r| r.unwrap().iter().map(str::to_string).collect()).collect())
}

/// Rewrites a CSV file keeping only the columns `keep` allows (a file as an older version
/// wrote it), renaming the planner.
fn as_older_file(path: &Path, keep: impl Fn(&str) -> bool, planner: &str) {
    let (header, rows) = csv_rows(path);
    let cols: Vec<usize> = (0..header.len()).filter(|&i| keep(&header[i])).collect();
    let mut w = csv::Writer::from_path(path).unwrap();
    w.write_record(cols.iter().map(|&i| header[i].as_str())).unwrap();
    for r in rows {
        w.write_record(cols.iter().map(|&i| if header[i] == "planner" { planner } else { r[i].as_str() })).unwrap();
    }
    w.flush().unwrap();
}

/// Clean success through summary.csv and the tables (issue 28, item 2): two tiny runs carry
/// it; a run made before the columns existed still reads, and shows `-`, never 0.
#[test]
fn tiny_runs_carry_clean_success_into_summary_and_tables() {
    let dir = temp_dir("clean");
    let runs = dir.join("runs");
    for scenario in ["block-normal", "novel-single"] {
        ok(bin()
            .args(["run", "--planner", "random", "--scenario", scenario, "--trials", "2", "--candidates", "10", "--width", "160", "--height", "120", "--out"])
            .arg(runs.join("random").join(scenario))
            .output()
            .unwrap());
    }
    let (header, rows) = csv_rows(&runs.join("random/block-normal/summary.csv"));
    assert_eq!(header.join(","), "scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted");
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (successes, clean): (u64, u64) = (rows[0][col("successes")].parse().unwrap(), rows[0][col("clean_successes")].parse().expect("a new run knows its clean successes"));
    assert!(clean <= successes && rows[0][col("co_lifted")].parse::<u64>().is_ok(), "{rows:?}");
    let (_, trials) = csv_rows(&runs.join("random/block-normal/trials.csv"));
    assert_eq!(trials.len(), 2);
    // The same run as an older version wrote it: no clean columns anywhere.
    let old = runs.join("old/block-normal");
    std::fs::create_dir_all(&old).unwrap();
    for f in ["trials.csv", "summary.csv", "run.json"] {
        std::fs::copy(runs.join("random/block-normal").join(f), old.join(f)).unwrap();
    }
    let new_column = |h: &str| ["clean_success", "co_lifted", "clean_successes", "clean_pct", "clean_ci95_low", "clean_ci95_high"].contains(&h);
    as_older_file(&old.join("trials.csv"), |h| !new_column(h), "old");
    as_older_file(&old.join("summary.csv"), |h| !new_column(h), "old");
    let tables = dir.join("tables");
    ok(bin().args(["table", "--name", "results", "--order", "random,old", "--runs"]).arg(&runs).arg("--out").arg(&tables).output().unwrap());
    let (h, table_rows) = csv_rows(&tables.join("results.csv"));
    assert_eq!(h, header, "the table's CSV has summary.csv's columns");
    let old_row = table_rows.iter().find(|r| r[1] == "old").unwrap();
    assert!(old_row[col("clean_successes")].is_empty() && old_row[col("clean_pct")].is_empty() && old_row[col("co_lifted")].is_empty(), "unknown is empty, not 0: {old_row:?}");
    assert_eq!(old_row[col("successes")], rows[0][col("successes")], "the success figures are unchanged");
    let md = std::fs::read_to_string(tables.join("results.md")).unwrap();
    let (success, clean_table) = md.split_once("**Clean success**").unwrap_or_else(|| panic!("no clean table:\n{md}"));
    let pct = |i: &str| format!("{:.1} [", rows[0][col(i)].parse::<f64>().unwrap());
    let random_line = |t: &str| t.lines().find(|l| l.starts_with("| random |")).unwrap().to_string();
    assert!(random_line(success).contains(&pct("success_pct")), "{md}");
    assert!(random_line(clean_table).contains(&pct("clean_pct")) && clean_table.contains("| old | - | - |"), "{md}");
    assert!(clean_table.contains("none moved more than 10 cm"), "{md}");
    let tex = std::fs::read_to_string(tables.join("results.tex")).unwrap();
    let (_, clean_panel) = tex.split_once(r"\emph{Clean success}").unwrap_or_else(|| panic!("no clean panel:\n{tex}"));
    assert!(clean_panel.contains(&format!("random & {}", pct("clean_pct"))) && clean_panel.contains(r"old & - & - \\"), "{tex}");
    let details = std::fs::read_to_string(tables.join("results-details.md")).unwrap();
    assert!(details.contains("| block-normal | old | 2 |") && details.contains(" | - | - | - |"), "{details}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Provenance you can read (issue 28, item 5): every row names the commit that computed it,
/// a forced resume by other code is recorded as an adoption, and `table` refuses one label
/// with two weights (run.json's sha256) unless `--allow-mixed-weights`, which the table notes.
#[test]
fn table_refuses_two_weights_under_one_label_unless_allowed() {
    let dir = temp_dir("weights");
    let runs = dir.join("runs");
    let run = |scenario: &str| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", scenario, "--trials", "2", "--candidates", "10", "--width", "160", "--height", "120", "--out"]).arg(runs.join("random").join(scenario));
        c
    };
    for scenario in ["block-normal", "novel-single"] {
        ok(run(scenario).output().unwrap());
    }
    let (a, b) = (runs.join("random/block-normal"), runs.join("random/novel-single"));
    let json = |d: &Path| -> serde_json::Value { serde_json::from_str(&std::fs::read_to_string(d.join("run.json")).unwrap()).unwrap() };
    let commit = json(&a)["commit"].as_str().unwrap().to_string();
    let (header, rows) = csv_rows(&a.join("trials.csv"));
    let at = header.iter().position(|h| h == "commit").expect("trials.csv has a commit column");
    assert!(rows.iter().all(|r| r[at] == commit), "each row names run.json's commit");
    // As if other code had made block-normal: --force-resume adopts it, and run.json says so.
    let mut m = json(&a);
    m["commit"] = serde_json::json!("0".repeat(40));
    std::fs::write(a.join("run.json"), m.to_string()).unwrap();
    ok(run("block-normal").arg("--force-resume").output().unwrap());
    let m = json(&a);
    assert_eq!((m["commit"].as_str(), m["adopted_by"][0]["from_commit"].as_str(), m["adopted_by"][0]["kept_trials"].as_u64()), (Some(commit.as_str()), Some(&*"0".repeat(40)), Some(2)), "{m}");
    assert!(json(&b).get("adopted_by").is_none(), "a run nobody adopted has no adopted_by");
    // One label, two weights: refused, naming the label, both folders and the flag.
    for (d, sha) in [(&a, "a"), (&b, "b")] {
        let mut m = json(d);
        m["weights"] = serde_json::json!({"w.safetensors": sha.repeat(64)});
        std::fs::write(d.join("run.json"), m.to_string()).unwrap();
    }
    let tables = dir.join("tables");
    let table = || {
        let mut c = bin();
        c.args(["table", "--name", "mixed", "--runs"]).arg(&runs).arg("--out").arg(&tables);
        c
    };
    let e = err(table().output().unwrap());
    assert!(e.contains("label 'random'") && e.contains(&a.display().to_string()) && e.contains(&b.display().to_string()), "{e}");
    assert!(e.contains("w.safetensors: aaaaaaaaaaaa vs bbbbbbbbbbbb") && e.contains("--allow-mixed-weights"), "{e}");
    assert!(!tables.exists(), "a refused table writes nothing");
    // With the flag: the table is made, and its notes say what was mixed.
    ok(table().arg("--allow-mixed-weights").output().unwrap());
    for f in ["mixed.md", "mixed.tex"] {
        let text = std::fs::read_to_string(tables.join(f)).unwrap();
        assert!(text.contains("Note: mixed weights accepted (--allow-mixed-weights): label 'random'"), "{f}:\n{text}");
    }
    // The details name each run's provenance: commits, adoption, weights.
    let details = std::fs::read_to_string(tables.join("mixed-details.md")).unwrap();
    assert!(details.contains("## Provenance") && details.contains(&"| 000000000000 | w.safetensors aaaaaaaaaaaa |".to_string()) && details.contains("w.safetensors bbbbbbbbbbbb"), "{details}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Sleeping in execution alone keeps the settled scene (and so the plan) of a run without
/// it; sleeping in settling too settles another pile. Both are recorded in run.json, a resume
/// that changes them is refused, and the two flags together are refused.
#[test]
fn sleeping_in_execution_alone_keeps_the_settled_scenes() {
    let dir = temp_dir("sleep");
    let run = |out: &Path, flags: &[&str]| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", "block-dense", "--trials", "2", "--seed", "3", "--width", "160", "--height", "120", "--candidates", "10", "--out"]).arg(out).args(flags);
        c.output().unwrap()
    };
    let settled = |d: &Path| -> Vec<(String, String)> {
        let (h, rows) = csv_rows(&d.join("trials.csv"));
        let col = |n: &str| h.iter().position(|c| c == n).unwrap();
        rows.iter().map(|r| (r[col("settle_steps")].clone(), r[col("x")].clone())).collect()
    };
    let json = |d: &Path| serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(d.join("run.json")).unwrap()).unwrap();
    let (off, exec, all) = (dir.join("off"), dir.join("exec"), dir.join("all"));
    ok(run(&off, &[]));
    ok(run(&exec, &["--sleep-execution"]));
    ok(run(&all, &["--sleep"]));
    assert_eq!(settled(&exec), settled(&off), "the same settled scenes, the same grasps");
    assert_ne!(settled(&all).iter().map(|s| &s.0).collect::<Vec<_>>(), settled(&off).iter().map(|s| &s.0).collect::<Vec<_>>(), "sleeping while settling settles otherwise");
    let (je, ja, jo) = (json(&exec), json(&all), json(&off));
    assert_eq!((je["exec"]["sleep"].as_bool(), je["settle"].get("sleep")), (Some(true), None), "{je}");
    assert_eq!((ja["exec"]["sleep"].as_bool(), ja["settle"]["sleep"].as_bool()), (Some(true), Some(true)), "{ja}");
    assert!(jo["exec"].get("sleep").is_none() && jo["settle"].get("sleep").is_none(), "{jo}");
    let e = err(run(&off, &["--sleep-execution"]));
    assert!(e.contains("exec.sleep"), "{e}");
    let e = err(run(&dir.join("both"), &["--sleep", "--sleep-execution"]));
    assert!(e.contains("--sleep-execution") && e.contains("--sleep"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
