"""Raw histories returned by the solvers: numpy arrays, before they become a Result."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Status", "History"]


class Status(enum.Enum):
    """Why a run stopped."""

    END_TIME = "end_time"
    HALTED = "halted"
    DIVERGED = "diverged"


@dataclass(eq=False)
class History:
    """What a run recorded (SI units). Time starts at 0 after the settling phase.

    time [s] (n,); travel s [m], speed [m/s], acceleration [m/s^2] (n_cars, n); rail deflection at
    each load or wheel [m] (n_loads, n); applied or contact force [N] (n_loads, n); the rail deflection
    profiles [m] (n_snapshots, n_r) at ``snapshot_times`` [s] on the moving coordinate ``r`` [m].
    """

    time: np.ndarray
    travel: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    rail_at_load: np.ndarray
    load_force: np.ndarray
    r: np.ndarray
    snapshot_times: np.ndarray
    snapshots: np.ndarray
    status: Status
    steps: int
    wall_time_s: float
    method: str
    n_dof: int
    extra: dict = field(default_factory=dict)
