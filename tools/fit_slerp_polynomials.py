#!/usr/bin/env python3
"""Coefficients of the slerp kernels, fitted on exactly the ranges they evaluate and rounded to
the kernel's type: double in include/hamilton/kernels/slerp_sse2.hpp, float (the chord polynomial
of the SSE2 kernel and of batch::slerp's AVX-512 kernel) in include/hamilton/kernels/slerp_chord.hpp,
and the double polynomials of float's wide form in include/hamilton/kernels/slerp_wide.hpp.

Double: sin x / x = 1 + x² P(x²), a Chebyshev fit (mpmath's chebyfit, 40 digits).
Float: sin(wθ)/sin θ = w + w (1 − u) A H(A, u) with u = w², A = 4 sin²(θ/2), and
H = Σ_k A^k h_k(u), h_k of degrees 0, 1, 2, 2, 1: a least-squares fit (numpy) of the
coefficient's relative error on a 60 × 60 Chebyshev grid of [0, 2 − √2] × [0, 1], reweighted
(Lawson) towards the minimax fit, the function itself evaluated in mpmath.
Wide form: F(z) = atan(√z)/√z on z ∈ [0, 1] (degree 9, printed as its even and odd coefficients)
and S(x²) = sin x / x on x² ∈ [0, π²] (degree 6), Chebyshev fits (mpmath's chebyfit) in double.
Double far form (include/hamilton/kernels/slerp_far.hpp): F(y) = atan(√y)/√y on y ∈ [0, 1]
(degree 21, printed as its low and high halves: F = low(y) + y¹¹ high(y)), and the tails of cos x =
1 − x²/2 + x⁴ Q(x²) and sin x = x + x³ P(x²) on x² ∈ [0, (π/2)²] (degree 7), in double.

For each it prints the C++ literals and the largest relative error, in units of the type's
epsilon, that the rounded coefficients leave in the function they feed, evaluated exactly
(mpmath) on a grid (the kernels' own rounding comes on top).

    /usr/bin/python3 tools/fit_slerp_polynomials.py      (Debian's python3-mpmath, python3-numpy)
"""
import struct

import mpmath as mp
import numpy as np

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


def coefficient_tail(A, u):  # H(A, u) = (sin(wθ)/(w sin θ) − 1)/(A (1 − u)), w = √u; and sin(wθ)/(w sin θ)
    A, u = mp.mpf(A), mp.mpf(u)
    th = angle(A)
    F = th / mp.sin(th) if u == 0 else mp.sin(mp.sqrt(u) * th) / (mp.sqrt(u) * mp.sin(th))
    return (F - 1) / (A * (1 - u)), F


def worst_on_grid(coeffs, f, hi, error):
    """The largest error(x, p(x), f(x)) on 4001 points of [0, hi], p the rounded polynomial
    (coefficients highest degree first), evaluated exactly."""
    worst = mp.mpf(0)
    for i in range(4001):
        x = hi * i / 4000
        p = mp.mpf(0)
        for c in coeffs:
            p = p * x + mp.mpf(c)
        worst = max(worst, error(x, p, f(x)))
    return worst


def fit(name, f, hi, degree, rounding, eps, suffix):
    coeffs = [rounding(c) for c in mp.chebyfit(f, [0, hi], degree + 1)]  # highest degree first
    # Relative to the function the tail feeds, 1 + x·tail.
    worst = worst_on_grid(coeffs, f, hi, lambda x, p, fx: abs(x * (p - fx)) / (1 + x * fx))
    literals = ', '.join(repr(c) + suffix for c in reversed(coeffs))
    print(f'{name} (degree {degree} on [0, {mp.nstr(hi, 6)}]): {literals}')
    print(f'    relative error of 1 + x·P: {mp.nstr(worst / eps, 3)} eps')


def fit_coefficient(degrees, hi, n=60, iterations=30):
    terms = [(k, j) for k, d in enumerate(degrees) for j in range(d + 1)]  # A^k u^j
    node = [(1 - np.cos(np.pi * (i + 0.5) / n)) / 2 for i in range(n)]
    grid = [(float(hi) * a, u) for a in node for u in node]
    target, weight = [], []
    for A, u in grid:
        h, F = coefficient_tail(A, u)
        target.append(float(h))
        weight.append(float(A * (1 - u) / F))  # δH → relative error of the coefficient
    target, weight = np.array(target), np.array(weight)
    X = np.array([[A ** k * u ** j for (k, j) in terms] for A, u in grid])
    lawson = np.ones(len(grid))
    for _ in range(iterations):
        sw = weight * lawson
        c, *_ = np.linalg.lstsq(X * sw[:, None], target * sw, rcond=None)
        lawson = np.maximum(lawson * np.abs(X @ c - target) * weight, 1e-300)
        lawson /= lawson.sum()
    c = [f32(v) for v in c]
    worst = mp.mpf(0)
    for A in np.linspace(1e-6, float(hi), 41):
        for u in np.linspace(0, 1 - 1e-9, 41):
            h, F = coefficient_tail(A, u)
            p = sum(mp.mpf(cv) * mp.mpf(A) ** k * mp.mpf(u) ** j for cv, (k, j) in zip(c, terms))
            worst = max(worst, abs(mp.mpf(A) * (1 - mp.mpf(u)) * (p - h) / F))
    print(f'float sin(wθ)/sin θ, A ≤ {mp.nstr(hi, 6)}, h_k of degrees {degrees}:')
    for k in range(len(degrees)):
        print(f'    h_{k}: ' + ', '.join(repr(cv) + 'f' for cv, (kk, j) in zip(c, terms) if kk == k) + '  (u⁰ first)')
    print(f'    relative error of the coefficient: {mp.nstr(worst / mp.mpf(2) ** -23, 3)} eps')


quarter_turn2 = (mp.pi / 4) ** 2
max_chord2 = 2 - mp.sqrt(2)
fit('double sinc, x² ≤ (π/4)²', sinc_tail, quarter_turn2, 5, float, mp.mpf(2) ** -52, '')
fit_coefficient([0, 1, 2, 2, 1], max_chord2)


def atan_ratio(z):  # F(z) = atan(√z)/√z
    if z == 0:
        return mp.mpf(1)
    r = mp.sqrt(z)
    return mp.atan(r) / r


def sinc(x2):  # S(x²) = sin x / x
    if x2 == 0:
        return mp.mpf(1)
    x = mp.sqrt(x2)
    return mp.sin(x) / x


def fit_wide(name, f, hi, degree, absolute):
    coeffs = [float(c) for c in mp.chebyfit(f, [0, hi], degree + 1)]  # highest degree first
    # F: relative error; S: the error of sin x = x S(x²), absolute (the coefficient's scale).
    worst = worst_on_grid(coeffs, f, hi, lambda x, p, fx: abs(p - fx) * (mp.sqrt(x) if absolute else 1 / fx))
    low_first = list(reversed(coeffs))
    if name == 'F':
        print(f'wide form F (degree {degree} on [0, 1]): even {", ".join(repr(c) for c in low_first[0::2])}')
        print(f'    odd {", ".join(repr(c) for c in low_first[1::2])}')
    else:
        print(f'wide form S (degree {degree} on [0, π²]): {", ".join(repr(c) for c in low_first)}')
    print(f'    {"absolute" if absolute else "relative"} error: {mp.nstr(worst, 3)}')


fit_wide('F', atan_ratio, mp.mpf(1), 9, False)
fit_wide('S', sinc, mp.pi ** 2, 6, True)


def cos_tail(x2):  # Q(x²) = (cos x − 1 + x²/2)/x⁴
    if x2 == 0:
        return mp.mpf(1) / 24
    x = mp.sqrt(x2)
    return (mp.cos(x) - 1 + x2 / 2) / x2 ** 2


def sin_tail(x2):  # P(x²) = (sin x / x − 1)/x²
    if x2 == 0:
        return -mp.mpf(1) / 6
    x = mp.sqrt(x2)
    return (mp.sin(x) / x - 1) / x2


def fit_far():
    coeffs = [float(c) for c in mp.chebyfit(atan_ratio, [0, 1], 22)]  # highest degree first
    worst = worst_on_grid(coeffs, atan_ratio, mp.mpf(1), lambda x, p, fx: abs(p - fx) / fx)
    low_first = list(reversed(coeffs))
    print(f'far form F (degree 21 on [0, 1]): low {", ".join(repr(c) for c in low_first[:11])}')
    print(f'    high {", ".join(repr(c) for c in low_first[11:])}')
    print(f'    relative error: {mp.nstr(worst / mp.mpf(2) ** -52, 3)} eps')
    quarter = (mp.pi / 2) ** 2
    for name, f, scale in (('cos tail Q', cos_tail, lambda x: x ** 2), ('sin tail P', sin_tail, lambda x: x * mp.sqrt(x))):
        c = [float(v) for v in mp.chebyfit(f, [0, quarter], 8)]
        worst = worst_on_grid(c, f, quarter, lambda x, p, fx, scale=scale: abs(p - fx) * scale(x))
        print(f'far form {name} (degree 7 on [0, (π/2)²]): {", ".join(repr(v) for v in reversed(c))}')
        print(f'    absolute error of {name[:3]} x: {mp.nstr(worst / mp.mpf(2) ** -52, 3)} eps')


fit_far()
