"""Compiled 2x2-block banded linear algebra for the time-stepping kernels.

Matrices are stored as in :mod:`railmem.track.parts`: ``B[k, i]`` is the block of row-node i and column-node
i + k - 1, k = 0..3 (one sub-diagonal, the diagonal, two super-diagonals). Hermite elements couple only
neighbouring nodes, so the matrices are 2x2-block tridiagonal, plus a second super-diagonal from the upwind
interface terms of the internal damping. With one sub-diagonal, Gaussian elimination fills in nothing
beyond the first super-diagonal: the LU costs O(n) and needs no pivoting while the effective matrix
a0 M + a1 C + K is dominated by its symmetric positive-definite part (tested against scipy's pivoted
solver at the top speeds allowed).

All functions are allocation-free ``njit`` helpers, called from inside the compiled time loops.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["factor", "solve", "factor_solve", "matvec_add", "new_factors"]

_OPTS = dict(cache=True, fastmath={"contract", "arcp", "reassoc", "nsz"}, nogil=True)


def new_factors(n_nodes: int) -> np.ndarray:
    """Workspace for :func:`factor`: (3, n, 2, 2) = (X multipliers, inverse pivots, modified U1)."""
    return np.zeros((3, n_nodes, 2, 2))


@njit(**_OPTS)
def factor(A, F):  # pragma: no cover - compiled
    """Block LU without pivoting of A (4, n, 2, 2) into F (3, n, 2, 2); A is left unchanged.

    F[0, i] = X_i = A_{i,i-1} D'_{i-1}^{-1}, F[1, i] = D'_i^{-1}, F[2, i] = U1'_i; U2 is unchanged by
    the elimination. Returns False if a pivot block is singular (or not finite).
    """
    n = A.shape[1]
    d00 = A[1, 0, 0, 0]
    d01 = A[1, 0, 0, 1]
    d10 = A[1, 0, 1, 0]
    d11 = A[1, 0, 1, 1]
    u00 = A[2, 0, 0, 0]
    u01 = A[2, 0, 0, 1]
    u10 = A[2, 0, 1, 0]
    u11 = A[2, 0, 1, 1]
    for i in range(n):
        if i > 0:
            # X = L_i * Dinv_{i-1}
            p00 = F[1, i - 1, 0, 0]
            p01 = F[1, i - 1, 0, 1]
            p10 = F[1, i - 1, 1, 0]
            p11 = F[1, i - 1, 1, 1]
            l00 = A[0, i, 0, 0]
            l01 = A[0, i, 0, 1]
            l10 = A[0, i, 1, 0]
            l11 = A[0, i, 1, 1]
            x00 = l00 * p00 + l01 * p10
            x01 = l00 * p01 + l01 * p11
            x10 = l10 * p00 + l11 * p10
            x11 = l10 * p01 + l11 * p11
            F[0, i, 0, 0] = x00
            F[0, i, 0, 1] = x01
            F[0, i, 1, 0] = x10
            F[0, i, 1, 1] = x11
            # D'_i = D_i - X U1'_{i-1}
            q00 = F[2, i - 1, 0, 0]
            q01 = F[2, i - 1, 0, 1]
            q10 = F[2, i - 1, 1, 0]
            q11 = F[2, i - 1, 1, 1]
            d00 = A[1, i, 0, 0] - (x00 * q00 + x01 * q10)
            d01 = A[1, i, 0, 1] - (x00 * q01 + x01 * q11)
            d10 = A[1, i, 1, 0] - (x10 * q00 + x11 * q10)
            d11 = A[1, i, 1, 1] - (x10 * q01 + x11 * q11)
            # U1'_i = U1_i - X U2_{i-1}
            w00 = A[3, i - 1, 0, 0]
            w01 = A[3, i - 1, 0, 1]
            w10 = A[3, i - 1, 1, 0]
            w11 = A[3, i - 1, 1, 1]
            u00 = A[2, i, 0, 0] - (x00 * w00 + x01 * w10)
            u01 = A[2, i, 0, 1] - (x00 * w01 + x01 * w11)
            u10 = A[2, i, 1, 0] - (x10 * w00 + x11 * w10)
            u11 = A[2, i, 1, 1] - (x10 * w01 + x11 * w11)
        det = d00 * d11 - d01 * d10
        if not (abs(det) > 0.0) or not np.isfinite(det):
            return False
        inv = 1.0 / det
        F[1, i, 0, 0] = d11 * inv
        F[1, i, 0, 1] = -d01 * inv
        F[1, i, 1, 0] = -d10 * inv
        F[1, i, 1, 1] = d00 * inv
        F[2, i, 0, 0] = u00
        F[2, i, 0, 1] = u01
        F[2, i, 1, 0] = u10
        F[2, i, 1, 1] = u11
    return True


@njit(**_OPTS)
def solve(A, F, f, x):  # pragma: no cover - compiled
    """Solve A x = f with the factors F of :func:`factor` (A supplies U2); f and x are (2 n,), may alias."""
    n = A.shape[1]
    # forward: y_i = f_i - X_i y_{i-1}, kept in x
    y0 = f[0]
    y1 = f[1]
    x[0] = y0
    x[1] = y1
    for i in range(1, n):
        z0 = f[2 * i] - (F[0, i, 0, 0] * y0 + F[0, i, 0, 1] * y1)
        z1 = f[2 * i + 1] - (F[0, i, 1, 0] * y0 + F[0, i, 1, 1] * y1)
        y0 = z0
        y1 = z1
        x[2 * i] = y0
        x[2 * i + 1] = y1
    # backward: x_i = Dinv_i (y_i - U1'_i x_{i+1} - U2_i x_{i+2})
    for i in range(n - 1, -1, -1):
        r0 = x[2 * i]
        r1 = x[2 * i + 1]
        if i + 1 < n:
            a0 = x[2 * i + 2]
            a1 = x[2 * i + 3]
            r0 -= F[2, i, 0, 0] * a0 + F[2, i, 0, 1] * a1
            r1 -= F[2, i, 1, 0] * a0 + F[2, i, 1, 1] * a1
        if i + 2 < n:
            b0 = x[2 * i + 4]
            b1 = x[2 * i + 5]
            r0 -= A[3, i, 0, 0] * b0 + A[3, i, 0, 1] * b1
            r1 -= A[3, i, 1, 0] * b0 + A[3, i, 1, 1] * b1
        x[2 * i] = F[1, i, 0, 0] * r0 + F[1, i, 0, 1] * r1
        x[2 * i + 1] = F[1, i, 1, 0] * r0 + F[1, i, 1, 1] * r1


@njit(**_OPTS)
def factor_solve(A, F, f, x):  # pragma: no cover - compiled
    """Factor A into F and solve A x = f; returns False on a singular pivot."""
    if not factor(A, F):
        return False
    solve(A, F, f, x)
    return True


@njit(**_OPTS)
def matvec_add(A, x, out, scale):  # pragma: no cover - compiled
    """out += scale * A x for a block-banded A (4, n, 2, 2)."""
    n = A.shape[1]
    for i in range(n):
        s0 = 0.0
        s1 = 0.0
        for k in range(4):
            j = i + k - 1
            if j < 0 or j >= n:
                continue
            x0 = x[2 * j]
            x1 = x[2 * j + 1]
            s0 += A[k, i, 0, 0] * x0 + A[k, i, 0, 1] * x1
            s1 += A[k, i, 1, 0] * x0 + A[k, i, 1, 1] * x1
        out[2 * i] += scale * s0
        out[2 * i + 1] += scale * s1
