"""The compiled loops run in chunks of simulated time with progress reports in between: a run in many chunks
is bit-identical to a run in one (moving loads on the MEM and the FEM, the 3-DOF train with either coupling
scheme), also when it diverges part-way, and ``progress(t, speed)`` is called after every chunk."""

import dataclasses

import numpy as np
import pytest

from railmem import load_scenario, run
from railmem.longitudinal.profiles import Phase, motion_at, phase_table
from railmem.simulate import layout, moving_mesh
from railmem.solver.coupled import ContactLaw, run_coupled
from railmem.solver.fem import fem_mesh, run_fem_moving_loads
from railmem.solver.history import History, Status
from railmem.solver.mem import _WARM, TimeGrid, run_mem_moving_loads
from railmem.track.mesh import uniform_mesh

ONE = 100.0  # [s]: longer than any run here, so the whole run is one chunk
LOADS = dict(forces=np.array([1.0e3, 2.0e3]), offsets=np.array([0.0, -3.0]))
FIG32 = "scenarios/ch3_fig3_2b.toml"
FIG45 = "scenarios/ch4_fig4_5.toml"


def assert_identical(a: History, b: History) -> None:
    """Every recorded array and count equal, bit for bit (np.array_equal), and the same status and steps."""
    for f in dataclasses.fields(History):
        if f.name in ("wall_time_s", "extra"):
            continue
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert x.shape == y.shape and np.array_equal(x, y), f.name
        else:
            assert x == y, f.name
    assert a.extra.keys() == b.extra.keys()
    for k, x in a.extra.items():
        if k == "setup_time_s":
            continue
        y = b.extra[k]
        if isinstance(x, np.ndarray):
            assert x.shape == y.shape and np.array_equal(x, y), k
        else:
            assert x == y, k


def braking_table(v0=70.0, decel=2.0, settle=0.0):
    pre = (Phase(duration=settle, acceleration=0.0),) if settle > 0 else ()
    return phase_table(v0, (*pre, Phase(duration=30.0, acceleration=-decel)), t_start=-settle, s_start=-v0 * settle)


@pytest.fixture(scope="module")
def track_and_mesh():
    s = load_scenario(FIG32)
    return s.track.constants(), moving_mesh(s), layout(s)


# ---------------------------------------------------------------------------------------------- moving loads
@pytest.mark.parametrize("piecewise", [False, True])
def test_mem_moving_loads_in_chunks_are_bit_identical(track_and_mesh, piecewise):
    tc, mesh, _ = track_and_mesh
    dt = 5e-4
    table = braking_table(settle=0.05)
    grid = TimeGrid.build(dt=dt, settle=0.05, duration=0.3, every=3, snapshot_times=[0.0, 0.1, 0.15, 0.3])
    kw = dict(**LOADS, table=table, grid=grid, piecewise=piecewise)
    whole = run_mem_moving_loads(tc, mesh, chunk=ONE, **kw)
    assert whole.status is Status.END_TIME and whole.steps == grid.n_steps and whole.time.size == grid.n_records
    # chunks of 13 steps (boundaries off the output grid), of 3 (on it) and of a single step
    for steps in (13, 3, 1):
        assert_identical(whole, run_mem_moving_loads(tc, mesh, chunk=steps * dt, **kw))


def test_fem_moving_loads_in_chunks_are_bit_identical(track_and_mesh):
    tc, mesh, lay = track_and_mesh
    dt = 5e-4
    table = braking_table(settle=0.05)
    grid = TimeGrid.build(dt=dt, settle=0.05, duration=0.3, every=3, snapshot_times=[0.0, 0.1, 0.15, 0.3])
    fm = fem_mesh(table, grid, back=lay.back, front=lay.front, element_size=0.25, pad=10.0)
    kw = dict(**LOADS, table=table, grid=grid, r_out=mesh.x)
    whole = run_fem_moving_loads(tc, fm, chunk=ONE, **kw)
    assert whole.status is Status.END_TIME and whole.snapshots.shape[0] == 4
    for steps in (13, 3, 1):
        assert_identical(whole, run_fem_moving_loads(tc, fm, chunk=steps * dt, **kw))


def test_diverging_moving_loads_in_chunks_stop_at_the_same_step_and_keep_what_they_computed(track_and_mesh):
    """A load so large that the rail runs away (MEM and FEM, deflection beyond 1 m once the speed has grown),
    and loads that leave a too short FEM rail: the same diverged step and records as in one chunk."""
    tc, mesh, lay = track_and_mesh
    dt = 5e-4
    table = phase_table(70.0, (Phase(duration=5.0, acceleration=60.0),), t_start=0.0, s_start=0.0)
    grid = TimeGrid.build(dt=dt, settle=0.0, duration=5.0, every=10, snapshot_times=[0.0, 0.5, 1, 2, 3, 4])
    huge = dict(forces=np.array([2.8e7]), offsets=np.array([0.0]), table=table, grid=grid)
    fm = fem_mesh(table, grid, back=lay.back, front=lay.front, element_size=0.25)
    short = uniform_mesh(-30.0, 600.0, 0.25)
    cases = [
        lambda chunk: run_mem_moving_loads(tc, mesh, chunk=chunk, **huge),
        lambda chunk: run_fem_moving_loads(tc, fm, chunk=chunk, r_out=mesh.x, **huge),
        lambda chunk: run_fem_moving_loads(tc, short, chunk=chunk, r_out=mesh.x, **LOADS, table=table, grid=grid),
    ]
    for case in cases:
        whole = case(ONE)
        assert whole.status is Status.DIVERGED and 0 < whole.steps < grid.n_steps
        assert 0 < whole.time.size < grid.n_records and 0 < whole.snapshots.shape[0] < 6
        assert whole.time[-1] <= grid.t0 + whole.steps * dt and np.all(np.isfinite(whole.snapshots))
        assert_identical(whole, case(0.0123))  # chunks of 25 steps


# ------------------------------------------------------------------------------------------------ 3-DOF train
def coupled(sets, chunk, progress=None, method="mem"):
    """A 3-DOF run of the Fig. 4.5 scenario lowered as simulate.run does, the loop in chunks of ``chunk`` s."""
    s = load_scenario(FIG45, sets)
    settle, dt = s.solver.settle_time, s.solver.time_step
    v0 = s.motion.initial_speed
    table = phase_table(v0, (Phase(duration=settle, acceleration=0.0),) if settle > 0 else (), t_start=-settle,
                        s_start=-v0 * settle)
    grid = TimeGrid.build(dt=dt, settle=settle, duration=float(s.solver.end), every=s.output.every,
                          snapshot_times=s.output.snapshot_times)
    mesh = moving_mesh(s)
    rail = mesh
    if method == "fem":
        lay = layout(s)
        rail = fem_mesh(table, grid, back=lay.back, front=lay.front, element_size=s.mesh.fine_size,
                        pad=s.solver.fem_pad)
    law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
    return run_coupled(s.track.constants(), rail, s.train.cars[0].system(r=0.0), law, table=table, grid=grid,
                       irregularity=(s.irregularity.amplitude, s.irregularity.wavelength),
                       irregularity_ramp=min(s.solver.irregularity_ramp, 0.5 * settle), scheme=s.solver.scheme,
                       tol=s.solver.contact_tolerance, max_iter=s.solver.max_iterations, method=method,
                       r_out=mesh.x if method == "fem" else None, chunk=chunk, progress=progress)


@pytest.mark.parametrize("method", ["mem", "fem"])
@pytest.mark.parametrize("scheme", ["implicit", "explicit"])
def test_coupled_runs_in_chunks_are_bit_identical(scheme, method):
    dt = 2e-4
    sets = [f"solver.scheme={scheme}", f"solver.time_step={dt}", "solver.settle_time=0.04", "solver.end=0.1",
            "solver.irregularity_ramp=0.02", "output.every=2", "output.snapshot_times=[0.0, 0.05, 0.1]"]
    whole = coupled(sets, ONE, method=method)
    assert whole.status is Status.END_TIME and whole.snapshots.shape[0] == 3
    assert whole.extra["contact_iterations"] > whole.steps  # the contact iteration did iterate
    for steps in (13, 2, 1):
        assert_identical(whole, coupled(sets, steps * dt, method=method))


def test_diverging_coupled_run_in_chunks_stops_at_the_same_step_and_keeps_what_it_computed():
    """The explicit iteration allowed 36 iterations fails part-way once the 2 mm irregularity makes the wheel
    jump (step 68 of 5000): status diverged, the records and snapshots before it kept, as in one chunk."""
    sets = ["solver.scheme=explicit", "solver.time_step=2e-4", "solver.settle_time=0", "solver.end=1.0",
            "irregularity.amplitude=2e-3", "solver.max_iterations=36", "output.every=1",
            "output.snapshot_times=[0.0, 0.005, 0.01, 0.02, 0.5]"]
    whole = coupled(sets, ONE)
    assert whole.status is Status.DIVERGED and 1 < whole.steps < 5000
    assert "did not converge" in whole.extra["stop_reason"]
    assert whole.time.size == whole.steps + 1 and 0 < whole.snapshots.shape[0] < 5
    for steps in (5, 1):
        assert_identical(whole, coupled(sets, steps * 2e-4))


# -------------------------------------------------------------------------------------------------- progress
def test_progress_is_called_after_every_chunk_with_increasing_times(track_and_mesh):
    tc, mesh, _ = track_and_mesh
    table = braking_table(settle=0.05)
    grid = TimeGrid.build(dt=5e-4, settle=0.05, duration=0.3, every=3, snapshot_times=[])
    calls = []
    run_mem_moving_loads(tc, mesh, **LOADS, table=table, grid=grid, chunk=0.05,
                         progress=lambda t, v: calls.append((t, v)))
    t = np.array([c[0] for c in calls])
    assert t.size == 7  # 0.35 s in chunks of 0.05 s
    assert np.all(np.diff(t) > 0) and t[0] > grid.t0
    assert t[-1] == pytest.approx(0.3, abs=1e-12)
    assert [c[1] for c in calls] == [motion_at(table, ti)[1] for ti in t]


@pytest.mark.parametrize("source, sets", [
    (FIG32, ["solver.end=1.2", "output.snapshot_times=[]"]),
    (FIG32, ["solver.end=1.2", "solver.method=fem", "output.snapshot_times=[]"]),
    (FIG45, ["solver.end=0.8", "solver.settle_time=0.3", "output.snapshot_times=[]"]),
    (FIG45, ["solver.end=0.8", "solver.settle_time=0.3", "solver.method=fem", "output.snapshot_times=[]"]),
], ids=["mem-load", "fem-load", "3dof", "3dof-fem"])
def test_run_reports_progress_for_moving_loads_fem_and_the_3dof_train(source, sets):
    """simulate.run passes ``progress`` down: called every 0.5 s of simulated time, with the time and speed.
    (The 3-DOF FEM run's compile-time warm-up once put its tiny rail around the travel at the start of the
    settling phase, -21 m here, while its wheel stood at s(0) = 0: forced to run again.)"""
    _WARM.discard(("coupled", "fem"))
    calls = []
    res = run(load_scenario(source, sets), progress=lambda t, v: calls.append((t, v)))
    t = np.array([c[0] for c in calls])
    assert t.size >= 3 and np.all(np.diff(t) > 0)
    assert t[-1] == pytest.approx(res.summary["final_time_s"], abs=1e-9)
    assert calls[-1][1] == pytest.approx(res.summary["final_speed_m_s"], abs=1e-12)


@pytest.mark.parametrize("scheme", ["implicit", "explicit"])
def test_railcar_runs_in_chunks_are_bit_identical(monkeypatch, scheme):
    """A braking railcar (brakes on after 0.1 s of settling) in one chunk and in chunks of 0.02 s and 0.013 s
    (65 steps, rounded to whole multiples of the receptance refresh): every recorded array equal bit for bit."""
    import functools

    import railmem.simulate as sim
    from railmem.solver.railcar import run_railcars

    s = load_scenario(None, ["solver.end=0.3", "solver.settle_time=0.1", f'solver.scheme="{scheme}"',
                             "output.snapshot_times=[0.0, 0.15]", "output.every=7"])
    out = {}
    for chunk in (ONE, 0.02, 0.013):
        monkeypatch.setattr(sim, "run_railcars", functools.partial(run_railcars, chunk=chunk))
        out[chunk] = run(s)
    for chunk in (0.02, 0.013):
        a, b = out[ONE].fields, out[chunk].fields
        for name, (_, x, _) in {**a.variables, **a.coords}.items():
            y = (b.variables | b.coords)[name][1]
            assert x.shape == y.shape and np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), (chunk, name)
        assert out[ONE].summary["steps"] == out[chunk].summary["steps"]
