"""Thesis chapter 6: trains of railcars joined by couplers with slack, braked on the Table 3.1 track.

Every function builds the chapter's scenarios, runs them with :func:`railmem.studies._runner.run_many` and
returns plain data (dicts of numpy arrays, lists, floats); nothing is plotted or written here.

Common set-up (thesis sections 6.5-6.6): the locomotive of Table 5.1 leading, passenger cars behind it (the
locomotive with m_c = 20 875 kg: static wheel loads 73.58 kN and 67.38 kN), the couplers of Table 6.1 (the
law of Eqs. 6.24-6.25 as read in docs/theory/couplers.md: taut at the start, 40 mm of slack on the compression
side, h4 = 0.8 m), 70 m/s, dry contact (Table 5.2), sinusoidal irregularity 1.5 mm / 4 m, the thesis's moving
domains of 95, 120 and 145 m for 2, 3 and 4 cars (68.5 m for the single railcar, as in chapter 5), 0.25 m
elements at the wheels graded to 1 m, dt = 2e-4 s, 1 s of settling at the initial speed (brakes off), then a
constant torque on every wheel of the braked cars. The thesis solves the contact with its explicit scheme;
railmem uses its implicit one (Newton on the contact forces; both converge to the same discrete solution,
docs/theory/coupling.md). The multiple-railcar train of sections 6.6.2-6.6.8 has three cars.

Coupler peaks and car accelerations are taken over the *journey*: from the brakes until every car has slowed
below REST_FRACTION (5 %) of the initial speed, the window in which
:func:`railmem.studies.torques.sliding_wheels` counts sliding. In the stopping phase below it, wheels that slid
re-adhere (Polach's friction rises as the slip velocity falls), the cars' decelerations part, and the slack
closes once more at up to 0.2 m/s: at 10 kN m a 130 kN tension in the last 0.2 s before the halt. Those
whole-run peaks are returned too (``*_whole_run``), not plotted. Coupler forces are positive in tension.

Wheels: arrays with a wheel axis are (car, position 1..4), front to back (1 = leading, 4 = trailing wheel).

``quick=True`` thins the grids (torques: the thesis's critical torques 12.5 and 13.5 kN m of Table 6.2 and
9, 11, 15, 18 kN m), runs the coupler and history studies for ``QUICK_END_S`` after the settling instead of to
the halt, and coarsens the bisections of Table 6.2 to 750 N m. The largest compressions come early (within
0.2-5 s of the brakes): the quick values equal the full runs' on every cell the grids share (Figs. 6.10-6.14,
measured). Some largest tensions come later, when wheels re-adhere as the train slows (wet, 6 kN m: 66 kN at
about 40 s), so quick tensions are lower bounds. Studies that need the whole journey (sliding durations,
Table 6.2) always run to the halt.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..results.metrics import REST_FRACTION
from ..results.result import Result
from ..scenario import Scenario, load_scenario
from ..train.railcar import Railcar
from ._runner import default_workers, run_many
from .scenarios import ThesisCase, sci, values
from .torques import optimal_and_critical_torques, sliding_wheels

__all__ = [
    "SPEED", "SPEEDS", "CAR_COUNTS", "TABLE_6_1", "TABLE_6_3", "GAPS", "QUICK_GAPS", "QUICK_CASES",
    "FIG_TORQUES", "QUICK_TORQUES", "WET_TORQUES", "QUICK_WET_TORQUES", "WHEEL_LOADS", "LOCOMOTIVE_WHEEL_LOAD",
    "BRAKE_CASES", "COMFORT_LIMIT", "QUICK_END_S", "HISTORY_WINDOW_S", "LIMIT_BRACKET", "TRAILING", "LEADING",
    "FIG6_5_TORQUE", "HISTORY_TORQUE", "FIG6_11_TORQUE",
    "train_scenario", "train_metrics", "coupler_sweep", "table6_1", "table6_2", "table6_3", "fig6_5", "fig6_6",
    "fig6_7", "fig6_8", "fig6_9", "fig6_10", "fig6_11", "fig6_12", "fig6_13", "fig6_14", "fig6_15",
    "comfort_limit", "reproduce", "cases",
]

#: initial speed of sections 6.5-6.6.6 [m/s], and the speeds of Fig. 6.14
SPEED = 70.0
SPEEDS = (50.0, 70.0, 90.0)
#: trains of Fig. 6.6 (the locomotive and 1, 2, 3 passenger cars)
CAR_COUNTS = (2, 3, 4)
#: Table 6.1 (Chou et al. 2007): the coupler between the locomotive and the first passenger car, and the others
TABLE_6_1 = ({"stiffness": 0.605e8, "damping": 0.605e6, "gap": 0.04},
             {"stiffness": 0.245e8, "damping": 0.245e6, "gap": 0.04})
#: Table 6.3, cases 1-8: (first coupler stiffness [N/m], its damping [N s/m], passenger couplers' stiffness, damping)
TABLE_6_3 = ((3.90e7, 3.90e5, 1.47e7, 1.47e5), (6.05e7, 6.05e5, 2.45e7, 2.45e5), (8.00e7, 8.00e5, 3.20e7, 3.20e5),
             (10.00e7, 10.00e5, 4.00e7, 4.00e5), (12.00e7, 12.00e5, 4.80e7, 4.80e5),
             (14.00e7, 14.00e5, 5.60e7, 5.60e5), (16.00e7, 16.00e5, 6.40e7, 6.40e5),
             (18.00e7, 18.00e5, 7.20e7, 7.20e5))
#: coupler gaps of Fig. 6.11 [m]: "5 mm to 40 mm" and the special case 0 (the thesis names 5, 20 and 40 mm)
GAPS = (0.0, 0.005, 0.01, 0.02, 0.03, 0.04)
QUICK_GAPS = (0.0, 0.005, 0.02, 0.04)
#: Table 6.3 cases (1-based) run with ``quick``
QUICK_CASES = (1, 2, 4, 6, 8)
#: torque of Fig. 6.5 (MEM vs FEM), of Figs. 6.6-6.8 and of Fig. 6.11 ("the critical torque") [N m]
FIG6_5_TORQUE, HISTORY_TORQUE, FIG6_11_TORQUE = 25.0e3, 13.0e3, 13.0e3
#: torque grids of Figs. 6.9-6.15 [N m] (the thesis's figures print no points)
FIG_TORQUES = tuple(1.0e3 * t for t in (8, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 15, 16, 18, 20))
QUICK_TORQUES = tuple(1.0e3 * t for t in (9, 11, 12.5, 13.5, 15, 18))
#: wet contact brakes lower (thesis: its coupler force peaks at 7.5 kN m)
WET_TORQUES = tuple(1.0e3 * t for t in (4, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 10, 11, 13, 15, 18))
QUICK_WET_TORQUES = tuple(1.0e3 * t for t in (5, 6.5, 7.5, 9, 13))
#: passenger cars' wheel loads of Fig. 6.12 [N]: empty (Tokunaga and Sogabe 2012) and full (Chen and Li 2000)
WHEEL_LOADS = (55.0e3, 69.0e3)
#: the locomotive's wheel load of Fig. 6.12 [N], as the thesis states for it (the preset's is 73.58 kN)
LOCOMOTIVE_WHEEL_LOAD = 75.0e3
#: Fig. 6.15: Case 1, all wheels braked; Case 2, the passenger cars' brakes failed (the locomotive alone brakes);
#: and, not in the thesis, the last car's brakes failed
BRAKE_CASES = {"all cars": "all", "locomotive only": (0,), "last car unbraked": (0, 1)}
#: largest longitudinal acceleration for passengers' comfort under emergency braking [m/s^2] (section 6.6.4)
COMFORT_LIMIT = 3.0
#: recorded time after the settling of the quick coupler and history runs [s]
QUICK_END_S = 10.0
#: window after the brakes [s] over which Fig. 6.6's histories are compared
HISTORY_WINDOW_S = 10.0
#: bisection bracket [N m] of the optimal and critical torques at 70 m/s, dry
LIMIT_BRACKET = (8.5e3, 15.0e3)
#: wheel positions of the thesis's "trailing" and "leading" wheels
TRAILING, LEADING = 4, 1
#: metrics of the runs done in this process, keyed by scenario: figures share cells, each is run once
_CACHE: dict[Scenario, dict[str, Any]] = {}
#: recorded histories (Figs. 6.6-6.8), keyed by scenario
_HISTORIES: dict[Scenario, dict[str, Any]] = {}


# ------------------------------------------------------------------------------------------- scenarios
def _couplers(n_cars: int, couplers: Sequence[Mapping[str, float]] | None) -> list[dict[str, float]]:
    first, rest = TABLE_6_1 if couplers is None else couplers
    return [dict(first if i == 0 else rest) for i in range(n_cars - 1)]


def train_scenario(torque: float, n_cars: int = 3, speed: float = SPEED, condition: str = "dry", *,
                   couplers: Sequence[Mapping[str, float]] | None = None, braked_cars: str | Sequence[int] = "all",
                   passenger_wheel_load: float | None = None, locomotive_wheel_load: float | None = None,
                   method: str = "mem", end: float | str = "halt", every: int = 10,
                   snapshot_times: Sequence[float] = ()) -> Scenario:
    """The chapter-6 case: the locomotive and ``n_cars - 1`` passenger cars at ``speed`` [m/s], ``torque``
    [N m] on every wheel of ``braked_cars``.

    ``couplers`` = (first coupler, the others), each {stiffness, damping, gap} (default Table 6.1). Wheel loads
    [N] set the car-body masses (m_c = 4 W/g - 2 m_b - 4 m_w, :meth:`Railcar.with_wheel_load`). ``n_cars`` = 1
    is the single railcar of chapter 5 (68.5 m domain). ``end``: "halt" or a duration after the settling [s].
    """
    cars: list[dict[str, Any]] = [{"model": "railcar", "preset": "locomotive"}]
    cars += [{"model": "railcar", "preset": "passenger"} for _ in range(n_cars - 1)]
    for i, w in enumerate((locomotive_wheel_load,) + (passenger_wheel_load,) * (n_cars - 1)):
        if w is not None:
            base = Railcar.preset("locomotive" if i == 0 else "passenger")
            cars[i]["car_body_mass"] = base.with_wheel_load(float(w)).car_body_mass
    train: dict[str, Any] = {"cars": cars}
    if n_cars > 1:
        train["couplers"] = _couplers(n_cars, couplers)
    braked = braked_cars if isinstance(braked_cars, str) else [int(i) for i in braked_cars]
    d: dict[str, Any] = {
        "title": f"ch6: {n_cars} cars, {speed:g} m/s, {torque / 1e3:g} kN m per wheel, {condition}, {method}",
        "track": {"damping_ratio": 0.1},
        "irregularity": {"kind": "sinusoidal", "amplitude": 1.5e-3, "wavelength": 4.0},
        "mesh": {"fine_size": 0.25, "coarse_size": 1.0},
        "train": train,
        "adhesion": {"condition": condition},
        "motion": {"kind": "braking", "initial_speed": float(speed), "braking_torque": float(torque),
                   "braked_cars": braked},
        "solver": {"method": method, "scheme": "implicit", "time_step": 2.0e-4, "end": end, "settle_time": 1.0},
        "output": {"every": every, "snapshot_times": [float(t) for t in snapshot_times]},
    }
    return load_scenario(d)


# ------------------------------------------------------------------------------------------- metrics
def _nan(x) -> float:
    return float("nan") if x is None else float(x)


def _journey_end(res: Result, initial_speed: float) -> float:
    """First instant [s] at which every car moves below REST_FRACTION of the initial speed (else the run's end)."""
    ds = res.dataset
    t = ds.time.values
    slow = np.flatnonzero(ds.speed.values.max(axis=0) <= REST_FRACTION * initial_speed)
    return float(t[slow[0]]) if slow.size else float(t[-1])


def _by_car(values, n_cars: int) -> np.ndarray:
    return np.asarray(values).reshape(n_cars, 4)


def train_metrics(res: Result, initial_speed: float) -> dict[str, Any]:
    """Metrics of a train's braking run; coupler peaks and accelerations over the journey (module docstring).

    Per coupler (front to back): max_tension_N, max_compression_N (>= 0), their times [s], and the whole-run
    peaks of the summary. Per car: max_acceleration_m_s2 (the largest value, signed: > 0 is a spike that
    reverses the braking), max_deceleration_m_s2 (>= 0). Per wheel (car, position): sliding (bool), t_s [s]
    (NaN: no lasting lock), sliding duration [s], DAF. Braking time [s] and distance [m] (NaN unless halted).
    """
    s = res.summary
    ds = res.dataset
    t = ds.time.values
    n_cars = int(ds.sizes["car"])
    t_end = _journey_end(res, initial_speed)
    j = t <= t_end + 1e-12
    j[0] = False  # the instant the brakes are applied: the settled state (zero acceleration)
    P = ds.coupler_force.values[:, j] if "coupler" in ds.dims and ds.sizes["coupler"] else np.zeros((0, j.sum()))
    a = ds.acceleration.values[:, j]
    tj = t[j]
    wheels = sorted(s["wheels"], key=lambda w: (w["car"], w["position"]))
    out: dict[str, Any] = {
        "status": s["status"], "n_cars": n_cars, "journey_end_s": t_end,
        "braking_time_s": _nan(s["braking_time_s"]), "braking_distance_m": _nan(s["braking_distance_m"]),
        "max_tension_N": np.maximum(P.max(axis=1), 0.0) + 0.0 if P.size else np.zeros(0),
        "max_compression_N": np.maximum(-P.min(axis=1), 0.0) + 0.0 if P.size else np.zeros(0),
        "max_tension_time_s": tj[P.argmax(axis=1)] if P.size else np.zeros(0),
        "max_compression_time_s": tj[P.argmin(axis=1)] if P.size else np.zeros(0),
        "max_tension_whole_run_N": np.array([c["max_tension_N"] for c in s["couplers"]], dtype=float),
        "max_compression_whole_run_N": np.array([c["max_compression_N"] for c in s["couplers"]], dtype=float),
        "max_acceleration_m_s2": a.max(axis=1),
        "max_deceleration_m_s2": np.maximum(-a.min(axis=1), 0.0) + 0.0,
        "sliding": _by_car(sliding_wheels(res, initial_speed), n_cars),
        "sliding_onset_s": _by_car([_nan(w["sliding_onset_s"]) for w in wheels], n_cars),
        "sliding_duration_s": _by_car([w["sliding_duration_s"] for w in wheels], n_cars),
        "daf": _by_car([w["daf"] for w in wheels], n_cars),
        "steps": int(s["steps"]), "wall_time_s": float(s["wall_time_s"]),
    }
    return out


def _run_cells(scenarios: Sequence[Scenario], workers: int | None) -> list[dict[str, Any]]:
    """Metrics of scenarios, run in batches so that only a few full histories are held."""
    workers = default_workers() if workers is None else workers
    todo = [s for s in dict.fromkeys(scenarios) if s not in _CACHE]
    batch = max(1, 2 * workers)
    for i in range(0, len(todo), batch):
        part = todo[i : i + batch]
        for sc, r in zip(part, run_many(part, workers), strict=True):
            _CACHE[sc] = train_metrics(r, sc.motion.initial_speed)
    return [_CACHE[s] for s in scenarios]


def _end(quick: bool) -> float | str:
    return QUICK_END_S if quick else "halt"


def coupler_sweep(torques: Sequence[float], *, quick: bool = False, workers: int | None = None,
                  **kwargs: Any) -> dict[str, Any]:
    """Metrics of the 3-car train (or ``n_cars``) against torque; ``kwargs`` go to :func:`train_scenario`.

    Arrays: max_tension_N, max_compression_N and their times (coupler, torque); max_acceleration_m_s2,
    max_deceleration_m_s2 (car, torque); sliding (car, position, torque) and n_sliding (car, torque);
    braking_time_s (torque; NaN for quick runs, which stop before the halt).
    """
    kwargs.setdefault("end", _end(quick))
    mets = _run_cells([train_scenario(t, **kwargs) for t in torques], workers)
    out: dict[str, Any] = {"torque_Nm": np.array(torques, dtype=float), "end": kwargs["end"]}
    for k in ("max_tension_N", "max_compression_N", "max_tension_time_s", "max_compression_time_s",
              "max_tension_whole_run_N", "max_compression_whole_run_N", "max_acceleration_m_s2",
              "max_deceleration_m_s2"):
        out[k] = np.stack([m[k] for m in mets], axis=-1)
    out["sliding"] = np.stack([m["sliding"] for m in mets], axis=-1)
    out["n_sliding"] = out["sliding"].sum(axis=1)
    out["braking_time_s"] = np.array([m["braking_time_s"] for m in mets])
    out["status"] = [m["status"] for m in mets]
    return out


def _grid(quick: bool, full: Sequence[float] = FIG_TORQUES, coarse: Sequence[float] = QUICK_TORQUES):
    return tuple(coarse if quick else full)


def _first_coupler(sw: dict[str, Any]) -> dict[str, Any]:
    """The first coupler's (locomotive - first passenger car) peaks against torque [N]."""
    return {"torque_Nm": sw["torque_Nm"], "max_tension_N": sw["max_tension_N"][0],
            "max_compression_N": sw["max_compression_N"][0]}


# ------------------------------------------------------------------------------------------- tables
def table6_1() -> dict[str, Any]:
    """Table 6.1 as used: the first coupler and the couplers between passenger cars."""
    return {"first": dict(TABLE_6_1[0]), "passenger": dict(TABLE_6_1[1])}


def table6_3() -> dict[str, np.ndarray]:
    """Table 6.3, cases 1-8: stiffness [N/m] and damping [N s/m] of the first and the passenger couplers."""
    t = np.array(TABLE_6_3)
    return {"case": np.arange(1, 9), "first_stiffness_N_m": t[:, 0], "first_damping_N_s_m": t[:, 1],
            "passenger_stiffness_N_m": t[:, 2], "passenger_damping_N_s_m": t[:, 3]}


def _limits(scenario: Scenario, quick: bool, workers: int | None, resolution: float | None,
            bracket: tuple[float, float]) -> dict[str, Any]:
    res = (750.0 if quick else 250.0) if resolution is None else float(resolution)
    lo, hi = bracket
    return {**optimal_and_critical_torques(scenario, lo=lo, hi=hi, resolution=res, workers=workers),
            "bracket_Nm": (lo, hi)}


def table6_2(quick: bool = False, workers: int | None = None, *, resolution: float | None = None,
             bracket: tuple[float, float] = LIMIT_BRACKET) -> dict[str, Any]:
    """Table 6.2 at 70 m/s, dry: optimal (largest torque with no wheel sliding) and critical (smallest with
    every wheel sliding) torques [N m] of the single railcar and of each car of the 3-car train.

    By k-section on full runs (:func:`optimal_and_critical_torques`) in ``bracket``: the optimal torque
    returned is the largest torque run without sliding, the critical the smallest with all sliding, so the
    true values lie in [optimal, optimal + resolution) and (critical - resolution, critical]. ``resolution``
    defaults to 750 N m with ``quick``, 250 N m otherwise. Keys "single", "train" (the raw answers), and
    "rows": {"optimal"/"critical": {"single", "second", "first", "locomotive"}} as the thesis prints them
    (2nd passenger car, 1st passenger car, locomotive), plus the passenger cars' percentages below the
    locomotive (thesis: 5.0 % and 7.4 %).
    """
    single = _limits(train_scenario(bracket[0], 1), quick, workers, resolution, bracket)
    train = _limits(train_scenario(bracket[0], 3), quick, workers, resolution, bracket)
    rows: dict[str, dict[str, float | None]] = {}
    pct: dict[str, float | None] = {}
    for kind in ("optimal", "critical"):
        k = f"{kind}_torque_Nm"
        cars = train["cars"]
        rows[kind] = {"single": single[k], "second": cars[2][k], "first": cars[1][k], "locomotive": cars[0][k]}
        loco, first = cars[0][k], cars[1][k]
        pct[kind] = None if loco is None or first is None else 100.0 * (1.0 - first / loco)
    return {"speed_m_s": SPEED, "condition": "dry", "single": single, "train": train, "rows": rows,
            "passenger_below_locomotive_percent": pct, "resolution_Nm": train["resolution_Nm"],
            "runs": single["runs"] + train["runs"]}


# ------------------------------------------------------------------------------------------- Fig. 6.5
def fig6_5(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Rail deflection profiles 0.5 s and 1.0 s after the brakes (2 cars, 25 kN m, 70 m/s, dry): MEM against
    FEM, and the FEM/MEM wall-time ratio (thesis: 11.5).

    The two runs are made one after the other in this process (``workers`` is not used), so that their wall
    times [s] are measured under the same load. ``locked_at_snapshot``: per method, (snapshot, wheel) locked
    (thesis: no wheel sliding at 0.5 s, all at 1.0 s). The FEM mesh is uniform (0.25 m) over the stretch the
    train travels plus the moving domain's extents (railmem's reading of the thesis's 140.5 m central part;
    its 24 m end parts are not added: ``solver.fem_pad`` = 0).
    """
    times = (0.5, 1.0)
    scen = [train_scenario(FIG6_5_TORQUE, 2, method=m, end=1.0, every=10, snapshot_times=times)
            for m in ("mem", "fem")]
    mem, fem = run_many(scen, workers=1)
    wm, wf = mem.dataset.rail_deflection.values, fem.dataset.rail_deflection.values
    diff = np.abs(wm - wf).max(axis=1)
    out: dict[str, Any] = {"torque_Nm": FIG6_5_TORQUE, "speed_m_s": SPEED, "n_cars": 2,
                           "snapshot_times_s": np.array(times), "r": mem.dataset.r.values, "mem": wm, "fem": wf,
                           "max_difference_m": diff, "max_relative_difference": diff / np.abs(wm).max(axis=1)}
    for name, r in (("mem", mem), ("fem", fem)):
        ds = r.dataset
        idx = [int(np.argmin(np.abs(ds.time.values - t))) for t in times]
        out[f"{name}_wall_time_s"] = float(r.summary["wall_time_s"])
        out[f"{name}_n_dof"] = int(r.summary["n_dof"])
        out[f"{name}_locked_at_snapshot"] = ds.wheel_angular_speed.values[:, idx].T <= 0.0
        out[f"{name}_status"] = r.status.value
    out["wall_time_ratio"] = out["fem_wall_time_s"] / out["mem_wall_time_s"]
    return out


# ------------------------------------------------------------------------------------------- Figs. 6.6-6.8
def _history(res: Result) -> dict[str, Any]:
    ds = res.dataset
    return {"time": ds.time.values, "speed": ds.speed.values, "acceleration": ds.acceleration.values,
            "coupler_force": ds.coupler_force.values if ds.sizes.get("coupler", 0) else np.zeros((0, ds.sizes["time"])),
            "rear_bogie_pitch": ds.train_displacement.sel(train_dof="car0.rear_bogie_pitch").values,
            "contact_force": ds.contact_force.values[:4]}


def _histories(scenarios: Sequence[Scenario], workers: int | None) -> list[dict[str, Any]]:
    todo = [s for s in dict.fromkeys(scenarios) if s not in _HISTORIES]
    for sc, r in zip(todo, run_many(todo, workers), strict=True):
        _HISTORIES[sc] = _history(r)
    return [_HISTORIES[s] for s in scenarios]


def _history_scenarios(n_cars: Sequence[int], quick: bool) -> list[Scenario]:
    return [train_scenario(HISTORY_TORQUE, n, end=_end(quick)) for n in n_cars]


def _compression_spikes(t: np.ndarray, force: np.ndarray, threshold: float = 1.0e3) -> dict[str, np.ndarray]:
    """Episodes of compression larger than ``threshold`` [N]: start times [s] and peaks [N] (>= 0)."""
    comp = -force > threshold
    edges = np.flatnonzero(np.diff(np.concatenate(([0], comp.astype(np.int8), [0]))))
    starts, ends = edges[0::2], edges[1::2]
    return {"start_s": t[starts], "peak_N": np.array([-force[a:b].min() for a, b in zip(starts, ends, strict=True)])}


def _relative_distance(x: np.ndarray, ref: np.ndarray) -> float:
    """||x - ref|| / ||ref - mean(ref)|| (RMS over the samples)."""
    return float(np.sqrt(np.mean((x - ref) ** 2)) / np.sqrt(np.mean((ref - ref.mean()) ** 2)))


def fig6_6(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Trains of 2, 3 and 4 cars at 13 kN m, 70 m/s, dry: histories of the first coupler's force [N], the
    locomotive's acceleration [m/s^2] and its rear bogie's pitch [rad, nose-down positive].

    The measure of "virtually the same" (thesis: 3 and 4 cars alike, 2 cars not): for each quantity and each
    train, the RMS of its difference from the 4-car history over the first ``HISTORY_WINDOW_S`` after the
    brakes, relative to the RMS of the 4-car history's fluctuation about its mean (``distance_to_4_cars``:
    quantity -> array over CAR_COUNTS). Also the compression spikes (episodes above 1 kN: start, peak) of the
    first coupler. ``quick`` records 10 s instead of running to the halt, and keeps every 2nd sample (4 ms).
    """
    hist = _histories(_history_scenarios(CAR_COUNTS, quick), workers)
    n = min(h["time"].size for h in hist)
    t = hist[0]["time"][:n]
    w = t <= HISTORY_WINDOW_S + 1e-9
    q = {"coupler_force": [h["coupler_force"][0][:n] for h in hist],
         "acceleration": [h["acceleration"][0][:n] for h in hist],
         "rear_bogie_pitch": [h["rear_bogie_pitch"][:n] for h in hist]}
    ref = CAR_COUNTS.index(4)
    dist = {k: np.array([_relative_distance(x[w], v[ref][w]) for x in v]) for k, v in q.items()}
    step = 2 if quick else 1
    return {"torque_Nm": HISTORY_TORQUE, "speed_m_s": SPEED, "n_cars": np.array(CAR_COUNTS), "time": t[::step],
            **{k: np.array([x[::step] for x in v]) for k, v in q.items()},
            "window_s": HISTORY_WINDOW_S, "distance_to_4_cars": dist,
            "compression_spikes": [_compression_spikes(t, x) for x in q["coupler_force"]],
            "max_compression_N": np.array([max(0.0, -x.min()) for x in q["coupler_force"]])}


def _single_and_train(quick: bool, workers: int | None) -> tuple[dict[str, Any], dict[str, Any]]:
    single, train = _histories(_history_scenarios((1, 3), quick), workers)
    n = min(single["time"].size, train["time"].size)
    cut = {k: (v[..., :n] if isinstance(v, np.ndarray) else v) for k, v in single.items()}
    return cut, {k: (v[..., :n] if isinstance(v, np.ndarray) else v) for k, v in train.items()}


def fig6_7(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """The single railcar (chapter 5) against the locomotive of the 3-car train, 13 kN m, 70 m/s, dry:
    the locomotive's acceleration [m/s^2] and rear bogie pitch [rad] histories.

    ``first_spike_s``: the first compression of the first coupler (above 1 kN); ``max_difference_before``:
    the largest |difference| of the acceleration before it (thesis: "nearly the same initially");
    ``acceleration_spikes``: the compression episodes and the locomotive's acceleration peak in each.
    ``quick`` records 10 s instead of running to the halt, and keeps every 2nd sample.
    """
    single, train = _single_and_train(quick, workers)
    t = train["time"]
    spikes = _compression_spikes(t, train["coupler_force"][0])
    first = float(spikes["start_s"][0]) if spikes["start_s"].size else float("nan")
    a1, a3 = single["acceleration"][0], train["acceleration"][0]
    before = t < first if np.isfinite(first) else np.ones_like(t, dtype=bool)
    comp = -train["coupler_force"][0] > 1.0e3
    edges = np.flatnonzero(np.diff(np.concatenate(([0], comp.astype(np.int8), [0]))))
    peaks = np.array([a3[a:b].max() for a, b in zip(edges[0::2], edges[1::2], strict=True)])
    step = 2 if quick else 1
    return {"torque_Nm": HISTORY_TORQUE, "speed_m_s": SPEED, "time": t[::step],
            "acceleration": {"single": a1[::step], "train": a3[::step]},
            "rear_bogie_pitch": {"single": single["rear_bogie_pitch"][::step],
                                 "train": train["rear_bogie_pitch"][::step]},
            "first_spike_s": first, "max_difference_before_m_s2": float(np.abs(a3 - a1)[before].max()),
            "acceleration_spikes": {"start_s": spikes["start_s"], "peak_acceleration_m_s2": peaks},
            "max_acceleration_m_s2": {"single": float(a1[1:].max()), "train": float(a3[1:].max())},
            "pitch_range_rad": {"single": (float(single["rear_bogie_pitch"].min()),
                                           float(single["rear_bogie_pitch"].max())),
                                "train": (float(train["rear_bogie_pitch"].min()),
                                          float(train["rear_bogie_pitch"].max()))}}


def fig6_8(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Contact forces [N] of the locomotive's trailing (4th) and leading (1st) wheels, single railcar against
    the 3-car train, 13 kN m, 70 m/s, dry.

    ``at_spike``: at the peak of the train's locomotive's acceleration during the first compression of its
    first coupler (the thesis's "first most significant spike": the compression pushes the braking locomotive
    forward), the relative difference train/single - 1 of each wheel's force (thesis: trailing -6.75 %,
    leading +3.75 %).
    """
    single, train = _single_and_train(quick, workers)
    t = train["time"]
    a3 = train["acceleration"][0]
    comp = -train["coupler_force"][0] > 1.0e3
    edges = np.flatnonzero(np.diff(np.concatenate(([0], comp.astype(np.int8), [0]))))
    i = int(edges[0] + np.argmax(a3[edges[0] : edges[1]])) if edges.size else int(np.argmax(a3))
    rel = {name: float(train["contact_force"][p - 1, i] / single["contact_force"][p - 1, i] - 1.0)
           for name, p in (("trailing", TRAILING), ("leading", LEADING))}
    step = 2 if quick else 1
    return {"torque_Nm": HISTORY_TORQUE, "speed_m_s": SPEED, "time": t[::step],
            "trailing": {"single": single["contact_force"][TRAILING - 1, ::step],
                         "train": train["contact_force"][TRAILING - 1, ::step]},
            "leading": {"single": single["contact_force"][LEADING - 1, ::step],
                        "train": train["contact_force"][LEADING - 1, ::step]},
            "spike_time_s": float(t[i]), "spike_acceleration_m_s2": float(a3[i]), "at_spike": rel}


# ------------------------------------------------------------------------------------------- Figs. 6.9-6.10
def fig6_9(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Sliding duration [s] of the locomotive's trailing and leading wheels against torque, single railcar
    and 3-car train (70 m/s, dry; full runs to the halt in both modes): arrays over torque."""
    torques = _grid(quick)
    out: dict[str, Any] = {"torque_Nm": np.array(torques)}
    for name, n in (("single", 1), ("train", 3)):
        mets = _run_cells([train_scenario(t, n) for t in torques], workers)
        dur = np.array([m["sliding_duration_s"][0] for m in mets])
        out[name] = {"trailing": dur[:, TRAILING - 1], "leading": dur[:, LEADING - 1],
                     "braking_time_s": np.array([m["braking_time_s"] for m in mets])}
    return out


def fig6_10(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Max tension and compression [N] of the first coupler against torque, 3 cars, 70 m/s, dry.

    Also per car the number of sliding wheels (car, torque), and the trend's markers: the grid torque of the
    largest compression, the compression / tension ratio there and over the grid (thesis: about 4), and the
    largest force at or above 18 kN m relative to the peak (thesis: "virtually zero").
    """
    sw = coupler_sweep(_grid(quick), quick=quick, workers=workers)
    first = _first_coupler(sw)
    k = int(np.argmax(first["max_compression_N"]))
    peak = float(first["max_compression_N"][k])
    high = first["torque_Nm"] >= 18.0e3
    big = max(peak, float(first["max_tension_N"].max()), 1.0)
    return {**first, "second_coupler": {"max_tension_N": sw["max_tension_N"][1],
                                        "max_compression_N": sw["max_compression_N"][1]},
            "max_tension_whole_run_N": sw["max_tension_whole_run_N"][0], "n_sliding": sw["n_sliding"],
            "peak_torque_Nm": float(first["torque_Nm"][k]), "peak_compression_N": peak,
            "compression_to_tension_at_peak": peak / max(float(first["max_tension_N"][k]), 1.0),
            "compression_to_tension_overall": peak / max(float(first["max_tension_N"].max()), 1.0),
            "high_torque_relative_force": (float(max(first["max_compression_N"][high].max(),
                                                     first["max_tension_N"][high].max())) / big
                                           if high.any() else float("nan")),
            "end": sw["end"]}


# ------------------------------------------------------------------------------------------- Fig. 6.11
def _table6_3_couplers(case: int, gap: float) -> tuple[dict[str, float], dict[str, float]]:
    k1, c1, k2, c2 = TABLE_6_3[case - 1]
    return ({"stiffness": k1, "damping": c1, "gap": gap}, {"stiffness": k2, "damping": c2, "gap": gap})


def fig6_11(quick: bool = False, workers: int | None = None, *, torque: float = FIG6_11_TORQUE) -> dict[str, Any]:
    """Table 6.3's couplers with gaps 0-40 mm, 3 cars at 13 kN m, 70 m/s, dry: the locomotive's largest
    acceleration (signed, the thesis's "maximum spike": > 0 when a spike reverses the braking) [m/s^2] and the
    first coupler's largest compression [N], arrays (gap, case). Also the largest tension and deceleration.

    13 kN m is the thesis's peak torque of Fig. 6.10 and its Figs. 6.6-6.8 torque, and railmem's critical
    torque of the train on a 0.5 kN m grid (every wheel slides at 13 kN m, not at 12.5 kN m).
    """
    gaps = QUICK_GAPS if quick else GAPS
    cases = QUICK_CASES if quick else tuple(range(1, 9))
    scen = [train_scenario(torque, 3, couplers=_table6_3_couplers(c, g), end=_end(quick)) for g in gaps for c in cases]
    mets = _run_cells(scen, workers)
    shape = (len(gaps), len(cases))

    def arr(key: str, idx: int) -> np.ndarray:
        return np.array([m[key][idx] for m in mets]).reshape(shape)

    return {"torque_Nm": torque, "gap_m": np.array(gaps), "case": np.array(cases),
            "first_stiffness_N_m": np.array([TABLE_6_3[c - 1][0] for c in cases]),
            "max_acceleration_m_s2": arr("max_acceleration_m_s2", 0),
            "max_deceleration_m_s2": arr("max_deceleration_m_s2", 0),
            "max_compression_N": arr("max_compression_N", 0), "max_tension_N": arr("max_tension_N", 0),
            "end": _end(quick)}


def _first_crossing(x: np.ndarray, y: np.ndarray, level: float) -> float | None:
    """Smallest x [linear interpolation] at which y rises through ``level``; None if it never exceeds it."""
    above = np.flatnonzero(y > level)
    if not above.size:
        return None
    i = int(above[0])
    if i == 0:
        return float(x[0])
    return float(x[i - 1] + (level - y[i - 1]) * (x[i] - x[i - 1]) / (y[i] - y[i - 1]))


# ------------------------------------------------------------------------------------------- Figs. 6.12-6.15
def fig6_12(quick: bool = False, workers: int | None = None, *,
            locomotive_wheel_load: float | None = LOCOMOTIVE_WHEEL_LOAD) -> dict[str, Any]:
    """First coupler's peaks [N] against torque for empty (55 kN) and full (69 kN) passenger cars, the
    locomotive at 75 kN as the thesis states (``locomotive_wheel_load`` = None: the preset's 73.58 kN).
    Keys "55 kN", "69 kN", each with max_tension_N, max_compression_N and n_sliding (car, torque)."""
    out: dict[str, Any] = {"torque_Nm": np.array(_grid(quick)), "locomotive_wheel_load_N": locomotive_wheel_load}
    for w in WHEEL_LOADS:
        sw = coupler_sweep(_grid(quick), quick=quick, workers=workers, passenger_wheel_load=w,
                           locomotive_wheel_load=locomotive_wheel_load)
        out[f"{w / 1e3:g} kN"] = {**_first_coupler(sw), "n_sliding": sw["n_sliding"]}
    return out


def fig6_13(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """First coupler's peaks [N] against torque, dry and wet (each on its own grid: wet brakes lower), and
    each condition's grid torque of the largest compression (thesis: 13.5 and 7.5 kN m)."""
    out: dict[str, Any] = {}
    for cond, grid in (("dry", _grid(quick)), ("wet", _grid(quick, WET_TORQUES, QUICK_WET_TORQUES))):
        sw = coupler_sweep(grid, quick=quick, workers=workers, condition=cond)
        f = _first_coupler(sw)
        k = int(np.argmax(f["max_compression_N"]))
        out[cond] = {**f, "n_sliding": sw["n_sliding"], "peak_torque_Nm": float(f["torque_Nm"][k]),
                     "peak_compression_N": float(f["max_compression_N"][k])}
    return out


def fig6_14(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """First coupler's largest compression [N] against torque at 50, 70 and 90 m/s, dry: array (speed, torque),
    each speed's peak and its grid torque (thesis: both fall as the speed rises)."""
    comp, tens, sliding = [], [], []
    for v in SPEEDS:
        sw = coupler_sweep(_grid(quick), quick=quick, workers=workers, speed=v)
        comp.append(sw["max_compression_N"][0])
        tens.append(sw["max_tension_N"][0])
        sliding.append(sw["n_sliding"])
    comp_a = np.array(comp)
    torques = np.array(_grid(quick))
    return {"speeds_m_s": np.array(SPEEDS), "torque_Nm": torques, "max_compression_N": comp_a,
            "max_tension_N": np.array(tens), "n_sliding": np.array(sliding),
            "peak_compression_N": comp_a.max(axis=1), "peak_torque_Nm": torques[comp_a.argmax(axis=1)]}


def fig6_15(quick: bool = False, workers: int | None = None, *,
            cases: Mapping[str, str | Sequence[int]] = BRAKE_CASES) -> dict[str, Any]:
    """First coupler's peaks [N] against torque with every car braked (Case 1), with the passenger cars'
    brakes failed (Case 2: the locomotive alone brakes) and with the last car's brakes failed, 3 cars, 70 m/s,
    dry. Keys are those of ``cases``; each also has the second coupler's largest compression."""
    out: dict[str, Any] = {"torque_Nm": np.array(_grid(quick))}
    for name, braked in cases.items():
        sw = coupler_sweep(_grid(quick), quick=quick, workers=workers, braked_cars=braked)
        out[name] = {**_first_coupler(sw), "braked_cars": braked, "n_sliding": sw["n_sliding"],
                     "second_coupler_max_compression_N": sw["max_compression_N"][1],
                     "max_compression_time_s": sw["max_compression_time_s"][0],
                     "braking_time_s": sw["braking_time_s"]}
    return out


# ------------------------------------------------------------------------------------------- comfort
def comfort_limit(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Section 6.6.4: peak longitudinal accelerations of the cars against the 3 m/s^2 comfort limit.

    ``torque``: over Fig. 6.10's grid (3 cars, Table 6.1), per car (car, torque) the largest acceleration
    (signed), the largest deceleration and the largest magnitude; ``exceeds`` where the magnitude is above the
    limit, ``spike_exceeds`` where the signed acceleration is (a forward spike above +3 m/s^2, the thesis's
    reading with Fig. 6.11a).
    ``stiffness``: over Fig. 6.11's grid, per gap the first coupler's stiffness [N/m] at which the locomotive's
    signed peak acceleration rises through +3 m/s^2 (linear interpolation; None if it never does; thesis:
    about 12e7 N/m for 20 mm, 8e7 N/m for 40 mm, never for 5 mm).
    """
    sw = coupler_sweep(_grid(quick), quick=quick, workers=workers)
    acc, dec = sw["max_acceleration_m_s2"], sw["max_deceleration_m_s2"]
    mag = np.maximum(np.abs(acc), dec)
    f11 = fig6_11(quick, workers)
    crit = {f"{g * 1e3:g} mm": _first_crossing(f11["first_stiffness_N_m"], f11["max_acceleration_m_s2"][i],
                                              COMFORT_LIMIT)
            for i, g in enumerate(f11["gap_m"])}
    return {"limit_m_s2": COMFORT_LIMIT,
            "torque": {"torque_Nm": sw["torque_Nm"], "max_acceleration_m_s2": acc, "max_deceleration_m_s2": dec,
                       "max_magnitude_m_s2": mag, "exceeds": mag > COMFORT_LIMIT,
                       "spike_exceeds": acc > COMFORT_LIMIT},
            "stiffness": {"gap_m": f11["gap_m"], "first_stiffness_N_m": f11["first_stiffness_N_m"],
                          "locomotive_max_acceleration_m_s2": f11["max_acceleration_m_s2"],
                          "critical_stiffness_N_m": crit}}


# ------------------------------------------------------------------------------------------- everything
def reproduce(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Every table and figure of chapter 6, keyed "table6_1" ... "fig6_15", and "comfort_limit"."""
    out: dict[str, Any] = {"table6_1": table6_1(), "table6_3": table6_3()}
    for fn in (fig6_5, fig6_6, fig6_7, fig6_8, table6_2, fig6_9, fig6_10, fig6_11, fig6_12, fig6_13, fig6_14,
               fig6_15, comfort_limit):
        out[fn.__name__] = fn(quick=quick, workers=workers)
    return out


# ------------------------------------------------------------------------------------------- scenario files
def _t(torque: float) -> str:
    return f"T{torque / 1e3:g}kNm"


def cases() -> dict[str, ThesisCase]:
    """The chapter's cases as scenario files (:mod:`railmem.studies.scenarios`): one per figure and table (one
    per run for the figures that compare a few runs), each a cell of its grid."""
    torques = ("motion.braking_torque", values(FIG_TORQUES))
    quick = (f"`railmem reproduce --quick` runs it for solver.end = {QUICK_END_S:g} s (not to the halt) on "
             f"motion.braking_torque = {values(QUICK_TORQUES).replace(',', ', ')}.",)
    out: dict[str, ThesisCase] = {}
    other = {"mem": "fem", "fem": "mem"}
    for m in ("mem", "fem"):
        out[f"ch6_fig6_5_{m}"] = ThesisCase(
            train_scenario(FIG6_5_TORQUE, 2, method=m, end=1.0, every=10, snapshot_times=(0.5, 1.0)),
            f"Fig. 6.5: rail profiles 0.5 s and 1.0 s after the brakes (locomotive and a passenger car, 25 kN m, "
            f"70 m/s, dry), {m.upper()}", "ch6.fig6_5", notes=(f"The figure's other run: ch6_fig6_5_{other[m]}.toml.",))
    for n in CAR_COUNTS:
        others = ", ".join(f"ch6_fig6_6_{k}cars_{_t(HISTORY_TORQUE)}.toml" for k in CAR_COUNTS if k != n)
        out[f"ch6_fig6_6_{n}cars_{_t(HISTORY_TORQUE)}"] = ThesisCase(
            train_scenario(HISTORY_TORQUE, n),
            f"Fig. 6.6: coupler force, deceleration and rear bogie pitch histories of trains of 2, 3 and 4 cars "
            f"(this: {n}) at 13 kN m, 70 m/s, dry" + ("; with the single railcar, Figs. 6.7 and 6.8" if n == 3 else ""),
            "ch6.fig6_6", notes=(f"The figure's other trains: {others}.",
                                 f"`railmem reproduce --quick` runs it for solver.end = {QUICK_END_S:g} s."))
    out[f"ch6_fig6_7_single_{_t(HISTORY_TORQUE)}"] = ThesisCase(
        train_scenario(HISTORY_TORQUE, 1),
        "Figs. 6.7 and 6.8: the single railcar against the locomotive of the 3-car train (13 kN m, 70 m/s, dry): "
        "acceleration, rear bogie pitch and contact force histories", "ch6.fig6_7",
        notes=(f"The 3-car train: ch6_fig6_6_3cars_{_t(HISTORY_TORQUE)}.toml.",
               f"`railmem reproduce --quick` runs it for solver.end = {QUICK_END_S:g} s."))
    lo, hi = LIMIT_BRACKET
    for name, n in (("single", 1), ("train", 3)):
        out[f"ch6_table6_2_{name}"] = ThesisCase(
            train_scenario(lo, n),
            f"Table 6.2: optimal and critical torques at 70 m/s, dry, of the {'single railcar' if n == 1 else ''}"
            f"{'3-car train, per car' if n == 3 else ''}", "ch6.table6_2",
            notes=(f"Run with `railmem torques scenarios/ch6_table6_2_{name}.toml --resolution 250` (the study "
                   f"brackets {values(LIMIT_BRACKET).replace(',', '-')} N m).",))
    t = 11.0e3
    for name, n in (("single", 1), ("train", 3)):
        out[f"ch6_fig6_9_{name}_{_t(t)}"] = ThesisCase(
            train_scenario(t, n),
            "Fig. 6.9: duration of sliding of the locomotive's trailing and leading wheels against the braking "
            f"torque, single railcar and 3-car train (this: {'single railcar' if n == 1 else '3-car train'}), "
            "70 m/s, dry", "ch6.fig6_9", vary=(torques,),
            notes=(f"The figure's other train: ch6_fig6_9_{'train' if n == 1 else 'single'}_{_t(t)}.toml.",))
    t = 12.5e3
    out[f"ch6_fig6_10_3cars_{_t(t)}"] = ThesisCase(
        train_scenario(t, 3),
        "Fig. 6.10: largest tension and compression of the first coupler against the braking torque, 3 cars, "
        "70 m/s, dry; also section 6.6.4's accelerations against the comfort limit", "ch6.fig6_10",
        vary=(torques,), notes=quick)
    case, gap = 4, 0.02
    table = ", ".join(f"{i} ({', '.join(map(sci, row))})" for i, row in enumerate(TABLE_6_3, 1))
    out[f"ch6_fig6_11_case{case}_gap{gap * 1e3:g}mm_{_t(FIG6_11_TORQUE)}"] = ThesisCase(
        train_scenario(FIG6_11_TORQUE, 3, couplers=_table6_3_couplers(case, gap)),
        f"Fig. 6.11: the locomotive's largest acceleration and the first coupler's largest compression for the "
        f"couplers of Table 6.3 (cases 1-8) and gaps 0-40 mm, 3 cars at 13 kN m, 70 m/s, dry (this: case {case}, "
        f"gap {gap * 1e3:g} mm); also section 6.6.4's critical stiffness", "ch6.fig6_11",
        notes=(f"The grid: train.couplers.0.gap and train.couplers.1.gap = {values(GAPS).replace(',', ', ')} m "
               "together; and Table 6.3's case i sets train.couplers.0.stiffness, .0.damping, .1.stiffness, "
               f".1.damping together to, for i = {table}.",
               f"`railmem reproduce --quick` runs it for solver.end = {QUICK_END_S:g} s."))
    passenger = values([Railcar.preset("passenger").with_wheel_load(w).car_body_mass for w in WHEEL_LOADS], exact=True)
    out[f"ch6_fig6_12_W69kN_{_t(FIG6_11_TORQUE)}"] = ThesisCase(
        train_scenario(FIG6_11_TORQUE, 3, passenger_wheel_load=WHEEL_LOADS[1],
                       locomotive_wheel_load=LOCOMOTIVE_WHEEL_LOAD),
        "Fig. 6.12: the first coupler's peaks against the braking torque for empty (55 kN) and full (69 kN) "
        "passenger cars, the locomotive at 75 kN, 3 cars, 70 m/s, dry (this: 69 kN)", "ch6.fig6_12",
        vary=(torques,),
        notes=(f"The passenger cars' wheel loads {values(WHEEL_LOADS, 1e-3).replace(',', ', ')} kN: "
               f"train.cars.1.car_body_mass and train.cars.2.car_body_mass = {passenger.replace(',', ', ')} kg "
               "(m_c = 4 W/g - 2 m_b - 4 m_w).", *quick))
    t = 7.5e3
    out[f"ch6_fig6_13_wet_{_t(t)}"] = ThesisCase(
        train_scenario(t, 3, condition="wet"),
        "Fig. 6.13: the first coupler's peaks against the braking torque, dry and wet, 3 cars, 70 m/s "
        "(this: wet)", "ch6.fig6_13", vary=(("motion.braking_torque", values(WET_TORQUES)),),
        notes=("Dry: adhesion.condition = \"dry\" on motion.braking_torque = "
               f"{values(FIG_TORQUES).replace(',', ', ')}.", *quick))
    t = 13.0e3
    out[f"ch6_fig6_14_v90_{_t(t)}"] = ThesisCase(
        train_scenario(t, 3, speed=90.0),
        "Fig. 6.14: the first coupler's largest compression against the braking torque at 50, 70 and 90 m/s, "
        "3 cars, dry", "ch6.fig6_14", vary=(("motion.initial_speed", values(SPEEDS)), torques), notes=quick)
    braked = "; ".join(f"{k}: {v!r}" for k, v in BRAKE_CASES.items()).replace("'", '"')
    out[f"ch6_fig6_15_locomotive_only_{_t(t)}"] = ThesisCase(
        train_scenario(t, 3, braked_cars=BRAKE_CASES["locomotive only"]),
        "Fig. 6.15: the first coupler's peaks against the braking torque with every car braked (Case 1) and "
        "with the passenger cars' brakes failed (Case 2), 3 cars, 70 m/s, dry (this: Case 2)", "ch6.fig6_15",
        vary=(torques,),
        notes=(f"motion.braked_cars: {braked.replace('(', '[').replace(')', ']').replace(',]', ']')}.", *quick))
    return out
