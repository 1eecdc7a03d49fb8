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

# (row, batch benchmark, the loop it replaces, Eigen's loop or None), names without the size.
ROWS = [
    ("multiply, double", "bench_core", "batch_product/double/hamilton", "product/double/hamilton", "product/double/Eigen"),
    ("multiply, float", "bench_core", "batch_product/float/hamilton", "product/float/hamilton", "product/float/Eigen"),
    ("rotate(q[], v[]), double", "bench_core", "batch_rotate/double/hamilton", "rotate/double/hamilton", "rotate/double/Eigen"),
    ("rotate(q[], v[]), float", "bench_core", "batch_rotate/float/hamilton", "rotate/float/hamilton", "rotate/float/Eigen"),
    ("to_rotation_matrix, double", "bench_core", "batch_to_matrix/double/hamilton", "to_matrix/double/hamilton", "to_matrix/double/Eigen"),
    ("to_rotation_matrix, float", "bench_core", "batch_to_matrix/float/hamilton", "to_matrix/float/hamilton", "to_matrix/float/Eigen"),
    ("from_rotation_matrix, double", "bench_core", "batch_from_matrix/double/hamilton", "from_matrix/double/hamilton", "from_matrix/double/Eigen"),
    ("from_rotation_matrix, float", "bench_core", "batch_from_matrix/float/hamilton", "from_matrix/float/hamilton", "from_matrix/float/Eigen"),
    ("slerp, ends within 1 rad, double", "bench_slerp", "batch_slerp/double/hamilton", "slerp/double/hamilton", "slerp/double/Eigen"),
    ("slerp, ends within 1 rad, float", "bench_slerp", "batch_slerp/float/hamilton", "slerp/float/hamilton", "slerp/float/Eigen"),
    ("slerp, random ends, double", "bench_slerp", "batch_slerp_far/double/hamilton", "slerp_far/double/hamilton", "slerp_far/double/Eigen"),
    ("slerp, random ends, float", "bench_slerp", "batch_slerp_far/float/hamilton", "slerp_far/float/hamilton", "slerp_far/float/Eigen"),
]
LEVELS = ["avx512", "avx2", "baseline"]


def run(binary, names, level, repetitions):
    pattern = "^(" + "|".join(names) + ")$"
    env = dict(os.environ, HAMILTON_SIMD_LIMIT=level)
    out = subprocess.run([binary, "--benchmark_filter=" + pattern, "--benchmark_format=json",
                          "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=true"],
                         env=env, check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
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
                    names += ["%s/%d" % (n, a.size) for n in r[2:] if n]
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
