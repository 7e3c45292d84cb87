"""The 15-DOF railcar (thesis section 5.3.1, Eqs. 5.1-5.15; Table 5.1 after Wu et al. 2001): parameters."""

from __future__ import annotations

from dataclasses import dataclass, replace

from .._validate import ScenarioError, check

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
        for f in ("h1", "h2", "h3"):
            check(self, f, unit="m", ge=0.0, le=5.0)
        check(self, "car_length", unit="m", gt=2.0 * (self.bogie_half_spacing + self.wheelbase_half), le=100.0)

    @property
    def wheel_offsets(self) -> tuple[float, float, float, float]:
        """Positions [m] of wheels 1 (leading) to 4 (trailing) from the car body's centre, positive ahead."""
        l1, l2 = self.bogie_half_spacing, self.wheelbase_half
        return (l1 + l2, l1 - l2, -l1 + l2, -l1 - l2)

    @classmethod
    def preset(cls, name: str) -> Railcar:
        """``locomotive`` (Table 5.1, thesis p. 97) or ``passenger`` (m_c = 20 875 kg, section 6.5)."""
        if name in ("locomotive", "default"):
            return cls()
        if name == "passenger":
            return replace(cls(), car_body_mass=20875.0)
        raise ScenarioError(f"preset = {name!r}: railcar presets are 'locomotive', 'passenger'",
                            key="preset", detail=f"= {name!r}: railcar presets are 'locomotive', 'passenger'")
