#!/usr/bin/env python3
"""The matrix-kernel study's summary (scripts/simd-study.sh): the same trials planned with
gemm's AVX2 kernels (AVX2_RUNS, the default build) and its AVX-512 kernels (AVX512_RUNS, a
build with `--features avx512`), paired by planner, scenario and trial (scripts/agreement.py).
The kernels sum each matrix product in other blocks, so the networks' outputs differ in their
last bits; the physics is the same code. Plan: worker seconds of planning summed over the
trials.

    scripts/simd-agreement.py AVX2_RUNS AVX512_RUNS      (each holds LABEL/SCENARIO/trials.csv)
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from agreement import pair, summary  # noqa: E402


def main():
    avx2, avx512 = Path(sys.argv[1]), Path(sys.argv[2])
    # The AVX-512 suite's planners only (the AVX2 runs also hold the oracle's and random's).
    labels = {p.name for p in avx512.iterdir() if p.is_dir()}
    per = pair(avx2, avx512, lambda r: float(r["plan_ms"]) / 1e3, "run scripts/simd-study.sh to the end", labels)
    intro = [
        "`scripts/simd-study.sh`: benchmarks/suites/simd-study.toml (the sleeping study's trials with",
        "sleeping in execution, dev split, seed 4) planned with the AVX-512 kernels, paired by",
        f"planner, scenario and trial with the AVX2 runs in {avx2}.",
        "Executed grasp: the same pose within 1 mm and 1 degree. Discordant: a success only with",
        "AVX2 / only with AVX-512; p: exact two-sided binomial test of their split. Plan: worker",
        "seconds of planning summed over the trials (wall clock: the two runs did not share one",
        "machine state, so benchmarks/simd.sh, not this column, is the speed measure).",
    ]
    title = "gemm's AVX-512 kernels against its AVX2 ones: agreement of the same trials"
    print(summary(title, intro, per, ("avx2", "avx512"), "plan s", "met: the AVX-512 kernels may be adopted", "not met: the default build keeps the AVX2 kernels"))


if __name__ == "__main__":
    main()
