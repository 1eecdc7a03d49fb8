#!/usr/bin/env python3
"""Writes the seed corpus of hamilton's fuzz harnesses: tests/fuzz/corpus/<harness>/.

Each seed is the byte encoding (see fuzz_support.hpp's Input) of an input that once found
a defect, or of an edge the harness must keep exploring: the reproducers of issue 15 and
ties, half turns, zero, NaN, ±inf, denormal and huge values. Run it after adding a
reproducer; the files are committed, and ctest replays every one of them.

Encoding: the first byte picks the scalar (even: double, odd: float); Input::value reads a
mode byte (15: the value follows raw, 8 bytes for double; 14: zero; 13: ±1 by the next
32-bit word; otherwise a 32-bit fraction scaled), Input::index reads a little-endian uint16.
"""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DBL_MAX = 1.7976931348623157e308
DENORM_MIN = 5e-324
NAN = float("nan")
INF = float("inf")


def raw(x):
    """Input::value<double> taking x exactly (mode 15, then 8 raw bytes)."""
    return bytes([15]) + struct.pack("<d", x)


def rawf(x):
    """Input::value<float> taking x exactly (mode 15, then 4 raw bytes)."""
    return bytes([15]) + struct.pack("<f", x)


def any_double(x):
    return struct.pack("<d", x)


def index(i):
    return struct.pack("<H", i)


def quat(w, x, y, z, f=raw):
    return f(w) + f(x) + f(y) + f(z)


def vec(x, y, z):
    return raw(x) + raw(y) + raw(z)


DOUBLE, FLOAT = b"\x00", b"\x01"
S = math.sqrt(0.5)


def quaternion_seeds():
    yield "zero", DOUBLE + quat(0, 0, 0, 0)
    yield "nan", DOUBLE + quat(NAN, 0, 0, 0)
    yield "inf", DOUBLE + quat(1, INF, 0, 0)
    # issue 15.8: checked_inverse at |q| = 2.2e-162 (q q^-1 was 0.9796) and 1.3e154 (rejected).
    yield "inverse_tiny", DOUBLE + quat(2.2e-162, 1e-162, 0, -1e-162)
    yield "inverse_huge", DOUBLE + quat(1.3e154, 0, 1.3e154, 0)
    yield "inverse_denormal", DOUBLE + quat(DENORM_MIN, 0, 0, 0)
    # issue 15.11: angular_distance(2q, 1) (the unit inputs come from normalising).
    yield "two_and_one", DOUBLE + quat(2, 0, 0, 0) + quat(2, 0, 0, 0) + quat(1, 0, 0, 0) + vec(1, 2, 3)
    yield "half_turns", DOUBLE + quat(0, 1, 0, 0) + quat(0, 1, 0, 0) + quat(0, S, -S, 0) + vec(0, 0, 1)
    yield "float_tiny", FLOAT + quat(1e-30, 1e-30, 0, 0, rawf) + quat(0, 1e-38, 0, 0, rawf)


def rotation_matrix_seeds():
    # kind 0: nine raw entries
    def matrix(*m):
        return DOUBLE + index(0) + b"".join(raw(v) for v in m)

    # (column-major order: Input fills m.data())
    yield "permutation", matrix(0, 1, 0, 0, 0, 1, 1, 0, 0)
    yield "half_turn_x", matrix(1, 0, 0, 0, -1, 0, 0, 0, -1)
    yield "half_turn_xy", matrix(0, 1, 0, 1, 0, 0, 0, 0, -1)
    yield "half_turn_x_minus_y", matrix(0, -1, 0, -1, 0, 0, 0, 0, -1)
    yield "reflection", matrix(1, 0, 0, 0, 1, 0, 0, 0, -1)
    yield "zero", matrix(0, 0, 0, 0, 0, 0, 0, 0, 0)
    yield "nan_entry", matrix(1, 0, 0, 0, NAN, 0, 0, 0, 1)
    # issue 15.4: nearest_rotation of huge and tiny matrices (was 1 rad off).
    yield "huge", matrix(*(v * 6.7e153 for v in (0.9, 0.1, 0, -0.1, 0.9, 0, 0, 0, 1)))
    yield "tiny", matrix(*(v * 1.1e-162 for v in (0.9, 0.1, 0, -0.1, 0.9, 0, 0, 0, 1)))
    # kind 1: the matrix of a unit quaternion, then the batch size and offset.
    for name, q in (("quat_half_turn", (0, S, -S, 0)), ("quat_120", (0.5, 0.5, 0.5, 0.5)),
                    ("quat_identity", (1, 0, 0, 0)), ("quat_tie", (0.5, -0.5, 0.5, 0.5))):
        yield name, DOUBLE + index(1) + quat(*q) + index(39) + index(5)
        yield name + "_float", FLOAT + index(1) + quat(*q, f=rawf) + index(17) + index(3)
    # kind 2: perturbed near the default tolerance (issue 15.3).
    yield "perturbed", DOUBLE + index(2) + quat(0.3, -0.5, 0.7, 0.1) + raw(1.4e-8) + b"".join(raw(1) for _ in range(9))


def euler_seeds():
    d = math.radians
    # issue 15.1: XYZ (-180, 90, -90) missed the lock; ZYX (45, 90, 35) (scipy's case).
    yield "xyz_lock", DOUBLE + index(0) + index(0) + raw(d(-180)) + raw(d(90)) + raw(d(-90))
    yield "zyx_lock", DOUBLE + index(5) + index(0) + raw(d(45)) + raw(d(90)) + raw(d(35))
    yield "zxz_lock_pi", DOUBLE + index(10) + index(1) + raw(d(30)) + raw(d(180)) + raw(d(-60))
    yield "xyz_lock_float", FLOAT + index(0) + index(1) + rawf(math.radians(-180)) + rawf(math.radians(90)) + rawf(0.5)
    # issue 15.9: far from unit (the scale index: 2^(i - 200)).
    for seq in (0, 6):
        yield f"scale_huge_{seq}", DOUBLE + index(seq) + index(0) + raw(0.1) * 3 + quat(0.5, 0.5, 0.5, 0.5) + index(399)
        yield f"scale_tiny_{seq}", DOUBLE + index(seq) + index(0) + raw(0.1) * 3 + quat(0.5, 0.5, 0.5, 0.5) + index(0)
    yield "quaternion_2e155", DOUBLE + index(3) + index(0) + raw(0) * 3 + quat(2e155, 1e155, 0, 3e155) + index(200)


def slerp_seeds():
    a = quat(0.9, 0.1, -0.3, 0.2)
    b = quat(0.8, 0.3, -0.2, 0.4)
    # issue 15.5: equal ends, t = 65 (float drifted 42 eps off unit).
    yield "equal_t65_float", FLOAT + quat(0.3, -0.5, 0.7, 0.1, rawf) + quat(0, 0, 0, 0, rawf) + index(0) + index(0) + index(1) + rawf(65)
    yield "equal_t65", DOUBLE + a + quat(0, 0, 0, 0) + index(0) + index(0) + index(1) + raw(65)
    yield "next_after", DOUBLE + a + quat(0, 0, 0, 0) + index(2) + index(2) + index(1) + raw(-65) + index(1) + raw(1e6) + index(1) + raw(0.5)
    # issue 15.6: t = 1e18 (|q| was 1.7e12), t·θ ≈ 2.5e14, NaN t.
    yield "t_1e18", DOUBLE + a + b + index(4) + index(2) + index(0) + any_double(1e18) + index(0) + any_double(2.5e15) + index(0) + any_double(NAN)
    yield "t_max", DOUBLE + a + b + index(4) + index(1) + index(0) + any_double(DBL_MAX)
    yield "antipodal", DOUBLE + a + b + index(1) + index(2) + index(1) + raw(0.5) + index(1) + raw(1)
    # Fuzzing found: antipodal float ends (b = -a) at t = 1.29e13 left the unit sphere (7 %),
    # projecting with 1 instead of 1/|a|^2 kept the rounding residue along a.
    yield "finding_antipodal_float_t1e13", FLOAT + quat(1.47731355e-14, 0.295600682, 0.167689219, -0.940478861, rawf) + quat(0, 0, 0, 0, rawf) + index(1) + index(0) + index(1) + rawf(1.28811333e13)
    # Fuzzing found: t = DBL_MAX made t*theta overflow to inf, and slerp returned NaN.
    yield "finding_t_dbl_max", DOUBLE + quat(0.2, 0.1, -0.95, 0.2) + quat(0.9, 0.1, -0.3, 0.2) + index(4) + index(0) + index(0) + any_double(DBL_MAX)
    yield "nearly_antipodal", DOUBLE + a + b + index(3) + index(2) + index(1) + raw(0.5) + index(1) + raw(0)


def trajectory(times, attitudes, extrapolation, queries, scalar=DOUBLE, f=raw, anyf=any_double):
    """The harness's layout: n, t0, then per sample (step kind, step, attitude kind, attitude),
    the options, then per query (kind, value); every time given exactly."""
    out = scalar + index(len(times)) + f(times[0] if times else 0)
    for i, q in enumerate(attitudes):
        nxt = times[i + 1] if i + 1 < len(times) else times[i] + 1
        out += index(0) + anyf(nxt) + index(1) + quat(*q, f=f)
    out += index(extrapolation) + index(1) + index(len(queries))
    for t in queries:
        out += index(0) + anyf(t)
    return out + index(1)


def trajectory_seeds():
    ident = (1, 0, 0, 0)
    turn = (0.99, 0.1, 0, 0)
    # issue 15.7: times closer than 1/DBL_MAX, a span over DBL_MAX, constant velocity at ±inf.
    yield "denormal_step", trajectory([0, DENORM_MIN], [ident, turn], 0, [0, DENORM_MIN])
    yield "span_over_max", trajectory([-DBL_MAX, DBL_MAX], [ident, turn], 1, [0])
    yield "cv_infinity", trajectory([0, 0.005], [ident, turn], 2, [INF, -INF, NAN, 1e300, 0.0025])
    yield "clamp_infinity", trajectory([0, 0.005], [ident, turn], 1, [INF, -INF, 0.005])
    # Fuzzing found: attitudes 1e-158 rad apart: |p|^2 underflowed, p/|p| was not unit and
    # constant-velocity extrapolation far out left the unit sphere.
    yield "finding_tiny_angle_far_out", trajectory([1e6, 1e6 + 1e-6], [ident, (1, -1.19e-158, -1.26e-161, -1.13e-158)],
                                                   2, [9.7e292, 1e6 + 5e-7, 3.49e62])
    # Fuzzing found: float constant velocity at t = -1.7e38: tau*theta overflowed to -inf (NaN).
    yield "finding_float_angle_overflow", trajectory([411795.344, 411795.875], [(-0.81, 0.336, 0.34, 0.34), (0.5, 0.5, 0.5, 0.5)],
                                                     2, [-1.7e38, 411795.5], scalar=FLOAT, f=rawf,
                                                     anyf=lambda x: struct.pack("<f", x))
    # issue 15.5: a stationary float segment extrapolated 100 s at constant velocity.
    yield "stationary_float", trajectory([0, 0.005], [(0.3, -0.5, 0.7, 0.1)] * 2, 2, [100, -100, 1],
                                         scalar=FLOAT, f=rawf, anyf=lambda x: struct.pack("<f", x))
    # issue 10's case: GPS seconds of week at 200 Hz.
    yield "gps_week_seconds", trajectory([345600 + 0.005 * i for i in range(6)],
                                         [(0.9, 0.1 * i, 0, 0) for i in range(6)], 0,
                                         [345600.0125, 345600.001, 345599, 345600.025])


def batch_seeds():
    for n, before, shift in ((0, 0, 0), (1, 1, 3), (17, 0, 5), (129, 1, 7), (255, 0, 1)):
        yield f"n{n}_b{before}_s{shift}", DOUBLE + index(n) + index(before) + index(shift)
        yield f"n{n}_b{before}_s{shift}_float", FLOAT + index(n) + index(before) + index(shift)


def georeference_seeds():
    # The first index picks double (0), float (1) or the frames' round trips (2); what
    # follows is read as the trajectory, the parameters and the points: varied lengths of
    # random bytes, so that trajectories of 2 to 9 keys and batches up to 39 points occur.
    rng = random.Random(11)
    for kind, label in ((0, "double"), (1, "float"), (2, "frames")):
        for size in (64, 400, 1500):
            yield f"{label}_{size}", index(kind) + bytes(rng.randrange(256) for _ in range(size))


def estimation_seeds():
    # n = 3 pairs: quaternions, vectors, weights; then two vectors for from_two_vectors.
    pair = index(1) + quat(0.9, 0.1, -0.3, 0.2) + vec(1, 0, 0) + vec(0, 1, 0) + index(1) + raw(1.0)
    yield "three_pairs", DOUBLE + index(3) + pair * 3 + index(1) + vec(1, 2, 3) + vec(-1, -2, -3)
    yield "antipodal_float", FLOAT + index(1) + index(1) + quat(1, 0, 0, 0, rawf) + vec(1, 0, 0) + vec(1, 0, 0) + index(1) + rawf(1) + index(0) + rawf(0) * 3 + rawf(1) * 3
    # a zero weight, an infinite weight, a NaN
    yield "infinite_weight", DOUBLE + index(2) + pair + index(1) + quat(0.5, 0.5, 0.5, 0.5) + vec(0, 0, 1) + vec(1, 0, 0) + index(0) + any_double(INF) + index(1)
    yield "nan_weight", DOUBLE + index(2) + pair + index(1) + quat(0.5, 0.5, 0.5, 0.5) + vec(0, 0, 1) + vec(1, 0, 0) + index(0) + any_double(NAN) + index(1)
    yield "huge", DOUBLE + index(2) + (index(0) + quat(1e300, 1e300, 0, 0) + vec(1e300, 0, 0) + vec(0, 1e300, 0) + index(1) + raw(1.0)) * 2 + index(1)
    rng = random.Random(13)
    for size in (64, 400, 1500):
        yield f"random_{size}", bytes(rng.randrange(256) for _ in range(size))


def geodesy_seeds():
    # The first index picks the projections (0), ECEF (1) or the kernels (2).
    yield "poles", index(0) + index(3) + index(31) + index(0) + (raw(math.pi / 2) + raw(0.0) + raw(0.0)) + (
        raw(-math.pi / 2) + raw(0.1) + raw(0.0)) + raw(0.0) + raw(0.0) * 5
    yield "bad_latitude", index(0) + index(2) + index(31) + index(1) + raw(1.6) + raw(0.0) + raw(0.0) + raw(NAN)
    yield "equator_quarter_turn", index(0) + index(1) + index(0) + index(0) + raw(0.0) + raw(math.pi / 2) + raw(0.0)
    yield "centre", index(1) + raw(1.0) + raw(-2.0) + raw(3.0)
    yield "huge", index(1) + raw(DBL_MAX) + raw(-DBL_MAX) + raw(DENORM_MIN)
    yield "kernels_special", index(2) + any_double(-0.99) + any_double(-0.0)
    yield "kernels_huge", index(2) + any_double(1e300) + any_double(DBL_MAX)
    rng = random.Random(17)
    for kind in (0, 1, 2):
        for size in (64, 400, 1500):
            yield f"kind{kind}_{size}", index(kind) + bytes(rng.randrange(256) for _ in range(size))


def las_seeds():
    # Whole files (their first byte, 'L', is even: the harness takes them as they are), from
    # PDAL's test data in tests/data/pdal/las; and header fields over the harness's valid header
    # (an odd first byte).
    las = os.path.join(HERE, "..", "data", "pdal", "las")
    for name in ("1.2_0.las", "1.2_1.las", "1.2_2.las", "1.2_3.las", "autzen.las"):
        with open(os.path.join(las, name), "rb") as f:
            yield name.replace(".las", ""), f.read()
    yield "header_evlr", b"\x01" + b"LASF" + bytes(231) + struct.pack("<QI", 405, 2)
    yield "header_huge_count", b"\x01" + b"LASF" + bytes(243) + struct.pack("<Q", 2**63)


def sbet_seeds():
    # Two option indices, then records of 17 values read by Input::value: a level flight at
    # 47° N (every value raw), a pole, and random bytes of several lengths.
    def record(t, lat, lon, h, heading=0.3, wander=0.1):
        return b"".join(raw(x) for x in (0, lat, lon, h, 60, 0, 0, 0.01, 0.02, heading, wander, 0, 0, 0, 0, 0, 0)) + raw(t)
    # (Input reads the 17 values, then the time offset: the record's field 0 is replaced.)
    yield "level", index(0) + index(1) + b"".join(record(0.0, 0.82, 0.19, 1500) for _ in range(4))
    yield "pole", index(0) + index(1) + record(0.0, math.pi / 2, 0.0, 100) + record(0.0, math.pi / 2, 3.0, 100)
    yield "bad_latitude", index(1) + index(1) + record(0.0, 1.6, 0.0, 100)
    rng = random.Random(19)
    for size in (64, 400, 1500):
        yield f"random_{size}", bytes(rng.randrange(256) for _ in range(size))


def csv_seeds():
    # Whole files (an even first byte: 't' is 116) and rows after the harness's header (odd).
    yield "valid", b"time,x,y,z\n345600.5,1.5,-2,3e2\n345600.6,+1,2,3\r\n"
    yield "columns_any_order", b"z, X ,note,TIME,y\n1,2,a,3,4\n\n5,6,b,7,8"
    yield "no_time", b"x,y,z\n1,2,3\n"
    yield "twice", b"time,x,y,z,x\n1,2,3,4,5\n"
    yield "fields", b"\x01" + b"1,2,3,4,5\n1,2,3\n"
    yield "not_numbers", b"\x01" + b"1,2,3,4,5,a\nnan,inf,1e400,-0x1p3,5,b\n"
    yield "empty", b""
    yield "quoted", b'"time","x","y","z","note"\r\n1,2,3,4,"a, ""b"""\n"5", 6 ,7,8, "c" \n'
    yield "quoted_bad", b"\x01" + b'1,2,3,4,5,"open\n1,2,3,4,"a"b,c\n'


def csd_seeds():
    # PDAL's sample: its header and first five pulses (the count set to five) as a whole file (a
    # first byte of 0), truncated, and fields over the harness's valid header (a first byte of 1).
    with open(os.path.join(HERE, "..", "data", "pdal", "optech", "sample.csd"), "rb") as f:
        sample = bytearray(f.read()[: 2048 + 5 * 69])
    sample[124:128] = struct.pack("<I", 5)
    yield "sample_5", b"\x00" + bytes(sample)
    yield "truncated", b"\x00" + bytes(sample[:2048 + 3 * 69])
    yield "header_size_small", b"\x01" + b"CSD\x00" + bytes(100) + struct.pack("<H", 12)
    yield "huge_count", b"\x01" + b"CSD\x00" + bytes(120) + struct.pack("<I", 2**32 - 1)


def main():
    rng = random.Random(15)
    harnesses = {
        "quaternion": quaternion_seeds,
        "rotation_matrix": rotation_matrix_seeds,
        "euler": euler_seeds,
        "slerp": slerp_seeds,
        "trajectory": trajectory_seeds,
        "batch": batch_seeds,
        "georeference": georeference_seeds,
        "estimation": estimation_seeds,
        "geodesy": geodesy_seeds,
        "las": las_seeds,
        "sbet": sbet_seeds,
        "csv": csv_seeds,
        "csd": csd_seeds,
    }
    for name, seeds in harnesses.items():
        folder = os.path.join(HERE, "corpus", name)
        os.makedirs(folder, exist_ok=True)
        for old in os.listdir(folder):
            if old.startswith("seed_"):
                os.remove(os.path.join(folder, old))
        for seed_name, data in seeds():
            with open(os.path.join(folder, "seed_" + seed_name), "wb") as f:
                f.write(data)
        for i in range(4):  # a few random inputs as well
            with open(os.path.join(folder, f"seed_random_{i}"), "wb") as f:
                f.write(bytes(rng.randrange(256) for _ in range(rng.randrange(16, 400))))


if __name__ == "__main__":
    main()
