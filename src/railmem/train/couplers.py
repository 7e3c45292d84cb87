"""Couplers between railcars (thesis section 6.3, Eqs. 6.24-6.25; Table 6.1 after Chou et al. 2007): parameters."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import check

__all__ = ["Coupler"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Coupler:
    """Spring and damper with slack between car i and car i + 1.

    Parameters (Table 6.1, locomotive - first passenger car)
    ----------
    stiffness : float  [N/m], > 0 (0.605e8; 0.245e8 between passenger cars).
    damping : float    [N s/m], >= 0 (0.605e6; 0.245e6).
    gap : float        slack [m], >= 0 (0.04).
    """

    stiffness: float = 0.605e8
    damping: float = 0.605e6
    gap: float = 0.04

    def __post_init__(self) -> None:
        check(self, "stiffness", unit="N/m", gt=0.0, le=1.0e11)
        check(self, "damping", unit="N s/m", ge=0.0, le=1.0e9)
        check(self, "gap", unit="m", ge=0.0, le=1.0)
