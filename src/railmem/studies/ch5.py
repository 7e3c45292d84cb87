"""Thesis chapter 5: the 15-DOF railcar (Table 5.1) braked on the Table 3.1 track, with wheel sliding.

Every function builds the chapter's scenarios, runs them with :func:`railmem.studies._runner.run_many` and
returns plain data (dicts of numpy arrays, lists, floats); nothing is plotted or written here.

Common set-up (thesis sections 5.5-5.6): the locomotive of Table 5.1 cruising at the initial speed (1 s of
settling with the irregularity on, brakes off), then a constant braking torque on all four wheels until the
train halts; sinusoidal irregularity 1.5 mm / 4 m; a 68.5 m moving domain, 0.25 m elements at the wheels
graded to 1 m; dt = 2e-4 s; dry contact (Table 5.2) unless "wet" is asked. The thesis solves the contact with
its explicit scheme; railmem uses its implicit one (Newton on the contact forces), which its verification
tests show agrees with the explicit one at this step.

Wheels are numbered by their position 1..4, front to back (1 = leading, 4 = trailing wheel); arrays with a
wheel axis hold positions 1..4 in that order. A wheel "slides" if it is locked at some instant while the train
still moves above REST_FRACTION of its initial speed (:func:`railmem.studies.torques.sliding_wheels`); its t_s
is ``summary.wheels[].sliding_onset_s`` (the start of the lock that lasts for the rest of the journey), its
sliding duration the total time it is locked. A zero torque never halts the train in a reasonable time: those
cells run for ``ZERO_TORQUE_DURATION`` after the settling (brakes "applied" with T_b = 0, the speed falling by
running resistance only) and give DAFs only; their braking time and distance are NaN.

``quick=True`` thins the torque grids (no 1 kN m run, which brakes for ~200 s) and coarsens the bisections of
the optimal and critical torques to 500 N m.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..results.result import Result
from ..scenario import Scenario, load_scenario
from ._runner import default_workers, run_many
from .scenarios import ThesisCase, values
from .torques import optimal_and_critical_torques, sliding_wheels

__all__ = [
    "SPEEDS", "TABLE_5_3_TORQUES", "FIG_TORQUES", "QUICK_TORQUES", "ZERO_TORQUE_DURATION", "TRAILING", "LEADING",
    "braking_scenario", "braking_metrics", "sweep", "table5_3", "fig5_3", "fig5_4", "fig5_6", "fig5_7", "fig5_8",
    "fig5_9", "fig5_10", "fig5_11", "torque_limits", "reproduce", "cases",
]

#: initial train speeds of Figs. 5.6-5.8 [m/s]
SPEEDS = (50.0, 70.0, 90.0)
#: braking torques of Table 5.3 [N m]
TABLE_5_3_TORQUES = (1.0e3, 6.0e3, 10.0e3, 10.5e3, 11.0e3, 13.0e3, 13.5e3, 20.0e3, 25.0e3)
#: torque grid of Figs. 5.6-5.11 [N m] (the thesis's figures span 0..25 kN m; their points are not printed)
FIG_TORQUES = tuple(1.0e3 * t for t in (0, 2, 4, 6, 8, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5,
                                        15, 17.5, 20, 22.5, 25))
#: the same, with ``quick``
QUICK_TORQUES = tuple(1.0e3 * t for t in (0, 4, 8, 11, 14, 20))
#: recorded time of the zero-torque cells [s]
ZERO_TORQUE_DURATION = 5.0
#: wheel positions of the thesis's "trailing" and "leading" wheels
TRAILING, LEADING = 4, 1
#: torque of Fig. 5.3 (MEM vs FEM) and Fig. 5.4 (histories) [N m]
FIG5_3_TORQUE, FIG5_4_TORQUE = 25.0e3, 11.0e3
#: Fig. 5.4(b): the window [s] after the brakes in which the mean deceleration peaks before it settles
EARLY_S = 2.0
#: bisection brackets [N m] of the optimal and critical torques (the thesis's optimal torques are 6-11 kN m)
LIMIT_BRACKETS = {"dry": (4.0e3, 25.0e3), "wet": (2.0e3, 25.0e3)}
#: metrics of the braking runs done in this process, keyed by (speed, torque, condition): the tables and
#: figures share cells, each is run once
_CACHE: dict[tuple[float, float, str], dict[str, Any]] = {}


# ------------------------------------------------------------------------------------------- scenarios
def braking_scenario(torque: float, speed: float = 70.0, condition: str = "dry", *, method: str = "mem",
                     end: float | str = "halt", every: int = 10, snapshot_times: Sequence[float] = ()) -> Scenario:
    """The chapter-5 case: the locomotive at ``speed`` [m/s] braked by ``torque`` [N m] on every wheel.

    ``end`` = "halt" runs until the train stops (a zero torque runs ``ZERO_TORQUE_DURATION`` instead);
    ``method`` "fem" is the fixed-frame reference of section 5.5 (give ``end`` as a duration).
    """
    if torque == 0.0 and end == "halt":
        end = ZERO_TORQUE_DURATION
    d: dict[str, Any] = {
        "title": f"ch5: {speed:g} m/s, {torque / 1e3:g} kN m per wheel, {condition}, {method}",
        "track": {"damping_ratio": 0.1},
        "irregularity": {"kind": "sinusoidal", "amplitude": 1.5e-3, "wavelength": 4.0},
        "mesh": {"length": 68.5, "fine_size": 0.25, "coarse_size": 1.0},
        "train": {"cars": [{"model": "railcar", "preset": "locomotive"}]},
        "adhesion": {"condition": condition},
        "motion": {"kind": "braking", "initial_speed": float(speed), "braking_torque": float(torque)},
        "solver": {"method": method, "scheme": "implicit", "time_step": 2.0e-4, "end": end, "settle_time": 1.0},
        "output": {"every": every, "snapshot_times": [float(t) for t in snapshot_times]},
    }
    return load_scenario(d)


# ------------------------------------------------------------------------------------------- metrics
def _nan(x) -> float:
    return float("nan") if x is None else float(x)


def braking_metrics(res: Result, initial_speed: float) -> dict[str, Any]:
    """Braking time [s] and distance [m] (NaN unless halted), max deceleration [m/s^2], and per wheel position
    1..4: DAF, t_s [s] (NaN: no lasting lock), sliding duration [s], sliding (bool), lock intervals [s]."""
    s = res.summary
    wheels = sorted(s["wheels"], key=lambda w: w["position"])
    static = np.array([w["static_load_N"] for w in wheels])
    return {
        "status": s["status"],
        "braking_time_s": _nan(s["braking_time_s"]),
        "braking_distance_m": _nan(s["braking_distance_m"]),
        "max_deceleration_m_s2": float(s["max_deceleration_m_s2"]),
        "daf": np.array([w["daf"] for w in wheels]),
        "min_force_ratio": np.array([w["min_contact_force_N"] for w in wheels]) / static,
        "contact_lost": np.array([w["contact_lost"] for w in wheels]),
        "sliding_onset_s": np.array([_nan(w["sliding_onset_s"]) for w in wheels]),
        "sliding_duration_s": np.array([w["sliding_duration_s"] for w in wheels]),
        "sliding": np.asarray(sliding_wheels(res, initial_speed))[[w["position"] - 1 for w in wheels]],
        "lock_intervals_s": [w["lock_intervals_s"] for w in wheels],
        "steps": int(s["steps"]),
        "wall_time_s": float(s["wall_time_s"]),
    }


def _key(speed: float, torque: float, condition: str) -> tuple[float, float, str]:
    return round(float(speed), 9), round(float(torque), 6), condition


def _run_cells(cells: Sequence[tuple[float, float, str]], workers: int | None) -> list[dict[str, Any]]:
    """Metrics of (speed, torque, condition) cells, run in batches so that only a few full histories are held."""
    workers = default_workers() if workers is None else workers
    keys = [_key(*c) for c in cells]
    todo = [k for k in dict.fromkeys(keys) if k not in _CACHE]
    batch = max(1, 2 * workers)
    for i in range(0, len(todo), batch):
        part = todo[i : i + batch]
        for k, r in zip(part, run_many([braking_scenario(t, v, c) for v, t, c in part], workers), strict=True):
            _CACHE[k] = braking_metrics(r, k[0])
    return [_CACHE[k] for k in keys]


def sweep(speeds: Sequence[float], torques: Sequence[float], condition: str = "dry",
          workers: int | None = None) -> dict[str, Any]:
    """Metrics on the grid speeds x torques: arrays (speed, torque) and (speed, torque, wheel position 1..4)."""
    cells = [(v, t, condition) for v in speeds for t in torques]
    mets = _run_cells(cells, workers)
    shape = (len(speeds), len(torques))
    out: dict[str, Any] = {"speeds_m_s": np.array(speeds, dtype=float), "torque_Nm": np.array(torques, dtype=float),
                           "condition": condition}
    for k in ("braking_time_s", "braking_distance_m", "max_deceleration_m_s2"):
        out[k] = np.array([m[k] for m in mets]).reshape(shape)
    for k in ("daf", "min_force_ratio", "contact_lost", "sliding_onset_s", "sliding_duration_s", "sliding"):
        out[k] = np.array([m[k] for m in mets]).reshape(*shape, 4)
    out["status"] = np.array([m["status"] for m in mets]).reshape(shape)
    return out


def _grid(quick: bool) -> tuple[float, ...]:
    return QUICK_TORQUES if quick else FIG_TORQUES


def sliding_order(onset: np.ndarray) -> list[int]:
    """Wheel positions with a lasting lock, in the order their t_s comes (ties: front first)."""
    pos = [p + 1 for p in np.flatnonzero(np.isfinite(onset))]
    return sorted(pos, key=lambda p: (onset[p - 1], p))


# ------------------------------------------------------------------------------------------- Table 5.3
def table5_3(quick: bool = False, workers: int | None = None, *,
             torques: Sequence[float] | None = None) -> dict[str, Any]:
    """Table 5.3 at 70 m/s, dry: braking time t_b [s] and t_s [s] per wheel position 1..4 for each torque.

    Also the braking distance [m], which wheels slide, and the order of their t_s. ``quick`` leaves out 1 kN m;
    ``torques`` [N m] picks other rows.
    """
    if torques is None:
        torques = tuple(t for t in TABLE_5_3_TORQUES if not (quick and t < 2.0e3))
    sw = sweep((70.0,), torques, "dry", workers)
    onset = sw["sliding_onset_s"][0]
    return {"speed_m_s": 70.0, "condition": "dry", "torque_Nm": sw["torque_Nm"],
            "braking_time_s": sw["braking_time_s"][0], "braking_distance_m": sw["braking_distance_m"][0],
            "sliding_onset_s": onset, "sliding": sw["sliding"][0],
            "sliding_order": [sliding_order(o) for o in onset], "daf": sw["daf"][0], "status": list(sw["status"][0])}


# ------------------------------------------------------------------------------------------- Fig. 5.3
def fig5_3(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Rail deflection profiles 0.5 s and 1.0 s after the brakes (25 kN m, 70 m/s, dry): MEM against FEM.

    The two runs are made one after the other in this process (``workers`` is not used), so that their wall
    times [s], and the FEM/MEM ratio, are measured under the same load. ``max_difference_m`` per snapshot, and
    relative to the largest MEM deflection of that snapshot. ``lock_intervals_s``: per method, per wheel.
    """
    times = (0.5, 1.0)
    scen = [braking_scenario(FIG5_3_TORQUE, 70.0, "dry", method=m, end=1.0, snapshot_times=times)
            for m in ("mem", "fem")]
    mem, fem = run_many(scen, workers=1)
    wm, wf = mem.dataset.rail_deflection.values, fem.dataset.rail_deflection.values
    diff = np.abs(wm - wf).max(axis=1)
    out: dict[str, Any] = {"torque_Nm": FIG5_3_TORQUE, "speed_m_s": 70.0, "snapshot_times_s": np.array(times),
                           "r": mem.dataset.r.values, "mem": wm, "fem": wf, "max_difference_m": diff,
                           "max_relative_difference": diff / np.abs(wm).max(axis=1)}
    for name, r in (("mem", mem), ("fem", fem)):
        wheels = sorted(r.summary["wheels"], key=lambda w: w["position"])
        out[f"{name}_wall_time_s"] = float(r.summary["wall_time_s"])
        out[f"{name}_n_dof"] = int(r.summary["n_dof"])
        out[f"{name}_lock_intervals_s"] = [w["lock_intervals_s"] for w in wheels]
        out[f"{name}_status"] = r.status.value
    out["wall_time_ratio"] = out["fem_wall_time_s"] / out["mem_wall_time_s"]
    return out


# ------------------------------------------------------------------------------------------- Fig. 5.4
def _moving_average(x: np.ndarray, n: int) -> np.ndarray:
    n = max(1, min(n, x.size))
    c = np.cumsum(np.concatenate(([0.0], x)))
    m = (c[n:] - c[:-n]) / n
    pad = n - 1
    return np.concatenate((np.full(pad // 2, m[0]), m, np.full(pad - pad // 2, m[-1])))


def fig5_4(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Histories at 11 kN m, 70 m/s, dry: wheel angular speeds [rad/s] (positions 1..4), train speed [m/s] and
    deceleration [m/s^2], with its running mean over ``mean_window_s`` (the "mean deceleration" of the text).

    Numbers of the text's description: the peak of the mean in the first ``EARLY_S`` after the brakes, the mean
    deceleration on the plateau (from 2 s after the last wheel locks to 2 s before the halt), and the mean at
    the halt. ``quick`` keeps every 5th record (10 ms); the metrics are from the 2 ms records either way.
    """
    res = run_many([braking_scenario(FIG5_4_TORQUE, 70.0, "dry")], workers)[0]
    ds = res.dataset
    t = ds.time.values
    decel = -ds.acceleration.values[0]
    window = 0.5
    mean = _moving_average(decel, int(round(window / float(np.median(np.diff(t))))))
    m = braking_metrics(res, 70.0)
    last_lock = np.nanmax(m["sliding_onset_s"]) if np.isfinite(m["sliding_onset_s"]).any() else 0.0
    plateau = (t > last_lock + 2.0) & (t < m["braking_time_s"] - 2.0)
    early = t < EARLY_S
    step = 5 if quick else 1
    return {
        "torque_Nm": FIG5_4_TORQUE, "speed_m_s": 70.0, "time": t[::step], "speed": ds.speed.values[0, ::step],
        "deceleration": decel[::step], "mean_deceleration": mean[::step], "mean_window_s": window,
        "wheel_angular_speed": ds.wheel_angular_speed.values[:, ::step],
        "wheel_radius_m": 0.46, "braking_time_s": m["braking_time_s"], "braking_distance_m": m["braking_distance_m"],
        "sliding_onset_s": m["sliding_onset_s"], "lock_intervals_s": m["lock_intervals_s"],
        "early_peak_mean_deceleration_m_s2": float(mean[early].max()),
        "early_peak_time_s": float(t[early][mean[early].argmax()]),
        "plateau_deceleration_m_s2": float(decel[plateau].mean()) if plateau.any() else float("nan"),
        "final_mean_deceleration_m_s2": float(mean[-1]),
        "max_deceleration_m_s2": m["max_deceleration_m_s2"],
    }


# ------------------------------------------------------------------------------------------- Figs. 5.6-5.8
def _wheel(a: np.ndarray, position: int) -> np.ndarray:
    return a[..., position - 1]


def fig5_6(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Sliding duration [s] of the trailing (4th) and leading (1st) wheel against torque at 50/70/90 m/s, dry.

    Arrays (speed, torque); also t_s of both wheels.
    """
    sw = sweep(SPEEDS, _grid(quick), "dry", workers)
    return {"speeds_m_s": sw["speeds_m_s"], "torque_Nm": sw["torque_Nm"],
            "trailing": _wheel(sw["sliding_duration_s"], TRAILING),
            "leading": _wheel(sw["sliding_duration_s"], LEADING),
            "trailing_onset_s": _wheel(sw["sliding_onset_s"], TRAILING),
            "leading_onset_s": _wheel(sw["sliding_onset_s"], LEADING),
            "braking_time_s": sw["braking_time_s"]}


def _grid_optimum(torques: np.ndarray, distance: np.ndarray) -> np.ndarray:
    """Per row, the torque [N m] of the shortest braking distance on the grid."""
    return np.array([torques[np.nanargmin(row)] for row in distance])


def fig5_7(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Braking distance [m] against torque at 50/70/90 m/s, dry: array (speed, torque), NaN at zero torque.

    ``sliding_count``: how many wheels slide; ``grid_optimal_torque_Nm``: per speed, the grid torque with the
    shortest distance.
    """
    sw = sweep(SPEEDS, _grid(quick), "dry", workers)
    return {"speeds_m_s": sw["speeds_m_s"], "torque_Nm": sw["torque_Nm"],
            "braking_distance_m": sw["braking_distance_m"], "braking_time_s": sw["braking_time_s"],
            "sliding_count": sw["sliding"].sum(axis=-1),
            "grid_optimal_torque_Nm": _grid_optimum(sw["torque_Nm"], sw["braking_distance_m"])}


def fig5_8(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """DAF in contact force at the trailing and leading wheel against torque at 50/70/90 m/s, dry: (speed, torque)."""
    sw = sweep(SPEEDS, _grid(quick), "dry", workers)
    return {"speeds_m_s": sw["speeds_m_s"], "torque_Nm": sw["torque_Nm"],
            "trailing": _wheel(sw["daf"], TRAILING), "leading": _wheel(sw["daf"], LEADING),
            "all_sliding": sw["sliding"].all(axis=-1)}


# ------------------------------------------------------------------------------------------- Figs. 5.9-5.11
def _dry_wet(quick: bool, workers: int | None) -> dict[str, dict[str, Any]]:
    return {c: sweep((70.0,), _grid(quick), c, workers) for c in ("dry", "wet")}


def fig5_9(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Sliding duration [s] of the trailing wheel against torque at 70 m/s, dry and wet: arrays over torque."""
    sw = _dry_wet(quick, workers)
    return {"speed_m_s": 70.0, "torque_Nm": sw["dry"]["torque_Nm"],
            **{c: _wheel(s["sliding_duration_s"], TRAILING)[0] for c, s in sw.items()},
            "onset_s": {c: _wheel(s["sliding_onset_s"], TRAILING)[0] for c, s in sw.items()}}


def fig5_10(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Braking distance [m] against torque at 70 m/s, dry and wet; ``grid_optimal_torque_Nm`` per condition."""
    sw = _dry_wet(quick, workers)
    return {"speed_m_s": 70.0, "torque_Nm": sw["dry"]["torque_Nm"],
            **{c: s["braking_distance_m"][0] for c, s in sw.items()},
            "grid_optimal_torque_Nm": {c: float(_grid_optimum(s["torque_Nm"], s["braking_distance_m"])[0])
                                       for c, s in sw.items()}}


def fig5_11(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """DAF at the leading wheel against torque at 70 m/s, dry and wet: arrays over torque."""
    sw = _dry_wet(quick, workers)
    return {"speed_m_s": 70.0, "torque_Nm": sw["dry"]["torque_Nm"],
            **{c: _wheel(s["daf"], LEADING)[0] for c, s in sw.items()}}


# ------------------------------------------------------------------------------------------- torques
def torque_limits(quick: bool = False, workers: int | None = None, *,
                  cases: Sequence[tuple[float, str]] = ((50.0, "dry"), (70.0, "dry"), (90.0, "dry"), (70.0, "wet")),
                  resolution: float | None = None) -> dict[str, Any]:
    """Optimal (largest torque with no wheel sliding) and critical (smallest with all four sliding) torques [N m]
    by k-section on full runs (:func:`optimal_and_critical_torques`), for each (speed, condition) of ``cases``.

    Keys "70 m/s dry" etc.; each value has optimal_torque_Nm, critical_torque_Nm (None if already true at the
    bracket's low end / not reached at its high end), the bracket, the resolution and the number of runs.
    ``resolution`` defaults to 500 N m with ``quick``, 100 N m otherwise.
    """
    res = (500.0 if quick else 100.0) if resolution is None else float(resolution)
    out: dict[str, Any] = {}
    for v, c in cases:
        lo, hi = LIMIT_BRACKETS[c]
        r = optimal_and_critical_torques(braking_scenario(lo, v, c), lo=lo, hi=hi, resolution=res, workers=workers)
        out[f"{v:g} m/s {c}"] = {"speed_m_s": v, "condition": c, "optimal_torque_Nm": r["optimal_torque_Nm"],
                                 "critical_torque_Nm": r["critical_torque_Nm"], "bracket_Nm": (lo, hi),
                                 "resolution_Nm": res, "runs": r["runs"]}
    return out


# ------------------------------------------------------------------------------------------- everything
def reproduce(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Every table and figure of chapter 5, keyed "table5_3", "fig5_3" ... "fig5_11", and "torque_limits"."""
    out: dict[str, Any] = {}
    for fn in (table5_3, fig5_3, fig5_4, fig5_6, fig5_7, fig5_8, fig5_9, fig5_10, fig5_11, torque_limits):
        out[fn.__name__] = fn(quick=quick, workers=workers)
    return out


# ------------------------------------------------------------------------------------------- scenario files
def _t(torque: float) -> str:
    return f"T{torque / 1e3:g}kNm"


def cases() -> dict[str, ThesisCase]:
    """The chapter's cases as scenario files (:mod:`railmem.studies.scenarios`): one per figure and table (two
    for Fig. 5.3, MEM and FEM), each a cell of its grid, and the base case of the optimal and critical torques."""
    torques = ("motion.braking_torque", values(FIG_TORQUES))
    speeds = ("motion.initial_speed", values(SPEEDS))
    conditions = ("adhesion.condition", "dry,wet")
    zero = (f"The grid's zero torque runs solver.end = {ZERO_TORQUE_DURATION:g} (the train does not halt "
            "without brakes).",)
    out: dict[str, ThesisCase] = {}
    t = 13.0e3
    out[f"ch5_table5_3_v70_{_t(t)}_dry"] = ThesisCase(
        braking_scenario(t, 70.0, "dry"),
        "Table 5.3: the mode of behaviour of each wheel (t_s, sliding) and the braking time at 70 m/s, dry, "
        "against the braking torque", "ch5.table5_3",
        vary=(("motion.braking_torque", values(TABLE_5_3_TORQUES)),))
    other = {"mem": "fem", "fem": "mem"}
    for m in ("mem", "fem"):
        out[f"ch5_fig5_3_{m}"] = ThesisCase(
            braking_scenario(FIG5_3_TORQUE, 70.0, "dry", method=m, end=1.0, snapshot_times=(0.5, 1.0)),
            f"Fig. 5.3: rail profiles 0.5 s and 1.0 s after the brakes (25 kN m, 70 m/s, dry), {m.upper()}",
            "ch5.fig5_3", notes=(f"The figure's other run: ch5_fig5_3_{other[m]}.toml.",))
    out[f"ch5_fig5_4_v70_{_t(FIG5_4_TORQUE)}_dry"] = ThesisCase(
        braking_scenario(FIG5_4_TORQUE, 70.0, "dry"),
        "Fig. 5.4: train speed, wheel angular speeds and deceleration histories at 11 kN m, 70 m/s, dry",
        "ch5.fig5_4")
    for name, fig, v, t in (("fig5_6", "Fig. 5.6: duration of wheel sliding of the trailing and leading wheels", 90.0,
                             12.0e3),
                            ("fig5_7", "Fig. 5.7: braking distance", 50.0, 10.0e3),
                            ("fig5_8", "Fig. 5.8: DAF in contact force at the trailing and leading wheels", 70.0,
                             20.0e3)):
        out[f"ch5_{name}_v{v:g}_{_t(t)}_dry"] = ThesisCase(
            braking_scenario(t, v, "dry"), f"{fig} against the braking torque at 50, 70 and 90 m/s, dry",
            f"ch5.{name}", vary=(speeds, torques), notes=zero)
    for name, fig, t in (("fig5_9", "Fig. 5.9: duration of sliding of the trailing wheel", 8.0e3),
                         ("fig5_10", "Fig. 5.10: braking distance", 6.0e3),
                         ("fig5_11", "Fig. 5.11: DAF in contact force at the leading wheel", 13.5e3)):
        out[f"ch5_{name}_v70_{_t(t)}_wet"] = ThesisCase(
            braking_scenario(t, 70.0, "wet"), f"{fig} against the braking torque at 70 m/s, dry and wet",
            f"ch5.{name}", vary=(conditions, torques), notes=zero)
    lo, hi = LIMIT_BRACKETS["dry"]
    out["ch5_torques_v70_dry"] = ThesisCase(
        braking_scenario(lo, 70.0, "dry"),
        "section 5.6: the optimal torque (largest with no wheel sliding; thesis: about 10 kN m dry, 6 kN m wet) "
        "and the critical torque (smallest with every wheel sliding) at 70 m/s", "ch5.torque_limits",
        notes=("Run with `railmem torques scenarios/ch5_torques_v70_dry.toml --resolution 100` (the study "
               f"brackets {values(LIMIT_BRACKETS['dry']).replace(',', '-')} N m dry, "
               f"{values(LIMIT_BRACKETS['wet']).replace(',', '-')} N m wet). "
               "The study's other cases: motion.initial_speed = 50, 90 dry, and adhesion.condition = \"wet\" "
               f"at 70 m/s (with motion.braking_torque = {LIMIT_BRACKETS['wet'][0]:g}).",))
    return out
