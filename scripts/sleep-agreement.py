#!/usr/bin/env python3
"""The sleeping study's summary (scripts/sleep-study.sh): the same trials without (OFF) and with
(ON) MuJoCo's sleeping (in settling and execution, or in execution only, as ON's run.json
says), paired by planner, scenario and trial.

    scripts/sleep-agreement.py OFF_RUNS ON_RUNS      (each holds LABEL/SCENARIO/trials.csv)

Per planner and in all: the trials, the outcome agreement (the same outcome: success,
collision, slip, ...), the success agreement, the executed-grasp agreement (the executed pose
within 1 mm and 1 degree), the discordant pairs (success only without sleeping / only with)
and the exact two-sided binomial test of their split. The speed issue's rule: sleeping is
adopted only if at least 98% of the outcomes agree and the discordant pairs show no direction
(p >= 0.05)."""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from agreement import pair, summary  # noqa: E402


def sleeping_where(root):
    """Where the ON runs slept, from their run.json: settling and execution (`sleep = true`) or
    trial execution only (`sleep_execution = true`)."""
    run = json.load(open(next(Path(root).glob("*/*/run.json"))))
    if run.get("settle", {}).get("sleep"):
        return "settling and execution"
    if run.get("exec", {}).get("sleep"):
        return "trial execution only (the same settled scenes)"
    sys.exit(f"{root}: its runs did not sleep (run.json has neither settle.sleep nor exec.sleep)")


def main():
    off_root, on_root = Path(sys.argv[1]), Path(sys.argv[2])
    per = pair(off_root, on_root, lambda r: (float(r["settle_ms"]) + float(r["sim_ms"])) / 1e3, "run scripts/sleep-study.sh to the end")
    intro = [
        "`scripts/sleep-study.sh` (benchmarks/suites/sleep-study.toml, dev split, seed 4), paired by",
        "planner, scenario and trial. Executed grasp: the same pose within 1 mm and 1 degree.",
        "Discordant: a success only without sleeping / only with it; p: exact two-sided binomial",
        "test of their split. Settle + execute: worker seconds summed over the trials (wall",
        "clock per trial: they move with whatever shared the cores, so they are no speed measure).",
    ]
    title = f"MuJoCo's sleeping in {sleeping_where(on_root)}: agreement with the trials without it"
    print(summary(title, intro, per, ("off", "on"), "settle + execute s", "met: sleeping may be adopted", "not met: sleeping stays off"))


if __name__ == "__main__":
    main()
