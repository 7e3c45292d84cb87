"""The Hertz contact ellipse of wheel and rail head (used by the adhesion model, thesis Eq. 5.21).

The wheel (rolling radius R_w, straight profile across) touches a rail head of transverse radius R_r (straight
along): relative curvatures A = 1/(2 R_w) in the rolling direction and B = 1/(2 R_r) across. Hertz theory
(Johnson, *Contact Mechanics*, 1985, section 4.2) gives an ellipse whose semi-axis a lies along the smaller
curvature: with e^2 = 1 - (b/a)^2 and K, E the complete elliptic integrals of modulus e,

    B/A = ((a/b)^2 E(e) - K(e)) / (K(e) - E(e)),      a^3 = 3 P (K(e) - E(e)) / (2 pi E* A e^2),

E* = E / (2 (1 - nu^2)) for two bodies of the same steel. The shape (e) does not depend on the load P; the
size grows as P^(1/3), so a b = (a b)_1N P^(2/3).
"""

from __future__ import annotations

import math

__all__ = ["contact_ellipse", "elliptic_ke"]


def elliptic_ke(m: float) -> tuple[float, float]:
    """Complete elliptic integrals K(m), E(m) of parameter m = e^2 in [0, 1), by the arithmetic-geometric mean
    (Abramowitz & Stegun 17.6): K = pi / (2 AGM(1, sqrt(1 - m))), E = K (1 - sum 2^(n-1) c_n^2), c_0^2 = m.
    Converges quadratically: five to seven iterations reach double precision. (Kept here so that a run does
    not import scipy, whose import costs a third of a second.)"""
    if not 0.0 <= m < 1.0:
        raise ValueError(f"elliptic parameter m must be in [0, 1), got {m}")
    a, b = 1.0, math.sqrt(1.0 - m)
    total = 0.5 * m  # n = 0 term: 2^-1 c_0^2
    weight = 0.5
    for _ in range(40):
        c = 0.5 * (a - b)
        a, b = 0.5 * (a + b), math.sqrt(a * b)
        weight *= 2.0
        total += weight * c * c
        if abs(c) <= 1e-17 * a:
            break
    k = math.pi / (2.0 * a)
    return k, k * (1.0 - total)


def _bisect(f, lo: float, hi: float, tol: float) -> float:
    """A root of f in [lo, hi], f(lo) < 0 < f(hi), by bisection to the absolute tolerance ``tol``."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= tol:
            break
    return 0.5 * (lo + hi)


def contact_ellipse(P: float, R_w: float, R_r: float, E: float, nu: float) -> tuple[float, float]:
    """Semi-axes (a along the rolling direction, b across) [m] of the contact under the normal load P [N]."""
    A, B = 1.0 / (2.0 * R_w), 1.0 / (2.0 * R_r)
    Es = E / (2.0 * (1.0 - nu * nu))
    if abs(A - B) < 1e-12 * (A + B):  # circle
        a = (3.0 * P / (8.0 * Es * A)) ** (1.0 / 3.0)  # R = 1/(2A): a = (3 P R / 4 E*)^(1/3)
        return a, a
    small, big = min(A, B), max(A, B)

    def ratio(e2: float) -> float:  # B/A for eccentricity e^2 = m, minus the target (increasing in e2)
        k, ee = elliptic_ke(e2)
        return ((ee / (1.0 - e2)) - k) / (k - ee) - big / small

    e2 = _bisect(ratio, 1e-12, 1.0 - 1e-12, 1e-15)
    k, ee = elliptic_ke(e2)
    a_long = (3.0 * P * (k - ee) / (2.0 * math.pi * Es * small * e2)) ** (1.0 / 3.0)
    b_short = a_long * math.sqrt(1.0 - e2)
    # the long axis lies along the smaller curvature
    return (a_long, b_short) if A <= B else (b_short, a_long)
