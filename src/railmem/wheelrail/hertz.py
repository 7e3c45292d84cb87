"""Normal wheel-rail contact: nonlinear and linearized Hertz springs (thesis section 2.3, Eqs. 2.4-2.9)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .._validate import check, check_choice

__all__ = ["Contact", "hertz_constant", "linear_hertz_constant"]


def hertz_constant(E: float, nu: float, R_w: float, R_r: float) -> float:
    """K_H [N/m^1.5] of Eq. 2.5: (2/3) sqrt(E^2 sqrt(R_w R_r) / (1 - nu^2)^2)."""
    return 2.0 / 3.0 * math.sqrt(E * E * math.sqrt(R_w * R_r) / (1.0 - nu * nu) ** 2)


def linear_hertz_constant(E: float, nu: float, R_w: float, R_r: float, W: float) -> float:
    """K_L [N/m] of Eq. 2.9 for the static wheel load W [N]: (3 E^2 W sqrt(R_w R_r) / (2 (1 - nu^2)^2))^(1/3)."""
    return (3.0 * E * E * W * math.sqrt(R_w * R_r) / (2.0 * (1.0 - nu * nu) ** 2)) ** (1.0 / 3.0)


@dataclass(frozen=True, slots=True, kw_only=True)
class Contact:
    """Wheel-rail contact parameters.

    Parameters
    ----------
    law : str               "hertz" (Eq. 2.4) or "linear_hertz" (Eq. 2.8).
    wheel_radius : float    R_w [m], > 0 (0.46).
    rail_head_radius : float  R_r [m], > 0 (0.30).
    poisson_ratio : float   nu [-], in [0, 0.5) (0.3).
    youngs_modulus : float  E [Pa], > 0. Not printed in the thesis: 2.0e11 Pa, the steel of a UIC 60 rail,
                            consistent with its EI = 6.12e6 N m^2 and I = 30.55e-6 m^4 (docs/theory/contact.md).
    """

    law: str = "hertz"
    wheel_radius: float = 0.46
    rail_head_radius: float = 0.30
    poisson_ratio: float = 0.3
    youngs_modulus: float = 2.0e11

    def __post_init__(self) -> None:
        check_choice(self, "law", ("hertz", "linear_hertz"))
        check(self, "wheel_radius", unit="m", gt=0.0, le=2.0)
        check(self, "rail_head_radius", unit="m", gt=0.0, le=2.0)
        check(self, "poisson_ratio", ge=0.0, lt=0.5)
        check(self, "youngs_modulus", unit="Pa", gt=0.0, le=1.0e13)

    @property
    def K_H(self) -> float:
        """Nonlinear Hertz constant [N/m^1.5] (Eq. 2.5)."""
        return hertz_constant(self.youngs_modulus, self.poisson_ratio, self.wheel_radius, self.rail_head_radius)

    def K_L(self, wheel_load: float) -> float:
        """Linearized Hertz constant [N/m] at the static wheel load [N] (Eq. 2.9)."""
        return linear_hertz_constant(
            self.youngs_modulus, self.poisson_ratio, self.wheel_radius, self.rail_head_radius, wheel_load
        )
