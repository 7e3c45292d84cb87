"""Compiled contact laws for the kernels (thesis Eqs. 2.4 and 2.8), with their derivatives.

law 0: nonlinear Hertz F = K_H d^1.5; law 1: linearized Hertz F = K_L d; both zero in separation (d < 0).
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["contact_force", "contact_stiffness", "irregularity_height", "HERTZ", "LINEAR_HERTZ"]

HERTZ, LINEAR_HERTZ = 0, 1


@njit(cache=True)
def contact_force(law, K, d):  # pragma: no cover - compiled
    """Normal contact force [N] for the indentation d [m] (Eq. 2.4 or 2.8); 0 when d < 0."""
    if d <= 0.0:
        return 0.0
    if law == HERTZ:
        return K * d * math.sqrt(d)
    return K * d


@njit(cache=True)
def contact_stiffness(law, K, d):  # pragma: no cover - compiled
    """dF/dd [N/m] at the indentation d [m]; 0 in separation."""
    if d <= 0.0:
        return 0.0
    if law == HERTZ:
        return 1.5 * K * math.sqrt(d)
    return K


@njit(cache=True)
def irregularity_height(amplitude, wavelength, x):  # pragma: no cover - compiled
    """y_t [m] = a_t sin(2 pi x / lambda_t) at the fixed-frame position x [m] (Eq. 2.7)."""
    if amplitude == 0.0:
        return 0.0
    return amplitude * math.sin(2.0 * math.pi * x / wavelength)


@njit(cache=True)
def polach_adhesion(F, V, w, kA, kS, mu0, A, B, kappa):  # pragma: no cover - compiled
    """Polach's adhesion force [N] (Eqs. 5.20-5.23) at normal force F [N], train speed V [m/s] and slip
    velocity w = s' - R theta' [m/s]; its sign follows the slip. kappa = G pi c11 a1 b1 / 4 [N^(1/3)] with
    a1 b1 the contact ellipse's semi-axes product at 1 N, so that eps = kappa F^(-1/3) c_l / mu (Eq. 5.21)."""
    if F <= 0.0 or w == 0.0:
        return 0.0
    aw = abs(w)
    mu = mu0 * ((1.0 - A) * math.exp(-B * aw) + A)
    cl = aw / max(V, 1.0e-6)
    eps = kappa * cl / (mu * F ** (1.0 / 3.0))
    ke = kA * eps
    f = 2.0 * mu * F / math.pi * (ke / (1.0 + ke * ke) + math.atan(kS * eps))
    return f if w > 0.0 else -f


@njit(cache=True)
def ramp(t, duration):  # pragma: no cover - compiled
    """Smooth 0 -> 1 over ``duration`` [s]: the irregularity is brought in during the settling phase so that
    the run does not start with a jump of the rail head under the wheels."""
    if duration <= 0.0 or t >= duration:
        return 1.0
    if t <= 0.0:
        return 0.0
    return 0.5 * (1.0 - math.cos(math.pi * t / duration))


@njit(cache=True)
def polach_adhesion_dw(F, V, w, kA, kS, mu0, A, B, kappa):  # pragma: no cover - compiled
    """Polach's adhesion force f [N] (as :func:`polach_adhesion`) and its slope df/dw [N s/m] (even in w)."""
    if F <= 0.0:
        return 0.0, 0.0
    return polach_core(F, kappa / (max(V, 1.0e-6) * F ** (1.0 / 3.0)), w, kA, kS, mu0, A, B)


@njit(cache=True)
def polach_core(F, Cc, w, kA, kS, mu0, A, B):  # pragma: no cover - compiled
    """(f, df/dw) of Polach's law with Cc = kappa / (V F^(1/3)) precomputed (eps = Cc |w| / mu), F > 0."""
    aw = abs(w)
    ex = math.exp(-B * aw)
    mu = mu0 * ((1.0 - A) * ex + A)
    dmu = -mu0 * (1.0 - A) * B * ex
    eps = Cc * aw / mu
    deps = Cc / mu * (1.0 - aw * dmu / mu)
    ke = kA * eps
    ks = kS * eps
    g = ke / (1.0 + ke * ke) + math.atan(ks)
    dg = kA * (1.0 - ke * ke) / (1.0 + ke * ke) ** 2 + kS / (1.0 + ks * ks)
    c = 2.0 * F / math.pi
    f = c * mu * g
    df = c * (dmu * g + mu * dg * deps)
    return (f if w > 0.0 else (-f if w < 0.0 else 0.0)), df
