"""``run(scenario) -> Result``: lower a scenario to a mesh, a time grid and a solver call, then to a Result."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validate import ScenarioError
from .longitudinal.profiles import Phase, halt_time, motion_at, phase_table
from .results.metrics import (
    exciting_frequency,
    force_factor,
    lock_intervals,
    loss_intervals,
    max_deceleration,
    sliding_onset,
)
from .results.result import Result, to_fields
from .scenario import Scenario, _train_positions, domain_length, scenario_to_toml
from .solver.coupled import ContactLaw, run_coupled
from .solver.fem import fem_mesh, run_fem_moving_loads
from .solver.history import History, Status
from .solver.mem import TimeGrid, end_constraints, run_mem_moving_loads
from .solver.newmark import Newmark
from .solver.railcar import TrainArrays, combine_systems, run_railcars
from .solver.stability import ExplicitCoupling, explicit_contraction, largest_time_step, required_contraction
from .track.mesh import Mesh, graded_mesh, uniform_mesh
from .track.parts import assemble_parts, constrain
from .train.moving_load import MovingLoad
from .train.railcar import Railcar
from .wheelrail.ellipse import contact_ellipse
from .wheelrail.kalker import c11

__all__ = ["run", "preflight", "modes", "moving_mesh", "Layout", "explicit_coupling", "check_explicit_time_step"]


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
    length = domain_length(s)
    ahead = s.mesh.ahead if s.mesh.ahead is not None else 0.4 * (length - extent)
    front = max(r) + ahead
    return Layout(back=front - length, front=front, fine_from=min(r) - s.mesh.fine_margin,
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


def run(scenario: Scenario, progress=None) -> Result:
    """Run one scenario and return its Result (histories, metrics, status).

    ``progress``: optional callable ``progress(t [s], speed [m/s])`` called after every chunk of simulated
    time the compiled loop runs (0.5 s for moving loads and the 3-DOF train, 5 s for railcars)."""
    from . import __version__

    s = scenario
    cars = s.train.cars
    car = cars[0]
    preflight(s)
    if isinstance(car, Railcar):
        return _run_railcars(s, progress)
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
                                     newmark=nm, end_condition=s.mesh.end_condition, progress=progress)
        else:
            h = run_mem_moving_loads(tc, mesh, forces=forces, offsets=offsets, table=table, grid=grid, newmark=nm,
                                     piecewise=s.solver.method == "mem_piecewise",
                                     end_condition=s.mesh.end_condition, progress=progress)
        static = forces
        wheel_car, wheel_pos = np.zeros(forces.size, dtype=int), np.arange(1, forces.size + 1)
        is_train = False
    else:
        train = car.system(r=0.0)
        law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
        irr = (s.irregularity.amplitude, s.irregularity.wavelength) if s.irregularity.active else (0.0, 1.0)
        h = run_coupled(tc, fm if fem else mesh, train, law, table=table, grid=grid, irregularity=irr,
                        irregularity_ramp=min(s.solver.irregularity_ramp, 0.5 * s.solver.settle_time),
                        scheme=s.solver.scheme, tol=s.solver.contact_tolerance, max_iter=s.solver.max_iterations,
                        newmark=nm, method=s.solver.method, end_condition=s.mesh.end_condition,
                        r_out=mesh.x if fem else None, progress=progress)
        static = train.static_wheel_load
        wheel_car, wheel_pos = train.wheel_car, train.wheel_position
        is_train = True
    if s.solver.end == "halt" and h.status is Status.END_TIME:  # the prescribed profile came to rest
        h.status = Status.HALTED
        h.extra["halt"] = (duration, float(motion_at(table, duration)[0]))
    toml = scenario_to_toml(s)
    fields = to_fields(h, wheel_car=wheel_car, wheel_position=wheel_pos, n_cars=1, n_couplers=0,
                       scenario_toml=toml, version=__version__)
    if is_train:
        fields.add("force_factor", ("wheel", "time"), force_factor(h.load_force, static), "1",
                   "force factor (F - W) / W; -1: contact lost")
        fields.add("train_displacement", ("train_dof", "time"), h.extra["train_dofs"], "m",
                   "train DOFs (car body, bogie, wheel-set), up")
        fields.add_coord("train_dof", ("train_dof",), np.array(list(train.dof_body)))
    return Result(fields=fields, summary=_summary(h, static, s, is_train), status=h.status, scenario_toml=toml)


def preflight(s: Scenario) -> None:
    """The input checks that need the lowered model (mesh, track and train matrices), made by :func:`run`
    before anything is computed (and by ``railmem sweep`` for every case before any runs): a time step the
    explicit contact scheme cannot resolve. Raises ScenarioError."""
    if s.solver.scheme == "explicit" and not isinstance(s.train.cars[0], MovingLoad):
        check_explicit_time_step(s)


#: the explicit scheme is checked with the contact stiffness at this multiple of the static wheel load: the
#: stiffness rises with the load (Hertz: as F^(1/3), 2^(1/3) = 1.26 at twice the static load), and the
#: dynamic loads of the thesis's in-contact cases stay below it (DAF about 1.5)
EXPLICIT_LOAD_FACTOR = 2.0


def explicit_coupling(s: Scenario) -> ExplicitCoupling:
    """What the explicit contact iteration's contraction depends on, for a scenario with wheels on the rail:
    the rail's parts on the run's mesh (a fixed mesh: a uniform one of the same element size over the moving
    domain, the wheels at four points across an element), the frame's speeds, the cars' vertical systems and
    the contact stiffness at EXPLICIT_LOAD_FACTOR times each static wheel load."""
    cars = s.train.cars
    if isinstance(cars[0], Railcar):
        systems = train_arrays(s).systems
    else:
        systems = (cars[0].system(r=0.0),)
    positions = np.concatenate([sy.wheel_r for sy in systems])
    fem = s.solver.method == "fem"
    if fem:  # the receptance over one step reaches a fraction of a metre: the local mesh gives it exactly
        lay = layout(s)
        mesh = uniform_mesh(lay.back, lay.front, s.mesh.fine_size)
        h = float(mesh.lengths[0])
        e, _ = mesh.locate(positions)
        positions = np.array([mesh.x[e] + f * h for f in (0.0, 0.25, 0.5, 0.75)])
        speeds: tuple[tuple[float, float], ...] = ((0.0, 0.0),)
    else:
        mesh = moving_mesh(s)
        positions = positions[None, :]
        v0 = s.motion.initial_speed
        if s.motion.kind == "profile":  # every speed the profile passes through, with its acceleration
            table, _ = _profile(s)
            speeds = tuple((float(v), float(a)) for v, a in table[:, 2:4]) + ((0.0, 0.0),)
        else:  # braking: s'' is not known before the run; its term (m s'' NN1) is ~1e-7 of a0 M here
            speeds = ((v0, 0.0), (0.0, 0.0))
    parts = constrain(assemble_parts(mesh, s.track.constants()), end_constraints(mesh, s.mesh.end_condition))
    law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
    W = np.concatenate([sy.static_wheel_load for sy in systems])
    Kc = law.constants(W)
    kc = law.stiffness(Kc, law.indentation(Kc, EXPLICIT_LOAD_FACTOR * W))
    return ExplicitCoupling(parts=parts, mesh=mesh, positions=positions, speeds=speeds,
                            piecewise=s.solver.method == "mem_piecewise", systems=systems, kc=kc)


def check_explicit_time_step(s: Scenario) -> None:
    """Refuse (ScenarioError on ``solver.time_step``) a time step at which the explicit contact iteration
    cannot converge: its contraction factor rho (contact stiffness at EXPLICIT_LOAD_FACTOR times the static
    wheel load) must not exceed
    :func:`~railmem.solver.stability.required_contraction` (docs/theory/coupling.md)."""
    sv = s.solver
    dt = sv.time_step
    c = explicit_coupling(s)
    nm = Newmark(beta=sv.beta, gamma=sv.gamma)
    limit = required_contraction(sv.contact_tolerance, sv.max_iterations)
    rho = explicit_contraction(c, nm, dt)
    if rho <= limit:
        return
    dt_max, rho_max = largest_time_step(c, nm, limit, dt)
    allowed = (f"allowed solver.time_step <= {dt_max:.2g} s (rho = {_rho(rho_max)} there)"
               if dt_max >= 1.0e-6 and rho_max <= limit else "no time step >= 1e-6 s is allowed")
    detail = (f"= {dt:g} s is too large for solver.scheme = 'explicit': its contact iteration multiplies the error "
              f"by rho = {_rho(rho)} per iteration (contact stiffness at {EXPLICIT_LOAD_FACTOR:g} x the static wheel "
              f"load), and reaching solver.contact_tolerance = {sv.contact_tolerance:g} within "
              f"solver.max_iterations = {sv.max_iterations} needs rho <= {limit:.3g}: {allowed}, "
              "or use solver.scheme = 'implicit' (any time step)")
    raise ScenarioError(f"solver.time_step {detail}", key="solver.time_step", detail=detail)


def _rho(r: float) -> str:
    return f"{r:.3f}" if 0.01 <= r < 10.0 else f"{r:.3g}"


def _wheel_contact(h: History, j: int, static_load: float) -> dict:
    """Contact metrics of wheel j: DAF, extreme forces and loss of contact over every step after the settling
    phase (the kernel's running statistics), and the loss intervals seen in the recorded samples."""
    fmax, fmin, lost = h.extra["contact_stats"][j]
    if not np.isfinite(fmax):  # no step after the settling phase
        return {"daf": None, "contact_lost": None, "max_contact_force_N": None, "min_contact_force_N": None,
                "contact_loss_time_s": None, "contact_loss_intervals_s": []}
    return {"daf": float(fmax / static_load), "contact_lost": bool(lost > 0), "max_contact_force_N": float(fmax),
            "min_contact_force_N": float(fmin), "contact_loss_time_s": float(lost * h.extra["dt"]),
            "contact_loss_intervals_s": [list(iv) for iv in loss_intervals(h.time, h.load_force[j])]}


def _summary(h: History, static: np.ndarray, s: Scenario, is_train: bool) -> dict:
    """summary.json: fields that do not apply to the model are null."""
    halted = h.status.value == "halted"
    wheels = []
    lost_any = False
    dafs = []
    for i, w in enumerate(static):
        entry = {"car": 0, "position": i + 1, "static_load_N": float(w), "daf": None, "contact_lost": None,
                 "sliding_onset_s": None, "sliding_duration_s": None,
                 "max_rail_deflection_m": float(np.max(np.abs(h.rail_at_load[i]))) if h.time.size else None}
        if is_train and h.time.size:
            entry.update(_wheel_contact(h, i, w))
            lost_any |= entry["contact_lost"]
            dafs.append(entry["daf"])
        wheels.append(entry)
    fe = None
    if is_train and s.irregularity.active:
        fe = exciting_frequency(s.motion.initial_speed, s.irregularity.wavelength)
    out = {
        "status": h.status.value,
        "method": h.method,
        "braking_time_s": h.extra["halt"][0] if halted else None,
        "braking_distance_m": h.extra["halt"][1] if halted else None,
        "max_deceleration_m_s2": max_deceleration(h.acceleration),
        "daf_max": max(dafs) if dafs and dafs[0] is not None else None,
        "contact_lost": lost_any if dafs and dafs[0] is not None else None,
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


# ------------------------------------------------------------------------------------------ railcars

#: passenger comfort limit on the spikes of a car's longitudinal acceleration under emergency braking [m/s^2]
#: (thesis section 6.6.4 after Iwnicki 2006, Powell and Palacin 2015): a car jolted forward by coupler
#: compression beyond +3 m/s^2; the braking deceleration itself (about 3 m/s^2 with the irregularity's
#: fluctuation) is reported as max_deceleration_m_s2
COMFORT_LIMIT = 3.0

#: Table 6.1 (Chou et al. 2007): stiffness [N/m], damping [N s/m], gap [m]; locomotive - first car, then others
COUPLER_TABLE_6_1 = ((0.605e8, 0.605e6, 0.04), (0.245e8, 0.245e6, 0.04))


def train_arrays(s: Scenario) -> TrainArrays:
    """Lower the scenario's railcars to the kernel's arrays (positions from the leading car's centre)."""
    cars = s.train.cars
    x0 = np.concatenate(([0.0], -np.cumsum([c.car_length for c in cars[:-1]])))
    systems = tuple(c.system(x0=float(x), car=i) for i, (c, x) in enumerate(zip(cars, x0, strict=True)))
    terms = [c.longitudinal_terms() for c in cars]
    nc = len(cars)
    braking = s.motion.kind == "braking"
    braked = range(nc) if s.motion.braked_cars == "all" else set(s.motion.braked_cars)
    ct = s.contact
    a1, b1 = contact_ellipse(1.0, ct.wheel_radius, ct.rail_head_radius, ct.youngs_modulus, ct.poisson_ratio)
    kappa = s.adhesion.shear_modulus * math.pi * c11(a1, b1, ct.poisson_ratio) * a1 * b1 / 4.0
    adh = s.adhesion.coefficients()
    if s.train.couplers:
        cpl = np.array([[c.stiffness, c.damping, c.gap, float(c.slack == "symmetric")] for c in s.train.couplers])
    else:
        cpl = np.array([(*COUPLER_TABLE_6_1[0 if i == 0 else 1], 0.0) for i in range(nc - 1)]).reshape(-1, 4)
    return TrainArrays(
        systems=systems, hs=np.stack([t[0] for t in terms]), hr=np.stack([t[1] for t in terms]),
        Hf=np.stack([t[2] for t in terms]), hc=np.stack([c.coupler_terms() for c in cars]),
        mass=np.array([c.total_mass for c in cars]), wheel_radius=np.full(4 * nc, ct.wheel_radius),
        wheel_inertia=np.repeat([c.wheel_inertia for c in cars], 4),
        brake_torque=np.array([s.motion.braking_torque if braking and i in braked else 0.0
                               for i in range(nc) for _ in range(4)]),
        kappa=np.full(4 * nc, kappa), adhesion=np.array([adh[k] for k in ("k_A", "k_S", "mu_0", "A", "B")]),
        resistance=np.array(s.resistance.coefficients()), couplers=cpl,
    )


def _run_railcars(s: Scenario, progress=None) -> Result:
    from . import __version__

    if s.motion.kind == "profile":
        raise ScenarioError("motion.kind = 'profile' with railcars: give 'braking' (speed from the dynamics) or "
                            "'constant'", key="motion.kind")
    train = train_arrays(s)
    mesh = moving_mesh(s)
    tc = s.track.constants()
    nm = Newmark(beta=s.solver.beta, gamma=s.solver.gamma)
    law = ContactLaw(s.contact.law, s.contact.K_H, s.contact.K_L)
    irr = (s.irregularity.amplitude, s.irregularity.wavelength) if s.irregularity.active else (0.0, 1.0)
    v0 = s.motion.initial_speed
    end = None if s.solver.end == "halt" else float(s.solver.end)
    settle = s.solver.settle_time
    if s.motion.kind == "constant":  # the speed stays prescribed: the whole run is a settling phase
        if end is None:
            raise ScenarioError("solver.end = 'halt' never ends at constant speed: give a duration in s",
                                key="solver.end")
    fem = s.solver.method == "fem"
    rail = mesh
    if fem:
        lay = layout(s)
        travel = v0 * (settle + (end if end is not None else 0.0))
        if end is None:
            travel = v0 * settle + _braking_distance_bound(s, train)
        rail = uniform_mesh(-v0 * settle + lay.back - s.solver.fem_pad, travel - v0 * settle + lay.front
                            + s.solver.fem_pad, s.mesh.fine_size)
    h = run_railcars(
        tc, rail, train, law, v0=v0, dt=s.solver.time_step,
        settle=settle, end=end, constant_speed=s.motion.kind == "constant",
        stop_speed=s.solver.stop_speed, every=s.output.every, snapshot_times=np.array(s.output.snapshot_times),
        irregularity=irr, irregularity_ramp=min(s.solver.irregularity_ramp, 0.5 * settle), scheme=s.solver.scheme,
        tol=s.solver.contact_tolerance, max_iter=s.solver.max_iterations, passes=s.solver.passes,
        refresh=s.solver.refresh, newmark=nm, method=s.solver.method,
        end_condition=s.mesh.end_condition, r_out=mesh.x if fem else None, max_duration=s.solver.max_duration,
        progress=progress,
    )
    whole = combine_systems(train.systems)
    toml = scenario_to_toml(s)
    fields = to_fields(h, wheel_car=whole.wheel_car, wheel_position=whole.wheel_position, n_cars=train.n_cars,
                       n_couplers=train.n_cars - 1, scenario_toml=toml, version=__version__)
    static = whole.static_wheel_load
    fields.add("force_factor", ("wheel", "time"), force_factor(h.load_force, static), "1",
               "force factor (F - W) / W; -1: contact lost")
    fields.add("train_displacement", ("train_dof", "time"), h.extra["train_dofs"], "m or rad",
               "railcar DOFs, bounce up, pitch nose-down")
    fields.add_coord("train_dof", ("train_dof",), np.array([f"car{c}.{b}" for c in range(train.n_cars)
                                                             for b in train.systems[0].dof_body]))
    return Result(fields=fields, summary=_railcar_summary(h, whole, s), status=h.status, scenario_toml=toml)


def _braking_distance_bound(s: Scenario, train: TrainArrays) -> float:
    """An upper bound [m] of the braking distance for sizing the FEM's rail: the running resistance at rest
    and the weakest braking a wheel can give (locked, at Polach's friction limit mu_0 A) decelerate every car."""
    adh = s.adhesion.coefficients()
    v0 = s.motion.initial_speed
    decel = []
    for c in range(train.n_cars):
        m = train.mass[c]
        tb = train.brake_torque[4 * c : 4 * c + 4]
        w = train.systems[c].static_wheel_load
        brake = sum(min(t / r, 0.5 * adh["mu_0"] * adh["A"] * wl)
                    for t, r, wl in zip(tb, train.wheel_radius[4 * c : 4 * c + 4], w, strict=True))
        m_eff = m + 4 * train.wheel_inertia[4 * c] / train.wheel_radius[0] ** 2
        decel.append((s.resistance.rolling * m + brake) / m_eff)
    a = max(min(decel), 1e-3)
    return 1.2 * v0 * v0 / (2.0 * a) + 50.0


def _railcar_summary(h: History, whole, s: Scenario) -> dict:
    t = h.time
    om = h.extra["wheel_angular_speed"]
    wheels = []
    dafs, lost_any = [], False
    dt_rec = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    for j in range(whole.n_wheels):
        w = float(whole.static_wheel_load[j])
        locked = om[j] <= 0.0
        intervals_locked = lock_intervals(t, locked)
        onset = sliding_onset(t, locked, h.speed[int(whole.wheel_car[j])], s.motion.initial_speed)
        duration = float(np.count_nonzero(locked) * dt_rec) if t.size else 0.0
        contact = _wheel_contact(h, j, w)
        dafs.append(contact["daf"])
        lost_any |= bool(contact["contact_lost"])
        wheels.append({"car": int(whole.wheel_car[j]), "position": int(whole.wheel_position[j]), "static_load_N": w,
                       "daf": contact["daf"], "contact_lost": contact["contact_lost"], "sliding_onset_s": onset,
                       "sliding_duration_s": duration, "lock_intervals_s": intervals_locked,
                       **{k: v for k, v in contact.items() if k not in ("daf", "contact_lost")}})
    P = h.extra["coupler_force"]
    couplers = [{"max_tension_N": float(max(0.0, P[c].max())) if P.shape[1] else 0.0,
                 "max_compression_N": float(max(0.0, -P[c].min())) if P.shape[1] else 0.0}
                for c in range(P.shape[0])]
    halted = h.status.value == "halted"
    after = t >= 0.0
    cars = []
    for c in range(h.speed.shape[0]):
        a = h.acceleration[c, after] if t.size else np.zeros(0)
        pitch = h.extra["train_dofs"][10 * c + 4 : 10 * c + 6, after] if t.size else np.zeros((2, 0))
        cars.append({
            "car": c,
            "max_deceleration_m_s2": float(max(0.0, -a.min())) if a.size else None,
            "max_acceleration_m_s2": float(max(0.0, a.max())) if a.size else None,
            "comfort_limit_exceeded": bool(a.max() > COMFORT_LIMIT) if a.size else None,
            "max_bogie_pitch_rad": float(np.max(np.abs(pitch))) if pitch.size else None,
        })
    out = {
        "status": h.status.value, "method": h.method,
        "braking_time_s": h.extra["halt_time_s"] if halted else None,
        "braking_distance_m": float(h.travel[0, -1]) if halted else None,
        "max_deceleration_m_s2": max_deceleration(h.acceleration[:, t >= 0] if t.size else h.acceleration),
        "daf_max": max(dafs) if dafs and dafs[0] is not None else None,
        "contact_lost": lost_any if dafs and dafs[0] is not None else None,
        "wheels": wheels, "couplers": couplers, "cars": cars,
        "final_time_s": float(t[-1]) if t.size else 0.0,
        "final_speed_m_s": float(h.speed[0, -1]) if t.size else None,
        "travel_m": float(h.travel[0, -1]) if t.size else None,
        "max_rail_deflection_m": float(np.max(np.abs(h.snapshots))) if h.snapshots.size else None,
        "n_dof": h.n_dof, "steps": h.steps, "wall_time_s": h.wall_time_s,
        "contact_iterations_per_step": h.extra["contact_iterations"] / max(h.steps, 1),
    }
    if h.extra.get("stop_reason"):
        out["stop_reason"] = h.extra["stop_reason"]
    return out
