#!/usr/bin/env python3
"""Coefficients of include/hamilton/detail/slerp_sse2.hpp: Chebyshev fits (mpmath's chebyfit,
40 digits) on exactly the ranges the SSE2 slerp kernels evaluate, rounded to the kernel's type.

For each polynomial it prints the C++ literals (lowest degree first) and the largest relative
error, in units of the type's epsilon, that the rounded coefficients leave in the function
they feed, evaluated exactly on 4001 points (the kernels' own rounding comes on top).

    /usr/bin/python3 tools/fit_slerp_polynomials.py      (Debian's python3-mpmath)
"""
import struct

import mpmath as mp

mp.mp.dps = 40


def f32(x):
    return struct.unpack('f', struct.pack('f', float(x)))[0]


def sinc_tail(x2):  # (sin x / x − 1) / x²
    if x2 == 0:
        return mp.mpf(-1) / 6
    x = mp.sqrt(x2)
    return (mp.sin(x) / x - 1) / x2


def angle(A):  # θ for A = |q1 − q2|² = 4 sin²(θ/2)
    return 2 * mp.asin(mp.sqrt(A) / 2)


def theta2_tail(A):  # (θ²/A − 1)/A
    if A == 0:
        return mp.mpf(1) / 12
    return (angle(A) ** 2 / A - 1) / A


def theta_over_sin_tail(A):  # (θ/sin θ − 1)/A
    if A == 0:
        return mp.mpf(1) / 6
    th = angle(A)
    return (th / mp.sin(th) - 1) / A


def fit(name, f, hi, degree, rounding, eps, suffix):
    coeffs = [rounding(c) for c in mp.chebyfit(f, [0, hi], degree + 1)]  # highest degree first
    worst = mp.mpf(0)
    for i in range(4001):
        x = hi * i / 4000
        p = mp.mpf(0)
        for c in coeffs:
            p = p * x + mp.mpf(c)
        full = 1 + x * f(x)  # the function the tail feeds: 1 + x·tail
        worst = max(worst, abs(x * (p - f(x))) / full)
    literals = ', '.join(repr(c) + suffix for c in reversed(coeffs))
    print(f'{name} (degree {degree} on [0, {mp.nstr(hi, 6)}]): {literals}')
    print(f'    relative error of 1 + x·P: {mp.nstr(worst / eps, 3)} eps')


quarter_turn2 = (mp.pi / 4) ** 2
max_chord2 = 2 - mp.sqrt(2)
fit('double sinc, x² ≤ (π/4)²', sinc_tail, quarter_turn2, 5, float, mp.mpf(2) ** -52, '')
fit('float sinc, x² ≤ (π/4)²', sinc_tail, quarter_turn2, 3, f32, mp.mpf(2) ** -23, 'f')
fit('float θ²/A, A ≤ 2 − √2', theta2_tail, max_chord2, 4, f32, mp.mpf(2) ** -23, 'f')
fit('float θ/sin θ, A ≤ 2 − √2', theta_over_sin_tail, max_chord2, 4, f32, mp.mpf(2) ** -23, 'f')
