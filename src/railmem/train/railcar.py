"""The 15-DOF railcar (thesis section 5.3.1, Eqs. 5.1-5.15; Table 5.1 after Wu et al. 2001): parameters."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .._validate import ScenarioError, check
from ..units import G
from .bodies import VerticalSystem

#: names of the ten vertical DOFs of a railcar, in kernel order (bounce [m], pitch [rad], positive nose-down)
RAILCAR_DOFS = ("car_body", "car_body_pitch", "front_bogie", "rear_bogie", "front_bogie_pitch",
                "rear_bogie_pitch", "wheel_1", "wheel_2", "wheel_3", "wheel_4")

__all__ = ["Railcar"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Railcar:
    """A half railcar: car body (bounce, pitch), two bogies (bounce, pitch), four wheels (bounce, spin).

    Parameters (Table 5.1, preset ``locomotive``; ``passenger`` has car_body_mass = 20 875 kg)
    ----------
    car_body_mass m_c [kg] (23.4e3), car_body_pitch_inertia J_c [kg m^2] (1040e3),
    bogie_mass m_b [kg] (1.52e3), bogie_pitch_inertia J_b [kg m^2] (1.965e3),
    wheel_mass m_w [kg] (0.89e3), wheel_inertia J_w [kg m^2] (92.126),
    secondary_stiffness k_s [N/m] (265e3), secondary_damping c_s [N s/m] (45.1e3),
    primary_stiffness k_p [N/m] (590e3), primary_damping c_p [N s/m] (19.6e3),
    bogie_half_spacing l1 [m] (8.75), wheelbase_half l2 [m] (1.25),
    h1, h2, h3 [m] (0.75, 0.42, 0.20): heights of the longitudinal internal forces (Eqs. 5.2, 5.5),
    coupler_height h4 [m] (0.8): vertical distance between the couplers and the car body's centre of mass
    (Eq. 6.2; not printed in the thesis: couplers at 1.0 m above the rail (EN 15020), car body centre of
    mass about 1.8 m, docs/theory/couplers.md),
    car_length [m] (25): spacing of consecutive cars' centres in a train.
    """

    model: str = "railcar"
    car_body_mass: float = 23.4e3
    car_body_pitch_inertia: float = 1040e3
    bogie_mass: float = 1.52e3
    bogie_pitch_inertia: float = 1.965e3
    wheel_mass: float = 0.89e3
    wheel_inertia: float = 92.126
    secondary_stiffness: float = 265e3
    secondary_damping: float = 45.1e3
    primary_stiffness: float = 590e3
    primary_damping: float = 19.6e3
    bogie_half_spacing: float = 8.75
    wheelbase_half: float = 1.25
    h1: float = 0.75
    h2: float = 0.42
    h3: float = 0.20
    coupler_height: float = 0.8
    car_length: float = 25.0

    def __post_init__(self) -> None:
        for f in ("car_body_mass", "bogie_mass", "wheel_mass"):
            check(self, f, unit="kg", gt=0.0, le=1.0e6)
        for f in ("car_body_pitch_inertia", "bogie_pitch_inertia", "wheel_inertia"):
            check(self, f, unit="kg m^2", gt=0.0, le=1.0e9)
        for f in ("secondary_stiffness", "primary_stiffness"):
            check(self, f, unit="N/m", gt=0.0, le=1.0e10)
        for f in ("secondary_damping", "primary_damping"):
            check(self, f, unit="N s/m", ge=0.0, le=1.0e8)
        check(self, "wheelbase_half", unit="m", gt=0.0, le=10.0)
        check(self, "bogie_half_spacing", unit="m", gt=self.wheelbase_half, le=50.0)
        for f in ("h1", "h2", "h3", "coupler_height"):
            check(self, f, unit="m", ge=0.0, le=5.0)
        check(self, "car_length", unit="m", gt=2.0 * (self.bogie_half_spacing + self.wheelbase_half), le=100.0)

    @property
    def wheel_offsets(self) -> tuple[float, float, float, float]:
        """Positions [m] of wheels 1 (leading) to 4 (trailing) from the car body's centre, positive ahead."""
        l1, l2 = self.bogie_half_spacing, self.wheelbase_half
        return (l1 + l2, l1 - l2, -l1 + l2, -l1 - l2)

    @property
    def total_mass(self) -> float:
        """m_c + 2 m_b + 4 m_w [kg]: the mass of Eq. 5.15 and of the running resistance."""
        return self.car_body_mass + 2.0 * self.bogie_mass + 4.0 * self.wheel_mass

    @property
    def static_wheel_load(self) -> float:
        """Static wheel load [N]: a quarter of the car's weight (the car is symmetric)."""
        return self.total_mass * G / 4.0

    def with_wheel_load(self, wheel_load: float) -> Railcar:
        """The same car with the car-body mass set for a static wheel load W [N]: m_c = 4 W/g - 2 m_b - 4 m_w."""
        return replace(self, car_body_mass=4.0 * wheel_load / G - 2.0 * self.bogie_mass - 4.0 * self.wheel_mass)

    def system(self, x0: float = 0.0, car: int = 0) -> VerticalSystem:
        """Eqs. 5.1-5.10 as M u'' + C u' + K u = g + B F_c (+ the longitudinal terms of :meth:`longitudinal_terms`).

        u = (u_c, theta_c, u_bf, u_br, theta_bf, theta_br, u_w1..u_w4) (RAILCAR_DOFS), pitch positive nose-down
        (the reading of the printed equations, docs/theory/railcar.md). K and C are built from the six
        suspension units, each a spring of extension e = b . u: secondary u_c -/+ l1 theta_c - u_b,
        primary u_b -/+ l2 theta_b - u_w. ``x0`` [m] is the car body's position in the moving frame.
        """
        l1, l2 = self.bogie_half_spacing, self.wheelbase_half
        units = [  # (stiffness, damping, {dof: coefficient})
            (self.secondary_stiffness, self.secondary_damping, {0: 1.0, 1: -l1, 2: -1.0}),
            (self.secondary_stiffness, self.secondary_damping, {0: 1.0, 1: l1, 3: -1.0}),
            (self.primary_stiffness, self.primary_damping, {2: 1.0, 4: -l2, 6: -1.0}),
            (self.primary_stiffness, self.primary_damping, {2: 1.0, 4: l2, 7: -1.0}),
            (self.primary_stiffness, self.primary_damping, {3: 1.0, 5: -l2, 8: -1.0}),
            (self.primary_stiffness, self.primary_damping, {3: 1.0, 5: l2, 9: -1.0}),
        ]
        K = np.zeros((10, 10))
        C = np.zeros((10, 10))
        for k, c, coef in units:
            b = np.zeros(10)
            for i, v in coef.items():
                b[i] = v
            K += k * np.outer(b, b)
            C += c * np.outer(b, b)
        mc, mb, mw = self.car_body_mass, self.bogie_mass, self.wheel_mass
        Jc, Jb = self.car_body_pitch_inertia, self.bogie_pitch_inertia
        M = np.array([mc, Jc, mb, mb, Jb, Jb, mw, mw, mw, mw])
        g = -G * np.array([mc, 0.0, mb, mb, 0.0, 0.0, mw, mw, mw, mw])
        return VerticalSystem(
            M=M, C=C, K=K, g=g, wheel_dof=np.arange(6, 10), wheel_r=x0 + np.array(self.wheel_offsets),
            static_wheel_load=np.full(4, self.static_wheel_load), dof_body=RAILCAR_DOFS,
            wheel_car=np.full(4, car), wheel_position=np.arange(1, 5),
        )

    def coupler_terms(self) -> np.ndarray:
        """Coefficient h_c (10,) of the net coupler force F_cf - F_cr [N] (forward positive) on the right-hand
        side: (h1 - h4) on the car body's pitch (Eq. 6.2)."""
        hc = np.zeros(10)
        hc[1] = self.h1 - self.coupler_height
        return hc

    def longitudinal_terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Coefficients (h_s, h_r, H_f) of the longitudinal terms on the right-hand side of Eqs. 5.2, 5.5, 5.6:
        h_s s'' + h_r F_r + H_f f, with s'' [m/s^2], running resistance F_r [N], adhesion forces f (4,) [N]."""
        h1, h2, h3 = self.h1, self.h2, self.h3
        hs = np.zeros(10)
        hr = np.zeros(10)
        Hf = np.zeros((10, 4))
        hs[1] = -self.car_body_mass * h1
        hr[1] = -h1
        hs[4] = hs[5] = 2.0 * self.wheel_mass * (h2 + h3) + self.bogie_mass * h2
        Hf[4, 0] = Hf[4, 1] = h2 + h3
        Hf[5, 2] = Hf[5, 3] = h2 + h3
        return hs, hr, Hf

    @classmethod
    def preset(cls, name: str) -> Railcar:
        """``locomotive`` (Table 5.1, thesis p. 97) or ``passenger`` (m_c = 20 875 kg, section 6.5)."""
        if name in ("locomotive", "default"):
            return cls()
        if name == "passenger":
            return replace(cls(), car_body_mass=20875.0)
        raise ScenarioError(f"preset = {name!r}: railcar presets are 'locomotive', 'passenger'",
                            key="preset", detail=f"= {name!r}: railcar presets are 'locomotive', 'passenger'")
