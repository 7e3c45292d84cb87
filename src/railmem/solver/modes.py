"""Natural frequencies of the linearized train-track system (thesis Eq. 4.8).

The rail is the moving-element model at the train's speed s' (its stiffness includes the speed terms), the
train its vertical system, and each wheel is joined to the rail by the Hertz spring linearized at the
static equilibrium, k_c = dF/dd at the static indentation. Frequencies come from det(K - w^2 M) = 0 as
Eq. 4.8 states; the damping ratio of each mode from the damped problem (lambda^2 M + lambda C + K) q = 0,
matched to it by frequency. Each mode is labelled with the body holding most of its kinetic energy.
For the thesis's 3-DOF train on the Table 3.1 track at 70 m/s this gives the wheel-set at 27.65 Hz
(thesis: 27.61 Hz); docs/theory/modes.md compares the other readings.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sl

from ..track.hermite import shape
from ..track.mesh import Mesh
from ..track.parts import Parts, to_dense
from ..train.bodies import VerticalSystem

__all__ = ["linearized_modes"]


def linearized_modes(parts: Parts, mesh: Mesh, constrained: list[tuple[int, int]], train: VerticalSystem | None,
                     wheel_positions: np.ndarray, contact_stiffness: np.ndarray, speed: float,
                     max_frequency_hz: float = 100.0) -> list[dict]:
    """Modes below ``max_frequency_hz`` [Hz]: frequency_hz, damping_ratio, dominant_dof, sorted by frequency."""
    M, C, K = (to_dense(B) for B in parts.matrices(speed, 0.0))
    keep = np.ones(mesh.n_dof, dtype=bool)
    for node, c in constrained:
        keep[2 * node + c] = False
    nr = mesh.n_dof
    nt = 0 if train is None else train.n
    n = nr + nt
    MM, CC, KK = (np.zeros((n, n)) for _ in range(3))
    MM[:nr, :nr], CC[:nr, :nr], KK[:nr, :nr] = M, C, K
    labels = ["track"] * nr
    if train is not None:
        MM[nr:, nr:] = np.diag(train.M)
        CC[nr:, nr:] = train.C
        KK[nr:, nr:] = train.K
        labels += list(train.dof_body)
        e, xi = mesh.locate(wheel_positions)
        N = shape(xi, mesh.lengths[e])
        for j in range(train.n_wheels):
            b = np.zeros(n)
            b[2 * e[j] : 2 * e[j] + 4] = N[j]
            b[nr + train.wheel_dof[j]] = -1.0
            KK += contact_stiffness[j] * np.outer(b, b)
    keep = np.concatenate([keep, np.ones(nt, dtype=bool)])
    MM, CC, KK = MM[np.ix_(keep, keep)], CC[np.ix_(keep, keep)], KK[np.ix_(keep, keep)]
    labels = [lab for lab, k in zip(labels, keep, strict=True) if k]
    w2, V = sl.eig(KK, MM)
    f = np.sqrt(np.abs(w2.real)) / (2.0 * np.pi)
    # damped problem in first-order form: damping ratio of each mode
    m = MM.shape[0]
    A = np.block([[np.zeros((m, m)), np.eye(m)], [-KK, -CC]])
    B = np.block([[np.eye(m), np.zeros((m, m))], [np.zeros((m, m)), MM]])
    lam = sl.eigvals(A, B)
    lam = lam[np.isfinite(lam) & (lam.imag >= 0.0)]
    fd, zeta = np.abs(lam) / (2.0 * np.pi), -lam.real / np.maximum(np.abs(lam), 1e-300)
    bodies = sorted(set(labels), key=labels.index)
    out = []
    for i in np.argsort(f):
        if not np.isfinite(f[i]) or f[i] > max_frequency_hz:
            continue
        energy = np.abs(V[:, i]) ** 2 * np.diag(MM)
        share = {b: float(sum(energy[k] for k, lab in enumerate(labels) if lab == b)) for b in bodies}
        j = int(np.argmin(np.abs(fd - f[i]))) if fd.size else -1
        out.append({"frequency_hz": float(f[i]), "damping_ratio": float(zeta[j]) if j >= 0 else None,
                    "dominant_dof": max(share, key=share.get)})
    return out
