"""Rail irregularity: smooth or sinusoidal (thesis Eq. 2.7)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validate import check, check_choice

__all__ = ["Irregularity"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Irregularity:
    """Vertical unevenness of the rail head, y_t(x) = a_t sin(2 pi x / lambda_t) (Eq. 2.7).

    Parameters
    ----------
    kind : str          "smooth" or "sinusoidal".
    amplitude : float   a_t [m], in [0, 0.05] (thesis chapter 5: 1.5e-3).
    wavelength : float  lambda_t [m], > 0 (chapter 5: 4.0).
    """

    kind: str = "sinusoidal"
    amplitude: float = 1.5e-3
    wavelength: float = 4.0

    def __post_init__(self) -> None:
        check_choice(self, "kind", ("smooth", "sinusoidal"))
        check(self, "amplitude", unit="m", ge=0.0, le=0.05)
        check(self, "wavelength", unit="m", gt=0.0, le=1.0e4)

    @property
    def active(self) -> bool:
        return self.kind == "sinusoidal" and self.amplitude > 0.0

    def height(self, x: np.ndarray | float) -> np.ndarray:
        """y_t [m] at fixed-frame positions x [m] (zero when smooth)."""
        if not self.active:
            return np.zeros_like(np.asarray(x, dtype=float))
        return self.amplitude * np.sin(2.0 * math.pi * np.asarray(x, dtype=float) / self.wavelength)
