#!/usr/bin/python3
"""Each batch function against a plain loop of its per-element function, and against
Eigen's loop, at every dispatch level forced in turn (HAMILTON_SIMD_LIMIT, which
benchmarks/libraries.hpp reads): the figures of a CPU without AVX-512 or without AVX2 on this
one. One binary per level run, every row of a level in the same run; CPU time, the median of
--repetitions runs.

  python3 benchmarks/levels.py build [--repetitions 5] [--size 1024]

Prints a Markdown table: batch time / loop time (below 1: the batch is faster).
"""
import argparse
import json
import os
import subprocess
import sys

# (row, binary, batch benchmark, the loop it replaces), names without the type and size:
# each row runs for double and float, against hamilton's loop and Eigen's.
SPEC = [
    ("multiply", "bench_core", "batch_product", "product"),
    ("rotate(q[], v[])", "bench_core", "batch_rotate", "rotate"),
    ("to_rotation_matrix", "bench_core", "batch_to_matrix", "to_matrix"),
    ("from_rotation_matrix", "bench_core", "batch_from_matrix", "from_matrix"),
    ("slerp, ends within 1 rad", "bench_slerp", "batch_slerp", "slerp"),
    ("slerp, random ends", "bench_slerp", "batch_slerp_far", "slerp_far"),
]
ROWS = [("%s, %s" % (row, t), binary, "%s/%s/hamilton" % (batch, t), "%s/%s/hamilton" % (loop, t),
         "%s/%s/Eigen" % (loop, t))
        for row, binary, batch, loop in SPEC for t in ("double", "float")]
LEVELS = ["avx512", "avx2", "baseline"]


def run(binary, names, level, repetitions):
    pattern = "^(" + "|".join(names) + ")$"
    env = dict(os.environ, HAMILTON_SIMD_LIMIT=level)
    out = subprocess.run([binary, "--benchmark_filter=" + pattern, "--benchmark_format=json",
                          "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=true"],
                         env=env, check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        # (One repetition reports the run itself, no aggregates.)
        if b.get("aggregate_name") == "median" or (repetitions == 1 and b.get("run_type") == "iteration"):
            times[b["run_name"]] = b["cpu_time"]
    return times


def main():
    p = argparse.ArgumentParser()
    p.add_argument("build")
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--size", type=int, default=1024)
    a = p.parse_args()
    table = {}
    for level in LEVELS:
        for binary in sorted({r[1] for r in ROWS}):
            names = []
            for r in ROWS:
                if r[1] == binary:
                    names += ["%s/%d" % (n, a.size) for n in r[2:]]
            table[(level, binary)] = run(os.path.join(a.build, "benchmarks", binary), names, level, a.repetitions)
    print("| batch / loop (batch / Eigen's loop), n = %d | %s |" % (a.size, " | ".join(LEVELS)))
    print("|---|" + "---|" * len(LEVELS))
    for row, binary, batch, loop, eigen in ROWS:
        cells = []
        for level in LEVELS:
            t = table[(level, binary)]
            b, l, e = (t.get("%s/%d" % (n, a.size)) for n in (batch, loop, eigen))
            cells.append("%.2f (%.2f)" % (b / l, b / e) if b and l and e else "–")
        print("| %s | %s |" % (row, " | ".join(cells)))


if __name__ == "__main__":
    sys.exit(main())
