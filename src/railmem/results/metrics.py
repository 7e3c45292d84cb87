"""Metrics of a run, computed from its recorded histories (DESIGN.md, "summary.json")."""

from __future__ import annotations

import numpy as np

__all__ = ["max_deceleration", "daf", "loss_intervals"]


def max_deceleration(acceleration: np.ndarray) -> float:
    """Largest deceleration [m/s^2] (>= 0) over the histories ``acceleration`` (..., time)."""
    if acceleration.size == 0:
        return 0.0
    return float(max(0.0, -np.min(acceleration)))


def daf(contact_force: np.ndarray, static_load: np.ndarray) -> np.ndarray:
    """Dynamic amplification factor per wheel: max dynamic contact force / static wheel load [-]."""
    return np.max(contact_force, axis=-1) / static_load


def loss_intervals(time: np.ndarray, force: np.ndarray) -> list[tuple[float, float]]:
    """Intervals [s] during which a contact force history is zero (the wheel has left the rail)."""
    lost = force <= 0.0
    if not lost.any():
        return []
    edges = np.flatnonzero(np.diff(np.concatenate(([0], lost.astype(np.int8), [0]))))
    starts, ends = edges[0::2], edges[1::2] - 1
    return [(float(time[a]), float(time[b])) for a, b in zip(starts, ends, strict=True)]
