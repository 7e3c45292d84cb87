"""Newmark time integration (thesis section 3.3, Eqs. 3.12-3.20)."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import check

__all__ = ["Newmark"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Newmark:
    """Newmark's parameters; the default is the constant average acceleration method (unconditionally stable).

    Parameters
    ----------
    beta : float   [-], in (0, 0.5]; 1/4 = average acceleration, 1/6 = linear acceleration.
    gamma : float  [-], in [0.5, 1]; 1/2 gives no numerical damping (second order).

    Unconditional stability needs beta >= (gamma + 1/2)^2 / 4; smaller beta (the linear acceleration
    method) is allowed but stable only for small enough steps.
    """

    beta: float = 0.25
    gamma: float = 0.5

    def __post_init__(self) -> None:
        check(self, "beta", gt=0.0, le=0.5)
        check(self, "gamma", ge=0.5, le=1.0)

    def constants(self, dt: float) -> tuple[float, float, float, float, float, float]:
        """(a0, a1, a2, a3, a4, a5) of Eqs. 3.14-3.20 for the time step ``dt`` [s]."""
        b, g = self.beta, self.gamma
        return 1 / (b * dt * dt), g / (b * dt), 1 / (b * dt), 1 / (2 * b) - 1, g / b - 1, dt * (g / (2 * b) - 1)
