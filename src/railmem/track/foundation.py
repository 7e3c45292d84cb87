"""Rail on a two-parameter visco-elastic foundation (thesis sections 2.4-2.6, Eq. 2.12).

The engineer's names live in :class:`Track`; the kernels use the thesis's symbols, gathered in
:class:`TrackConstants`:

============================  =========  ==================
``Track`` field               symbol     unit
============================  =========  ==================
``bending_stiffness``         EI         N m^2
``mass``                      m          kg/m
``foundation_stiffness``      k          N/m^2
``shear_stiffness``           k_sm       N
``viscous_damping``           alpha      N s/m^2
``shear_damping``             lam        N s
``internal_damping``          phi        s
============================  =========  ==================
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .._validate import ScenarioError, check

__all__ = ["Track", "TrackConstants", "rayleigh_coefficients", "default_rayleigh_frequencies"]


@dataclass(frozen=True, slots=True)
class TrackConstants:
    """The coefficients of Eq. 2.12 in the thesis's symbols (SI units)."""

    EI: float
    m: float
    k: float
    k_sm: float
    alpha: float
    lam: float
    phi: float


def default_rayleigh_frequencies(EI: float, m: float, k: float, k_sm: float) -> tuple[float, float]:
    """The two circular frequencies [rad/s] at which the damping ratio is matched (docs/theory/damping.md).

    omega_1 = sqrt(k/m) is the cut-off frequency of the rail on its foundation (the wave of zero
    wavenumber); omega_2 is the frequency of the free wave whose wavenumber is the characteristic
    wavenumber beta = (k / 4 EI)^(1/4) of the static deflection bowl. With omega_1 = sqrt(k/m) the
    viscous coefficient becomes alpha = 2 xi sqrt(k m), the classical damping ratio of a Winkler layer.
    """
    beta = (k / (4.0 * EI)) ** 0.25
    w1 = math.sqrt(k / m)
    w2 = math.sqrt((k + k_sm * beta**2 + EI * beta**4) / m)
    return w1, w2


def rayleigh_coefficients(xi: float, w1: float, w2: float) -> tuple[float, float]:
    """Rayleigh coefficients (a0 [1/s], a1 [s]) giving damping ratio ``xi`` at ``w1`` and ``w2`` [rad/s].

    Clough and Penzien (1993): a0 = 2 xi w1 w2 / (w1 + w2), a1 = 2 xi / (w1 + w2).
    """
    return 2.0 * xi * w1 * w2 / (w1 + w2), 2.0 * xi / (w1 + w2)


@dataclass(frozen=True, slots=True, kw_only=True)
class Track:
    """Euler-Bernoulli rail on a Winkler + shear-layer foundation with three dampings (Eq. 2.12).

    Parameters
    ----------
    bending_stiffness : float
        EI [N m^2], > 0. Thesis Table 3.1: 6.12e6 (UIC 60).
    mass : float
        m [kg/m], > 0. Not printed in the thesis; UIC 60 (60 E1) is 60.21 kg/m.
    foundation_stiffness : float
        Winkler modulus k [N/m^2], > 0. Table 3.1: 1e7.
    shear_stiffness : float
        Shear-layer parameter k_sm [N], >= 0. Table 3.1: 8.12e6 (Feng and Cook 1983).
    damping_ratio : float or None
        xi [-], in [0, 1): Rayleigh damping (Eqs. 3.6-3.7) gives alpha, phi and lambda.
        Used when none of the three coefficients below is given (default 0.1, Table 3.1).
    viscous_damping, shear_damping, internal_damping : float or None
        alpha [N s/m^2], lambda [N s], phi [s] of Eq. 2.11, given directly instead of a damping ratio.
        Those not given are zero.
    rayleigh_frequencies_hz : tuple of two floats or None
        The frequencies f1 < f2 [Hz] at which ``damping_ratio`` is matched; by default the cut-off
        frequency sqrt(k/m)/2pi and the frequency of the characteristic wave (docs/theory/damping.md).
    """

    bending_stiffness: float = 6.12e6
    mass: float = 60.21
    foundation_stiffness: float = 1.0e7
    shear_stiffness: float = 8.12e6
    damping_ratio: float | None = None
    viscous_damping: float | None = None
    shear_damping: float | None = None
    internal_damping: float | None = None
    rayleigh_frequencies_hz: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        check(self, "bending_stiffness", unit="N m^2", gt=0.0)
        check(self, "mass", unit="kg/m", gt=0.0)
        check(self, "foundation_stiffness", unit="N/m^2", gt=0.0)
        check(self, "shear_stiffness", unit="N", ge=0.0)
        check(self, "damping_ratio", ge=0.0, lt=1.0, allow_none=True)
        check(self, "viscous_damping", unit="N s/m^2", ge=0.0, allow_none=True)
        check(self, "shear_damping", unit="N s", ge=0.0, allow_none=True)
        check(self, "internal_damping", unit="s", ge=0.0, allow_none=True)
        direct = self._direct_given()
        if direct and self.damping_ratio is not None:
            detail = ("is given together with viscous_damping/shear_damping/internal_damping: "
                      "give either the damping ratio or the coefficients")
            raise ScenarioError(f"Track.damping_ratio {detail}", key="damping_ratio", detail=detail)
        f = self.rayleigh_frequencies_hz
        if f is not None:
            for i, fi in enumerate(f):
                check(None, f"rayleigh_frequencies_hz[{i}]", value=fi, unit="Hz", gt=0.0, le=1.0e5)
            if len(f) != 2 or not f[0] < f[1]:
                detail = f"= {list(f)!r}: must be two increasing frequencies f1 < f2 [Hz]"
                raise ScenarioError(f"Track.rayleigh_frequencies_hz {detail}", key="rayleigh_frequencies_hz",
                                    detail=detail)

    def _direct_given(self) -> bool:
        return any(v is not None for v in (self.viscous_damping, self.shear_damping, self.internal_damping))

    @classmethod
    def thesis_table_3_1(cls) -> Track:
        """Table 3.1 (thesis p. 40, after Koh et al. 2003), rail mass of UIC 60."""
        return cls()

    def constants(self) -> TrackConstants:
        """The coefficients of Eq. 2.12; Rayleigh damping by Eq. 3.7 when a damping ratio is used."""
        EI, m, k, k_sm = self.bending_stiffness, self.mass, self.foundation_stiffness, self.shear_stiffness
        if self._direct_given():
            alpha = self.viscous_damping or 0.0
            lam = self.shear_damping or 0.0
            phi = self.internal_damping or 0.0
        else:
            xi = 0.1 if self.damping_ratio is None else self.damping_ratio
            if self.rayleigh_frequencies_hz is None:
                w1, w2 = default_rayleigh_frequencies(EI, m, k, k_sm)
            else:
                w1, w2 = (2.0 * math.pi * f for f in self.rayleigh_frequencies_hz)
            a0, a1 = rayleigh_coefficients(xi, w1, w2)
            alpha, phi, lam = a0 * m + a1 * k, a1, a1 * k_sm  # Eq. 3.7
        return TrackConstants(EI=EI, m=m, k=k, k_sm=k_sm, alpha=alpha, lam=lam, phi=phi)

    def critical_speed(self) -> float:
        """Critical speed [m/s] of the undamped rail, v_cr^2 = (2 sqrt(k EI) + k_sm) / m."""
        c = self.constants()
        return math.sqrt((2.0 * math.sqrt(c.k * c.EI) + c.k_sm) / c.m)
