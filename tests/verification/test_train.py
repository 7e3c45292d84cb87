"""Trains of railcars (thesis chapter 6): couplers with slack, momentum balance, one track for every car."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from railmem import load_scenario, run
from railmem.solver._railcar import coupler_force

K, C, GAP = 0.605e8, 0.605e6, 0.04  # Table 6.1, first coupler


def test_coupler_law_regions():
    """Tension for delta = s_rear - s_front <= 0, nothing inside the gap, compression beyond it."""
    assert coupler_force(K, C, GAP, False, -0.001, 0.0) == pytest.approx(-K * 0.001)
    for d in (1e-9, 0.01, 0.02, GAP):
        assert coupler_force(K, C, GAP, False, d, 0.3) == 0.0
    assert coupler_force(K, C, GAP, False, GAP + 0.002, 0.0) == pytest.approx(K * 0.002)
    # a spring-damper in contact never pulls in compression nor pushes in tension
    assert coupler_force(K, C, GAP, False, GAP + 1e-6, -10.0) == 0.0
    assert coupler_force(K, C, GAP, False, -1e-6, 10.0) == 0.0
    # symmetric slack: free on |delta| <= gap / 2
    assert coupler_force(K, C, GAP, True, 0.019, 0.0) == 0.0
    assert coupler_force(K, C, GAP, True, -0.021, 0.0) == pytest.approx(-K * 0.001)


def test_two_masses_closing_a_gap_match_the_hand_solution():
    """Rear mass m2 at relative speed v closes the gap g, then an undamped coupler spring acts: contact at
    t = g / v, peak force v sqrt(k mu), contact for half a period pi sqrt(mu / k), mu = m1 m2 / (m1 + m2),
    and the masses separate with their speeds exchanged in the centre-of-mass frame (elastic impact)."""
    m1, m2, v = 30000.0, 27475.0, 0.5
    mu = m1 * m2 / (m1 + m2)

    def rhs(t, y):
        s1, s2, v1, v2 = y
        P = coupler_force(K, 0.0, GAP, False, s2 - s1, v2 - v1)
        return [v1, v2, P / m1, -P / m2]

    t_end = GAP / v + np.pi * np.sqrt(mu / K) + 0.05
    ts = np.linspace(0.0, t_end, 200001)
    sol = solve_ivp(rhs, (0, t_end), [0.0, GAP * 1e-9, 0.0, v], t_eval=ts, rtol=1e-11, atol=1e-13, max_step=2e-5)
    P = np.array([coupler_force(K, 0.0, GAP, False, b - a, d - c) for a, b, c, d in sol.y.T])
    on = np.flatnonzero(P > 0)
    assert ts[on[0]] == pytest.approx(GAP / v, rel=1e-3)
    assert P.max() == pytest.approx(v * np.sqrt(K * mu), rel=1e-3)
    assert ts[on[-1]] - ts[on[0]] == pytest.approx(np.pi * np.sqrt(mu / K), rel=2e-3)
    v1, v2 = sol.y[2, -1], sol.y[3, -1]
    assert v1 == pytest.approx(2 * m2 * v / (m1 + m2), rel=1e-6)
    assert v2 == pytest.approx((m2 - m1) * v / (m1 + m2), rel=1e-6)


TWO = {"train": {"cars": [{"preset": "locomotive"}, {"preset": "passenger"}]},
       "motion": {"braking_torque": 13.0e3},
       "solver": {"end": 6.0, "settle_time": 0.5}, "output": {"every": 1, "snapshot_times": []}}


@pytest.fixture(scope="module")
def two_cars():
    return run(load_scenario(TWO))


def test_momentum_balance_couplers_cancel(two_cars):
    """Newton's third law: the couplers' forces cancel in the train's momentum, so at every step
    sum_j M_j s''_j = -sum(f) - sum(F_r) holds to round-off (the discrete balance of the kernel)."""
    ds, s = two_cars.dataset, load_scenario(TWO)
    masses = np.array([c.total_mass for c in s.train.cars])
    acc, V = ds.acceleration.values, ds.speed.values
    f = ds.adhesion_force.values
    r = s.resistance
    Fr = masses[:, None] * (r.rolling + r.linear * V + r.aerodynamic * V**2)
    lhs = (masses[:, None] * acc).sum(axis=0)
    rhs = -(f.sum(axis=0) + Fr.sum(axis=0))
    sel = ds.time.values > 1e-9  # from the first braking step (the speed is prescribed while settling)
    assert np.max(np.abs(lhs - rhs)[sel]) < 1e-6 * np.max(np.abs(rhs[sel]))
    assert np.any(np.abs(ds.coupler_force.values) > 1e3)  # the coupler did act


def test_coupler_force_is_zero_inside_the_gap(two_cars):
    ds = two_cars.dataset
    d = ds.travel.values[1] - ds.travel.values[0]
    P = ds.coupler_force.values[0]
    inside = (d > 1e-9) & (d <= GAP - 1e-9)
    assert inside.any() and np.all(P[inside] == 0.0)
    assert np.all(P[d <= 0.0] >= 0.0)  # tension (positive) when the rear car lags
    assert np.all(P[d > GAP] <= 0.0)  # compression beyond the gap


def test_one_car_of_a_train_with_loose_couplers_is_the_single_railcar():
    """With a symmetric 1 m slack the cars do not touch in 1.5 s of braking (they drift 0.3 m apart), and the
    locomotive brakes as the single railcar of chapter 5: the cars share the rail, but 25 m apart their
    deflection bowls do not overlap. Measured: speeds agree to 2.5e-5 m/s,
    the locomotive's wheel loads to 1.3e-3 of the static load (the 95 m and 68.5 m domains are meshed
    differently under the wheels: the difference is the discretisation's, cf. the FEM's 3e-4 for a load
    between two nodes)."""
    cpl = [{"stiffness": K, "damping": C, "gap": 1.0, "slack": "symmetric"}]
    loose = {**TWO, "train": {**TWO["train"], "couplers": cpl},
             "solver": {**TWO["solver"], "end": 1.5}}
    a = run(load_scenario(loose))
    single = {k: v for k, v in loose.items() if k != "train"}
    b = run(load_scenario(single))
    va, vb = a.dataset.speed.values[0], b.dataset.speed.values[0]
    assert np.max(np.abs(va - vb)) < 1e-4
    Fa, Fb = a.dataset.contact_force.values[:4], b.dataset.contact_force.values
    assert np.max(np.abs(Fa - Fb)) < 3e-3 * 73575.0
    assert np.all(a.dataset.coupler_force.values == 0.0)


def test_two_car_mem_matches_fem():
    """Thesis Fig. 6.5: locomotive + passenger car, 25 kN m: rail profiles 0.5 s and 1.0 s after the brakes,
    MEM (95 m domain) vs the fixed-frame FEM within 2 % of the peak. Measured: 2.0e-4 and 1.7e-4."""
    base = {"train": TWO["train"], "motion": {"braking_torque": 25e3}, "solver": {"end": 1.0, "settle_time": 0.5},
            "output": {"every": 50, "snapshot_times": [0.5, 1.0]}}
    m = run(load_scenario(base))
    f = run(load_scenario({**base, "solver": {**base["solver"], "method": "fem"}}))
    for k in range(2):
        a, b = m.dataset.rail_deflection.values[k], f.dataset.rail_deflection.values[k]
        assert np.max(np.abs(a - b)) < 0.02 * np.max(np.abs(a))
        assert np.max(np.abs(a - b)) < 1e-3 * np.max(np.abs(a))
