"""The MEM against exact solutions: static point loads, the constant-speed steady state, and the
consistency of the internal-damping (phi) term, which needs the upwind interface terms.

References: winkler_static / pasternak_static (closed forms), infinite_beam_steady_state (residue theorem,
exact to ~1e-12, tests/verification/test_analytical.py) and modal_steady_state (Eqs. 3.26-3.29, a series
whose truncation error is measured below).
"""

import dataclasses

import numpy as np
import pytest

from railmem.longitudinal.profiles import Phase, phase_table
from railmem.solver.analytical import (
    infinite_beam_steady_state,
    modal_steady_state,
    pasternak_static,
    winkler_static,
)
from railmem.solver.mem import TimeGrid, end_constraints, load_vector, run_mem_moving_loads, sample, steady_state
from railmem.track.foundation import Track
from railmem.track.mesh import Mesh, graded_mesh, uniform_mesh
from railmem.track.parts import assemble_parts, constrain

F = 1.0e3  # 1 kN, thesis section 3.6
TABLE_3_1 = Track()


def thesis_mesh(back: float = -30.0, front: float = 20.0) -> Mesh:
    """The MEM mesh of thesis section 3.6: 50 m, 0.25 m within 5 m of the load, graded to 1 m."""
    return graded_mesh(front=front, back=back, fine_size=0.25, coarse_size=1.0, fine_from=-5.0, fine_to=5.0)


def inside(mesh: Mesh, n: int = 2001) -> np.ndarray:
    """n points spanning the mesh (its end nodes may differ from the nominal ends by rounding)."""
    return np.linspace(mesh.x[0], mesh.x[-1], n)


def analytical_kw(track: Track) -> dict:
    c = track.constants()
    return dict(EI=c.EI, m=c.m, k=c.k, k_sm=c.k_sm, alpha=c.alpha, lam=c.lam, phi=c.phi)


def mem_steady(track: Track, mesh: Mesh, speed: float, *, end: str = "clamped", upwind: bool = True) -> np.ndarray:
    parts = constrain(assemble_parts(mesh, track.constants(), upwind_jumps=upwind), end_constraints(mesh, end))
    return steady_state(parts, load_vector(mesh, np.array([0.0]), np.array([F])), speed)


def rel(y: np.ndarray, ref: np.ndarray, peak: float | None = None) -> float:
    return float(np.abs(y - ref).max() / (np.abs(ref).max() if peak is None else peak))


# ----------------------------------------------------------------- static
@pytest.mark.parametrize("foundation", ["winkler", "pasternak"])
def test_static_point_load(foundation):
    """Speed 0: MEM steady state = Hetenyi's Winkler / the Pasternak closed form.

    Measured (max over 2001 points, relative to the peak): Winkler 9.8e-6, Pasternak 1.9e-5 (nodes alone:
    6.7e-6, 1.0e-5): the Hermite-cubic error on the 0.25-1 m mesh; the references are exact. Bound 1e-4
    (5x the measured error), inside the required 0.5 %.
    """
    if foundation == "winkler":
        track = Track(shear_stiffness=0.0)
        exact = lambda r: winkler_static(r, load=F, EI=track.bending_stiffness, k=track.foundation_stiffness)  # noqa: E731
    else:
        track = TABLE_3_1
        exact = lambda r: pasternak_static(  # noqa: E731
            r, load=F, EI=track.bending_stiffness, k=track.foundation_stiffness, k_sm=track.shear_stiffness
        )
    mesh = thesis_mesh()
    z = mem_steady(track, mesh, 0.0)
    r = inside(mesh)
    ref = exact(r)
    assert rel(sample(mesh, z, r), ref) < 1e-4
    assert rel(z[0::2], exact(mesh.x), np.abs(ref).max()) < 1e-4
    # the peak itself, under the load (downward: negative)
    i0 = int(np.argmin(np.abs(mesh.x)))
    assert mesh.x[i0] == pytest.approx(0.0, abs=1e-12)
    assert z[2 * i0] == pytest.approx(float(exact(0.0)), rel=1e-4)
    assert z[2 * i0] < 0.0


# ----------------------------------------------------------------- constant speed, time-stepped
SPEEDS = (20.0, 70.0, 90.0)


@pytest.fixture(scope="module")
def constant_speed_runs():
    """run_mem_moving_loads at constant speed, Table 3.1, dt = 0.5 ms, 1 s, thesis mesh."""
    mesh = thesis_mesh()
    grid = TimeGrid.build(dt=5e-4, settle=0.0, duration=1.0, every=1, snapshot_times=[0.0, 1.0])
    runs = {}
    for v in SPEEDS:
        table = phase_table(v, (Phase(duration=10.0, acceleration=0.0),))
        runs[v] = run_mem_moving_loads(
            TABLE_3_1.constants(), mesh, forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid
        )
    return mesh, runs


@pytest.mark.parametrize("v", SPEEDS)
def test_constant_speed_equals_residue_solution(constant_speed_runs, v):
    """Deflection at t = 1 s vs the exact residue solution. Measured (relative to the peak, on 3001 points):
    2.0e-5 (20 m/s), 2.3e-5 (70), 3.1e-5 (90); at the nodes 1.0e-5, 7.9e-6, 7.9e-6. Bound 2e-4 (the
    required 1 % is 50x looser); the reference is exact to ~1e-12."""
    mesh, runs = constant_speed_runs
    h = runs[v]
    assert h.status.value == "end_time"
    r = inside(mesh, 3001)
    ref = infinite_beam_steady_state(r, **analytical_kw(TABLE_3_1), speed=v, loads=(F,))
    assert rel(sample(mesh, h.extra["snapshot_dofs"][-1], r), ref) < 2e-4
    assert rel(h.snapshots[-1], infinite_beam_steady_state(mesh.x, **analytical_kw(TABLE_3_1), speed=v,
                                                           loads=(F,)), np.abs(ref).max()) < 2e-4


@pytest.mark.parametrize("v", SPEEDS)
def test_constant_speed_equals_modal_solution(constant_speed_runs, v):
    """The same against the modal series (Eqs. 3.26-3.29) on a 400 m simply supported span, load at
    mid-span, 8000 modes. The series' own truncation error, measured against the residue solution, is
    1.9e-6 / 8.3e-7 / 6.1e-7 (4000 modes: 1.6e-5); MEM vs modal measured 1.1e-5 at the nodes. Bound 2e-4."""
    mesh, runs = constant_speed_runs
    L = 400.0
    ref = modal_steady_state(
        L / 2 + mesh.x, s=L / 2, length=L, n_modes=8000, **analytical_kw(TABLE_3_1), speed=v, loads=(F,)
    )
    exact = infinite_beam_steady_state(mesh.x, **analytical_kw(TABLE_3_1), speed=v, loads=(F,))
    assert rel(ref, exact) < 1e-5  # the reference is what we think it is
    assert rel(runs[v].snapshots[-1], ref) < 2e-4


@pytest.mark.parametrize("v", SPEEDS)
def test_constant_speed_run_has_no_transient(constant_speed_runs, v):
    """Started from the discrete steady state, the run stays there: the deflection under the load moves
    by 1.3e-12 relative at most (measured; round-off of 2000 steps); bound 1e-6."""
    mesh, runs = constant_speed_runs
    h = runs[v]
    y = h.rail_at_load[0]
    assert y.size == 2001
    assert np.abs(y - y[0]).max() < 1e-6 * abs(y[0])
    assert rel(h.snapshots[-1], h.snapshots[0]) < 1e-6


# ----------------------------------------------------------------- internal damping: the consistency proof
PHI_TRACK = Track(viscous_damping=4.9e3, internal_damping=1e-3)
H_SEQUENCE = (0.5, 0.25, 0.125, 0.0625)


@pytest.fixture(scope="module")
def phi_refinement():
    """Nodal errors (relative to the exact peak) of the steady state on uniform meshes, upwind and plain."""
    out = {}
    for v in (300.0, 400.0):
        kw = analytical_kw(PHI_TRACK)
        peak = np.abs(infinite_beam_steady_state(np.linspace(-30, 20, 5001), **kw, speed=v, loads=(F,))).max()
        for upwind in (True, False):
            errs = []
            for h in H_SEQUENCE:
                mesh = uniform_mesh(-30.0, 20.0, h)
                z = mem_steady(PHI_TRACK, mesh, v, upwind=upwind)
                ref = infinite_beam_steady_state(mesh.x, **kw, speed=v, loads=(F,))
                errs.append(rel(z[0::2], ref, peak))
            out[v, upwind] = np.array(errs)
    return out


@pytest.mark.parametrize("v", [300.0, 400.0])
def test_upwind_jumps_converge_to_exact_solution(phi_refinement, v):
    """phi = 1e-3 s at 300-400 m/s (boundary layer of width phi v = 0.3-0.4 m behind the load).

    Measured errors, h = 0.5 / 0.25 / 0.125 / 0.0625 m: 300 m/s 1.2e-3, 1.9e-4, 2.5e-5, 3.3e-6;
    400 m/s 1.3e-3, 1.6e-4, 2.2e-5, 2.9e-6: order 2.9-3.0 (h^3, not the h^4 of phi = 0: the upwind flux
    of the fifth-order term costs one order). Asserted: order > 2.5 on each of the last two halvings,
    and the finest error < 1e-5.
    """
    e = phi_refinement[v, True]
    orders = np.log2(e[:-1] / e[1:])
    assert np.all(orders[1:] > 2.5), orders
    assert e[-1] < 1e-5


@pytest.mark.parametrize("v", [300.0, 400.0])
def test_plain_element_integral_converges_to_a_wrong_answer(phi_refinement, v):
    """Without the interface terms, the printed Eq. 3.5 (∫N_rr^T N_rrr element by element) is
    inconsistent for C1 elements: the error stalls. Measured, h = 0.5 ... 0.0625 m: 300 m/s 4.5e-2,
    5.2e-2, 5.39e-2, 5.39e-2; 400 m/s 8.0e-2, 9.7e-2, 9.68e-2, 9.67e-2 (5.4 % and 9.7 % of the peak,
    unchanged at h = 0.03125). Asserted: > 4 % on every mesh from 0.25 m, the last two within 2 %
    of each other, and > 1000x the upwind error on the finest mesh."""
    e = phi_refinement[v, False]
    assert np.all(e[1:] > 0.04), e
    assert abs(e[-1] / e[-2] - 1.0) < 0.02, e
    assert e[-1] > 1000.0 * phi_refinement[v, True][-1]


# ----------------------------------------------------------------- end conditions
def fig_3_2b_run(mesh: Mesh, end: str):
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=-2.0),))
    grid = TimeGrid.build(dt=5e-4, settle=0.0, duration=1.0, every=1, snapshot_times=[1.0])
    return run_mem_moving_loads(
        TABLE_3_1.constants(), mesh, forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid,
        end_condition=end,
    )


def test_end_condition_does_not_matter_on_the_default_domain():
    """Clamped vs free ends on 50 m, Table 3.1: the steady state at 70 m/s differs by 4.7e-9 of the peak
    and the decelerating run (Fig. 3.2b) at 1 s by 4.8e-9 (measured; the bowl decays like exp(-r) with
    r = 20-30 m to the ends). Bound 1e-6, far below the MEM's own error (~1e-5)."""
    mesh = thesis_mesh()
    zc, zf = mem_steady(TABLE_3_1, mesh, 70.0, end="clamped"), mem_steady(TABLE_3_1, mesh, 70.0, end="free")
    assert rel(zf[0::2], zc[0::2]) < 1e-6
    hc, hf = fig_3_2b_run(mesh, "clamped"), fig_3_2b_run(mesh, "free")
    assert hc.status.value == hf.status.value == "end_time"
    assert rel(hf.snapshots[-1], hc.snapshots[-1]) < 1e-6


def test_end_condition_matters_on_a_too_short_domain():
    """On 7 m (-4 to 3 m) the ends are inside the bowl: clamped and free differ by 11.6 % of the peak
    (steady, 70 m/s) and 11.7 % (run at 1 s), measured. Asserted > 5 %: the comparison above can tell."""
    mesh = thesis_mesh(back=-4.0, front=3.0)
    zc, zf = mem_steady(TABLE_3_1, mesh, 70.0, end="clamped"), mem_steady(TABLE_3_1, mesh, 70.0, end="free")
    assert rel(zf[0::2], zc[0::2]) > 0.05
    hc, hf = fig_3_2b_run(mesh, "clamped"), fig_3_2b_run(mesh, "free")
    assert rel(hf.snapshots[-1], hc.snapshots[-1]) > 0.05


def test_winkler_track_is_a_pasternak_track_with_zero_shear():
    """Guard for the Winkler case above: shear_stiffness = 0 really removes the shear layer (the two
    static answers differ by 23 % of the peak, measured)."""
    mesh = thesis_mesh()
    zw = mem_steady(Track(shear_stiffness=0.0), mesh, 0.0)
    zp = mem_steady(TABLE_3_1, mesh, 0.0)
    assert rel(zw[0::2], zp[0::2]) > 0.1
    assert dataclasses.replace(TABLE_3_1, shear_stiffness=0.0).constants().k_sm == 0.0
