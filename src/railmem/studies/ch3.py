"""Thesis chapter 3: the moving element method verified for a moving load (section 3.6, Fig. 3.2).

A 1 kN load on the Table 3.1 track (damping ratio 0.1), Newmark's average acceleration with dt = 5e-4 s,
a 50 m moving domain (20 m ahead of the load, 0.25 m elements at the load graded to 1 m), as in
``scenarios/ch3_fig3_2b.toml``:

* Fig. 3.2(a): constant 70 m/s. The rail profile around the load after 1 s by the MEM and the FEM
  (``solver.method`` = "mem" | "fem"), against the exact steady state of the infinite beam
  (:func:`~railmem.solver.analytical.infinite_beam_steady_state`) and the modal solution of Eqs. 3.26-3.29
  (:func:`~railmem.solver.analytical.modal_steady_state`, a simply supported beam of ``MODAL_LENGTH`` with the
  load at mid-span and ``MODAL_MODES`` modes; the thesis does not print its span or number of modes).
* Fig. 3.2(b): the load decelerating at 2 m/s^2 from 70 m/s; the profiles 1 s after the deceleration starts
  (68 m/s) by the MEM and the FEM.
* The cost: MEM and FEM wall times, for the 1 s runs of the figures and for a run over the braking
  (to rest: 35 s; ``quick``: its first ``QUICK_TIMING_S``), in which the FEM's fixed rail must cover the whole
  travel.

Every run starts from the static equilibrium at the initial speed, which for a moving load on a linear track
is the moving steady state, so no settling time is needed (``settle_time = 0``). Differences are the largest
over the mesh nodes (where both methods report the rail), relative to the peak deflection of the reference.
Functions return plain data (dicts of numpy arrays and floats); nothing is plotted or written here.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..scenario import Scenario, load_scenario
from ..solver.analytical import infinite_beam_steady_state, modal_steady_state
from ._runner import run_many
from .scenarios import ThesisCase

__all__ = [
    "SPEED", "DECELERATION", "LOAD", "DT", "SNAPSHOT_S", "MODAL_LENGTH", "MODAL_MODES", "QUICK_TIMING_S",
    "moving_load_scenario", "fig3_2a", "fig3_2b", "timing", "reproduce", "cases",
]

#: initial speed [m/s], deceleration [m/s^2], load [N], time step [s] (section 3.6)
SPEED = 70.0
DECELERATION = 2.0
LOAD = 1.0e3
DT = 5.0e-4
#: time of the profiles after the start (Fig. 3.2b: 1 s after the deceleration starts) [s]
SNAPSHOT_S = 1.0
#: span [m] and number of sine modes of the modal solution (not printed; 3000 modes leave ~1e-4 of the peak)
MODAL_LENGTH = 400.0
MODAL_MODES = 3000
#: braking time over which the wall times are measured with ``quick`` [s]
QUICK_TIMING_S = 5.0
#: points of the analytical and modal curves
_CURVE_POINTS = 1001


def moving_load_scenario(method: str, deceleration: float = 0.0, *, end: float | str = SNAPSHOT_S,
                         snapshot_times: tuple[float, ...] = (SNAPSHOT_S,), every: int = 10) -> Scenario:
    """The 1 kN load at 70 m/s, at constant speed (``deceleration`` 0) or decelerating [m/s^2] until rest."""
    d: dict[str, Any] = {
        "title": f"ch3 Fig. 3.2: 1 kN load, 70 m/s, deceleration {deceleration:g} m/s^2, {method}",
        "track": {"damping_ratio": 0.1},
        "mesh": {"length": 50.0, "fine_size": 0.25, "coarse_size": 1.0, "ahead": 20.0},
        "train": {"cars": [{"model": "moving_load", "load": LOAD}]},
        "solver": {"method": method, "time_step": DT, "end": end, "settle_time": 0.0},
        "output": {"every": every, "snapshot_times": list(snapshot_times)},
    }
    if deceleration == 0.0:
        d["motion"] = {"kind": "constant", "initial_speed": SPEED}
    else:
        d["motion"] = {"kind": "profile", "initial_speed": SPEED,
                       "phases": [{"duration": SPEED / deceleration, "acceleration": -deceleration}]}
    return load_scenario(d)


def _track_kw(s: Scenario, speed: float) -> dict[str, float]:
    c = s.track.constants()
    return {"EI": c.EI, "m": c.m, "k": c.k, "k_sm": c.k_sm, "alpha": c.alpha, "lam": c.lam, "phi": c.phi,
            "speed": speed}


def _run_pair(deceleration: float, workers: int | None) -> dict[str, Any]:
    """MEM and FEM runs of the same case: the profile at SNAPSHOT_S on the mesh nodes, and run facts."""
    scen = [moving_load_scenario(m, deceleration) for m in ("mem", "fem")]
    out: dict[str, Any] = {}
    for name, r in zip(("mem", "fem"), run_many(scen, workers), strict=True):
        ds = r.dataset
        out[name] = {"r": ds.r.values, "deflection": ds.rail_deflection.values[-1],
                     "wall_time_s": float(r.summary["wall_time_s"]), "steps": int(r.summary["steps"]),
                     "n_dof": int(r.summary["n_dof"]), "status": r.status.value,
                     "speed_m_s": float(ds.speed.values[0, -1]), "travel_m": float(ds.travel.values[0, -1])}
    return out


def _rel(a: np.ndarray, b: np.ndarray, peak: float) -> float:
    return float(np.abs(a - b).max() / peak)


def fig3_2a(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Fig. 3.2(a): profiles at constant 70 m/s by the analytical, modal, MEM and FEM solutions.

    Returns ``r`` [m] and ``analytical``, ``modal`` [m] on a fine grid over the moving domain; per method
    (``mem``, ``fem``) the nodes ``r`` [m], ``deflection`` [m] and the run's wall time [s], steps, DOFs, status;
    ``max_difference`` (relative to the analytical peak) and ``max_difference_m`` for ``mem``, ``fem``,
    ``modal`` against the analytical solution and for ``mem_vs_fem``. ``quick`` changes nothing (1 s runs).
    """
    runs = _run_pair(0.0, workers)
    s = moving_load_scenario("mem")
    kw = _track_kw(s, SPEED)
    nodes = runs["mem"]["r"]
    r = np.linspace(nodes[0], nodes[-1], _CURVE_POINTS)

    def analytical(x):
        return infinite_beam_steady_state(x, **kw, loads=(LOAD,))

    def modal(x):
        mid = 0.5 * MODAL_LENGTH
        return modal_steady_state(x + mid, s=mid, length=MODAL_LENGTH, n_modes=MODAL_MODES, **kw, loads=(LOAD,))

    ref = analytical(nodes)
    peak = float(np.abs(ref).max())
    values = {"mem": runs["mem"]["deflection"], "fem": runs["fem"]["deflection"], "modal": modal(nodes)}
    diff = {k: _rel(v, ref, peak) for k, v in values.items()}
    diff["mem_vs_fem"] = _rel(values["mem"], values["fem"], peak)
    return {"speed_m_s": SPEED, "load_N": LOAD, "time_s": SNAPSHOT_S, "r": r, "analytical": analytical(r),
            "modal": modal(r), "modal_length_m": MODAL_LENGTH, "modal_modes": MODAL_MODES,
            "peak_deflection_m": peak, "max_difference": diff,
            "max_difference_m": {k: v * peak for k, v in diff.items()}, **runs}


def fig3_2b(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Fig. 3.2(b): profiles 1 s after a 2 m/s^2 deceleration from 70 m/s starts, by the MEM and the FEM.

    Per method the nodes ``r`` [m], ``deflection`` [m], speed [m/s] and travel [m] at 1 s, wall time [s];
    ``max_difference`` (MEM vs FEM, relative to the FEM's peak) and ``max_difference_m``. For reference,
    ``steady_state`` [m]: the exact steady state at the speed reached (68 m/s) on the nodes, and
    ``steady_state_difference``: the FEM's largest difference from it, relative to the FEM's peak.
    """
    runs = _run_pair(DECELERATION, workers)
    speed = SPEED - DECELERATION * SNAPSHOT_S
    nodes = runs["mem"]["r"]
    yf = runs["fem"]["deflection"]
    peak = float(np.abs(yf).max())
    steady = infinite_beam_steady_state(nodes, **_track_kw(moving_load_scenario("mem"), speed), loads=(LOAD,))
    d = _rel(runs["mem"]["deflection"], yf, peak)
    return {"initial_speed_m_s": SPEED, "deceleration_m_s2": DECELERATION, "load_N": LOAD, "time_s": SNAPSHOT_S,
            "speed_at_time_m_s": speed, "peak_deflection_m": peak, "max_difference": d,
            "max_difference_m": d * peak, "steady_state": steady,
            "steady_state_difference": _rel(yf, steady, peak), **runs}


def timing(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """MEM and FEM wall times [s] over the braking from 70 m/s at 2 m/s^2: to rest, or ``QUICK_TIMING_S``.

    Per method: wall time [s] (building and stepping, DESIGN.md), steps, DOFs, travel [m], status;
    ``ratio`` = FEM / MEM wall time. The FEM's rail spans the whole travel plus the moving domain.
    """
    end: float | str = QUICK_TIMING_S if quick else "halt"
    scen = [moving_load_scenario(m, DECELERATION, end=end, snapshot_times=(), every=100) for m in ("mem", "fem")]
    out: dict[str, Any] = {"duration_s": QUICK_TIMING_S if quick else SPEED / DECELERATION}
    for name, r in zip(("mem", "fem"), run_many(scen, workers), strict=True):
        out[name] = {"wall_time_s": float(r.summary["wall_time_s"]), "steps": int(r.summary["steps"]),
                     "n_dof": int(r.summary["n_dof"]), "travel_m": float(r.summary["travel_m"]),
                     "status": r.status.value}
    out["ratio"] = out["fem"]["wall_time_s"] / out["mem"]["wall_time_s"]
    return out


def reproduce(quick: bool = False, workers: int | None = None) -> dict[str, Any]:
    """Every figure of chapter 3, keyed "fig3_2a", "fig3_2b", and the wall times ("timing")."""
    return {fn.__name__: fn(quick=quick, workers=workers) for fn in (fig3_2a, fig3_2b, timing)}


def cases() -> dict[str, ThesisCase]:
    """The chapter's cases as scenario files (:mod:`railmem.studies.scenarios`): Fig. 3.2(a) and (b) and the
    wall-time comparison, each by the MEM and the FEM."""
    out: dict[str, ThesisCase] = {}
    other = {"mem": "fem", "fem": "mem"}
    for m in ("mem", "fem"):
        out[f"ch3_fig3_2a_{m}"] = ThesisCase(
            moving_load_scenario(m, 0.0),
            f"Fig. 3.2(a): rail profile under a 1 kN load at a constant 70 m/s, after {SNAPSHOT_S:g} s "
            f"({m.upper()}; against the analytical and modal solutions)", "ch3.fig3_2a",
            notes=(f"The figure's other run: ch3_fig3_2a_{other[m]}.toml (solver.method = \"{other[m]}\").",))
    for m in ("mem", "fem"):
        out[f"ch3_fig3_2b_{m}"] = ThesisCase(
            moving_load_scenario(m, DECELERATION),
            f"Fig. 3.2(b): rail profile {SNAPSHOT_S:g} s after the 1 kN load starts decelerating at "
            f"{DECELERATION:g} m/s^2 from 70 m/s ({m.upper()})", "ch3.fig3_2b",
            notes=(f"The figure's other run: ch3_fig3_2b_{other[m]}.toml (solver.method = \"{other[m]}\").",))
    for m in ("mem", "fem"):
        out[f"ch3_timing_{m}"] = ThesisCase(
            moving_load_scenario(m, DECELERATION, end="halt", snapshot_times=(), every=100),
            f"section 3.6, cost of the MEM and the FEM: the braking from 70 m/s at {DECELERATION:g} m/s^2 to rest "
            f"({m.upper()}; compare summary.json's wall_time_s)", "ch3.timing",
            notes=(f"`railmem reproduce --quick` stops it after {QUICK_TIMING_S:g} s (solver.end = "
                   f"{QUICK_TIMING_S:g}).",))
    return out
