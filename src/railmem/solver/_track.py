"""The fused MEM track step: form K_eff and the Newmark right-hand side, factor, solve, in two passes.

This is the hot path of every moving-element run. The parts are packed node-major, ``pk[i, :]`` holding
every coefficient of block-row i (88 values), so that one pass over the nodes forms the effective matrix
K_eff = KB + v KV + v^2 KV2 + a KA (KB = K0 + a0 M + a1 C0, KV = K1 + a1 C1, KV2 = K2, KA = K3), the
right-hand side h = M (a0 z + a2 z' + a3 z'') + (C0 + v C1)(a1 z + a4 z' + a5 z''), eliminates the
sub-diagonal (2x2-block LU, no pivoting, see _banded.py) and runs the forward substitution; a second pass
runs the back substitution. The factors stay in ``fac`` so further right-hand sides (the iterations of an
explicit contact scheme, the columns of an implicit coupling) cost one :func:`resolve` each.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["pack_parts", "new_workspace", "factor_solve_step", "factor_forward", "factor_only", "history_rhs",
           "newmark_constants", "newmark_update", "resolve", "N_PARTS", "N_COL", "N_FAC"]

# packed parts pk[part, i, c]: row i of each part, c = 4 k + (2x2 entry) for blocks k = 0, 1, 2 (sub, diag,
# super) and k = 3 (second super-diagonal, K1 only; zero elsewhere)
_KB, _KV, _KV2, _KA, _M, _C0, _C1 = 0, 1, 2, 3, 4, 5, 6
N_PARTS = 7
N_COL = 16
# factor row: X (4), Dinv (4), U1' (4), U2 (4); before the elimination reaches row i it holds K_eff's row i
N_FAC = N_COL

_OPTS = dict(cache=True, fastmath={"contract", "arcp", "reassoc", "nsz"}, nogil=True)


@njit(**_OPTS)
def newmark_constants(beta, gamma, dt):  # pragma: no cover - compiled
    """(a0, a1, a2, a3, a4, a5) of Eqs. 3.14-3.20 for the step dt [s] (as ``Newmark.constants``)."""
    return (1.0 / (beta * dt * dt), gamma / (beta * dt), 1.0 / (beta * dt), 1.0 / (2.0 * beta) - 1.0,
            gamma / beta - 1.0, dt * (gamma / (2.0 * beta) - 1.0))


@njit(inline="always", **_OPTS)
def newmark_update(z, zd, zdd, znew, dt, gamma, a0, a2, a3, limit):  # pragma: no cover - compiled
    """Eqs. 3.14-3.15: new acceleration and velocity from the new displacement; state updated in place.
    Returns True if the new displacement is not finite or exceeds ``limit`` (a blow-up)."""
    bad = False
    for i in range(z.size):
        acc = a0 * (znew[i] - z[i]) - a2 * zd[i] - a3 * zdd[i]
        zd[i] = zd[i] + dt * ((1.0 - gamma) * zdd[i] + gamma * acc)
        zdd[i] = acc
        z[i] = znew[i]
        if not (abs(znew[i]) < limit):
            bad = True
    return bad


def pack_parts(stack: np.ndarray, a0: float, a1: float, piecewise: bool = False) -> np.ndarray:
    """Pack the parts (7, 4, n, 2, 2) = M, C0, C1, K0, K1, K2, K3 for the Newmark constants a0, a1.

    Returns pk (7, n, 16): KB, KV, KV2, KA, M, C0, C1, each node-major with its 16 coefficients of row i
    contiguous, so that combining K_eff = KB + v KV + v^2 KV2 + a KA is one flat, vectorisable loop.
    ``piecewise`` zeroes the s'' part (the piecewise-constant-speed MEM of Koh et al. 2003).
    """
    M, C0, C1, K0, K1, K2, K3 = stack
    n = M.shape[1]
    if np.any(M[3]) or np.any(C0[3]) or np.any(C1[3]) or np.any(K0[3]) or np.any(K2[3]) or np.any(K3[3]):
        raise ValueError("only K1 may have a second super-diagonal")
    if np.any(stack[:, 0, 0]) or np.any(stack[:, 2:, -1]) or np.any(stack[:, 3, -2]):
        raise ValueError("the first row has no sub-diagonal block and the last rows no super-diagonal ones")
    parts = (K0 + a0 * M + a1 * C0, K1 + a1 * C1, K2, 0.0 * K3 if piecewise else K3, M, C0, C1)
    return np.ascontiguousarray(np.stack([B.transpose(1, 0, 2, 3).reshape(n, N_COL) for B in parts]))


def new_workspace(n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """(fac (n, 16), h (2 n)) for :func:`factor_solve_step`."""
    return np.zeros((n_nodes, N_FAC)), np.zeros(2 * n_nodes)


@njit(inline="always", **_OPTS)
def factor_solve_step(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):  # pragma: no cover
    """One MEM Newmark step: K_eff(v, a) x = p + h, with h the history part (stored in ``h``).

    ``p`` is the load vector (2 n) of the step, (z, zd, zdd) the state at its start; the new displacement
    goes into ``x`` (may not alias z). Returns False on a singular or non-finite pivot.
    """
    if not factor_forward(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):
        return False
    _back(fac, x)
    return True


@njit(inline="always", **_OPTS)
def factor_forward(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):  # pragma: no cover
    """The first pass of :func:`factor_solve_step`: factors into ``fac``, history part into ``h``, and
    the forward-substituted right-hand side into ``x``; ``_back`` finishes the solve. ``h`` and ``x`` are
    also its scratch: they may alias only when z = z' = z'' = 0 (as in :func:`factor_only`)."""
    n = pk.shape[1]
    v2 = v * v
    # K_eff = KB + v KV + v^2 KV2 + a KA into fac, one flat loop (SIMD); the elimination overwrites it row by row
    flat = pk.reshape(N_PARTS, n * N_COL)
    kb = flat[_KB]
    kv = flat[_KV]
    kv2 = flat[_KV2]
    ka = flat[_KA]
    kf = fac.reshape(n * N_COL)
    for q in range(n * N_COL):
        kf[q] = kb[q] + v * kv[q] + v2 * kv2[q] + a * ka[q]
    # the Newmark vectors u = a0 z + a2 z' + a3 z'' (in h) and w = a1 z + a4 z' + a5 z'' (in x), one flat
    # SIMD loop; the node loop reads node i + 1's before row i + 1 overwrites them with its results
    for q in range(2 * n):
        h[q] = a0 * z[q] + a2 * zd[q] + a3 * zdd[q]
        x[q] = a1 * z[q] + a4 * zd[q] + a5 * zdd[q]
    up0 = 0.0
    up1 = 0.0
    wp0 = 0.0
    wp1 = 0.0
    uc0 = h[0]
    uc1 = h[1]
    wc0 = x[0]
    wc1 = x[1]
    # previous row's factors
    p00 = 0.0
    p01 = 0.0
    p10 = 0.0
    p11 = 0.0
    q00 = 0.0
    q01 = 0.0
    q10 = 0.0
    q11 = 0.0
    w200 = 0.0
    w201 = 0.0
    w210 = 0.0
    w211 = 0.0
    y0 = 0.0
    y1 = 0.0
    for i in range(n):
        # node i + 1 (the last row reads itself again: its super-diagonal coefficients are zero, no branch)
        j = min(2 * i + 2, 2 * n - 2)
        un0 = h[j]
        un1 = h[j + 1]
        wn0 = x[j]
        wn1 = x[j + 1]
        # history part of row i: M u + (C0 + v C1) w over blocks (i-1, i, i+1)
        h0 = (pk[_M, i, 0] * up0 + pk[_M, i, 1] * up1 + pk[_M, i, 4] * uc0 + pk[_M, i, 5] * uc1
              + pk[_M, i, 8] * un0 + pk[_M, i, 9] * un1
              + (pk[_C0, i, 0] + v * pk[_C1, i, 0]) * wp0 + (pk[_C0, i, 1] + v * pk[_C1, i, 1]) * wp1
              + (pk[_C0, i, 4] + v * pk[_C1, i, 4]) * wc0 + (pk[_C0, i, 5] + v * pk[_C1, i, 5]) * wc1
              + (pk[_C0, i, 8] + v * pk[_C1, i, 8]) * wn0 + (pk[_C0, i, 9] + v * pk[_C1, i, 9]) * wn1)
        h1 = (pk[_M, i, 2] * up0 + pk[_M, i, 3] * up1 + pk[_M, i, 6] * uc0 + pk[_M, i, 7] * uc1
              + pk[_M, i, 10] * un0 + pk[_M, i, 11] * un1
              + (pk[_C0, i, 2] + v * pk[_C1, i, 2]) * wp0 + (pk[_C0, i, 3] + v * pk[_C1, i, 3]) * wp1
              + (pk[_C0, i, 6] + v * pk[_C1, i, 6]) * wc0 + (pk[_C0, i, 7] + v * pk[_C1, i, 7]) * wc1
              + (pk[_C0, i, 10] + v * pk[_C1, i, 10]) * wn0 + (pk[_C0, i, 11] + v * pk[_C1, i, 11]) * wn1)
        h[2 * i] = h0
        h[2 * i + 1] = h1
        f0 = p[2 * i] + h0
        f1 = p[2 * i + 1] + h1
        up0 = uc0
        up1 = uc1
        wp0 = wc0
        wp1 = wc1
        uc0 = un0
        uc1 = un1
        wc0 = wn0
        wc1 = wn1
        # K_eff blocks of row i
        l00 = fac[i, 0]
        l01 = fac[i, 1]
        l10 = fac[i, 2]
        l11 = fac[i, 3]
        d00 = fac[i, 4]
        d01 = fac[i, 5]
        d10 = fac[i, 6]
        d11 = fac[i, 7]
        u00 = fac[i, 8]
        u01 = fac[i, 9]
        u10 = fac[i, 10]
        u11 = fac[i, 11]
        s00 = fac[i, 12]
        s01 = fac[i, 13]
        s10 = fac[i, 14]
        s11 = fac[i, 15]
        # row 0 has no sub-diagonal block and the "previous" factors start at zero: no branch
        x00 = l00 * p00 + l01 * p10
        x01 = l00 * p01 + l01 * p11
        x10 = l10 * p00 + l11 * p10
        x11 = l10 * p01 + l11 * p11
        d00 -= x00 * q00 + x01 * q10
        d01 -= x00 * q01 + x01 * q11
        d10 -= x10 * q00 + x11 * q10
        d11 -= x10 * q01 + x11 * q11
        u00 -= x00 * w200 + x01 * w210
        u01 -= x00 * w201 + x01 * w211
        u10 -= x10 * w200 + x11 * w210
        u11 -= x10 * w201 + x11 * w211
        f0 -= x00 * y0 + x01 * y1
        f1 -= x10 * y0 + x11 * y1
        det = d00 * d11 - d01 * d10
        if not (0.0 < abs(det) < np.inf):
            return False
        inv = 1.0 / det
        p00 = d11 * inv
        p01 = -d01 * inv
        p10 = -d10 * inv
        p11 = d00 * inv
        q00 = u00
        q01 = u01
        q10 = u10
        q11 = u11
        w200 = s00
        w201 = s01
        w210 = s10
        w211 = s11
        y0 = f0
        y1 = f1
        fac[i, 0] = x00
        fac[i, 1] = x01
        fac[i, 2] = x10
        fac[i, 3] = x11
        fac[i, 4] = p00
        fac[i, 5] = p01
        fac[i, 6] = p10
        fac[i, 7] = p11
        fac[i, 8] = u00
        fac[i, 9] = u01
        fac[i, 10] = u10
        fac[i, 11] = u11
        fac[i, 12] = s00
        fac[i, 13] = s01
        fac[i, 14] = s10
        fac[i, 15] = s11
        x[2 * i] = f0
        x[2 * i + 1] = f1
    return True


@njit(inline="always", **_OPTS)
def history_rhs(pk, v, z, zd, zdd, a0, a2, a3, a1, a4, a5, h):  # pragma: no cover - compiled
    """h = M (a0 z + a2 z' + a3 z'') + (C0 + v C1)(a1 z + a4 z' + a5 z''): the right-hand side of a step
    whose matrix is factorised already (the fixed-frame FEM, v = 0)."""
    n = pk.shape[1]
    for i in range(n):
        h0 = 0.0
        h1 = 0.0
        for k in range(3):
            j = i + k - 1
            if j < 0 or j >= n:
                continue
            u0 = a0 * z[2 * j] + a2 * zd[2 * j] + a3 * zdd[2 * j]
            u1 = a0 * z[2 * j + 1] + a2 * zd[2 * j + 1] + a3 * zdd[2 * j + 1]
            w0 = a1 * z[2 * j] + a4 * zd[2 * j] + a5 * zdd[2 * j]
            w1 = a1 * z[2 * j + 1] + a4 * zd[2 * j + 1] + a5 * zdd[2 * j + 1]
            o = 4 * k
            h0 += (pk[_M, i, o] * u0 + pk[_M, i, o + 1] * u1 + (pk[_C0, i, o] + v * pk[_C1, i, o]) * w0
                   + (pk[_C0, i, o + 1] + v * pk[_C1, i, o + 1]) * w1)
            h1 += (pk[_M, i, o + 2] * u0 + pk[_M, i, o + 3] * u1 + (pk[_C0, i, o + 2] + v * pk[_C1, i, o + 2]) * w0
                   + (pk[_C0, i, o + 3] + v * pk[_C1, i, o + 3]) * w1)
        h[2 * i] = h0
        h[2 * i + 1] = h1


@njit(**_OPTS)
def factor_only(pk, v, a, fac):  # pragma: no cover - compiled
    """Factor K_eff(v, a) into ``fac`` (for a matrix that stays constant, as in the fixed-frame FEM)."""
    n = pk.shape[1]
    z = np.zeros(2 * n)
    h = np.zeros(2 * n)
    return factor_forward(pk, v, a, z, z, z, z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, fac, h, h)


@njit(inline="always", **_OPTS)
def _back(fac, x):  # pragma: no cover - compiled
    n = fac.shape[0]
    b0 = 0.0
    b1 = 0.0
    c0 = 0.0
    c1 = 0.0
    for i in range(n - 1, -1, -1):
        r0 = x[2 * i] - (fac[i, 8] * b0 + fac[i, 9] * b1) - (fac[i, 12] * c0 + fac[i, 13] * c1)
        r1 = x[2 * i + 1] - (fac[i, 10] * b0 + fac[i, 11] * b1) - (fac[i, 14] * c0 + fac[i, 15] * c1)
        c0 = b0
        c1 = b1
        b0 = fac[i, 4] * r0 + fac[i, 5] * r1
        b1 = fac[i, 6] * r0 + fac[i, 7] * r1
        x[2 * i] = b0
        x[2 * i + 1] = b1


@njit(inline="always", **_OPTS)
def resolve(fac, f, x):  # pragma: no cover - compiled
    """Solve K_eff x = f again with the factors of the last :func:`factor_solve_step` (f, x may alias)."""
    n = fac.shape[0]
    y0 = 0.0
    y1 = 0.0
    for i in range(n):
        f0 = f[2 * i] - (fac[i, 0] * y0 + fac[i, 1] * y1)
        f1 = f[2 * i + 1] - (fac[i, 2] * y0 + fac[i, 3] * y1)
        y0 = f0
        y1 = f1
        x[2 * i] = f0
        x[2 * i + 1] = f1
    _back(fac, x)
