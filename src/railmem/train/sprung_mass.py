"""The 3-DOF sprung mass (thesis section 2.2.2, Eqs. 2.1-2.3; Table 4.2 after Wu et al. 2001)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import ScenarioError, check
from ..units import G
from .bodies import VerticalSystem

__all__ = ["SprungMass"]


@dataclass(frozen=True, slots=True, kw_only=True)
class SprungMass:
    """Car body m1 on bogie m2 on wheel-set m3, joined by secondary (k1, c1) and primary (k2, c2) suspensions.

    Parameters (Table 4.2, preset ``wu2001``)
    ----------
    car_body_mass : float       m1 [kg], > 0 (5218.75).
    bogie_mass : float          m2 [kg], > 0 (760).
    wheelset_mass : float       m3 [kg], > 0 (890).
    secondary_stiffness : float k1 [N/m], > 0 (1.325e5).
    secondary_damping : float   c1 [N s/m], >= 0 (22.55e3).
    primary_stiffness : float   k2 [N/m], > 0 (5.9e5).
    primary_damping : float     c2 [N s/m], >= 0 (19.6e3).
    """

    model: str = "sprung_mass"
    car_body_mass: float = 5218.75
    bogie_mass: float = 760.0
    wheelset_mass: float = 890.0
    secondary_stiffness: float = 1.325e5
    secondary_damping: float = 22.55e3
    primary_stiffness: float = 5.9e5
    primary_damping: float = 19.6e3

    def __post_init__(self) -> None:
        for f in ("car_body_mass", "bogie_mass", "wheelset_mass"):
            check(self, f, unit="kg", gt=0.0, le=1.0e6)
        for f in ("secondary_stiffness", "primary_stiffness"):
            check(self, f, unit="N/m", gt=0.0, le=1.0e10)
        for f in ("secondary_damping", "primary_damping"):
            check(self, f, unit="N s/m", ge=0.0, le=1.0e8)

    @property
    def total_mass(self) -> float:
        """m1 + m2 + m3 [kg]."""
        return self.car_body_mass + self.bogie_mass + self.wheelset_mass

    @property
    def static_wheel_load(self) -> float:
        """(m1 + m2 + m3) g [N]: the static wheel load of the DAF (thesis section 4.6.1.1)."""
        return self.total_mass * G

    def with_wheel_load(self, wheel_load: float) -> SprungMass:
        """The same train with the car-body mass set for a static wheel load W [N]: m1 = W/g - m2 - m3
        (how the thesis varies the wheel load, Tables 4.4-4.5)."""
        from dataclasses import replace

        return replace(self, car_body_mass=wheel_load / G - self.bogie_mass - self.wheelset_mass)

    def system(self, r: float = 0.0) -> VerticalSystem:
        """Eqs. 2.1-2.3 as M u'' + C u' + K u = g + B F_c, u = (u1, u2, u3) upward [m], wheel at ``r`` [m]."""
        m1, m2, m3 = self.car_body_mass, self.bogie_mass, self.wheelset_mass
        k1, k2, c1, c2 = self.secondary_stiffness, self.primary_stiffness, self.secondary_damping, self.primary_damping
        K = np.array([[k1, -k1, 0.0], [-k1, k1 + k2, -k2], [0.0, -k2, k2]])
        C = np.array([[c1, -c1, 0.0], [-c1, c1 + c2, -c2], [0.0, -c2, c2]])
        return VerticalSystem(
            M=np.array([m1, m2, m3]), C=C, K=K, g=-G * np.array([m1, m2, m3]),
            wheel_dof=np.array([2]), wheel_r=np.array([float(r)]),
            static_wheel_load=np.array([self.static_wheel_load]),
            dof_body=("car_body", "bogie", "wheelset"),
            wheel_car=np.array([0]), wheel_position=np.array([1]),
        )

    @classmethod
    def preset(cls, name: str) -> SprungMass:
        """``wu2001``: Table 4.2 (thesis p. 50, after Wu et al. 2001)."""
        if name in ("wu2001", "default"):
            return cls()
        raise ScenarioError(f"preset = {name!r}: sprung_mass presets are 'wu2001'",
                            key="preset", detail=f"= {name!r}: sprung_mass presets are 'wu2001'")
