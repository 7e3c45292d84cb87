"""Hermite cubic beam elements: shape functions and the six element integrals of the MEM.

An element of length L has the degrees of freedom (w_0, theta_0, w_1, theta_1) (deflection [m] and slope
[-] at its two nodes). With xi = r / L in [0, 1], N(r) = H(xi) S, S = diag(1, L, 1, L), and each r-derivative
brings a factor 1/L, so every integral

    I_ij = ∫_0^L (d^i N / dr^i)^T (d^j N / dr^j) dr = L^(1 - i - j) S H_ij S,   H_ij = ∫_0^1 H^(i)T H^(j) dxi,

is a reference matrix scaled per element: vectorised over all elements at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ElementIntegrals", "element_integrals", "shape", "reference_shape"]

# H(xi) and its derivatives in xi, as polynomial coefficients (lowest power first), per DOF.
_H = np.array(
    [
        [1.0, 0.0, -3.0, 2.0],
        [0.0, 1.0, -2.0, 1.0],
        [0.0, 0.0, 3.0, -2.0],
        [0.0, 0.0, -1.0, 1.0],
    ]
)


def _deriv(coeffs: np.ndarray, order: int) -> np.ndarray:
    c = coeffs.copy()
    for _ in range(order):
        c = c[:, 1:] * np.arange(1, c.shape[1])
        if c.shape[1] == 0:
            c = np.zeros((4, 1))
    return c


def reference_shape(xi: np.ndarray | float, order: int = 0) -> np.ndarray:
    """d^order H / dxi^order at ``xi`` (shape ``xi.shape + (4,)``), reference element [0, 1]."""
    x = np.asarray(xi, dtype=float)
    c = _deriv(_H, order)
    powers = x[..., None] ** np.arange(c.shape[1])
    return powers @ c.T


def _reference_integral(i: int, j: int) -> np.ndarray:
    # 5-point Gauss-Legendre on [0, 1]: exact for the degree <= 6 products here.
    g, w = np.polynomial.legendre.leggauss(5)
    xi, w = 0.5 * (g + 1.0), 0.5 * w
    Hi, Hj = reference_shape(xi, i), reference_shape(xi, j)
    return np.einsum("q,qa,qb->ab", w, Hi, Hj)


_REF = {(i, j): _reference_integral(i, j) for i in range(4) for j in range(4) if i <= j + 1}


def _scaled(L: np.ndarray, i: int, j: int) -> np.ndarray:
    S = np.ones((L.size, 4))
    S[:, 1] = S[:, 3] = L
    return (L ** (1 - i - j))[:, None, None] * S[:, :, None] * _REF[(i, j)][None] * S[:, None, :]


@dataclass(frozen=True, slots=True, eq=False)
class ElementIntegrals:
    """The element integrals (n_elements, 4, 4) of the MEM Galerkin form (docs/theory/mem.md).

    ``NN`` = ∫N^T N, ``NN1`` = ∫N^T N_r, ``N1N1`` = ∫N_r^T N_r, ``N1N2`` = ∫N_r^T N_rr,
    ``N2N2`` = ∫N_rr^T N_rr, ``N2N3`` = ∫N_rr^T N_rrr (units m^(1-i-j) times the DOF scaling).
    """

    NN: np.ndarray
    NN1: np.ndarray
    N1N1: np.ndarray
    N1N2: np.ndarray
    N2N2: np.ndarray
    N2N3: np.ndarray


def element_integrals(lengths: np.ndarray) -> ElementIntegrals:
    """The six element integrals for elements of the given lengths [m], vectorised."""
    L = np.asarray(lengths, dtype=float)
    return ElementIntegrals(
        NN=_scaled(L, 0, 0),
        NN1=_scaled(L, 0, 1),
        N1N1=_scaled(L, 1, 1),
        N1N2=_scaled(L, 1, 2),
        N2N2=_scaled(L, 2, 2),
        N2N3=_scaled(L, 2, 3),
    )


def shape(xi: np.ndarray | float, L: np.ndarray | float, order: int = 0) -> np.ndarray:
    """d^order N / dr^order at local coordinate ``xi`` in [0, 1] of elements of length ``L`` [m]."""
    xi, L = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(L, dtype=float))
    H = reference_shape(xi, order)
    S = np.ones(xi.shape + (4,))
    S[..., 1] = S[..., 3] = L
    return H * S / L[..., None] ** order
