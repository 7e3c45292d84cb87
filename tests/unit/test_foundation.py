"""Track parameters: Table 3.1 defaults, Rayleigh damping (Eq. 3.7) and its frequencies, validation."""

import math
import re

import numpy as np
import pytest

from railmem import ScenarioError
from railmem.track.foundation import Track, default_rayleigh_frequencies, rayleigh_coefficients


def test_table_3_1_defaults():
    t = Track.thesis_table_3_1()
    assert (t.bending_stiffness, t.foundation_stiffness, t.shear_stiffness) == (6.12e6, 1.0e7, 8.12e6)
    assert t.mass == 60.21  # UIC 60, not printed in the thesis


def test_rayleigh_gives_every_wave_the_rayleigh_ratio_and_xi_at_both_frequencies():
    """Eq. 3.7 makes c(kappa) = a0 m + a1 m omega^2 for every free wave, so zeta = xi at omega_1, omega_2."""
    xi = 0.1
    c = Track(damping_ratio=xi).constants()
    w1, w2 = default_rayleigh_frequencies(c.EI, c.m, c.k, c.k_sm)
    for kappa in np.linspace(0.0, 3.0, 13):
        omega = math.sqrt((c.k + c.k_sm * kappa**2 + c.EI * kappa**4) / c.m)
        damping = c.alpha + c.lam * kappa**2 + c.phi * c.EI * kappa**4
        a0, a1 = rayleigh_coefficients(xi, w1, w2)
        assert damping / (2 * c.m * omega) == pytest.approx(a0 / (2 * omega) + a1 * omega / 2, rel=1e-12)
    for w in (w1, w2):
        a0, a1 = rayleigh_coefficients(xi, w1, w2)
        assert a0 / (2 * w) + a1 * w / 2 == pytest.approx(xi, rel=1e-12)


def test_viscous_coefficient_is_the_winkler_damping_ratio():
    """With omega_1 = sqrt(k/m), alpha = 2 xi sqrt(k m) exactly (the classical definition, Koh et al. 2003)."""
    for xi in (0.05, 0.1, 0.3):
        c = Track(damping_ratio=xi).constants()
        assert c.alpha == pytest.approx(2 * xi * math.sqrt(c.k * c.m), rel=1e-12)
        assert c.lam == pytest.approx(c.phi * c.k_sm, rel=1e-12)


def test_explicit_coefficients_and_frequencies():
    c = Track(viscous_damping=3.0e3).constants()
    assert (c.alpha, c.lam, c.phi) == (3.0e3, 0.0, 0.0)
    c = Track(damping_ratio=0.1, rayleigh_frequencies_hz=(10.0, 100.0)).constants()
    a0, a1 = rayleigh_coefficients(0.1, 2 * math.pi * 10, 2 * math.pi * 100)
    assert c.phi == pytest.approx(a1) and c.alpha == pytest.approx(a0 * c.m + a1 * c.k)
    assert Track().constants() == Track(damping_ratio=0.1).constants()  # Table 3.1: xi = 0.1


def test_critical_speed_of_table_3_1():
    c = Track().constants()
    assert Track().critical_speed() == pytest.approx(math.sqrt((2 * math.sqrt(c.k * c.EI) + c.k_sm) / c.m))


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        ({"mass": -1.0}, "mass = -1 kg/m: must be > 0"),
        ({"bending_stiffness": 0.0}, "bending_stiffness = 0 N m^2: must be > 0"),
        ({"damping_ratio": 1.5}, "damping_ratio = 1.5: must be >= 0 and < 1"),
        ({"damping_ratio": 0.1, "viscous_damping": 1.0}, "damping_ratio is given together"),
        ({"rayleigh_frequencies_hz": (50.0, 10.0)}, "rayleigh_frequencies_hz"),
        ({"shear_stiffness": float("nan")}, "must be finite"),
    ],
)
def test_errors_name_the_field(kwargs, fragment):
    with pytest.raises(ScenarioError, match=re.escape(fragment)):
        Track(**kwargs)
