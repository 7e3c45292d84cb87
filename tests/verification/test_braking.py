"""The braked 15-DOF railcar (thesis chapter 5): rigid-body check, schemes, dt convergence, lock rule."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from railmem import load_scenario, run

BASE = {"solver": {"scheme": "implicit", "time_step": 2e-4, "settle_time": 0.5}, "output": {"every": 10,
        "snapshot_times": []}}


def scenario(**sections):
    data = {k: dict(v) for k, v in BASE.items()}
    for k, v in sections.items():
        data.setdefault(k, {}).update(v)
    return load_scenario(data)


def test_rigid_body_braking_time_on_a_smooth_rail():
    """Torque well below adhesion on a smooth rail: the braking time is the solution of
    (M + 4 J_w / R^2) s'' = -4 T_b / R - F_r(s') (the issue's check), to 0.5 %.

    Measured: 60.4552 s vs 60.4554 s, 2.6e-6 relative (the rolling wheels' creep makes the rest)."""
    T = 4.0e3
    s = scenario(irregularity={"kind": "smooth"}, motion={"braking_torque": T})
    res = run(s)
    assert res.summary["status"] == "halted"
    car, r = s.train.cars[0], s.contact.wheel_radius
    M = car.total_mass
    Meff = M + 4 * car.wheel_inertia / r**2
    c = s.resistance

    def rhs(t, y):
        v = y[0]
        return [-(4 * T / r + M * (c.rolling + c.linear * v + c.aerodynamic * v * v)) / Meff]

    stop = lambda t, y: y[0] - s.solver.stop_speed  # noqa: E731
    stop.terminal = True
    ode = solve_ivp(rhs, (0, 1000), [s.motion.initial_speed], events=stop, rtol=1e-10, atol=1e-10)
    t_ref = ode.t_events[0][0]
    assert res.summary["braking_time_s"] == pytest.approx(t_ref, rel=5e-3)
    assert all(w["sliding_onset_s"] is None and w["sliding_duration_s"] == 0.0 for w in res.summary["wheels"])


def test_implicit_and_explicit_schemes_agree():
    """2 s of braking at 11 kN m, dt = 2e-4 s: both schemes converge the contact forces to the same
    discrete solution (tolerance 1e-8 of the static load), so histories agree to round-off-level noise."""
    sec = {"motion": {"braking_torque": 11e3}, "solver": {"end": 2.0, "contact_tolerance": 1e-9}}
    a = run(scenario(**sec))
    b = run(scenario(**{**sec, "solver": {**sec["solver"], "scheme": "explicit"}}))
    Fa, Fb = a.dataset.contact_force.values, b.dataset.contact_force.values
    assert np.max(np.abs(Fa - Fb)) < 1e-5 * np.max(Fa)
    assert np.max(np.abs(a.dataset.speed.values - b.dataset.speed.values)) < 1e-8


def test_lock_rule_a_locked_wheel_has_adhesion_moment_below_the_brake_torque():
    """While a wheel is locked (angular speed 0) the adhesion moment R f stays <= T_b (static brake)."""
    T = 13.5e3
    res = run(scenario(motion={"braking_torque": T}, solver={"end": 6.0}))
    ds = res.dataset
    om, f = ds.wheel_angular_speed.values, ds.adhesion_force.values
    locked = om <= 0.0
    assert locked.any()
    assert np.all(0.46 * f[locked] <= T * (1 + 1e-9))
    assert np.all(om >= 0.0)  # never spun backwards


def test_sliding_onset_converges_with_the_time_step():
    """Heavy braking (20 kN m, dry): each wheel's lock instant, with dt from 8e-4 to 1e-4 s.

    The spin equation is stiff near the adhesion peak (its time constant falls like the speed); it is
    integrated implicitly (backward Euler with Newton, the brake lock as a complementarity condition), so
    even dt = 8e-4 s locks every wheel within one step of the dt = 1e-4 s instant. Measured: the lock
    instants (1.066, 1.076, 1.180, 1.212 s for wheels 4, 2, 3, 1 at dt = 1e-4 s; thesis Table 5.3: 1.08,
    1.09, 1.20, 1.23 s) move by at most 0.4 ms between step sizes."""
    dts = [8e-4, 4e-4, 2e-4, 1e-4]
    onsets = []
    for dt in dts:
        res = run(scenario(motion={"braking_torque": 20e3}, solver={"end": 2.5, "time_step": dt},
                           output={"every": 1}))
        ds = res.dataset
        t, om = ds.time.values, ds.wheel_angular_speed.values
        onsets.append([t[np.argmax(om[j] <= 0.0)] for j in range(4)])
    onsets = np.array(onsets)
    for dt, row in zip(dts, onsets, strict=True):  # every step size within one of its steps of the finest
        assert np.all(np.abs(row - onsets[-1]) <= dt + 1e-9), (dt, row, onsets[-1])
    # Table 5.3 at 20 kN m: the trailing wheels lock first (4th, then 2nd), the others after
    assert onsets[-1][3] <= onsets[-1][1] < onsets[-1][2] and onsets[-1][1] < onsets[-1][0]


def test_halt_does_not_depend_on_the_stop_speed():
    """Braking time and distance at 11 kN m with stop speeds 0.1 and 0.05 m/s: the last 0.1 m/s at about
    2.7 m/s^2 take 0.04 s and 2 mm, so the time changes by < 0.05 s and the distance by < 0.01 m."""
    a = run(scenario(motion={"braking_torque": 11e3}, solver={"stop_speed": 0.1}, output={"every": 100}))
    b = run(scenario(motion={"braking_torque": 11e3}, solver={"stop_speed": 0.05}, output={"every": 100}))
    assert abs(a.summary["braking_time_s"] - b.summary["braking_time_s"]) < 0.05
    assert abs(a.summary["braking_distance_m"] - b.summary["braking_distance_m"]) < 0.01


def test_lagging_the_longitudinal_terms_one_step_is_harmless():
    """s'' and the adhesion forces enter the track and pitch equations from the previous step (passes = 1);
    repeating each step with the values just found (passes = 2) changes little, at 13.5 kN m (all wheels
    lock). Measured: speeds 5.9e-5 m/s, contact forces 1.2e-3 of the static load, lock instants by at most
    one step (wheels 4, 2, 3, 1 at 2.104, 2.159, 2.769, 2.999 s; thesis Table 5.3: 2.14, 2.20, 2.88, 3.29)."""
    sec = {"motion": {"braking_torque": 13.5e3}, "solver": {"end": 5.0}, "output": {"every": 1}}
    a = run(scenario(**sec))
    b = run(scenario(**{**sec, "solver": {**sec["solver"], "passes": 2}}))
    assert np.max(np.abs(a.dataset.speed.values - b.dataset.speed.values)) < 1e-4
    assert np.max(np.abs(a.dataset.contact_force.values - b.dataset.contact_force.values)) < 5e-3 * 73575.0
    ta, tb = a.dataset.time.values, b.dataset.time.values
    for j in range(4):
        la = ta[np.argmax(a.dataset.wheel_angular_speed.values[j] <= 0)]
        lb = tb[np.argmax(b.dataset.wheel_angular_speed.values[j] <= 0)]
        assert abs(la - lb) <= 2e-4 + 1e-9


def test_railcar_at_constant_speed_on_a_smooth_rail_has_daf_one():
    """Started from the static equilibrium at 70 m/s, a railcar with its brakes off and the speed held stays
    there: every wheel's DAF is 1 to the contact tolerance (1e-9 here) and every step is recorded."""
    res = run(scenario(motion={"kind": "constant"}, irregularity={"kind": "smooth"},
                       solver={"end": 1.0, "contact_tolerance": 1e-9}, output={"every": 10}))
    assert res.dataset.sizes["time"] == 501
    assert np.all(res.dataset.speed.values == 70.0)
    for w in res.summary["wheels"]:
        assert w["daf"] == pytest.approx(1.0, abs=1e-8) and not w["contact_lost"]
