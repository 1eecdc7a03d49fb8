#!/usr/bin/env python3
"""Runs hamilton's benchmarks and prints time ratios against Eigen as a Markdown table.

    python3 benchmarks/compare.py [BUILD_DIR] [--min-time SECONDS]

Per element time = 1 / items_per_second. A ratio below 1 means faster than Eigen.
Batch rows (batch_*) compare the batch call with Eigen's per-element loop of the same job.
Memory-resident batch rows also give the fraction of the copy bandwidth measured in the
same binary. Only the Python standard library is used.
"""
import json
import os
import platform
import subprocess
import sys


def run(binary, min_time):
    out = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_min_time={min_time}"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main():
    args = [a for a in sys.argv[1:]]
    min_time = "0.3"
    if "--min-time" in args:
        i = args.index("--min-time")
        min_time = args[i + 1]
        del args[i:i + 2]
    build = args[0] if args else "build"
    results = {}
    context = None
    for name in ("bench_core", "bench_slerp"):
        path = os.path.join(build, "benchmarks", name)
        data = run(path, min_time)
        context = context or data["context"]
        for b in data["benchmarks"]:
            parts = b["name"].split("/")
            op, typ, lib = parts[0], parts[1], parts[2]
            size = parts[3] if len(parts) > 3 else "-"
            results[(op, typ, lib, size)] = {
                "ns": 1e9 / b["items_per_second"],
                "bytes": b.get("bytes_per_second"),
            }

    caches = ", ".join(f"L{c['level']} {c['size'] // 1024} KiB" for c in context.get("caches", [])
                       if c.get("type") in ("Data", "Unified"))
    print(f"CPU: {cpu_name()}, {context.get('num_cpus')} cores at {context.get('mhz_per_cpu')} MHz ({caches}); "
          f"run {context.get('date', '')}")
    print()
    print("| operation | scalar | elements | Eigen ns/elem | hamilton / Eigen | GLM / Eigen |")
    print("|---|---|---|---|---|---|")
    keys = sorted({(op, typ, size) for (op, typ, lib, size) in results if lib == "Eigen"})
    for op, typ, size in keys:
        e = results[(op, typ, "Eigen", size)]["ns"]
        h = results.get((op, typ, "hamilton", size))
        g = results.get((op, typ, "GLM", size))
        hs = f"{h['ns'] / e:.2f}" if h else "—"
        gs = f"{g['ns'] / e:.2f}" if g else "—"
        print(f"| {op} | {typ} | {size} | {e:.2f} | {hs} | {gs} |")
    print()
    print("| batch operation | scalar | elements | hamilton batch / Eigen loop | of copy bandwidth |")
    print("|---|---|---|---|---|")
    for (op, typ, lib, size), r in sorted(results.items()):
        if not op.startswith("batch_"):
            continue
        base = op[len("batch_"):]
        base = {"to_matrix": "to_matrix", "from_matrix": "from_matrix"}.get(base, base)
        e = results.get((base, typ, "Eigen", size))
        ratio = f"{r['ns'] / e['ns']:.2f}" if e else "—"
        copy = results.get(("copy", typ, "memcpy", size))
        frac = f"{r['bytes'] / copy['bytes']:.0%}" if (r["bytes"] and copy and copy["bytes"]) else "—"
        print(f"| {op} | {typ} | {size} | {ratio} | {frac} |")


if __name__ == "__main__":
    main()
