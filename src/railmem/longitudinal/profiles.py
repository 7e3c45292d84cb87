"""Prescribed speed profiles: phases of constant acceleration (thesis Tables 4.1 and 4.6, Fig. 3.1).

A profile is lowered to a table of rows (t_start [s], s_start [m], v_start [m/s], a [m/s^2]); the last row
extends to infinity. A phase that would take the speed below zero ends at the halt, after which the train
stays at rest (the table gets a final row with v = a = 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from .._validate import ScenarioError, check

__all__ = ["Phase", "phase_table", "motion_at", "halt_time", "three_phase"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Phase:
    """A phase of constant acceleration.

    Parameters
    ----------
    duration : float       [s], > 0.
    acceleration : float   [m/s^2]; negative decelerates.
    """

    duration: float
    acceleration: float

    def __post_init__(self) -> None:
        check(self, "duration", unit="s", gt=0.0)
        check(self, "acceleration", unit="m/s^2", ge=-100.0, le=100.0)


def three_phase(max_speed: float, acceleration: float, t1: float, t2: float, t3: float) -> tuple[Phase, ...]:
    """The three-phase profile of thesis Fig. 4.2 / Tables 4.1 and 4.6: accelerate from rest at
    ``acceleration`` [m/s^2] until t1, cruise to t2, decelerate to a halt at t3 [s].

    The deceleration is a t1 / (t3 - t2), so that the train does come to rest at t3 from the speed it reached.
    The printed tables are rounded: Case 1 of Table 4.6 reaches 0.720 x 98 = 70.56 m/s, not the printed 70;
    ``max_speed`` is only checked to within 2 %.
    """
    reached = acceleration * t1
    if abs(reached - max_speed) > 0.02 * max_speed:
        raise ScenarioError(f"three_phase: {acceleration:g} m/s^2 for {t1:g} s reaches {reached:g} m/s, "
                            f"not {max_speed:g} m/s", key="motion.phases")
    return (
        Phase(duration=t1, acceleration=acceleration),
        Phase(duration=t2 - t1, acceleration=0.0),
        Phase(duration=t3 - t2, acceleration=-reached / (t3 - t2)),
    )


def phase_table(
    initial_speed: float, phases: tuple[Phase, ...], t_start: float = 0.0, s_start: float = 0.0
) -> np.ndarray:
    """Rows (t_start, s_start, v_start, a) of the profile starting at time ``t_start`` [s] at ``s_start`` [m]."""
    check(None, "motion.initial_speed", value=initial_speed, unit="m/s", ge=0.0)
    rows = []
    t, s, v = t_start, s_start, initial_speed
    for ph in phases:
        a = ph.acceleration
        if v == 0.0 and a < 0.0:
            break
        dur = ph.duration
        if a < 0.0 and v + a * dur < 0.0:
            dur = -v / a
            rows.append((t, s, v, a))
            t, s, v = t + dur, s + v * dur + 0.5 * a * dur * dur, 0.0
            break
        rows.append((t, s, v, a))
        t, s, v = t + dur, s + v * dur + 0.5 * a * dur * dur, v + a * dur
    rows.append((t, s, max(v, 0.0), 0.0))
    table = np.array(rows, dtype=float)
    if np.any(table[:, 2] > 1.0e3):
        raise ScenarioError("motion.phases: the profile reaches a speed above 1000 m/s")
    return table


def halt_time(table: np.ndarray) -> float:
    """The time [s] at which the profile comes to rest, or inf if it never does."""
    last = table[-1]
    return float(last[0]) if last[2] == 0.0 else math.inf


@njit(cache=True)
def motion_at(table, t):  # pragma: no cover - compiled
    """(s [m], s' [m/s], s'' [m/s^2]) of the profile ``table`` at time ``t`` [s]."""
    i = 0
    while i + 1 < table.shape[0] and t >= table[i + 1, 0]:
        i += 1
    tau = t - table[i, 0]
    if tau < 0.0:
        tau = 0.0
    a = table[i, 3]
    return table[i, 1] + table[i, 2] * tau + 0.5 * a * tau * tau, table[i, 2] + a * tau, a
