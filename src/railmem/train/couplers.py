"""Couplers between railcars (thesis section 6.3, Eqs. 6.24-6.25; Table 6.1 after Chou et al. 2007): parameters."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import check, check_choice

__all__ = ["Coupler"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Coupler:
    """Spring and damper with slack between car i and car i + 1.

    Parameters (Table 6.1, locomotive - first passenger car)
    ----------
    stiffness : float  [N/m], > 0 (0.605e8; 0.245e8 between passenger cars).
    damping : float    [N s/m], >= 0 (0.605e6; 0.245e6).
    gap : float        slack [m], >= 0 (0.04).
    slack : str        "asymmetric" (the thesis's Eqs. 6.24-6.25 as read in docs/theory/couplers.md: taut at the
                       start, tension as soon as the rear car lags, compression once it has closed the gap) or
                       "symmetric" (the gap centred: free while |s_rear - s_front| <= gap / 2).
    """

    stiffness: float = 0.605e8
    damping: float = 0.605e6
    gap: float = 0.04
    slack: str = "asymmetric"

    def __post_init__(self) -> None:
        check_choice(self, "slack", ("asymmetric", "symmetric"))
        check(self, "stiffness", unit="N/m", gt=0.0, le=1.0e11)
        check(self, "damping", unit="N s/m", ge=0.0, le=1.0e9)
        check(self, "gap", unit="m", ge=0.0, le=1.0)
