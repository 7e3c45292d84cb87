"""Thesis chapter 4: the 3-DOF train (Table 4.2) on the Table 3.1 track, at constant and non-uniform speed.

Every function builds the chapter's scenarios, runs them with :func:`railmem.studies._runner.run_many` and
returns plain data (dicts of numpy arrays, lists, floats); nothing is plotted or written here.

Common set-up (thesis section 4.5.1): a 50 m moving domain, 0.25 m elements at the wheel graded to 1 m,
the implicit coupling with dt = 5e-4 s (section 4.5.2), the Table 3.1 track with a damping ratio of 0.1,
wheel and rail-head radii 0.46 m and 0.30 m, Poisson's ratio 0.3. Runs at constant speed settle for
``SETTLE_S`` at their speed (the irregularity brought in over the core's default ``solver.irregularity_ramp``)
and record ``RECORD_S`` afterwards; the DAF of runs that keep contact, or lose it once per period, changes by
less than 0.1 % when both are made 2-4 times longer (docs/thesis-ch4.md). "Jumping wheel" means the
contact force reaches zero at least once after the settling time. The wheel load W is varied as the thesis
does, through the car-body mass, m1 = W/g - m2 - m3 (:meth:`SprungMass.with_wheel_load`).

The speed profiles of Table 4.6 start from rest, accelerate at the printed rate until t1, cruise to t2 and
decelerate from the speed reached to rest at t3 (:func:`railmem.longitudinal.profiles.three_phase`); they are
run until t3 and the histories are split at t1 and t2 for the per-phase metrics (Figs. 4.10-4.12, Tables
4.7-4.8). Case 1 as printed reaches 0.720 m/s^2 x 98 s = 70.56 m/s, not the printed 70 m/s.

``quick=True`` keeps the thesis's cells of every table but thins the grids of the figures.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..longitudinal.profiles import three_phase
from ..results.metrics import exciting_frequency
from ..results.result import Result
from ..scenario import Scenario, load_scenario
from ..train.sprung_mass import SprungMass
from ._runner import default_workers, run_many
from .scenarios import ThesisCase, values

__all__ = [
    "SPEEDS", "LAWS", "WHEEL_LOADS", "DT", "SETTLE_S", "RECORD_S", "ProfileCase", "CASE_1", "CASE_2",
    "PHASES", "TABLE_4_7_AMPLITUDES", "TABLE_4_8_WAVELENGTHS",
    "constant_speed_scenario", "profile_scenario", "phase_windows", "run_metrics", "phase_metrics", "run_constant",
    "wheelset_frequency",
    "fig4_5", "fig4_6", "fig4_7", "fig4_8", "table4_3", "table4_4", "table4_5", "table4_6", "fig4_9",
    "fig4_10", "fig4_11", "fig4_12", "table4_7", "table4_8", "reproduce", "cases",
]

#: train speeds of Figs. 4.6-4.8 and Tables 4.3-4.5 [m/s]
SPEEDS = (50.0, 70.0, 90.0)
#: contact laws compared in Figs. 4.6-4.8
LAWS = ("hertz", "linear_hertz")
#: wheel loads of Fig. 4.8 and Tables 4.4-4.5 [N] (empty passenger car, locomotive; section 4.6.1.2)
WHEEL_LOADS = (55.0e3, 75.0e3)
#: time step of the implicit scheme [s] (section 4.5.2)
DT = 5.0e-4
#: settling time and recorded time of the constant-speed runs [s]
SETTLE_S = 1.0
RECORD_S = 1.0
PHASES = ("acceleration", "constant", "deceleration")
#: per-phase metrics of the Case 1 runs done in this process, keyed by (amplitude, wavelength, wheel load):
#: Tables 4.7-4.8 and Figs. 4.9-4.12 share cells, each is run once
_CASE1_CACHE: dict[tuple, dict] = {}


@dataclass(frozen=True, slots=True)
class ProfileCase:
    """A speed profile of Table 4.6: max speed [m/s], acceleration magnitude [m/s^2], t1 < t2 < t3 [s]."""

    name: str
    max_speed: float
    acceleration: float
    t1: float
    t2: float
    t3: float


CASE_1 = ProfileCase("Case 1", 70.0, 0.720, 98.0, 100.0, 198.0)
CASE_2 = ProfileCase("Case 2", 70.0, 2.222, 31.5, 33.5, 65.0)


# ------------------------------------------------------------------------------------------- scenarios
def _car(wheel_load: float | None) -> dict[str, Any]:
    car: dict[str, Any] = {"model": "sprung_mass", "preset": "wu2001"}
    if wheel_load is not None:
        car["car_body_mass"] = SprungMass().with_wheel_load(wheel_load).car_body_mass
    return car


def _common(amplitude: float, wavelength: float, law: str, wheel_load: float | None) -> dict[str, Any]:
    return {
        "track": {"damping_ratio": 0.1},
        "irregularity": {"kind": "sinusoidal", "amplitude": float(amplitude), "wavelength": float(wavelength)},
        "mesh": {"length": 50.0, "fine_size": 0.25, "coarse_size": 1.0, "ahead": 20.0},
        "train": {"cars": [_car(wheel_load)]},
        "contact": {"law": law},
    }


def constant_speed_scenario(speed: float, amplitude: float, wavelength: float, law: str = "hertz", *,
                            wheel_load: float | None = None, dt: float = DT, scheme: str = "implicit",
                            settle: float = SETTLE_S, duration: float = RECORD_S, every: int = 1) -> Scenario:
    """The 3-DOF train at a constant ``speed`` [m/s] on a sinusoidal irregularity (amplitude, wavelength [m])."""
    d = _common(amplitude, wavelength, law, wheel_load)
    d["title"] = (f"ch4: {speed:g} m/s, {amplitude * 1e3:g} mm / {wavelength:g} m, {law}"
                  + (f", W = {wheel_load / 1e3:g} kN" if wheel_load is not None else ""))
    d["motion"] = {"kind": "constant", "initial_speed": float(speed)}
    d["solver"] = {"method": "mem", "scheme": scheme, "time_step": dt, "end": float(duration),
                   "settle_time": float(settle)}
    d["output"] = {"every": every, "snapshot_times": []}
    return load_scenario(d)


def profile_scenario(case: ProfileCase, amplitude: float, wavelength: float, law: str = "hertz", *,
                     wheel_load: float | None = None, dt: float = DT, every: int = 1) -> Scenario:
    """The 3-DOF train on the three-phase profile ``case`` (Table 4.6), from rest, run until t3."""
    phases = three_phase(case.max_speed, case.acceleration, case.t1, case.t2, case.t3)
    d = _common(amplitude, wavelength, law, wheel_load)
    d["title"] = (f"ch4 {case.name}: {amplitude * 1e3:g} mm / {wavelength:g} m, {law}"
                  + (f", W = {wheel_load / 1e3:g} kN" if wheel_load is not None else ""))
    d["motion"] = {"kind": "profile", "initial_speed": 0.0,
                   "phases": [{"duration": p.duration, "acceleration": p.acceleration} for p in phases]}
    d["solver"] = {"method": "mem", "scheme": "implicit", "time_step": dt, "end": float(case.t3),
                   "settle_time": SETTLE_S}
    d["output"] = {"every": every, "snapshot_times": []}
    return load_scenario(d)


def phase_windows(case: ProfileCase) -> dict[str, tuple[float, float]]:
    """The three phases of the profile as [start, end) windows on the result's time axis [s]."""
    phases = three_phase(case.max_speed, case.acceleration, case.t1, case.t2, case.t3)
    t = np.concatenate(([0.0], np.cumsum([p.duration for p in phases])))
    return {name: (float(t[i]), float(t[i + 1])) for i, name in enumerate(PHASES)}


# ------------------------------------------------------------------------------------------- metrics
def _static_load(res: Result) -> float:
    return float(res.summary["wheels"][0]["static_load_N"])


def _loss_summary(t: np.ndarray, f: np.ndarray) -> dict[str, Any]:
    lost = f <= 0.0
    if not lost.any():
        return {"jumping": False, "loss_first_s": None, "loss_last_s": None, "loss_time_s": 0.0,
                "loss_events": 0}
    dt = float(t[1] - t[0]) if t.size > 1 else 0.0
    events = int(np.count_nonzero(np.diff(np.concatenate(([0], lost.astype(np.int8)))) == 1))
    return {"jumping": True, "loss_first_s": float(t[lost][0]), "loss_last_s": float(t[lost][-1]),
            "loss_time_s": float(np.count_nonzero(lost) * dt), "loss_events": events}


def _window_metrics(t: np.ndarray, f: np.ndarray, w: float, speed: np.ndarray | None = None) -> dict[str, Any]:
    out = {"daf": float(f.max() / w), "min_force_ratio": float(f.min() / w)}
    out.update(_loss_summary(t, f))
    if speed is not None and out["jumping"]:
        lost = f <= 0.0
        out["loss_speed_range_m_s"] = (float(speed[lost].min()), float(speed[lost].max()))
    return out


def run_metrics(res: Result) -> dict[str, Any]:
    """DAF, min contact force / static load, jumping (contact lost after the settling time) of a run."""
    ds = res.dataset
    out = _window_metrics(ds.time.values, ds.contact_force.values[0], _static_load(res))
    out["status"] = res.status.value
    return out


def phase_metrics(res: Result, case: ProfileCase) -> dict[str, dict[str, Any]]:
    """The metrics of :func:`run_metrics` within each phase of ``case`` (histories split at t1 and t2)."""
    ds = res.dataset
    t, f, v = ds.time.values, ds.contact_force.values[0], ds.speed.values[0]
    w = _static_load(res)
    out = {}
    windows = phase_windows(case)
    for name, (a, b) in windows.items():
        m = (t >= a) & ((t < b) if name != PHASES[-1] else (t <= b + 1e-9))
        out[name] = _window_metrics(t[m], f[m], w, v[m])
    out["status"] = res.status.value
    return out


def _chunks(seq: Sequence, n: int):
    for i in range(0, len(seq), n):
        yield seq[i : i + n]


def run_constant(scenarios: Sequence[Scenario], workers: int | None = None) -> list[dict[str, Any]]:
    """:func:`run_metrics` of each scenario (run in parallel)."""
    return [run_metrics(r) for r in run_many(list(scenarios), workers)]


def _run_profiles(scenarios: Sequence[Scenario], case: ProfileCase, workers: int | None) -> list[dict[str, Any]]:
    """Per-phase metrics of long profile runs, in batches so that only a few full histories are held."""
    workers = default_workers() if workers is None else workers
    out: list[dict[str, Any]] = []
    for batch in _chunks(list(scenarios), max(1, 2 * workers)):
        out.extend(phase_metrics(r, case) for r in run_many(batch, workers))
    return out


def _grid(quick: bool, full: np.ndarray, coarse: np.ndarray) -> np.ndarray:
    return np.round(np.asarray(coarse if quick else full, dtype=float), 10)


# ------------------------------------------------------------------------------------------- Fig. 4.5
def fig4_5(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Contact force histories at 70 m/s on 0.5 mm / 0.5 m: implicit dt = 5e-4 s against explicit dt = 2e-4 s.

    Returns, per scheme, time [s], contact force [N], DAF, steps, wall time [s], contact iterations per step;
    ``max_difference_N`` / ``max_relative_difference``: largest difference on the common times (every 1 ms),
    relative to the static load.
    """
    duration = 0.5 if quick else RECORD_S
    runs = {"implicit": (5.0e-4, "implicit"), "explicit": (2.0e-4, "explicit")}
    scen = [constant_speed_scenario(70.0, 0.5e-3, 0.5, "hertz", dt=dt, scheme=sch, duration=duration)
            for dt, sch in runs.values()]
    res = run_many(scen, workers)
    out: dict[str, Any] = {"speed_m_s": 70.0, "amplitude_m": 0.5e-3, "wavelength_m": 0.5,
                           "static_load_N": _static_load(res[0])}
    for (name, (dt, _)), r in zip(runs.items(), res, strict=True):
        out[name] = {"time_step_s": dt, "time": r.dataset.time.values,
                     "contact_force": r.dataset.contact_force.values[0],
                     "daf": float(r.summary["daf_max"]), "steps": int(r.summary["steps"]),
                     "wall_time_s": float(r.summary["wall_time_s"]), "status": r.status.value,
                     "contact_iterations_per_step": r.summary.get("contact_iterations_per_step")}
    ti, fi = out["implicit"]["time"], out["implicit"]["contact_force"]
    te, fe = out["explicit"]["time"], out["explicit"]["contact_force"]
    common = np.round(np.arange(0.0, min(ti[-1], te[-1]) + 1e-9, 1.0e-3), 9)
    ii = np.searchsorted(np.round(ti, 9), common)
    ie = np.searchsorted(np.round(te, 9), common)
    diff = np.abs(fi[ii] - fe[ie])
    out["max_difference_N"] = float(diff.max())
    out["max_relative_difference"] = float(diff.max() / out["static_load_N"])
    return out


# ------------------------------------------------------------------------------------------- Figs. 4.6-4.8
def _daf_sweep(speeds, amplitudes, wavelengths, laws, loads, workers) -> dict[str, np.ndarray]:
    """Metrics on the grid speeds x loads x amplitudes x wavelengths for each law: arrays of that shape."""
    keys = [(law, v, w, a, lam) for law in laws for v in speeds for w in loads for a in amplitudes
            for lam in wavelengths]
    scen = [constant_speed_scenario(v, a, lam, law, wheel_load=w) for law, v, w, a, lam in keys]
    mets = run_constant(scen, workers)
    shape = (len(speeds), len(loads), len(amplitudes), len(wavelengths))
    out: dict[str, Any] = {}
    for law in laws:
        rows = [m for k, m in zip(keys, mets, strict=True) if k[0] == law]
        out[law] = {
            "daf": np.array([m["daf"] for m in rows]).reshape(shape),
            "min_force_ratio": np.array([m["min_force_ratio"] for m in rows]).reshape(shape),
            "jumping": np.array([m["jumping"] for m in rows]).reshape(shape),
        }
    return out


def fig4_6(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """DAF against irregularity amplitude 0..2 mm (wavelength 0.5 m) at 50/70/90 m/s, nonlinear vs linear Hertz.

    ``daf[law]``, ``min_force_ratio[law]``, ``jumping[law]``: arrays (speed, amplitude).
    """
    amps = _grid(quick, np.arange(0.0, 2.0001, 0.1), np.arange(0.0, 2.0001, 0.25)) * 1e-3
    sw = _daf_sweep(SPEEDS, amps, (0.5,), LAWS, (None,), workers)
    return {"speeds_m_s": np.array(SPEEDS), "amplitude_m": amps, "wavelength_m": 0.5,
            **{k: {law: sw[law][k][:, 0, :, 0] for law in LAWS} for k in ("daf", "min_force_ratio", "jumping")}}


def fig4_7(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """DAF against irregularity wavelength 0.5..5 m (amplitude 1.5 mm) at 50/70/90 m/s, both contact laws.

    ``daf[law]`` etc.: arrays (speed, wavelength).
    """
    lams = _grid(quick, np.arange(0.5, 5.0001, 0.1), np.arange(0.5, 5.0001, 0.25))
    sw = _daf_sweep(SPEEDS, (1.5e-3,), lams, LAWS, (None,), workers)
    return {"speeds_m_s": np.array(SPEEDS), "wavelength_m": lams, "amplitude_m": 1.5e-3,
            **{k: {law: sw[law][k][:, 0, 0, :] for law in LAWS} for k in ("daf", "min_force_ratio", "jumping")}}


def fig4_8(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Figs. 4.8(a)-(c): DAF against amplitude 0..2 mm (0.5 m) for wheel loads 55 and 75 kN, both laws.

    ``daf[law]`` etc.: arrays (speed, wheel load, amplitude).
    """
    amps = _grid(quick, np.arange(0.0, 2.0001, 0.1), np.arange(0.0, 2.0001, 0.25)) * 1e-3
    sw = _daf_sweep(SPEEDS, amps, (0.5,), LAWS, WHEEL_LOADS, workers)
    return {"speeds_m_s": np.array(SPEEDS), "wheel_loads_N": np.array(WHEEL_LOADS), "amplitude_m": amps,
            "wavelength_m": 0.5,
            **{k: {law: sw[law][k][:, :, :, 0] for law in LAWS} for k in ("daf", "min_force_ratio", "jumping")}}


# ------------------------------------------------------------------------------------------- Tables 4.3-4.5
def table4_3() -> dict[str, Any]:
    """Exciting frequencies f_e = s'/lambda_t [Hz] (Eq. 4.6): array (speed, wavelength)."""
    lams = np.round(np.arange(0.5, 5.0001, 0.5), 10)
    f = np.array([[exciting_frequency(v, lam) for lam in lams] for v in SPEEDS])
    return {"speeds_m_s": np.array(SPEEDS), "wavelength_m": lams, "frequency_hz": f}


def wheelset_frequency(speed: float = 70.0) -> float:
    """Natural frequency [Hz] of the wheel-set mode of the linearized train-track system (Eq. 4.8)."""
    from ..simulate import modes

    ms = modes(constant_speed_scenario(speed, 0.0, 0.5))
    return float(next(m["frequency_hz"] for m in ms if m["dominant_dof"] == "wheelset"))


def _jumping_table(amplitudes, wavelengths, workers) -> dict[str, Any]:
    sw = _daf_sweep(SPEEDS, amplitudes, wavelengths, ("hertz",), WHEEL_LOADS, workers)["hertz"]
    return {k: np.squeeze(v) for k, v in sw.items()}


def table4_4(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Table 4.4: jumping wheel (Y/N) at 0.5 m wavelength, amplitudes 0.01/1/2 mm, 55/75 kN, 50/70/90 m/s.

    ``jumping``, ``daf``, ``min_force_ratio``: arrays (speed, wheel load, amplitude); nonlinear Hertz. The grid
    is the table's own (18 short runs), the same with ``quick``.
    """
    amps = np.array([0.01, 1.0, 2.0]) * 1e-3
    t = _jumping_table(amps, (0.5,), workers)
    return {"speeds_m_s": np.array(SPEEDS), "wheel_loads_N": np.array(WHEEL_LOADS), "amplitude_m": amps,
            "wavelength_m": 0.5, **t}


def table4_5(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Table 4.5: jumping wheel (Y/N) at 2 mm amplitude, wavelengths 0.5/2.5/4 m, 55/75 kN, 50/70/90 m/s.

    ``jumping``, ``daf``, ``min_force_ratio``: arrays (speed, wheel load, wavelength); nonlinear Hertz.
    """
    lams = np.array([0.5, 2.5, 4.0])
    t = _jumping_table((2.0e-3,), lams, workers)
    return {"speeds_m_s": np.array(SPEEDS), "wheel_loads_N": np.array(WHEEL_LOADS), "wavelength_m": lams,
            "amplitude_m": 2.0e-3, **t}


# ------------------------------------------------------------------------------------------- Table 4.6, Fig. 4.9
def table4_6() -> dict[str, Any]:
    """The two profiles of Table 4.6 as railmem runs them: parameters, phases and the speeds they reach."""
    out = {}
    for case in (CASE_1, CASE_2):
        phases = three_phase(case.max_speed, case.acceleration, case.t1, case.t2, case.t3)
        peak = case.acceleration * case.t1
        out[case.name] = {
            "max_speed_m_s": case.max_speed, "acceleration_m_s2": case.acceleration,
            "t1_s": case.t1, "t2_s": case.t2, "t3_s": case.t3,
            "phases": [{"duration_s": p.duration, "acceleration_m_s2": p.acceleration} for p in phases],
            "speed_at_t1_m_s": peak,
            "speed_at_t3_m_s": max(0.0, peak + phases[2].acceleration * phases[2].duration),
            "windows_s": phase_windows(case),
        }
    return out


def fig4_9(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Force factor history (FF = F/W - 1; -1: contact lost) on 2 mm / 1 m for Case 2 (the figure) and Case 1.

    Per case: time [s], speed [m/s], force factor, and per phase the metrics of :func:`phase_metrics`
    (first and last instant of contact loss, time without contact, the speeds between which it happens,
    max FF = DAF - 1). ``quick`` returns the Case 1 history decimated to every 10th step (its metrics are
    from every step either way).
    """
    res = run_many([profile_scenario(CASE_2, 2.0e-3, 1.0), profile_scenario(CASE_1, 2.0e-3, 1.0)], workers)
    out: dict[str, Any] = {"amplitude_m": 2.0e-3, "wavelength_m": 1.0}
    for case, r in zip((CASE_2, CASE_1), res, strict=True):
        ds = r.dataset
        step = 10 if (quick and case is CASE_1) else 1
        mets = phase_metrics(r, case)
        if case is CASE_1:
            _CASE1_CACHE.setdefault((2.0e-3, 1.0, None), mets)
        out[case.name] = {
            "time": ds.time.values[::step], "speed": ds.speed.values[0, ::step],
            "force_factor": ds.force_factor.values[0, ::step], "phases": mets, "static_load_N": _static_load(r),
        }
    return out


# ------------------------------------------------------------------------------------------- Figs. 4.10-4.12
def _case1_sweep(cells, workers) -> dict[str, Any]:
    """Metrics arrays per phase for Case 1 cells (amplitude [m], wavelength [m], wheel load [N] or None)."""
    cells = [(round(float(a), 12), round(float(lam), 12), None if w is None else float(w)) for a, lam, w in cells]
    todo = [c for c in dict.fromkeys(cells) if c not in _CASE1_CACHE]
    if todo:
        scen = [profile_scenario(CASE_1, a, lam, "hertz", wheel_load=w) for a, lam, w in todo]
        for c, m in zip(todo, _run_profiles(scen, CASE_1, workers), strict=True):
            _CASE1_CACHE[c] = m
    mets = [_CASE1_CACHE[c] for c in cells]
    out: dict[str, Any] = {}
    for ph in PHASES:
        out[ph] = {k: np.array([m[ph][k] for m in mets]) for k in ("daf", "min_force_ratio", "jumping")}
        out[ph]["loss_time_s"] = np.array([m[ph]["loss_time_s"] for m in mets])
    out["status"] = [m["status"] for m in mets]
    return out

TABLE_4_7_AMPLITUDES = (0.01e-3, 0.4e-3, 0.8e-3, 1.2e-3, 1.6e-3, 2.0e-3)
TABLE_4_8_WAVELENGTHS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0)


def fig4_10(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Fig. 4.10: DAF per phase against irregularity amplitude (wavelength 1 m), Case 1, nonlinear Hertz.

    ``phases[name]``: arrays over amplitude of daf, min_force_ratio, jumping, loss_time_s.
    """
    amps = np.array(TABLE_4_7_AMPLITUDES if quick else (0.01e-3, *np.arange(0.2, 2.0001, 0.2) * 1e-3))
    sw = _case1_sweep([(a, 1.0, None) for a in amps], workers)
    return {"case": CASE_1.name, "amplitude_m": amps, "wavelength_m": 1.0, "phases": {p: sw[p] for p in PHASES},
            "status": sw["status"]}


def fig4_11(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Fig. 4.11: DAF per phase against irregularity wavelength (amplitude 2 mm), Case 1, nonlinear Hertz."""
    lams = np.array(TABLE_4_8_WAVELENGTHS if quick else np.round(np.arange(0.5, 5.0001, 0.25), 10))
    sw = _case1_sweep([(2.0e-3, lam, None) for lam in lams], workers)
    return {"case": CASE_1.name, "wavelength_m": lams, "amplitude_m": 2.0e-3, "phases": {p: sw[p] for p in PHASES},
            "status": sw["status"]}


def fig4_12(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Fig. 4.12: DAF per phase against amplitude (wavelength 1 m) for wheel loads 55 and 75 kN, Case 1.

    ``phases[name][key]``: arrays (wheel load, amplitude).
    """
    amps = np.array((0.01e-3, 0.4e-3, 0.8e-3, 1.2e-3, 2.0e-3) if quick
                    else (0.01e-3, *np.arange(0.2, 2.0001, 0.2) * 1e-3))
    cells = [(a, 1.0, w) for w in WHEEL_LOADS for a in amps]
    sw = _case1_sweep(cells, workers)
    shape = (len(WHEEL_LOADS), amps.size)
    return {"case": CASE_1.name, "amplitude_m": amps, "wavelength_m": 1.0, "wheel_loads_N": np.array(WHEEL_LOADS),
            "phases": {p: {k: v.reshape(shape) for k, v in sw[p].items()} for p in PHASES}, "status": sw["status"]}


def table4_7(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Table 4.7: jumping wheel per phase (Case 1, wavelength 1 m) at amplitudes 0.01..2 mm.

    ``jumping[phase]``, ``daf[phase]``, ``min_force_ratio[phase]``: arrays over amplitude (the table's own
    six cells, the same with ``quick``).
    """
    amps = np.array(TABLE_4_7_AMPLITUDES)
    sw = _case1_sweep([(a, 1.0, None) for a in amps], workers)
    return {"case": CASE_1.name, "amplitude_m": amps, "wavelength_m": 1.0,
            **{k: {p: sw[p][k] for p in PHASES} for k in ("jumping", "daf", "min_force_ratio", "loss_time_s")}}


def table4_8(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Table 4.8: jumping wheel per phase (Case 1, amplitude 2 mm) at wavelengths 0.5..4 m."""
    lams = np.array(TABLE_4_8_WAVELENGTHS)
    sw = _case1_sweep([(2.0e-3, lam, None) for lam in lams], workers)
    return {"case": CASE_1.name, "wavelength_m": lams, "amplitude_m": 2.0e-3,
            **{k: {p: sw[p][k] for p in PHASES} for k in ("jumping", "daf", "min_force_ratio", "loss_time_s")}}


# ------------------------------------------------------------------------------------------- everything
def reproduce(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Every table and figure of chapter 4, keyed "fig4_5" ... "table4_8", plus the wheel-set frequency."""
    out: dict[str, Any] = {"wheelset_frequency_hz": wheelset_frequency(), "table4_3": table4_3(),
                           "table4_6": table4_6()}
    for fn in (fig4_5, fig4_6, fig4_7, fig4_8, table4_4, table4_5, fig4_9, table4_7, table4_8, fig4_10,
               fig4_11, fig4_12):
        out[fn.__name__] = fn(quick=quick, workers=workers)
    return out


# ------------------------------------------------------------------------------------------- scenario files
def _masses(loads: Sequence[float]) -> str:
    """``train.cars.0.car_body_mass`` values [kg] that give the wheel loads [N] (m1 = W/g - m2 - m3)."""
    return values([SprungMass().with_wheel_load(w).car_body_mass for w in loads], exact=True)


def cases() -> dict[str, ThesisCase]:
    """The chapter's cases as scenario files (:mod:`railmem.studies.scenarios`): one per figure and table (two
    for the figures that compare two runs), each a cell of the figure's or table's grid."""
    speeds = ("motion.initial_speed", values(SPEEDS))
    laws = ("contact.law", ",".join(LAWS))
    loads = ("train.cars.0.car_body_mass", _masses(WHEEL_LOADS))
    load_note = (f"train.cars.0.car_body_mass = {_masses(WHEEL_LOADS).replace(',', ', ')} kg gives the wheel "
                 f"loads W = {values(WHEEL_LOADS, 1e-3).replace(',', ', ')} kN (m1 = W/g - m2 - m3).")
    fig_amps = ("irregularity.amplitude", values(np.round(np.arange(0.0, 2.0001, 0.1), 10) * 1e-3))
    fig_lams = ("irregularity.wavelength", values(np.round(np.arange(0.5, 5.0001, 0.1), 10)))
    case1_amps = ("irregularity.amplitude", values((0.01e-3, *np.round(np.arange(0.2, 2.0001, 0.2), 10) * 1e-3)))
    profile_note = ("motion.phases: Table 4.6's profile (from rest, accelerate to t1, cruise to t2, decelerate to "
                    "rest at t3); the histories are split at t1 and t2 for the per-phase metrics.")
    w75, w55 = WHEEL_LOADS[1], WHEEL_LOADS[0]
    out: dict[str, ThesisCase] = {}
    for name, dt, scheme, other in (("implicit", 5.0e-4, "implicit", "explicit"),
                                    ("explicit", 2.0e-4, "explicit", "implicit")):
        out[f"ch4_fig4_5_{name}"] = ThesisCase(
            constant_speed_scenario(70.0, 0.5e-3, 0.5, "hertz", dt=dt, scheme=scheme),
            f"Fig. 4.5: contact force history at 70 m/s on a 0.5 mm / 0.5 m irregularity, {name} scheme, "
            f"dt = {dt:g} s", "ch4.fig4_5", notes=(f"The figure's other run: ch4_fig4_5_{other}.toml.",))
    out["ch4_fig4_6_v70_a1mm_hertz"] = ThesisCase(
        constant_speed_scenario(70.0, 1.0e-3, 0.5, "hertz"),
        "Fig. 4.6: DAF against irregularity amplitude 0-2 mm (wavelength 0.5 m) at 50, 70 and 90 m/s, nonlinear "
        "and linearized Hertz contact", "ch4.fig4_6", vary=(speeds, fig_amps, laws))
    out["ch4_fig4_7_v70_l2m_hertz"] = ThesisCase(
        constant_speed_scenario(70.0, 1.5e-3, 2.0, "hertz"),
        "Fig. 4.7: DAF against irregularity wavelength 0.5-5 m (amplitude 1.5 mm) at 50, 70 and 90 m/s, both "
        "contact laws", "ch4.fig4_7", vary=(speeds, fig_lams, laws))
    out["ch4_fig4_8_v70_W55kN_a1mm_hertz"] = ThesisCase(
        constant_speed_scenario(70.0, 1.0e-3, 0.5, "hertz", wheel_load=w55),
        "Fig. 4.8(a)-(c): DAF against irregularity amplitude 0-2 mm (wavelength 0.5 m) for wheel loads 55 and "
        "75 kN, at 50, 70 and 90 m/s, both contact laws", "ch4.fig4_8", vary=(speeds, loads, fig_amps, laws),
        notes=(load_note,))
    out["ch4_table4_3_modes_v70"] = ThesisCase(
        constant_speed_scenario(70.0, 0.0, 0.5),
        "Table 4.3: exciting frequencies f_e = v / lambda (Eq. 4.6) against the wheel-set frequency of the "
        "linearized train-track system (Eq. 4.8)", "ch4.wheelset_frequency",
        notes=("Run with `railmem modes scenarios/ch4_table4_3_modes_v70.toml`: the wheel-set mode's frequency. "
               "With a non-zero irregularity.amplitude it also prints f_e at the initial speed and each mode's "
               "resonant speed; Table 4.3's grid is motion.initial_speed = 50, 70, 90 x irregularity.wavelength "
               "= 0.5, 1, ..., 5.",))
    out["ch4_table4_4_v70_W75kN_a2mm"] = ThesisCase(
        constant_speed_scenario(70.0, 2.0e-3, 0.5, "hertz", wheel_load=w75),
        "Table 4.4: occurrence of the jumping wheel (contact force zero after the settling) at wavelength "
        "0.5 m, amplitudes 0.01, 1 and 2 mm, wheel loads 55 and 75 kN, 50, 70 and 90 m/s", "ch4.table4_4",
        vary=(speeds, loads, ("irregularity.amplitude", values((0.01e-3, 1.0e-3, 2.0e-3))),), notes=(load_note,))
    out["ch4_table4_5_v70_W75kN_l2.5m"] = ThesisCase(
        constant_speed_scenario(70.0, 2.0e-3, 2.5, "hertz", wheel_load=w75),
        "Table 4.5: occurrence of the jumping wheel at amplitude 2 mm, wavelengths 0.5, 2.5 and 4 m, wheel "
        "loads 55 and 75 kN, 50, 70 and 90 m/s", "ch4.table4_5",
        vary=(speeds, loads, ("irregularity.wavelength", values((0.5, 2.5, 4.0)))), notes=(load_note,))
    for case, other in ((CASE_2, CASE_1), (CASE_1, CASE_2)):
        tag = case.name.replace(" ", "").lower()
        out[f"ch4_fig4_9_{tag}"] = ThesisCase(
            profile_scenario(case, 2.0e-3, 1.0),
            f"Fig. 4.9: force factor history on a 2 mm / 1 m irregularity, {case.name} of Table 4.6 "
            f"({case.acceleration:g} m/s^2 to {case.t1:g} s, cruise to {case.t2:g} s, to rest at {case.t3:g} s)"
            + (" (the figure's profile)" if case is CASE_2 else ""), "ch4.fig4_9",
            notes=(profile_note, f"Table 4.6's other profile: ch4_fig4_9_{other.name.replace(' ', '').lower()}"
                   ".toml."))
    out["ch4_table4_7_case1_a1.2mm"] = ThesisCase(
        profile_scenario(CASE_1, 1.2e-3, 1.0),
        "Table 4.7: occurrence of the jumping wheel per phase of Case 1 (Table 4.6), wavelength 1 m, amplitudes "
        "0.01-2 mm", "ch4.table4_7", vary=(("irregularity.amplitude", values(TABLE_4_7_AMPLITUDES)),),
        notes=(profile_note,))
    out["ch4_table4_8_case1_l2.5m"] = ThesisCase(
        profile_scenario(CASE_1, 2.0e-3, 2.5),
        "Table 4.8: occurrence of the jumping wheel per phase of Case 1, amplitude 2 mm, wavelengths 0.5-4 m",
        "ch4.table4_8", vary=(("irregularity.wavelength", values(TABLE_4_8_WAVELENGTHS)),), notes=(profile_note,))
    out["ch4_fig4_10_case1_a1mm"] = ThesisCase(
        profile_scenario(CASE_1, 1.0e-3, 1.0),
        "Fig. 4.10: DAF per phase of Case 1 against irregularity amplitude (wavelength 1 m)", "ch4.fig4_10",
        vary=(case1_amps,), notes=(profile_note,))
    out["ch4_fig4_11_case1_l3m"] = ThesisCase(
        profile_scenario(CASE_1, 2.0e-3, 3.0),
        "Fig. 4.11: DAF per phase of Case 1 against irregularity wavelength (amplitude 2 mm)", "ch4.fig4_11",
        vary=(("irregularity.wavelength", values(np.round(np.arange(0.5, 5.0001, 0.25), 10))),),
        notes=(profile_note,))
    out["ch4_fig4_12_case1_W55kN_a1mm"] = ThesisCase(
        profile_scenario(CASE_1, 1.0e-3, 1.0, wheel_load=w55),
        "Fig. 4.12: DAF per phase of Case 1 against irregularity amplitude (wavelength 1 m) for wheel loads 55 "
        "and 75 kN", "ch4.fig4_12", vary=(loads, case1_amps), notes=(load_note, profile_note))
    return out
