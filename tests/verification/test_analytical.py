"""Verification of ``railmem.solver.analytical`` against independent solutions.

The reference for the moving-load solution is an independent brute-force
Fourier inverse (scipy ``quad``) of a symbol built here directly from the
moving-frame ODE, and the modal solution of Eqs. (3.26)-(3.29), which starts
from the fixed-frame Eq. (2.12).
"""

import numpy as np
import pytest
from scipy import integrate, optimize

from railmem.solver.analytical import (
    characteristic_roots,
    critical_speed,
    infinite_beam_steady_state,
    modal_steady_state,
    pasternak_static,
    winkler_static,
)

# Table 3.1 of the thesis; Rayleigh damping (Eq. 3.7) with a1 = 2e-4 s
EI, M, K, KSM = 6.12e6, 60.21, 1.0e7, 8.12e6
A1 = 2.0e-4
TRACK = {"EI": EI, "m": M, "k": K}
DAMP = {"alpha": 4.9e3, "lam": A1 * KSM, "phi": A1}
F = 1.0e3  # 1 kN wheel load (thesis Sec. 3.6)


def ode_coefficients(*, EI, m, k, k_sm=0.0, alpha=0.0, lam=0.0, phi=0.0, speed=0.0):
    """Coefficients c_n of d^n y/dr^n in the moving-frame ODE, written from Eq. (2.12)."""
    v = speed
    return {0: k, 1: -alpha * v, 2: m * v**2 - k_sm, 3: lam * v, 4: EI, 5: -phi * EI * v}


def fourier_inverse(r, load, **params):
    """y(r) = 1/(2 pi) int -F exp(i xi r) / D(xi) dxi, with D(xi) = sum c_n (i xi)^n."""
    coeffs = ode_coefficients(**params)
    k = params["k"]

    def inv_symbol(xi):  # k / D(xi), O(1) so that absolute quad tolerances are meaningful
        return k / sum(c * (1j * xi) ** n for n, c in coeffs.items())

    opts = {"limit": 2000, "epsabs": 1e-12}
    out = []
    for ri in np.atleast_1d(r):
        # D(-xi) = conj D(xi)  =>  integral over R = 2 Re int_0^inf
        if ri == 0.0:
            val = integrate.quad(lambda xi: inv_symbol(xi).real, 0, np.inf, epsrel=1e-12, **opts)[0]
        else:
            re = integrate.quad(lambda xi: inv_symbol(xi).real, 0, np.inf, weight="cos", wvar=abs(ri), **opts)
            im = integrate.quad(lambda xi: inv_symbol(xi).imag, 0, np.inf, weight="sin", wvar=abs(ri), **opts)
            val = re[0] - np.sign(ri) * im[0]
        out.append(-load * val / (np.pi * k))
    return np.array(out)


def rel_err(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


# ---------------------------------------------------------------- static limits
R = np.linspace(-12.0, 12.0, 961)


@pytest.mark.parametrize("damp", [{}, DAMP], ids=["undamped", "damped"])
def test_residue_static_equals_winkler(damp):
    y = infinite_beam_steady_state(R, **TRACK, **damp, speed=0.0, loads=(F,))
    ref = winkler_static(R, load=F, EI=EI, k=K)
    # both exact; residue evaluation error is O(machine eps * root conditioning) ~ 1e-15
    assert rel_err(y, ref) < 1e-9
    assert ref[480] == pytest.approx(-F * (K / (4 * EI)) ** 0.25 / (2 * K), rel=1e-14)


@pytest.mark.parametrize("k_sm", [KSM, 1.0e6, 2.0e8], ids=["table3.1", "weak", "overdamped"])
def test_residue_static_equals_pasternak(k_sm):
    assert (k_sm**2 > 4 * K * EI) == (k_sm == 2.0e8)
    y = infinite_beam_steady_state(R, **TRACK, k_sm=k_sm, speed=0.0, loads=(F,))
    ref = pasternak_static(R, load=F, EI=EI, k=K, k_sm=k_sm)
    assert rel_err(y, ref) < 1e-9  # both exact, see above


def test_pasternak_reduces_to_winkler():
    ref = winkler_static(R, load=F, EI=EI, k=K)
    assert rel_err(pasternak_static(R, load=F, EI=EI, k=K, k_sm=0.0), ref) < 1e-13


@pytest.mark.parametrize("k_sm", [KSM, 2.0e8], ids=["oscillatory", "overdamped"])
def test_pasternak_static_against_fourier_quad(k_sm):
    r = np.array([-7.3, -2.0, -0.4, 0.0, 0.9, 3.1, 6.0])
    ref = fourier_inverse(r, F, **TRACK, k_sm=k_sm)
    y = pasternak_static(r, load=F, EI=EI, k=K, k_sm=k_sm)
    # quad is run to ~1e-13 absolute on an O(1) integrand; 1e-7 leaves ample margin
    assert rel_err(y, ref) < 1e-7


def test_pasternak_continuous_across_regime_boundary():
    ksm_c = 2.0 * np.sqrt(K * EI)
    a = np.sqrt(ksm_c / (2.0 * EI))
    x = np.abs(R)
    limit = -F * (1 + a * x) * np.exp(-a * x) / (4.0 * np.sqrt(K * EI) * a)
    for k_sm in (ksm_c * (1 - 1e-9), ksm_c, ksm_c * (1 + 1e-9)):
        # the solution depends smoothly on k_sm: change O(1e-9) plus rounding in sqrt(b^2)
        assert rel_err(pasternak_static(R, load=F, EI=EI, k=K, k_sm=k_sm), limit) < 1e-6


# ------------------------------------------------------------ moving load, exact
CASES = {
    "table3.1_70": ({**DAMP, "k_sm": KSM}, 70.0),
    "table3.1_reverse": ({**DAMP, "k_sm": KSM}, -70.0),
    "viscous_only_90": ({"alpha": 4.9e3, "k_sm": KSM}, 90.0),
    "shear_damping_only": ({"lam": 5e4, "k_sm": KSM}, 150.0),
    "kelvin_voigt_only": ({"phi": 1e-3}, 120.0),
    "supercritical_damped": ({**DAMP, "alpha": 1e5, "k_sm": KSM}, 1.2 * critical_speed(**TRACK, k_sm=KSM)),
}


@pytest.mark.parametrize("params,speed", CASES.values(), ids=CASES.keys())
def test_residue_against_fourier_quad(params, speed):
    r = np.array([-9.0, -3.3, -1.0, -0.2, 0.0, 0.15, 0.8, 2.5, 6.4])
    ref = fourier_inverse(r, F, **TRACK, **params, speed=speed)
    y = infinite_beam_steady_state(r, **TRACK, **params, speed=speed, loads=(F,))
    # brief asks 1e-4 of peak; measured ~1e-14 (quad epsabs 1e-12 on an O(1) integrand)
    assert rel_err(y, ref) < 1e-8


@pytest.mark.parametrize("params,speed", CASES.values(), ids=CASES.keys())
def test_jump_conditions_at_load(params, speed):
    phi = params.get("phi", 0.0)
    order = 5 if phi * speed != 0 else 4
    eps = 1e-12  # one-sided limits; y^(n+1) * eps is far below the tolerance below
    kw = {**TRACK, **params, "speed": speed, "loads": (F,)}
    for n in range(order):
        left = infinite_beam_steady_state(-eps, derivative=n, **kw)
        right = infinite_beam_steady_state(eps, derivative=n, **kw)
        scale = np.max(np.abs(infinite_beam_steady_state(R, derivative=n, **kw)))
        if n < order - 1:
            expected = 0.0  # y .. y^(order-2) continuous
        elif order == 5:
            expected = F / (phi * EI * speed)  # -phi EI v [y''''] = -F
        else:
            expected = -F / EI  # EI [y'''] = -F
        assert abs(right - left - expected) < 1e-8 * max(scale, abs(expected)), n
    if order == 4:
        # EI y'''' = -F delta - lam v y''' + ...  =>  [y''''] = -lam v [y'''] / EI
        jump4 = infinite_beam_steady_state(eps, derivative=4, **kw) - infinite_beam_steady_state(
            -eps, derivative=4, **kw
        )
        lam = params.get("lam", 0.0)
        assert jump4 == pytest.approx(lam * speed * F / EI**2, rel=1e-7, abs=1e-12 * F / EI)


@pytest.mark.parametrize("params,speed", CASES.values(), ids=CASES.keys())
def test_residue_satisfies_ode_away_from_load(params, speed):
    r = np.concatenate([np.linspace(-8, -0.05, 50), np.linspace(0.05, 8, 50)])
    kw = {**TRACK, **params, "speed": speed, "loads": (F,)}
    terms = [c * infinite_beam_steady_state(r, derivative=n, **kw)
             for n, c in ode_coefficients(**TRACK, **params, speed=speed).items()]
    residual = np.sum(terms, axis=0)
    # cancellation of terms each ~ max|term|; rounding ~1e-15 relative
    assert np.max(np.abs(residual)) < 1e-9 * np.max(np.abs(terms))
    # derivative=1 really is dy/dr (central difference, O(h^2) ~ 1e-8 relative)
    h = 1e-4
    fd = (infinite_beam_steady_state(r + h, **kw) - infinite_beam_steady_state(r - h, **kw)) / (2 * h)
    assert rel_err(fd, infinite_beam_steady_state(r, derivative=1, **kw)) < 1e-6


def test_speed_reversal_mirrors_profile():
    kw = {**TRACK, **DAMP, "k_sm": KSM, "loads": (F,)}
    fwd = infinite_beam_steady_state(R, speed=70.0, **kw)
    assert rel_err(infinite_beam_steady_state(-R, speed=-70.0, **kw), fwd) < 1e-12
    assert rel_err(fwd[::-1], fwd) > 1e-4  # damping makes the profile asymmetric


def test_output_shape_and_scalar():
    y = infinite_beam_steady_state(0.0, **TRACK, speed=30.0)
    assert isinstance(y, float)
    grid = R.reshape(31, 31)
    assert infinite_beam_steady_state(grid, **TRACK, **DAMP, speed=30.0).shape == (31, 31)
    assert isinstance(pasternak_static(1.0, load=F, EI=EI, k=K, k_sm=KSM), float)


# ------------------------------------------------------------ modal solution
@pytest.mark.parametrize("speed", [20.0, 70.0, 90.0])
@pytest.mark.parametrize("damp", [DAMP, {}], ids=["rayleigh", "undamped"])
def test_modal_matches_residue_on_long_beam(speed, damp):
    length, s = 400.0, 200.0
    x = np.linspace(s - 20.0, s + 20.0, 801)
    ym = modal_steady_state(x, s=s, length=length, n_modes=3000, **TRACK, k_sm=KSM, **damp,
                            speed=speed, loads=(F,))
    ya = infinite_beam_steady_state(x - s, **TRACK, k_sm=KSM, **damp, speed=speed, loads=(F,))
    # truncation at xi = 3000 pi / L ~ 24 1/m leaves ~1e-4 of peak; end effects e^{-a 200} ~ 0
    assert rel_err(ym, ya) < 5e-3


def test_modal_superposition_and_acceleration_term():
    kw = {"s": 150.0, "length": 300.0, "n_modes": 1500, **TRACK, "k_sm": KSM, **DAMP, "speed": 70.0}
    x = np.linspace(120.0, 180.0, 301)
    pair = modal_steady_state(x, loads=(F, 2 * F), offsets=(0.0, -3.0), **kw)
    single = modal_steady_state(x, loads=(F,), offsets=(0.0,), **kw) + modal_steady_state(
        x, loads=(2 * F,), offsets=(-3.0,), **kw
    )
    assert rel_err(pair, single) < 1e-12  # pure linear algebra
    braking = modal_steady_state(x, loads=(F,), acceleration=-2.0, **kw)
    base = modal_steady_state(x, loads=(F,), **kw)
    assert 0 < rel_err(braking, base) < 1e-2  # s'' acts like a small extra damping term


# ------------------------------------------------------------ critical speed
def test_critical_speed_is_minimum_phase_speed():
    res = optimize.minimize_scalar(lambda xi: (EI * xi**2 + KSM + K / xi**2) / M, bounds=(0.1, 10),
                                   method="bounded", options={"xatol": 1e-10})
    assert critical_speed(**TRACK, k_sm=KSM) == pytest.approx(np.sqrt(res.fun), rel=1e-9)
    assert res.x == pytest.approx((K / EI) ** 0.25, rel=1e-4)


@pytest.mark.parametrize("factor", [1.0, 1.0 + 1e-9, 1.5, -1.0])
def test_undamped_raises_at_or_above_critical(factor):
    v = factor * critical_speed(**TRACK, k_sm=KSM)
    with pytest.raises(ValueError, match="critical speed"):
        infinite_beam_steady_state(R, **TRACK, k_sm=KSM, speed=v)
    roots, _ = characteristic_roots(**TRACK, k_sm=KSM, speed=abs(v) * (1 + 1e-3))
    assert np.max(np.abs(roots.imag)) < 1e-6  # above v_cr the undamped roots are real


def test_undamped_just_below_critical():
    v_cr = critical_speed(**TRACK, k_sm=KSM)
    xi_cr = (K / EI) ** 0.25
    seps, peaks = [], []
    for delta in (1e-2, 1e-4, 1e-6):
        v = v_cr * (1 - delta)
        roots, _ = characteristic_roots(**TRACK, k_sm=KSM, speed=v)
        right = roots[roots.real > 0]  # the pair p +- i q coalescing at +xi_cr
        assert right.size == 2 and np.allclose(np.abs(right.real), xi_cr, rtol=2 * np.sqrt(delta))
        seps.append(abs(right[0] - right[1]))
        y = infinite_beam_steady_state(R, **TRACK, k_sm=KSM, speed=v, loads=(F,))
        assert np.all(np.isfinite(y))
        assert rel_err(y[::-1], y) < 1e-8  # undamped steady state is symmetric
        peaks.append(np.max(np.abs(y)))
    # the pair separates like sqrt(v_cr - v): 100x closer in delta -> 10x closer roots
    assert seps[1] / seps[0] == pytest.approx(0.1, rel=0.05)
    assert seps[2] / seps[1] == pytest.approx(0.1, rel=0.05)
    assert peaks[0] < peaks[1] < peaks[2]  # response grows towards resonance


# ------------------------------------------------------------ superposition
def test_two_loads_equal_sum_of_single_loads():
    kw = {**TRACK, "k_sm": KSM, **DAMP, "speed": 70.0}
    pair = infinite_beam_steady_state(R, loads=(F, 2.5 * F), offsets=(0.0, -2.5), **kw)
    first = infinite_beam_steady_state(R, loads=(F,), **kw)
    second = infinite_beam_steady_state(R, loads=(2.5 * F,), offsets=(-2.5,), **kw)
    assert rel_err(pair, first + second) < 1e-12  # linear; rounding only
    # an offset load is the centred solution shifted in r
    shifted = 2.5 * infinite_beam_steady_state(R + 2.5, loads=(F,), **kw)
    assert rel_err(second, shifted) < 1e-12
