"""``run(scenario) -> Result``: lower a scenario to a mesh, a time grid and a solver call, then to a Result."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import ScenarioError
from .longitudinal.profiles import Phase, halt_time, phase_table
from .results.metrics import daf, exciting_frequency, force_factor, loss_intervals, max_deceleration
from .results.result import Result, to_dataset
from .scenario import Scenario, _train_positions, scenario_to_toml
from .solver.coupled import ContactLaw, run_coupled
from .solver.fem import fem_mesh, run_fem_moving_loads
from .solver.history import History
from .solver.mem import TimeGrid, run_mem_moving_loads
from .solver.newmark import Newmark
from .track.mesh import Mesh, graded_mesh
from .train.moving_load import MovingLoad
from .train.railcar import Railcar

__all__ = ["run", "modes", "moving_mesh", "Layout"]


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
    car = cars[0]
    if isinstance(car, Railcar):
        raise ScenarioError("train.cars.0.model = 'railcar': the 15-DOF railcar is being built (issue 4); this "
                            "version runs 'moving_load' and 'sprung_mass' trains", key="train.cars.0.model")
    if s.motion.kind == "braking":
        raise ScenarioError("motion.kind = 'braking' needs railcars (issue 4)", key="motion.kind")
    table, duration = _profile(s)
    grid = TimeGrid.build(dt=s.solver.time_step, settle=s.solver.settle_time, duration=duration,
                          every=s.output.every, snapshot_times=[t for t in s.output.snapshot_times if t <= duration])
    mesh = moving_mesh(s)
    tc = s.track.constants()
    nm = Newmark(beta=s.solver.beta, gamma=s.solver.gamma)
    fem = s.solver.method == "fem"
    if fem:
        lay = layout(s)
        fm = fem_mesh(table, grid, back=lay.back, front=lay.front, element_size=s.mesh.fine_size,
                      pad=s.solver.fem_pad)
    if isinstance(car, MovingLoad):
        forces, offsets = np.array(car.forces), np.array(car.positions)
        if fem:
            h = run_fem_moving_loads(tc, fm, forces=forces, offsets=offsets, table=table, grid=grid, r_out=mesh.x,
                                     newmark=nm, end_condition=s.mesh.end_condition)
        else:
            h = run_mem_moving_loads(tc, mesh, forces=forces, offsets=offsets, table=table, grid=grid, newmark=nm,
                                     piecewise=s.solver.method == "mem_piecewise",
                                     end_condition=s.mesh.end_condition)
        static = forces
        wheel_car, wheel_pos = np.zeros(forces.size, dtype=int), np.arange(1, forces.size + 1)
        is_train = False
    else:
        train = car.system(r=0.0)
        law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
        irr = (s.irregularity.amplitude, s.irregularity.wavelength) if s.irregularity.active else (0.0, 1.0)
        h = run_coupled(tc, fm if fem else mesh, train, law, table=table, grid=grid, irregularity=irr,
                        scheme=s.solver.scheme, tol=s.solver.contact_tolerance, max_iter=s.solver.max_iterations,
                        newmark=nm, method=s.solver.method, end_condition=s.mesh.end_condition,
                        r_out=mesh.x if fem else None)
        static = train.static_wheel_load
        wheel_car, wheel_pos = train.wheel_car, train.wheel_position
        is_train = True
    toml = scenario_to_toml(s)
    ds = to_dataset(h, wheel_car=wheel_car, wheel_position=wheel_pos, n_cars=1, n_couplers=0, scenario_toml=toml,
                    version=__version__)
    if is_train:
        ds["force_factor"] = (("wheel", "time"), force_factor(h.load_force, static),
                              {"units": "1", "long_name": "force factor (F - W) / W; -1: contact lost"})
        ds["train_displacement"] = (("train_dof", "time"), h.extra["train_dofs"],
                                    {"units": "m", "long_name": "train DOFs (car body, bogie, wheel-set), up"})
        ds = ds.assign_coords(train_dof=("train_dof", list(train.dof_body)))
    return Result(dataset=ds, summary=_summary(h, static, s, is_train), status=h.status, scenario_toml=toml)


def _summary(h: History, static: np.ndarray, s: Scenario, is_train: bool) -> dict:
    """summary.json: fields that do not apply to the model are null."""
    wheels = []
    lost_any = False
    dafs = []
    for i, w in enumerate(static):
        entry = {"car": 0, "position": i + 1, "static_load_N": float(w), "daf": None, "contact_lost": None,
                 "sliding_onset_s": None, "sliding_duration_s": None,
                 "max_rail_deflection_m": float(np.max(np.abs(h.rail_at_load[i]))) if h.time.size else None}
        if is_train and h.time.size:
            f = h.load_force[i]
            intervals = loss_intervals(h.time, f)
            entry.update({"daf": float(daf(f, w)), "contact_lost": bool(intervals), "max_contact_force_N":
                          float(f.max()), "min_contact_force_N": float(f.min()),
                          "contact_loss_intervals_s": [list(iv) for iv in intervals]})
            lost_any |= bool(intervals)
            dafs.append(entry["daf"])
        wheels.append(entry)
    fe = None
    if is_train and s.irregularity.active:
        fe = exciting_frequency(s.motion.initial_speed, s.irregularity.wavelength)
    out = {
        "status": h.status.value,
        "method": h.method,
        "braking_time_s": None,
        "braking_distance_m": None,
        "max_deceleration_m_s2": max_deceleration(h.acceleration),
        "daf_max": max(dafs) if dafs else None,
        "contact_lost": lost_any if is_train and h.time.size else None,
        "wheels": wheels,
        "couplers": [],
        "exciting_frequency_hz": fe,
        "final_time_s": float(h.time[-1]) if h.time.size else 0.0,
        "final_speed_m_s": float(h.speed[0, -1]) if h.time.size else None,
        "travel_m": float(h.travel[0, -1]) if h.time.size else None,
        "max_rail_deflection_m": float(np.max(np.abs(h.snapshots))) if h.snapshots.size else None,
        "n_dof": h.n_dof,
        "steps": h.steps,
        "wall_time_s": h.wall_time_s,
    }
    if h.extra.get("stop_reason"):
        out["stop_reason"] = h.extra["stop_reason"]
    if "contact_iterations" in h.extra:
        out["contact_iterations_per_step"] = h.extra["contact_iterations"] / max(h.steps, 1)
    return out


def modes(scenario: Scenario, max_frequency_hz: float = 100.0) -> list[dict]:
    """Natural frequencies of the linearized train-track system at the initial speed (thesis Eq. 4.8)."""
    from .solver.coupled import static_equilibrium
    from .solver.mem import end_constraints
    from .solver.modes import linearized_modes
    from .track.parts import assemble_parts, constrain

    s = scenario
    car = s.train.cars[0]
    if isinstance(car, Railcar):
        raise ScenarioError("train.cars.0.model = 'railcar': modes of the 15-DOF railcar come with issue 4",
                            key="train.cars.0.model")
    mesh = moving_mesh(s)
    cons = end_constraints(mesh, s.mesh.end_condition)
    parts = constrain(assemble_parts(mesh, s.track.constants()), cons)
    v0 = s.motion.initial_speed
    if isinstance(car, MovingLoad):
        return linearized_modes(parts, mesh, cons, None, np.empty(0), np.empty(0), v0, max_frequency_hz)
    train = car.system(r=0.0)
    law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
    Kc = law.constants(train.static_wheel_load)
    _, _, F = static_equilibrium(parts, mesh, train, law, Kc, train.wheel_r, v0)
    kc = law.stiffness(Kc, law.indentation(Kc, F))
    return linearized_modes(parts, mesh, cons, train, train.wheel_r, kc, v0, max_frequency_hz)
