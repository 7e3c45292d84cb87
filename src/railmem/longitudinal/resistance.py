"""Running resistance of a high-speed train (thesis Eq. 5.16, after Yang and Sun 1999/2001)."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import check

__all__ = ["Resistance"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Resistance:
    """Davis form R = c0 + cv s' + ca s'^2 per kg of train [N/kg]; the force is R times the car's mass.

    Parameters (thesis section 5.5)
    ----------
    rolling : float      c0 [N/kg] (1176e-5).
    linear : float       cv [N s/(m kg)] (77.616e-5).
    aerodynamic : float  ca [N s^2/(m^2 kg)] (1.6e-5).
    """

    rolling: float = 1176e-5
    linear: float = 77.616e-5
    aerodynamic: float = 1.6e-5

    def __post_init__(self) -> None:
        check(self, "rolling", unit="N/kg", ge=0.0, le=1.0)
        check(self, "linear", unit="N s/(m kg)", ge=0.0, le=1.0)
        check(self, "aerodynamic", unit="N s^2/(m^2 kg)", ge=0.0, le=1.0)

    def force(self, mass: float, speed: float) -> float:
        """F_r [N] of a car of ``mass`` [kg] at ``speed`` [m/s] (Eq. 5.16)."""
        return mass * (self.rolling + self.linear * speed + self.aerodynamic * speed * speed)

    def coefficients(self) -> tuple[float, float, float]:
        return self.rolling, self.linear, self.aerodynamic
