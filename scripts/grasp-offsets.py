#!/usr/bin/env python3
"""How far each executed grasp of a run lay from its target's true centre (horizontal distance
between the TCP and the chosen instance's settled position), and the outcomes per 10 mm band.
Each trial's scene is rebuilt from its recorded seed with `clutterbench scene` (cached in
SCENES/<trial>/). Usage:
  scripts/grasp-offsets.py RUN_DIR [SCENES (default out/scenes/<scenario>)] [BIN]
e.g. scripts/grasp-offsets.py results/runs/6gn/block-dense"""
import collections, csv, json, math, os, subprocess, sys

run = sys.argv[1] if len(sys.argv) > 1 else sys.exit(__doc__)
rows = list(csv.DictReader(open(os.path.join(run, "trials.csv"))))
if not rows:
    sys.exit(f"{run}/trials.csv: no trials")
scenario = rows[0]["scenario"]
scenes = sys.argv[2] if len(sys.argv) > 2 else os.path.join("out", "scenes", scenario)
binary = sys.argv[3] if len(sys.argv) > 3 else "target/release/clutterbench"
bands = collections.defaultdict(collections.Counter)
for r in sorted(rows, key=lambda r: int(r["trial"])):
    if r["chosen_instance"] == "":
        continue  # nothing executed (no_grasp, ik_failed)
    folder = os.path.join(scenes, r["trial"])
    scene = os.path.join(folder, "scene.json")
    if not os.path.exists(scene):
        print(f"building trial {r['trial']}'s scene into {folder}", file=sys.stderr)
        subprocess.run([binary, "scene", "--scenario", scenario, "--seed", r["seed"], "--out", folder], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    objects = json.load(open(scene))["objects"]
    target = next(o for o in objects if o["instance"] == int(r["chosen_instance"]))
    cx, cy, _ = target["pose"]["pos"]
    offset_mm = 1000 * math.hypot(float(r["x"]) - cx, float(r["y"]) - cy)
    bands[min(int(offset_mm // 10), 3)][r["outcome"]] += 1
print(f"{run}: executed grasps by horizontal distance from the target's true centre")
for b in sorted(bands):
    c = bands[b]
    n = sum(c.values())
    label = f"{10 * b}-{10 * b + 10} mm" if b < 3 else "30 mm or more"
    detail = ", ".join(f"{k} {v}" for k, v in c.most_common())
    print(f"  {label:>13}: {n:3} trials, success {100 * c['success'] / n:3.0f}% ({detail})")
