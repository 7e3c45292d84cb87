"""Global parts of the MEM matrices, assembled once per mesh in 2x2-block banded storage.

Storage: an array ``B`` of shape (4, n_nodes, 2, 2); ``B[k, i]`` is the 2x2 block coupling the DOFs of
node i (rows) to those of node i + k - 1 (columns): k = 0 sub-diagonal, 1 diagonal, 2 super-diagonal,
3 second super-diagonal (used only by the upwind jump terms of the internal damping).

The MEM matrices at speed v = s' [m/s] and acceleration a = s'' [m/s^2] are combined from the parts
(docs/theory/mem.md, the corrected Eqs. 3.3-3.5):

    M = m NN
    C = C0 + v C1,              C0 = phi EI N2N2 + lam N1N1 + alpha NN,    C1 = -2 m NN1
    K = K0 + v K1 + v^2 K2 + a K3
        K0 = EI N2N2 + k_sm N1N1 + k NN
        K1 = -(alpha NN1 + lam N1N2 + phi EI (N2N3 + J))
        K2 = -m N1N1,  K3 = -m NN1

where J holds the interface terms that make the fifth-order internal-damping term consistent for C1
elements: J = sum over interior nodes j of a_j (b_j - a_j)^T, a_j = N_rr of the element behind node j at
its front end, b_j = N_rr of the element ahead of node j at its rear end (upwinded: the rail flows
backwards through the moving frame when the train moves forward, s' >= 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .foundation import TrackConstants
from .hermite import ElementIntegrals, element_integrals, shape
from .mesh import Mesh

__all__ = ["Parts", "assemble", "assemble_parts", "jump_matrix", "to_dense", "constrain"]


def assemble(mesh: Mesh, element_matrices: np.ndarray) -> np.ndarray:
    """Assemble element matrices (n_elements, 4, 4) into block-banded storage (4, n_nodes, 2, 2)."""
    B = np.zeros((4, mesh.n_nodes, 2, 2))
    E = element_matrices
    B[1, :-1] += E[:, 0:2, 0:2]
    B[1, 1:] += E[:, 2:4, 2:4]
    B[2, :-1] += E[:, 0:2, 2:4]
    B[0, 1:] += E[:, 2:4, 0:2]
    return B


def jump_matrix(mesh: Mesh) -> np.ndarray:
    """The upwind interface matrix J of the internal-damping convection term (block-banded)."""
    L = mesh.lengths
    a = shape(1.0, L[:-1], order=2)  # (n_nodes - 2, 4): N_rr at the front end of the element behind node j
    b = shape(0.0, L[1:], order=2)  # N_rr at the rear end of the element ahead of node j
    B = np.zeros((4, mesh.n_nodes, 2, 2))
    n = mesh.n_nodes
    # - a a^T: the element-behind pattern (rows and columns on nodes j-1, j)
    aa = np.einsum("ja,jb->jab", a, a)
    B[1, 0 : n - 2] -= aa[:, 0:2, 0:2]
    B[2, 0 : n - 2] -= aa[:, 0:2, 2:4]
    B[0, 1 : n - 1] -= aa[:, 2:4, 0:2]
    B[1, 1 : n - 1] -= aa[:, 2:4, 2:4]
    # + a b^T: rows on nodes (j-1, j), columns on nodes (j, j+1)
    ab = np.einsum("ja,jb->jab", a, b)
    B[2, 0 : n - 2] += ab[:, 0:2, 0:2]  # (j-1, j)
    B[3, 0 : n - 2] += ab[:, 0:2, 2:4]  # (j-1, j+1)
    B[1, 1 : n - 1] += ab[:, 2:4, 0:2]  # (j, j)
    B[2, 1 : n - 1] += ab[:, 2:4, 2:4]  # (j, j+1)
    return B


@dataclass(frozen=True, slots=True, eq=False)
class Parts:
    """The seven block-banded parts of the MEM matrices (each (4, n_nodes, 2, 2))."""

    M: np.ndarray
    C0: np.ndarray
    C1: np.ndarray
    K0: np.ndarray
    K1: np.ndarray
    K2: np.ndarray
    K3: np.ndarray

    def matrices(self, v: float = 0.0, a: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C, K) at speed ``v`` [m/s] and acceleration ``a`` [m/s^2], block-banded."""
        return self.M, self.C0 + v * self.C1, self.K0 + v * self.K1 + v * v * self.K2 + a * self.K3


def assemble_parts(
    mesh: Mesh, t: TrackConstants, *, upwind_jumps: bool = True, integrals: ElementIntegrals | None = None
) -> Parts:
    """The parts of M, C and K for the track ``t`` on ``mesh`` (docs/theory/mem.md).

    ``upwind_jumps=False`` drops the interface terms J: the plain element integral of the printed Eq. 3.5,
    kept only to show in the tests that it converges to a wrong answer when phi != 0.
    """
    g = integrals or element_integrals(mesh.lengths)
    A = lambda E: assemble(mesh, E)  # noqa: E731
    K1 = -(A(t.alpha * g.NN1 + t.lam * g.N1N2 + t.phi * t.EI * g.N2N3))
    if upwind_jumps and t.phi != 0.0:
        K1 -= t.phi * t.EI * jump_matrix(mesh)
    return Parts(
        M=A(t.m * g.NN),
        C0=A(t.phi * t.EI * g.N2N2 + t.lam * g.N1N1 + t.alpha * g.NN),
        C1=A(-2.0 * t.m * g.NN1),
        K0=A(t.EI * g.N2N2 + t.k_sm * g.N1N1 + t.k * g.NN),
        K1=K1,
        K2=A(-t.m * g.N1N1),
        K3=A(-t.m * g.NN1),
    )


def constrain(parts: Parts, dofs: list[tuple[int, int]]) -> Parts:
    """Fix DOFs (node, component) to zero: their rows and columns vanish, M and K0 get 1 on the diagonal
    (so that M stays invertible for the initial acceleration; the fixed DOFs stay exactly zero)."""
    out = {}
    for name in ("M", "C0", "C1", "K0", "K1", "K2", "K3"):
        B = getattr(parts, name).copy()
        n = B.shape[1]
        for node, c in dofs:
            B[:, node, c, :] = 0.0
            for k in range(4):
                row = node - (k - 1)
                if 0 <= row < n:
                    B[k, row, :, c] = 0.0
        if name in ("K0", "M"):
            for node, c in dofs:
                B[1, node, c, c] = 1.0
        out[name] = B
    return Parts(**out)


def to_dense(B: np.ndarray) -> np.ndarray:
    """Dense matrix (n_dof, n_dof) of a block-banded array, for tests and the reference solver."""
    n = B.shape[1]
    D = np.zeros((2 * n, 2 * n))
    for k in range(4):
        for i in range(n):
            j = i + k - 1
            if 0 <= j < n:
                D[2 * i : 2 * i + 2, 2 * j : 2 * j + 2] = B[k, i]
    return D
