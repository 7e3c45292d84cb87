"""Tangential wheel-rail force: Polach's adhesion model (thesis section 5.3.4, Eqs. 5.20-5.23): parameters."""

from __future__ import annotations

from dataclasses import dataclass

from .._validate import check, check_choice

__all__ = ["Adhesion", "POLACH_TABLE_5_2"]

#: Table 5.2 (thesis p. 97, after Polach 2005): k_A, k_S, mu_0, A, B
POLACH_TABLE_5_2 = {
    "dry": {"k_A": 1.00, "k_S": 0.40, "mu_0": 0.55, "A": 0.40, "B": 0.60},
    "wet": {"k_A": 0.30, "k_S": 0.10, "mu_0": 0.30, "A": 0.40, "B": 0.20},
}


@dataclass(frozen=True, slots=True, kw_only=True)
class Adhesion:
    """Polach's parameters: the rail condition of Table 5.2, or each coefficient given explicitly.

    Parameters
    ----------
    condition : str      "dry" or "wet" (Table 5.2); the coefficients below override it one by one.
    k_A, k_S : float     reduction factors in the adhesion and slip areas [-], in (0, 1].
    mu_0 : float         friction coefficient at zero slip velocity [-], in (0, 1].
    A : float            mu_inf / mu_0 [-], in (0, 1].
    B : float            exponential friction decrease [s/m], >= 0.
    shear_modulus : float  G [Pa] of wheel and rail steel, E / (2 (1 + nu)) = 7.69e10 for E = 2e11, nu = 0.3.
    """

    condition: str = "dry"
    k_A: float | None = None
    k_S: float | None = None
    mu_0: float | None = None
    A: float | None = None
    B: float | None = None
    shear_modulus: float = 2.0e11 / 2.6

    def __post_init__(self) -> None:
        check_choice(self, "condition", ("dry", "wet"))
        for f in ("k_A", "k_S", "mu_0", "A"):
            check(self, f, gt=0.0, le=1.0, allow_none=True)
        check(self, "B", unit="s/m", ge=0.0, le=100.0, allow_none=True)
        check(self, "shear_modulus", unit="Pa", gt=0.0, le=1.0e13)

    def coefficients(self) -> dict[str, float]:
        """k_A, k_S, mu_0, A, B after the explicit overrides of the condition's Table 5.2 values."""
        base = dict(POLACH_TABLE_5_2[self.condition])
        for key in base:
            v = getattr(self, key)
            if v is not None:
                base[key] = float(v)
        return base
