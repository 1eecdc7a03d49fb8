#!/usr/bin/env python3
"""Runs hamilton's benchmarks at every flag set built and prints time ratios against Eigen.

    python3 benchmarks/compare.py [BUILD_DIR] [--min-time SECONDS] [--repetitions N]
                                  [--variants release,native,native_fast,o2] [--filter REGEX]
                                  [--csv FILE]

The benchmarks are built once per flag set (benchmarks/CMakeLists.txt): release (-O3,
baseline x86-64: what CMake's Release gives users), o2 (-O2), native (-O3 -march=native) and
native_fast (native with -fno-math-errno -fno-trapping-math). Each table has one ratio column
per flag set, so that what a user gets at their flags is read off directly.
Every benchmark runs N times (default 5), the runs of all benchmarks shuffled together
(Google Benchmark's random interleaving), and the median of each is used for the time
ratios: on a shared, noisy machine a slow spell then hits every library alike instead of one
row. The bandwidth column uses each row's best repetition and the copy's best repetition,
as STREAM does: other tenants' memory traffic only ever takes bandwidth away.
Per element time = 1 / items_per_second. A ratio below 1 means faster than Eigen.
Batch rows (batch_*) compare the batch call with Eigen's per-element loop of the same job;
the dispatch table compares each batch row's time at release with its time at native_fast
(how much of the -march=native speed a baseline build gets from run-time dispatch).
--csv FILE also writes the ratios of the 1024-element rows and trajectory_sample, one column
per flag set (what docs/plots.py draws as speed_ratios.png).
Only the Python standard library is used.
"""
import json
import os
import platform
import statistics
import subprocess
import sys


VARIANTS = {"release": ("", "-O3"), "o2": ("_o2", "-O2"), "native": ("_native", "-O3 -march=native"),
            "native_fast": ("_native_fast", "native + math flags")}


def run(binary, min_time, repetitions, bench_filter):
    command = [binary, "--benchmark_format=json", f"--benchmark_min_time={min_time}",
               f"--benchmark_repetitions={repetitions}", "--benchmark_enable_random_interleaving=true"]
    if bench_filter:
        command.append(f"--benchmark_filter={bench_filter}")
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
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


def option(args, name, default):
    if name in args:
        i = args.index(name)
        value = args[i + 1]
        del args[i:i + 2]
        return value
    return default


def measure(build, variant, min_time, repetitions, bench_filter):
    """{(op, scalar, lib, size): {"ns": median ns per element, "bytes": best bytes/s}}, context."""
    results = {}
    context = None
    suffix = VARIANTS[variant][0]
    for name in ("bench_core", "bench_slerp"):
        path = os.path.join(build, "benchmarks", name + suffix)
        data = run(path, min_time, repetitions, bench_filter)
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
    return results, context


def write_csv(path, measured, variants):
    """Ratios hamilton / Eigen (batch rows: the batch call / Eigen's loop) at 1024 elements, and
    trajectory_sample, per flag set."""
    first = measured[variants[0]]
    rows = []
    for (op, typ, lib, size) in sorted(first):
        if size not in ("1024", "-") or op in ("copy", "product_offset"):
            continue
        if op.startswith("batch_") and lib == "hamilton":
            label, base = op.replace("batch_", "batch::"), op[len("batch_"):]
        elif lib == "hamilton" and not op.startswith("batch_"):
            label, base = op, op
        else:
            continue
        cells = []
        for v in variants:
            h, e = measured[v].get((op, typ, lib, size)), measured[v].get((base, typ, "Eigen", size))
            cells.append(f"{h['ns'] / e['ns']:.3f}" if (h and e) else "")
        if any(cells):
            rows.append([label, typ] + cells)
    with open(path, "w") as f:
        f.write("row,type," + ",".join(VARIANTS[v][1] for v in variants) + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")
    print(f"ratios written to {path}")


def main():
    args = [a for a in sys.argv[1:]]
    min_time = option(args, "--min-time", "0.1")
    repetitions = option(args, "--repetitions", "5")
    bench_filter = option(args, "--filter", "")
    csv_path = option(args, "--csv", "")
    build = args[0] if args else "build"
    wanted = option(args, "--variants", "release,native,native_fast,o2").split(",")
    variants = [v for v in wanted if os.path.exists(os.path.join(build, "benchmarks", "bench_core" + VARIANTS[v][0]))]
    if not variants:
        sys.exit(f"no benchmark binaries in {build}/benchmarks")
    measured = {}
    context = None
    for v in variants:
        measured[v], c = measure(build, v, min_time, repetitions, bench_filter)
        context = context or c

    caches = ", ".join(f"L{c['level']} {c['size'] // 1024} KiB" for c in context.get("caches", [])
                       if c.get("type") in ("Data", "Unified"))
    print(f"CPU: {cpu_name()}, {context.get('num_cpus')} cores at {context.get('mhz_per_cpu')} MHz ({caches}); "
          f"run {context.get('date', '')}; median of {repetitions} interleaved runs; GCC flag sets: " +
          ", ".join(f"{v} = `{VARIANTS[v][1]}`" for v in variants))
    print()
    columns = " | ".join(f"hamilton / Eigen, {v}" for v in variants)
    print(f"| operation | scalar | elements | Eigen ns/elem ({variants[0]}) | {columns} | GLM / Eigen, {variants[0]} |")
    print("|---|---|---|---|" + "---|" * len(variants) + "---|")
    first = measured[variants[0]]
    keys = sorted({(op, typ, size) for (op, typ, lib, size) in first if lib == "Eigen"})
    for op, typ, size in keys:
        cells = []
        for v in variants:
            r = measured[v]
            e = r.get((op, typ, "Eigen", size))
            h = r.get((op, typ, "hamilton", size))
            cells.append(f"{h['ns'] / e['ns']:.2f}" if (h and e) else "—")
        e0 = first[(op, typ, "Eigen", size)]["ns"]
        g = first.get((op, typ, "GLM", size))
        gs = f"{g['ns'] / e0:.2f}" if g else "—"
        print(f"| {op} | {typ} | {size} | {e0:.2f} | " + " | ".join(cells) + f" | {gs} |")
    print()
    # The machine's copy bandwidth: the largest copy in the run (2^20 double quaternions,
    # 32 MiB each way), which no cache holds; the float copy (16 MiB each way) may be
    # partly served from L3 and would overstate it. Best repetition of each (see above).
    copies = {(typ, int(size)): r for (op, typ, lib, size), r in first.items()
              if op == "copy" and size != "-" and r["bytes"]}
    largest = max((size for (_, size) in copies), default=None)
    bandwidth = None
    if largest is not None:
        r = copies.get(("double", largest)) or next(r for (t, s_), r in copies.items() if s_ == largest)
        bandwidth = r["bytes"]
        print(f"Copy bandwidth ({variants[0]}; std::copy of {largest} double quaternions, bytes read + written, "
              f"best of the repetitions): {bandwidth / 1e9:.1f} GB/s")
        print()
    columns = " | ".join(f"batch / Eigen loop, {v}" for v in variants)
    print(f"| batch operation | scalar | elements | {columns} | of copy bandwidth ({variants[0]}) |")
    print("|---|---|---|" + "---|" * len(variants) + "---|")
    batch_keys = sorted(k for k in first if k[0].startswith("batch_") or
                        (k[0] == "rotate_one_quaternion" and k[2] == "hamilton"))
    for key in batch_keys:
        op, typ, lib, size = key
        base = op[len("batch_"):] if op.startswith("batch_") else op
        cells = []
        for v in variants:
            r = measured[v].get(key)
            e = measured[v].get((base, typ, "Eigen", size))
            cells.append(f"{r['ns'] / e['ns']:.2f}" if (r and e) else "—")
        r0 = first[key]
        memory = size != "-" and int(size) >= 1 << 20
        frac = f"{r0['bytes'] / bandwidth:.0%}" if (memory and r0["bytes"] and bandwidth) else "—"
        print(f"| {op} | {typ} | {size} | " + " | ".join(cells) + f" | {frac} |")
    if csv_path:
        write_csv(csv_path, measured, variants)
    if "release" in measured and "native_fast" in measured:
        print()
        print("| dispatch: batch operation | scalar | elements | time at release / time at native_fast |")
        print("|---|---|---|---|")
        dispatch_keys = sorted(k for k in first if k[0].startswith("batch_") or
                               (k[0] == "trajectory_sample" and k[2] == "hamilton"))
        for key in dispatch_keys:
            op, typ, lib, size = key
            a, b = measured["release"].get(key), measured["native_fast"].get(key)
            if a and b:
                print(f"| {op} | {typ} | {size} | {a['ns'] / b['ns']:.2f} |")

if __name__ == "__main__":
    main()
