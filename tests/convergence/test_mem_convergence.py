"""Observed orders of the MEM: 2 in the time step (average-acceleration Newmark), 4 in the element size
(nodal deflections of Hermite cubics), measured against a much finer run or the exact steady state."""

import numpy as np
import pytest

from railmem.longitudinal.profiles import Phase, phase_table
from railmem.solver.analytical import infinite_beam_steady_state
from railmem.solver.mem import (
    TimeGrid,
    end_constraints,
    initial_acceleration,
    load_vector,
    run_mem_moving_loads,
    steady_state,
)
from railmem.track.foundation import Track
from railmem.track.mesh import graded_mesh, uniform_mesh
from railmem.track.parts import assemble_parts, constrain, to_dense

F = 1.0e3
HEAVY = Track(
    bending_stiffness=6.12e6, mass=3675.0, foundation_stiffness=4.27e5, shear_stiffness=0.0, damping_ratio=0.1
)


def slope(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of log y against log x."""
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


# ----------------------------------------------------------------- the start of a run
@pytest.mark.parametrize("end", ["clamped", "free"])
def test_initial_acceleration_satisfies_the_equation_of_motion(end):
    """At the first instant of a braking run, M z'' = P - C z' - K(s', s'') z on the free DOFs.

    With clamped ends this fails with the current src: constrain() zeroes M's rows and columns at the
    fixed DOFs without a unit diagonal, so factor_solve(M) reports a singular pivot, the return value is
    ignored and z'' stays 0 (measured: |z''| = 0 against 8.2e-5 m/s^2 expected). Free ends: exact to
    round-off. The right side is a difference of ~1e3 N terms (P and K z) cancelling to 4.5e-4 N, so the
    floor is the round-off of K z: measured residual 6.4e-11 N = 6e-14 |P|; bound 1e-10 |P|.
    """
    track = Track()
    mesh = graded_mesh(front=20.0, back=-30.0, fine_size=0.25, coarse_size=1.0, fine_from=-5.0, fine_to=5.0)
    cons = end_constraints(mesh, end)
    parts = constrain(assemble_parts(mesh, track.constants()), cons)
    p = load_vector(mesh, np.array([0.0]), np.array([F]))
    v, a = 70.0, -2.0
    z = steady_state(parts, p, v)
    zd = np.zeros_like(z)
    zdd = initial_acceleration(parts, p, z, zd, v, a)
    M, C, K = (to_dense(X) for X in parts.matrices(v, a))
    free = np.setdiff1d(np.arange(mesh.n_dof), [2 * n + c for n, c in cons])
    lhs = (M @ zdd)[free]
    rhs = (p - C @ zd - K @ z)[free]
    assert np.abs(rhs).max() > 0.0  # braking: the steady state at 70 m/s is not in equilibrium at s'' != 0
    assert np.abs(lhs - rhs).max() < 1e-10 * np.abs(p).max()


# ----------------------------------------------------------------- order in dt
DTS = 2e-3 / 2.0 ** np.arange(5)  # 2 ms ... 0.125 ms: four halvings
DT_REF = DTS[-1] / 8.0  # its own error is 1/64 of the finest run's: biases the slope by < 0.01


def dt_errors(track: Track, back: float, front: float, acceleration: float, duration: float, end: str):
    """Max error of the deflection under the load over the run (on a common 2 ms grid), relative to its
    peak, for each dt in DTS against DT_REF."""
    c = track.constants()
    mesh = graded_mesh(front=front, back=back, fine_size=0.25, coarse_size=1.0, fine_from=-5.0, fine_to=5.0)
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=acceleration),))

    def run(dt):
        grid = TimeGrid.build(dt=dt, settle=0.0, duration=duration, every=int(round(2e-3 / dt)),
                              snapshot_times=[duration])
        h = run_mem_moving_loads(c, mesh, forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid,
                                 end_condition=end)
        assert h.status.value == "end_time"
        return h.rail_at_load[0]

    ref = run(DT_REF)
    return np.array([np.abs(run(dt) - ref).max() / np.abs(ref).max() for dt in DTS])


@pytest.mark.parametrize(
    "case,end",
    [("fig3.2b", "clamped"), ("fig3.2b", "free"), ("heavy", "clamped")],
)
def test_time_step_order_is_two(case, end):
    """Braking from the steady state at 70 m/s excites the rail (s'' switches on at t = 0): Fig. 3.2b
    (Table 3.1, 2 m/s^2, 0.25 s) and the heavy beam (10 m/s^2, 0.5 s, 120 m domain).

    Measured slopes: 2.008 (Fig. 3.2b, free ends; per halving 2.00, 2.01, 2.01, 2.01; errors 1.7e-7 ...
    6.4e-10 of the peak, far above round-off), 2.002 (heavy). With clamped ends the current src gives 1.16 and
    1.03: the run starts with z'' = 0 instead of the consistent z'' (see the test above), an O(dt)
    velocity error that average acceleration never damps. With that fixed (measured with a patched src)
    the clamped slopes are 2.008 and 2.002. Bound |slope - 2| < 0.15.
    """
    if case == "fig3.2b":
        e = dt_errors(Track(), -30.0, 20.0, -2.0, 0.25, end)
    else:
        e = dt_errors(HEAVY, -80.0, 40.0, -10.0, 0.5, end)
    assert np.all(np.diff(e) < 0.0), e
    assert slope(DTS, e) == pytest.approx(2.0, abs=0.15)


# ----------------------------------------------------------------- order in h
H_SEQUENCE = np.array([1.0, 0.5, 0.25, 0.125, 0.0625])


def h_errors(track: Track, speed: float) -> np.ndarray:
    """Nodal deflection errors of the MEM steady state on uniform meshes over [-30, 20] m (the load on a
    node), relative to the exact peak."""
    c = track.constants()
    kw = dict(EI=c.EI, m=c.m, k=c.k, k_sm=c.k_sm, alpha=c.alpha, lam=c.lam, phi=c.phi, speed=speed, loads=(F,))
    peak = np.abs(infinite_beam_steady_state(np.linspace(-30.0, 20.0, 5001), **kw)).max()
    errs = []
    for h in H_SEQUENCE:
        mesh = uniform_mesh(-30.0, 20.0, h)
        parts = constrain(assemble_parts(mesh, c), end_constraints(mesh, "clamped"))
        z = steady_state(parts, load_vector(mesh, np.array([0.0]), np.array([F])), speed)
        errs.append(np.abs(z[0::2] - infinite_beam_steady_state(mesh.x, **kw)).max() / peak)
    return np.array(errs)


@pytest.mark.parametrize("speed", [70.0, 300.0])
def test_element_size_order_is_four(speed):
    """Table 3.1 with the Rayleigh alpha and lambda but phi = 0 (see below), 70 and 300 m/s.

    Measured errors, h = 1 ... 0.0625 m: 70 m/s 2.4e-3, 1.6e-4, 1.0e-5, 6.5e-7, 4.0e-8 (per halving
    3.88, 3.97, 3.99, 4.00); 300 m/s 1.9e-3 ... 3.1e-8 (3.95, 3.98, 3.99, 4.00); fitted slope from
    h = 0.5 m: 3.987 and 3.991. Asserted: that slope is 4 +- 0.2 and every halving from h = 0.5 m gains
    > 3.7 (the reference is exact; the 50 m domain's truncation is ~1e-9, below the finest error).

    With phi != 0 (the Rayleigh phi = 2.1e-4 s of Table 3.1) the exact solution has a boundary layer of
    width phi s' behind the load (1.5 cm at 70 m/s): until h resolves it the error does not follow h^4
    (70 m/s: 1.5e-6 at 0.125 m, 1.1e-6 at 0.0625 m); once resolved the upwind interface terms give h^3
    (test_static_and_steady.py).
    """
    t = Track().constants()
    track = Track(viscous_damping=t.alpha, shear_damping=t.lam, internal_damping=0.0)
    e = h_errors(track, speed)
    assert slope(H_SEQUENCE[1:], e[1:]) == pytest.approx(4.0, abs=0.2)
    assert np.all(np.log2(e[1:-1] / e[2:]) > 3.7), np.log2(e[:-1] / e[1:])
