"""Meshes of the rail: the non-uniform moving mesh of the MEM and the uniform fixed mesh of the FEM.

Both are node coordinates (sorted, [m]) with two DOFs per node (deflection, slope). A point of the rail is
located by :meth:`Mesh.locate`, which returns its element and local coordinate, so loads and wheels need not
sit on nodes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import ScenarioError

__all__ = ["Mesh", "graded_mesh", "uniform_mesh"]


@dataclass(frozen=True, slots=True, eq=False)
class Mesh:
    """Nodes of a 1-D Hermite mesh [m], increasing; ``x[i]`` is node i."""

    x: np.ndarray

    def __post_init__(self) -> None:
        x = np.ascontiguousarray(self.x, dtype=float)
        if x.ndim != 1 or x.size < 3 or np.any(np.diff(x) <= 0.0):
            raise ScenarioError("mesh: node coordinates must increase, with at least 2 elements")
        x.setflags(write=False)
        object.__setattr__(self, "x", x)

    @property
    def n_nodes(self) -> int:
        return self.x.size

    @property
    def n_dof(self) -> int:
        return 2 * self.x.size

    @property
    def lengths(self) -> np.ndarray:
        return np.diff(self.x)

    def locate(self, r: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Element index and local coordinate xi in [0, 1] of points ``r`` [m] inside the mesh."""
        r = np.asarray(r, dtype=float)
        if np.any(r < self.x[0]) or np.any(r > self.x[-1]):
            raise ScenarioError(
                f"mesh: a point at r = {r.min():g}..{r.max():g} m lies outside the rail domain "
                f"[{self.x[0]:g}, {self.x[-1]:g}] m"
            )
        e = np.clip(np.searchsorted(self.x, r, side="right") - 1, 0, self.x.size - 2)
        xi = (r - self.x[e]) / (self.x[e + 1] - self.x[e])
        return e, xi


def _graded(start: float, stop: float, h0: float, h_max: float, growth: float) -> np.ndarray:
    """Nodes from ``start`` towards ``stop`` (either direction): sizes h0*growth, h0*growth^2, ... below
    ``h_max``, then uniform elements no larger than ``h_max`` to the end."""
    direction = 1.0 if stop > start else -1.0
    span = abs(stop - start)
    grading = []
    h = h0 * growth
    while h < h_max and sum(grading) + h < span:
        grading.append(h)
        h *= growth
    rest = span - sum(grading)
    n = int(np.ceil(rest / h_max - 1e-9)) if rest > 1e-9 else 0
    sizes = np.array(grading + [rest / n] * n)
    return start + direction * np.concatenate(([0.0], np.cumsum(sizes)))


def graded_mesh(
    *,
    front: float,
    back: float,
    fine_size: float,
    coarse_size: float,
    fine_from: float,
    fine_to: float,
    growth: float = 1.25,
) -> Mesh:
    """A moving mesh over [back, front] [m]: uniform ``fine_size`` on [fine_from, fine_to], graded outwards.

    Element sizes grow geometrically by ``growth`` from the fine zone to ``coarse_size`` and stay coarse to
    the ends. The fine zone is clipped to the domain.
    """
    a, b = max(back, fine_from), min(front, fine_to)
    n_fine = max(1, int(np.ceil((b - a) / fine_size - 1e-9)))
    h = (b - a) / n_fine
    fine = np.linspace(a, b, n_fine + 1)
    ahead = _graded(b, front, h, coarse_size, growth)[1:] if front > b + 1e-12 else np.empty(0)
    behind = _graded(a, back, h, coarse_size, growth)[1:][::-1] if back < a - 1e-12 else np.empty(0)
    x = np.concatenate((behind, fine, ahead))
    x[0], x[-1] = back, front  # exact ends (no round-off from the summed sizes)
    return Mesh(x)


def uniform_mesh(start: float, stop: float, size: float) -> Mesh:
    """A uniform mesh over [start, stop] [m] with elements as close to ``size`` [m] as fit exactly."""
    n = max(2, int(np.ceil((stop - start) / size - 1e-9)))
    return Mesh(np.linspace(start, stop, n + 1))
