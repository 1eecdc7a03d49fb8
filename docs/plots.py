#!/usr/bin/env python3
"""Draws the guides' figures (docs/img/*.png) from the examples' CSV output.

    python3 docs/plots.py [BUILD_DIR]      (default: build)

Runs build/examples/example_lidar_attitude, example_gimbal_lock, example_georeference and
example_uncertainty with
a temporary directory as their argument (each writes its CSV there: the columns are named in
each file's header line), then draws, with matplotlib (Debian's python3-matplotlib):

  interpolation_error.png  attitude error of SLERP, nlerp, angle lerp and the C² spline against
                           the true motion, for the handheld scanner tilted through pitch 90°
  rate_error.png           angular-rate error of SLERP (a staircase) and the spline, for the
                           spinning gimbal
  gimbal_lock.png          (ω, φ, κ) extracted along a steady turn that passes the lock
  georeference_error.png   ground error of each LiDAR return, spline + Hermite against SLERP +
                           linear position
  uncertainty_swath.png    THU95 and TVU95 from nadir to 60° off nadir and each input's share of
                           the variance (example_uncertainty)
  command_line_frames.png  a schematic of the body and sensor frames, the lever arm and the scan
                           (hamilton-georeference's calibration conventions; no data)
  speed_ratios.png         hamilton / Eigen time per flag set, from benchmarks/ratios.csv (written
                           by `python3 benchmarks/compare.py build --csv benchmarks/ratios.csv`),
                           if that file exists

Nothing here computes a result: every number drawn comes from the examples (or the benchmarks).
"""
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
IMG = os.path.join(HERE, "img")
WIDTH = 8.0  # inches at 100 dpi: 800 px, the width a README shows


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def save(fig, name, rect=(0, 0, 1, 1)):
    fig.tight_layout(rect=rect)
    path = os.path.join(IMG, name)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print("wrote", os.path.relpath(path, os.path.dirname(HERE)))


def binned_max(t, y, width):
    """The largest y in each bin of `width` seconds: the envelope of a fast oscillation."""
    out_t, out_y = [], []
    start, peak = None, 0.0
    for ti, yi in zip(t, y):
        b = int(ti / width)
        if start is None or b != start:
            if start is not None:
                out_t.append((start + 0.5) * width)
                out_y.append(peak)
            start, peak = b, yi
        else:
            peak = max(peak, yi)
    if start is not None:
        out_t.append((start + 0.5) * width)
        out_y.append(peak)
    return out_t, out_y


def interpolation_error(d):
    methods = [("angle_lerp_arcsec", "heading/pitch/roll lerp", "tab:red"),
               ("nlerp_arcsec", "nlerp (normalised lerp; under SLERP's line)", "tab:orange"),
               ("slerp_arcsec", "SLERP (AttitudeTrajectory)", "tab:blue"),
               ("spline_arcsec", "C² spline (AttitudeSpline)", "tab:green")]
    fig, (whole, zoom) = plt.subplots(1, 2, figsize=(WIDTH, 3.6), gridspec_kw={"width_ratios": [3, 2]})
    for key, label, color in methods:
        bt, by = binned_max(d["t"], d[key], 0.05)
        whole.semilogy(bt, by, color=color, label=label, lw=1.2)
    whole.set_xlabel("time (s)")
    whole.set_ylabel("largest error in each 50 ms (arcsec)")
    whole.set_title("Handheld scanner tilted through pitch 90°, 200 Hz INS", fontsize=10)
    whole.legend(fontsize=8, loc="lower right")
    whole.grid(True, which="major", alpha=0.3)
    # The 30 ms around angle lerp's worst error: the arches between 200 Hz keys.
    worst = max(range(len(d["t"])), key=lambda i: d["angle_lerp_arcsec"][i])
    t0 = d["t"][worst]
    idx = [i for i, t in enumerate(d["t"]) if abs(t - t0) <= 0.015]
    for key, label, color in methods:
        zoom.semilogy([(d["t"][i] - t0) * 1e3 for i in idx], [max(d[key][i], 1e-6) for i in idx], color=color,
                      lw=1.0, marker=".", ms=3)
    zoom.set_xlabel(f"time − {t0:.3f} s (ms); keys every 5 ms")
    zoom.set_ylabel("error (arcsec)")
    zoom.set_title("30 ms around the worst angle lerp", fontsize=10)
    zoom.grid(True, alpha=0.3)
    save(fig, "interpolation_error.png")


def rate_error(d):
    fig, ax = plt.subplots(figsize=(WIDTH, 3.2))
    t0 = 2.0
    idx = [i for i, t in enumerate(d["t"]) if t0 <= t <= t0 + 0.05]
    ts = [(d["t"][i] - t0) * 1e3 for i in idx]
    ax.semilogy(ts, [d["rate_slerp_deg_s"][i] for i in idx], color="tab:blue", lw=1.2,
                label="SLERP: constant per segment")
    ax.semilogy(ts, [d["rate_spline_deg_s"][i] for i in idx], color="tab:green", lw=1.2, label="C² spline")
    ax.set_xlabel(f"time − {t0:.1f} s (ms); keys every 5 ms")
    ax.set_ylabel("|ω − ω_true| (deg/s)")
    ax.set_title("Angular-rate error, spinning gimbal (yaw 180°/s, 3 Hz nod of ±0.5 rad)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save(fig, "rate_error.png")


def gimbal_lock(d):
    fig, ax = plt.subplots(figsize=(WIDTH, 3.6))
    x = d["turned_deg"]
    def unjoined(y):
        # No line across a wrap from +180° to −180° (the same angle).
        out = list(y)
        for i in range(1, len(out)):
            if abs(y[i] - y[i - 1]) > 180:
                out[i - 1] = float("nan")
        return out
    ax.plot(x, unjoined(d["omega_deg"]), color="tab:blue", lw=1.4, label="ω")
    ax.plot(x, unjoined(d["phi_deg"]), color="tab:green", lw=1.4, label="φ")
    ax.plot(x, unjoined(d["kappa_deg"]), color="tab:red", lw=1.4, label="κ")
    ax.axhline(90, color="gray", lw=0.8, ls="--")
    ax.text(x[0], 93, "φ = 90°: gimbal lock", fontsize=8, color="gray")
    ax.set_xlabel("rotation turned from the start (deg), at a steady rate")
    ax.set_ylabel("extracted angle (deg)")
    step = d["step_deg"][1:]
    closest = 90 - max(abs(p) for p in d["phi_deg"])
    ax.set_title(f"(ω, φ, κ) along a 40° turn passing {closest:.2f}° from the lock; the attitude moves "
                 f"{min(step):.3f}–{max(step):.3f}° per step", fontsize=9)
    ax.set_yticks(range(-180, 181, 45))
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, alpha=0.3)
    save(fig, "gimbal_lock.png")


def georeference_error(d):
    fig, ax = plt.subplots(figsize=(WIDTH, 3.4))
    spline = [1e3 * (a * a + b * b + c * c) ** 0.5 for a, b, c in zip(d["dE_spline"], d["dN_spline"], d["dU_spline"])]
    slerp = [1e3 * (a * a + b * b + c * c) ** 0.5 for a, b, c in zip(d["dE_slerp"], d["dN_slerp"], d["dU_slerp"])]
    floor = 1e-9
    ax.semilogy(d["t"], [max(v, floor) for v in slerp], ".", ms=1.5, color="tab:blue",
                label="SLERP attitude + linear position")
    ax.semilogy(d["t"], [max(v, floor) for v in spline], ".", ms=1.5, color="tab:green",
                label="spline attitude + Hermite position")
    ax.set_xlabel("time (s); an S-turn to a flight line 150 m east, centred at 10 s")
    ax.set_ylabel("ground error (mm)")
    ax.set_title("Airborne LiDAR at 300 m from a 200 Hz SBET file, into ECEF: every 997th return against the truth",
                 fontsize=10)
    ax.legend(fontsize=8, markerscale=6, loc="lower right")
    ax.grid(True, alpha=0.3)
    save(fig, "georeference_error.png")


SPEED_ROWS = ["product", "rotate", "to_matrix", "from_matrix", "to_euler", "slerp", "batch::product",
              "batch::rotate", "batch::slerp", "trajectory_sample"]


def speed_ratios(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    order = ["-O3", "-O2", "-O3 -march=native", "native + math flags"]
    flag_sets = [k for k in order if k in rows[0]] + [k for k in rows[0] if k not in order + ["row", "type"]]
    labels = [r for r in SPEED_ROWS if any(x["row"] == r for x in rows)]
    fig, axes = plt.subplots(1, 2, figsize=(WIDTH, 4.8), sharey=True)
    for ax, scalar in zip(axes, ("double", "float")):
        sub = {r["row"]: r for r in rows if r["type"] == scalar}
        width = 0.8 / len(flag_sets)
        for j, fs in enumerate(flag_sets):
            ys = [i + (j - (len(flag_sets) - 1) / 2) * width for i in range(len(labels))]
            xs = [float(sub[lab][fs]) if lab in sub and sub[lab][fs] else 0 for lab in labels]
            ax.barh(ys, xs, height=width, label=fs)
        ax.axvline(1.0, color="black", lw=0.8)
        ax.set_xlabel("time, hamilton / Eigen (below 1: faster)", fontsize=9)
        ax.set_title(scalar, fontsize=10)
        ax.grid(True, axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(labels)))
    axes[0].set_yticklabels(labels, fontsize=8)
    axes[0].invert_yaxis()  # (the axis is shared: once)
    handles, names = axes[0].get_legend_handles_labels()
    fig.suptitle("Time, hamilton / Eigen, GCC 12: 1024 elements in L1 (trajectory_sample: 10⁶ times;\n"
                 "batch:: rows against Eigen's per-element loop)", fontsize=9)
    fig.legend(handles, names, loc="lower center", ncol=len(names), fontsize=8)
    save(fig, "speed_ratios.png", rect=(0, 0.06, 1, 0.95))


def uncertainty_swath(d):
    groups = ["position", "attitude", "boresight", "lever_arm", "time_offset", "range", "scan_angle"]
    fig, (top, left, right) = plt.subplots(1, 3, figsize=(WIDTH, 3.2))
    top.plot(d["angle"], d["thu95"], label="THU95")
    top.plot(d["angle"], d["tvu95"], label="TVU95")
    top.set_xlabel("angle off nadir (°)")
    top.set_ylabel("m")
    top.set_title("95 % uncertainty, 1000 m above ground", fontsize=9)
    top.legend(fontsize=8)
    for ax, prefix, title in ((left, "h_", "share of the horizontal variance"), (right, "v_", "share of the vertical variance")):
        shares = [[100 * x for x in d[prefix + g]] for g in groups]
        ax.stackplot(d["angle"], *shares, labels=[g.replace("_", " ") for g in groups])
        ax.set_xlabel("angle off nadir (°)")
        ax.set_ylabel("%")
        ax.set_ylim(0, 100)
        ax.set_title(title, fontsize=9)
    right.legend(fontsize=7, loc="lower left")
    save(fig, "uncertainty_swath.png")


def frames():
    """The body frame (x forward, y right, z down) at the INS, the sensor frame at the end of the
    lever arm, turned by the boresight (exaggerated), and the scan across track: a side view and a
    view from behind."""
    import math
    fig, (side, back) = plt.subplots(1, 2, figsize=(WIDTH, 3.6))
    arrow = dict(arrowstyle="-|>", lw=1.6)
    for ax, title in ((side, "side view (looking from the right wing)"), (back, "from behind (looking forward)")):
        ax.set_title(title, fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlim(-2.2, 2.6)
        ax.set_ylim(-3.1, 1.3)
        ax.axis("off")
    # Side view: x to the right of the page (forward), z down the page.
    side.add_patch(plt.Polygon([(-2, 0.25), (1.6, 0.25), (2.2, 0), (1.6, -0.25), (-2, -0.25)], closed=True,
                               fc="0.92", ec="0.5"))
    side.plot([0], [0], "ko")
    side.annotate("", xy=(1.2, 0), xytext=(0, 0), arrowprops=dict(arrow, color="C0"))
    side.annotate("", xy=(0, -1.2), xytext=(0, 0), arrowprops=dict(arrow, color="C0"))
    side.text(1.25, 0.08, "$x_b$ forward", color="C0")
    side.text(0.07, -1.25, "$z_b$ down", color="C0")
    side.text(-0.9, 0.45, "INS reference point", fontsize=8)
    lever = (0.9, -0.6)  # forward and down
    side.annotate("", xy=lever, xytext=(0, 0), arrowprops=dict(arrow, color="C3", ls="--"))
    side.text(-0.95, -0.55, "lever arm $a_b$", color="C3", fontsize=8)
    t = math.radians(8)  # the boresight pitch, exaggerated
    side.annotate("", xy=(lever[0] + 0.9 * math.cos(t), lever[1] + 0.9 * math.sin(t)), xytext=lever,
                  arrowprops=dict(arrow, color="C2"))
    side.annotate("", xy=(lever[0] - 0.9 * math.sin(t), lever[1] - 0.9 * math.cos(t)), xytext=lever,
                  arrowprops=dict(arrow, color="C2"))
    side.text(lever[0] + 0.95, lever[1] + 0.15, "$x_s$", color="C2")
    side.text(lever[0] - 0.45, lever[1] - 1.0, "$z_s$", color="C2")
    side.text(-2.1, -2.3, "boresight $R_s^b = R_z(yaw)\\,R_y(pitch)\\,R_x(roll)$\n(sensor axes in body axes)",
              fontsize=8, color="C2")
    # From behind: y to the right of the page (right wing), z down; the scan fan in the y-z plane.
    back.add_patch(plt.Polygon([(-2, 0.1), (2, 0.1), (2, -0.1), (-2, -0.1)], closed=True, fc="0.92", ec="0.5"))
    back.add_patch(plt.Circle((0, 0), 0.3, fc="0.92", ec="0.5"))
    back.plot([0], [0], "ko")
    back.annotate("", xy=(1.2, 0), xytext=(0, 0), arrowprops=dict(arrow, color="C0"))
    back.annotate("", xy=(0, -1.2), xytext=(0, 0), arrowprops=dict(arrow, color="C0"))
    back.text(1.25, 0.1, "$y_b$ right", color="C0")
    back.text(0.07, -1.25, "$z_b$ down", color="C0")
    for a in (-30, -15, 0, 15, 30):
        r = math.radians(a)
        back.plot([0, 2.6 * math.sin(r)], [-0.3, -0.3 - 2.6 * math.cos(r)], color="C1", lw=0.8, alpha=0.7)
    back.text(-2.1, -2.95, "returns: $p_s = (0,\\ r \\sin\\theta,\\ r \\cos\\theta)$ for a line scanner",
              fontsize=8, color="C1")
    back.text(0.9, -2.2, "scan angle $\\theta$", color="C1", fontsize=8)
    fig.suptitle("x = r_ins(t + dt) + R_b^e(t + dt) (R_s^b p_s + a_b)", fontsize=10, family="monospace")
    save(fig, "command_line_frames.png", rect=(0, 0, 1, 0.93))


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    os.makedirs(IMG, exist_ok=True)
    frames()
    with tempfile.TemporaryDirectory() as tmp:
        for example in ("lidar_attitude", "gimbal_lock", "georeference", "uncertainty"):
            subprocess.run([os.path.join(build, "examples", "example_" + example), tmp], check=True,
                           stdout=subprocess.DEVNULL)
        interpolation_error(read(os.path.join(tmp, "lidar_attitude_scanner.csv")))
        rate_error(read(os.path.join(tmp, "lidar_attitude_gimbal.csv")))
        gimbal_lock(read(os.path.join(tmp, "gimbal_lock_angles.csv")))
        georeference_error(read(os.path.join(tmp, "georeference_points.csv")))
        uncertainty_swath(read(os.path.join(tmp, "uncertainty_swath.csv")))
    ratios = os.path.join(os.path.dirname(HERE), "benchmarks", "ratios.csv")
    if os.path.exists(ratios):
        speed_ratios(ratios)
    else:
        print("no benchmarks/ratios.csv: speed_ratios.png not redrawn")


if __name__ == "__main__":
    main()
