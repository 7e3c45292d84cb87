"""Convergence of the explicit contact iteration: its contraction factor over one Newmark step.

Within a step the explicit scheme (``scheme = "explicit"`` in :mod:`railmem.solver._coupled` and
:mod:`railmem.solver._railcar`) is the plain fixed point F <- H(d(F)), no relaxation: rail and train are
solved with the forces of the last iterate and the forces re-evaluated from the new indentation
d = y_r + y_irr - u_w. Both solves are linear in F, d(F) = d0 - (G_r + G_w) F, with

- G_r[j, k] = N_j K_eff^-1 N_k^T, the rail's receptance between the contact points over one step
  (K_eff = K(v, a) + a1 C(v) + a0 M of the track, N the Hermite shape functions at the wheels),
- G_w[j, k] = (K_t + a1 C_t + a0 M_t)^-1 [wheel j, wheel k], the train's (zero between cars),

so the error of an iterate is multiplied by -K_c (G_r + G_w), K_c = diag(H'(d)) the contact stiffnesses.
The iteration converges iff the spectral radius rho of K_c (G_r + G_w) is below 1, and reaches a relative
tolerance tol from an error of the whole wheel load within n iterations if rho <= tol^(1/n)
(docs/theory/coupling.md). For small dt the wheel's receptance is that of its mass, dt^2 / (4 m_w) at
beta = 1/4, and the rail's that of the length of rail a step reaches, (EI / (a0 m))^(1/4) with
a0 = 1 / (beta dt^2): G_r ~ dt^1.5, so rho grows as dt^1.5 to dt^2 (measured: about dt^1.75).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..track.hermite import shape
from ..track.mesh import Mesh
from ..track.parts import Parts
from ..train.bodies import VerticalSystem
from ._banded import factor, new_factors, solve
from .newmark import Newmark

__all__ = ["ExplicitCoupling", "rail_receptance", "train_receptance", "explicit_contraction", "required_contraction",
           "largest_time_step"]


@dataclass(frozen=True, slots=True, eq=False)
class ExplicitCoupling:
    """What the contraction of one step depends on besides dt.

    parts, mesh: the constrained track parts and the rail mesh of the run; positions: (n_p, n_w) sets of
    contact points on the mesh [m] (each row one placement of the wheels, e.g. several points within an
    element for a fixed mesh); speeds: (speed [m/s], acceleration [m/s^2]) pairs of the moving frame to try
    ((0, 0) for a fixed mesh); piecewise: the s'' terms dropped (``mem_piecewise``); systems: the cars'
    vertical systems, whose wheels are the columns of ``positions`` in order; kc: (n_w,) contact stiffness
    [N/m] of each wheel.
    """

    parts: Parts
    mesh: Mesh
    positions: np.ndarray
    speeds: tuple[tuple[float, float], ...]
    piecewise: bool
    systems: tuple[VerticalSystem, ...]
    kc: np.ndarray


def rail_receptance(parts: Parts, mesh: Mesh, positions: np.ndarray, v: float, a: float, a0: float,
                    a1: float) -> np.ndarray:
    """G_r (n_w, n_w) [m/N]: the rail's deflection (down) at contact point j per unit downward force at k
    within one Newmark step, N_j K_eff^-1 N_k^T with K_eff = K(v, a) + a1 C(v) + a0 M."""
    M, C, K = parts.matrices(v, a)
    Keff = np.ascontiguousarray(K + a1 * C + a0 * M)
    fac = new_factors(mesh.n_nodes)
    if not factor(Keff, fac):
        raise FloatingPointError("singular effective rail matrix")
    e, xi = mesh.locate(np.asarray(positions, dtype=float))
    N = shape(xi, mesh.lengths[e])
    nw = N.shape[0]
    idx = 2 * e[:, None] + np.arange(4)
    G = np.zeros((nw, nw))
    for k in range(nw):
        rhs = np.zeros(mesh.n_dof)
        rhs[idx[k]] = N[k]
        col = np.zeros(mesh.n_dof)
        solve(Keff, fac, rhs, col)
        G[:, k] = np.einsum("jq,jq->j", N, col[idx])
    return G


def train_receptance(systems: tuple[VerticalSystem, ...], a0: float, a1: float) -> np.ndarray:
    """G_w (n_w, n_w) [m/N]: each wheel's upward displacement per unit upward contact force on a wheel of the
    same car within one Newmark step, (K_t + a1 C_t + a0 M_t)^-1 at the wheel DOFs (block-diagonal by car)."""
    blocks = []
    for s in systems:
        Kinv = np.linalg.inv(s.K + a0 * np.diag(s.M) + a1 * s.C)
        blocks.append(Kinv[np.ix_(s.wheel_dof, s.wheel_dof)])
    nw = sum(b.shape[0] for b in blocks)
    G = np.zeros((nw, nw))
    off = 0
    for b in blocks:
        G[off : off + b.shape[0], off : off + b.shape[0]] = b
        off += b.shape[0]
    return G


def explicit_contraction(c: ExplicitCoupling, newmark: Newmark, dt: float) -> float:
    """The contraction factor rho of the explicit contact iteration at time step ``dt`` [s]: the largest
    spectral radius of K_c (G_r + G_w) over the placements and speeds of ``c``."""
    a0, a1 = newmark.constants(dt)[:2]
    Gw = train_receptance(c.systems, a0, a1)
    rho = 0.0
    for v, a in c.speeds:
        for pos in np.atleast_2d(c.positions):
            Gr = rail_receptance(c.parts, c.mesh, pos, v, 0.0 if c.piecewise else a, a0, a1)
            lam = np.linalg.eigvals(c.kc[:, None] * (Gr + Gw))
            rho = max(rho, float(np.max(np.abs(lam))))
    return rho


def required_contraction(tolerance: float, max_iterations: int) -> float:
    """The largest contraction factor with which the explicit iteration reduces an error of the whole wheel
    load below ``tolerance`` (relative to it) within ``max_iterations``: min(1, tolerance^(1/max_iterations))."""
    return min(1.0, tolerance ** (1.0 / max_iterations))


def largest_time_step(c: ExplicitCoupling, newmark: Newmark, limit: float, dt: float,
                      digits: int = 2) -> tuple[float, float]:
    """The largest time step [s], rounded down to ``digits`` significant digits, at which the contraction is
    at most ``limit``, and the contraction there. Starts from rho ~ dt^2 scaled from ``dt`` and corrects with
    the measured exponent (secant in log rho against log dt), then checks the rounded step by recomputing."""
    x0, r0 = np.log(dt), np.log(explicit_contraction(c, newmark, dt))
    slope = 2.0
    target = np.log(limit)
    x1 = x0 + (target - r0) / slope
    for _ in range(30):
        r1 = np.log(explicit_contraction(c, newmark, float(np.exp(x1))))
        if abs(r1 - target) < 1e-4:
            break
        if x1 != x0 and np.isfinite(r1):
            slope = min(max((r1 - r0) / (x1 - x0), 0.5), 4.0)
        x0, r0 = x1, r1
        x1 = x0 + (target - r0) / slope
    dt_max = float(np.exp(x1))
    scale = 10.0 ** (np.floor(np.log10(dt_max)) - (digits - 1))
    n = int(np.floor(dt_max / scale * (1 + 1e-12)))
    rho = explicit_contraction(c, newmark, n * scale)
    while rho > limit and n > 1:  # the dependence on dt is not exactly a power law: step down until it holds
        n -= 1
        rho = explicit_contraction(c, newmark, n * scale)
    return float(f"{n * scale:.{digits}g}"), rho
