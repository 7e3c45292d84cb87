"""``run(scenario) -> Result``: lower a scenario to a mesh, a time grid and a solver call, then to a Result."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import ScenarioError
from .longitudinal.profiles import Phase, halt_time, phase_table
from .results.metrics import max_deceleration
from .results.result import Result, to_dataset
from .scenario import Scenario, _train_positions, scenario_to_toml
from .solver.fem import fem_mesh, run_fem_moving_loads
from .solver.history import History
from .solver.mem import TimeGrid, run_mem_moving_loads
from .solver.newmark import Newmark
from .track.mesh import Mesh, graded_mesh
from .train.moving_load import MovingLoad

__all__ = ["run", "moving_mesh", "Layout"]


@dataclass(frozen=True, slots=True)
class Layout:
    """Where the moving domain lies: its ends [m] and the fine zone [m], origin at the leading car or load."""

    back: float
    front: float
    fine_from: float
    fine_to: float


def layout(s: Scenario) -> Layout:
    r = _train_positions(s)
    extent = max(r) - min(r)
    ahead = s.mesh.ahead if s.mesh.ahead is not None else 0.4 * (s.mesh.length - extent)
    front = max(r) + ahead
    return Layout(back=front - s.mesh.length, front=front, fine_from=min(r) - s.mesh.fine_margin,
                  fine_to=max(r) + s.mesh.fine_margin)


def moving_mesh(s: Scenario) -> Mesh:
    """The non-uniform moving mesh of the scenario (fine at every load or wheel, graded to coarse)."""
    lay = layout(s)
    m = s.mesh
    return graded_mesh(front=lay.front, back=lay.back, fine_size=m.fine_size, coarse_size=m.coarse_size,
                       fine_from=lay.fine_from, fine_to=lay.fine_to, growth=m.growth)


def _profile(s: Scenario) -> tuple[np.ndarray, float]:
    """The speed table (with the settling phase before t = 0, so that s(0) = 0) and the run's duration [s]."""
    v0 = s.motion.initial_speed
    settle = s.solver.settle_time
    phases = s.motion.phases if s.motion.kind == "profile" else ()
    pre = (Phase(duration=settle, acceleration=0.0),) if settle > 0 else ()
    table = phase_table(v0, pre + tuple(phases), t_start=-settle, s_start=-v0 * settle)
    if s.solver.end == "halt":
        t_halt = halt_time(table)
        if not math.isfinite(t_halt):
            raise ScenarioError("solver.end = 'halt' but the motion never comes to rest: give a duration in s",
                                key="solver.end")
        duration = t_halt
    else:
        duration = float(s.solver.end)
    return table, duration


def run(scenario: Scenario) -> Result:
    """Run one scenario and return its Result (histories, metrics, status)."""
    from . import __version__

    s = scenario
    cars = s.train.cars
    if not all(isinstance(c, MovingLoad) for c in cars):
        raise ScenarioError(
            f"train.cars.0.model = {cars[0].model!r}: this version of railmem runs 'moving_load' trains; the "
            "sprung mass and railcar models are being built (issues 3-5)", key="train.cars.0.model")
    if s.motion.kind == "braking":
        raise ScenarioError("motion.kind = 'braking' needs railcars (issue 4)", key="motion.kind")
    car = cars[0]
    table, duration = _profile(s)
    grid = TimeGrid.build(dt=s.solver.time_step, settle=s.solver.settle_time, duration=duration,
                          every=s.output.every, snapshot_times=[t for t in s.output.snapshot_times if t <= duration])
    mesh = moving_mesh(s)
    tc = s.track.constants()
    nm = Newmark(beta=s.solver.beta, gamma=s.solver.gamma)
    forces, offsets = np.array(car.forces), np.array(car.positions)
    if s.solver.method == "fem":
        lay = layout(s)
        fm = fem_mesh(table, grid, back=lay.back, front=lay.front, element_size=s.mesh.fine_size,
                      pad=s.solver.fem_pad)
        h = run_fem_moving_loads(tc, fm, forces=forces, offsets=offsets, table=table, grid=grid, r_out=mesh.x,
                                 newmark=nm, end_condition=s.mesh.end_condition)
    else:
        h = run_mem_moving_loads(tc, mesh, forces=forces, offsets=offsets, table=table, grid=grid, newmark=nm,
                                 piecewise=s.solver.method == "mem_piecewise", end_condition=s.mesh.end_condition)
    toml = scenario_to_toml(s)
    n_w = forces.size
    ds = to_dataset(h, wheel_car=np.zeros(n_w, dtype=int), wheel_position=np.arange(1, n_w + 1), n_cars=1,
                    n_couplers=0, scenario_toml=toml, version=__version__)
    return Result(dataset=ds, summary=_summary(h, forces), status=h.status, scenario_toml=toml)


def _summary(h: History, forces: np.ndarray) -> dict:
    """summary.json for a moving-load run: fields about wheels and brakes that do not apply are null."""
    wheels = [
        {"car": 0, "position": i + 1, "static_load_N": float(f), "daf": None, "contact_lost": None,
         "sliding_onset_s": None, "sliding_duration_s": None,
         "max_rail_deflection_m": float(np.max(np.abs(h.rail_at_load[i]))) if h.time.size else None}
        for i, f in enumerate(forces)
    ]
    return {
        "status": h.status.value,
        "method": h.method,
        "braking_time_s": None,
        "braking_distance_m": None,
        "max_deceleration_m_s2": max_deceleration(h.acceleration),
        "daf_max": None,
        "contact_lost": None,
        "wheels": wheels,
        "couplers": [],
        "final_time_s": float(h.time[-1]) if h.time.size else 0.0,
        "final_speed_m_s": float(h.speed[0, -1]) if h.time.size else None,
        "travel_m": float(h.travel[0, -1]) if h.time.size else None,
        "max_rail_deflection_m": float(np.max(np.abs(h.snapshots))) if h.snapshots.size else None,
        "n_dof": h.n_dof,
        "steps": h.steps,
        "wall_time_s": h.wall_time_s,
    }
