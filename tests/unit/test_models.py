"""Train, contact and adhesion models against the thesis's equations and independent closed forms."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from railmem.train.railcar import Railcar
from railmem.train.sprung_mass import SprungMass
from railmem.wheelrail._laws import polach_adhesion, polach_adhesion_dw
from railmem.wheelrail.ellipse import contact_ellipse
from railmem.wheelrail.hertz import Contact, hertz_constant
from railmem.wheelrail.kalker import KALKER_C11_AB, KALKER_C11_BA, c11
from railmem.wheelrail.polach import Adhesion

SHARED = Path(__file__).resolve().parents[3] / "shared" / "data" / "kalker_c11_c22.csv"


def test_railcar_matrices_are_eqs_5_1_to_5_10_term_by_term():
    car = Railcar()
    sysm = car.system()
    rng = np.random.default_rng(1)
    u, ud = rng.normal(size=10), rng.normal(size=10)
    uc, tc, ubf, ubr, tbf, tbr, w1, w2, w3, w4 = u
    l1, l2, ks, kp = car.bogie_half_spacing, car.wheelbase_half, car.secondary_stiffness, car.primary_stiffness
    # the stiffness rows of Eqs. 5.1-5.10 written out as printed
    expected = np.array([
        ks * (2 * uc - ubr - ubf),
        ks * l1 * (ubf + 2 * l1 * tc - ubr),
        ks * (ubf + l1 * tc - uc) + kp * (2 * ubf - w2 - w1),
        ks * (ubr - l1 * tc - uc) + kp * (2 * ubr - w4 - w3),
        kp * l2 * (w1 + 2 * l2 * tbf - w2),
        kp * l2 * (w3 + 2 * l2 * tbr - w4),
        kp * (w1 + l2 * tbf - ubf),
        kp * (w2 - l2 * tbf - ubf),
        kp * (w3 + l2 * tbr - ubr),
        kp * (w4 - l2 * tbr - ubr),
    ])
    assert sysm.K @ u == pytest.approx(expected, rel=1e-12)
    assert sysm.C @ ud == pytest.approx(_damped(car, ud), rel=1e-12)
    hs, hr, Hf = car.longitudinal_terms()
    assert hs[1] == -car.car_body_mass * car.h1 and hr[1] == -car.h1  # Eq. 5.2, moved to the right-hand side
    assert hs[4] == hs[5] == 2 * car.wheel_mass * (car.h2 + car.h3) + car.bogie_mass * car.h2  # Eqs. 5.5-5.6
    assert Hf[4, :2].tolist() == [car.h2 + car.h3] * 2 and Hf[5, 2:].tolist() == [car.h2 + car.h3] * 2
    assert car.coupler_terms()[1] == car.h1 - car.coupler_height  # Eq. 6.2
    assert sysm.static_wheel_load[0] == pytest.approx(30000 * 9.81 / 4)
    assert car.wheel_offsets == (10.0, 7.5, -7.5, -10.0)


def _damped(car, ud):
    uc, tc, ubf, ubr, tbf, tbr, w1, w2, w3, w4 = ud
    l1, l2, cs, cp = car.bogie_half_spacing, car.wheelbase_half, car.secondary_damping, car.primary_damping
    return np.array([
        cs * (2 * uc - ubr - ubf), cs * l1 * (ubf + 2 * l1 * tc - ubr),
        cs * (ubf + l1 * tc - uc) + cp * (2 * ubf - w2 - w1), cs * (ubr - l1 * tc - uc) + cp * (2 * ubr - w4 - w3),
        cp * l2 * (w1 + 2 * l2 * tbf - w2), cp * l2 * (w3 + 2 * l2 * tbr - w4),
        cp * (w1 + l2 * tbf - ubf), cp * (w2 - l2 * tbf - ubf), cp * (w3 + l2 * tbr - ubr), cp * (w4 - l2 * tbr - ubr),
    ])


def test_sprung_mass_is_eqs_2_1_to_2_3():
    t = SprungMass()
    s = t.system()
    u = np.array([0.3, -0.2, 0.1])
    k1, k2 = t.secondary_stiffness, t.primary_stiffness
    assert s.K @ u == pytest.approx([k1 * (u[0] - u[1]), k2 * (u[1] - u[2]) - k1 * (u[0] - u[1]),
                                     -k2 * (u[1] - u[2])])
    assert t.static_wheel_load == pytest.approx((5218.75 + 760 + 890) * 9.81)
    assert t.with_wheel_load(55e3).static_wheel_load == pytest.approx(55e3)
    assert Railcar().with_wheel_load(69e3).static_wheel_load == pytest.approx(69e3)


def test_hertz_constant_of_eq_2_5():
    c = Contact()
    assert c.K_H == pytest.approx(2 / 3 * math.sqrt(2e11**2 * math.sqrt(0.46 * 0.30) / (1 - 0.09) ** 2))
    assert c.K_H == pytest.approx(8.93e10, rel=1e-3)
    W = 67.38e3
    assert c.K_L(W) == pytest.approx((3 * 2e11**2 * W * math.sqrt(0.46 * 0.3) / (2 * 0.91**2)) ** (1 / 3))
    # the linearised spring of Eq. 2.9 is the tangent of Eq. 2.4 at the static load: dF/dd = 1.5 W / d
    d = (W / c.K_H) ** (2 / 3)
    assert c.K_L(W) == pytest.approx(1.5 * W / d, rel=1e-12)
    assert hertz_constant(2e11, 0.3, 0.46, 0.30) == c.K_H


def test_contact_ellipse_limits_and_scaling():
    E, nu = 2e11, 0.3
    # crossed cylinders of equal radius R = a sphere of radius R on a flat: a = (3 P R / (4 E*))^(1/3)
    a, b = contact_ellipse(1e4, 0.5, 0.5, E, nu)
    Es = E / (2 * (1 - nu * nu))
    assert a == pytest.approx(b) and a == pytest.approx((3 * 1e4 * 0.5 / (4 * Es)) ** (1 / 3), rel=1e-9)
    # nearly equal radii approach the circle continuously
    a2, b2 = contact_ellipse(1e4, 0.5, 0.4999, E, nu)
    assert a2 == pytest.approx(a, rel=1e-3) and b2 == pytest.approx(a, rel=1e-3)
    # the shape does not depend on the load, the size grows as P^(1/3)
    a1, b1 = contact_ellipse(1.0, 0.46, 0.30, E, nu)
    aP, bP = contact_ellipse(73575.0, 0.46, 0.30, E, nu)
    assert aP / a1 == pytest.approx(73575.0 ** (1 / 3), rel=1e-9) and bP / aP == pytest.approx(b1 / a1)
    assert aP > bP  # the long axis lies along the larger radius (the rolling direction)
    assert (aP * 1e3, bP * 1e3) == pytest.approx((6.571, 4.943), abs=1e-3)


@pytest.mark.parametrize("m", [0.0, 1e-9, 0.1, 0.43, 0.5, 0.9, 0.999, 1 - 1e-9])
def test_elliptic_integrals_equal_scipy(m):
    from scipy.special import ellipe, ellipk

    from railmem.wheelrail.ellipse import elliptic_ke

    k, e = elliptic_ke(m)
    assert k == pytest.approx(ellipk(m), rel=1e-14) and e == pytest.approx(ellipe(m), rel=1e-14)


def test_kalker_table_is_the_shared_reference():
    if not SHARED.exists():
        pytest.skip("shared/data is not beside this clone")
    rows = [r for r in csv.reader(line for line in SHARED.read_text().splitlines() if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    ab = [[float(x) for x in r[2:5]] for r in data if r[0] == "a/b"]
    ba = [[float(x) for x in r[2:5]] for r in data if r[0] == "b/a"]
    assert header[:5] == ["case", "g", "C11_nu0", "C11_nu025", "C11_nu05"]
    assert np.array_equal(np.array(ab), KALKER_C11_AB) and np.array_equal(np.array(ba), KALKER_C11_BA)


def test_c11_interpolation():
    assert c11(1.0, 1.0, 0.25) == pytest.approx(4.12)
    assert c11(1.0, 1.0, 0.3) == pytest.approx(4.12 + 0.2 * (5.20 - 4.12))
    a, b = contact_ellipse(73575.0, 0.46, 0.30, 2e11, 0.3)
    assert c11(a, b, 0.3) == pytest.approx(4.656, abs=2e-3)
    with pytest.raises(ValueError):
        c11(1.0, 0.01, 0.3)


def test_polach_is_odd_bounded_and_its_slope_is_exact():
    kappa, F, V = 5200.0, 73575.0, 70.0
    prm = Adhesion().coefficients()
    args = (prm["k_A"], prm["k_S"], prm["mu_0"], prm["A"], prm["B"], kappa)
    for w in (1e-4, 1e-2, 0.3, 2.0, 20.0):
        f = polach_adhesion(F, V, w, *args)
        assert polach_adhesion(F, V, -w, *args) == -f
        assert 0.0 < f <= prm["mu_0"] * F
        h = 1e-6 * max(w, 1e-3)
        num = (polach_adhesion(F, V, w + h, *args) - polach_adhesion(F, V, w - h, *args)) / (2 * h)
        assert polach_adhesion_dw(F, V, w, *args)[1] == pytest.approx(num, rel=1e-5)
    assert polach_adhesion(0.0, V, 0.3, *args) == 0.0  # no adhesion without contact
    # at large slip the force tends to mu_inf F = A mu_0 F
    assert polach_adhesion(F, V, 1e3, *args) == pytest.approx(prm["A"] * prm["mu_0"] * F, rel=1e-3)


def test_wet_parameters_are_table_5_2():
    assert Adhesion(condition="wet").coefficients() == {"k_A": 0.3, "k_S": 0.1, "mu_0": 0.3, "A": 0.4, "B": 0.2}
    assert Adhesion(condition="dry", mu_0=0.5).coefficients()["mu_0"] == 0.5
