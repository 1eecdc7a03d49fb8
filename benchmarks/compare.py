#!/usr/bin/env python3
"""Runs hamilton's benchmarks and prints time ratios against Eigen as a Markdown table.

    python3 benchmarks/compare.py [BUILD_DIR] [--min-time SECONDS] [--repetitions N]

Every benchmark runs N times (default 5), the runs of all benchmarks shuffled together
(Google Benchmark's random interleaving), and the median of each is used for the time
ratios: on a shared, noisy machine a slow spell then hits every library alike instead of one
row. The bandwidth column uses each row's best repetition and the copy's best repetition,
as STREAM does: other tenants' memory traffic only ever takes bandwidth away.
Per element time = 1 / items_per_second. A ratio below 1 means faster than Eigen.
Batch rows (batch_*) compare the batch call with Eigen's per-element loop of the same job.
Memory-resident batch rows also give the fraction of the copy bandwidth measured in the
same binary. Only the Python standard library is used.
"""
import json
import os
import platform
import statistics
import subprocess
import sys


def run(binary, min_time, repetitions):
    out = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_min_time={min_time}",
                          f"--benchmark_repetitions={repetitions}",
                          "--benchmark_enable_random_interleaving=true"],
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
    min_time = "0.1"
    repetitions = "5"
    if "--min-time" in args:
        i = args.index("--min-time")
        min_time = args[i + 1]
        del args[i:i + 2]
    if "--repetitions" in args:
        i = args.index("--repetitions")
        repetitions = args[i + 1]
        del args[i:i + 2]
    build = args[0] if args else "build"
    results = {}
    context = None
    for name in ("bench_core", "bench_slerp"):
        path = os.path.join(build, "benchmarks", name)
        data = run(path, min_time, repetitions)
        context = context or data["context"]
        runs = {}
        for b in data["benchmarks"]:
            if b.get("run_type") == "aggregate":
                continue
            runs.setdefault(b.get("run_name", b["name"]), []).append(b)
        for run_name, reps in runs.items():
            parts = run_name.split("/")
            op, typ, lib = parts[0], parts[1], parts[2]
            size = parts[3] if len(parts) > 3 else "-"
            rates = [b["items_per_second"] for b in reps]
            byte_rates = [b["bytes_per_second"] for b in reps if b.get("bytes_per_second")]
            results[(op, typ, lib, size)] = {
                "ns": 1e9 / statistics.median(rates),
                # Bandwidth: the best repetition, as STREAM reports it; on a shared machine
                # other tenants' traffic only ever takes bandwidth away.
                "bytes": max(byte_rates) if byte_rates else None,
            }

    caches = ", ".join(f"L{c['level']} {c['size'] // 1024} KiB" for c in context.get("caches", [])
                       if c.get("type") in ("Data", "Unified"))
    print(f"CPU: {cpu_name()}, {context.get('num_cpus')} cores at {context.get('mhz_per_cpu')} MHz ({caches}); "
          f"run {context.get('date', '')}; median of {repetitions} interleaved runs")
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
    # The machine's copy bandwidth: the largest copy in the run (2^20 double quaternions,
    # 32 MiB each way), which no cache holds; the float copy (16 MiB each way) may be
    # partly served from L3 and would overstate it. Best repetition of each (see above).
    copies = {(typ, int(size)): r for (op, typ, lib, size), r in results.items()
              if op == "copy" and size != "-" and r["bytes"]}
    largest = max((size for (_, size) in copies), default=None)
    bandwidth = None
    if largest is not None:
        r = copies.get(("double", largest)) or next(r for (t, s_), r in copies.items() if s_ == largest)
        bandwidth = r["bytes"]
        print(f"Copy bandwidth (std::copy of {largest} double quaternions, bytes read + written, "
              f"best of the repetitions): {bandwidth / 1e9:.1f} GB/s")
        print()
    print("| batch operation | scalar | elements | hamilton batch / Eigen loop | of copy bandwidth (best runs) |")
    print("|---|---|---|---|---|")
    for (op, typ, lib, size), r in sorted(results.items()):
        if not (op.startswith("batch_") or (op == "rotate_one_quaternion" and lib == "hamilton")):
            continue
        base = op[len("batch_"):] if op.startswith("batch_") else op
        e = results.get((base, typ, "Eigen", size))
        ratio = f"{r['ns'] / e['ns']:.2f}" if e else "—"
        memory = size != "-" and int(size) >= 1 << 20
        frac = f"{r['bytes'] / bandwidth:.0%}" if (memory and r["bytes"] and bandwidth) else "—"
        print(f"| {op} | {typ} | {size} | {ratio} | {frac} |")


if __name__ == "__main__":
    main()
