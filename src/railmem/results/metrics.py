"""Metrics of a run, computed from its recorded histories (DESIGN.md, "summary.json")."""

from __future__ import annotations

import numpy as np

__all__ = ["lock_intervals", "sliding_onset", "REST_FRACTION", "max_deceleration", "daf", "loss_intervals",
           "force_factor", "exciting_frequency", "resonant_speed"]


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


def force_factor(contact_force: np.ndarray, static_load: np.ndarray) -> np.ndarray:
    """Force factor FF = (F - W) / W [-] (thesis section 4.6.2.1): -1 when the wheel has left the rail."""
    return contact_force / np.asarray(static_load)[..., None] - 1.0


def exciting_frequency(speed: float, wavelength: float) -> float:
    """f_e = s' / lambda_t [Hz] of the irregularity's excitation (Eq. 4.6)."""
    return speed / wavelength


def resonant_speed(natural_frequency_hz: float, wavelength: float) -> float:
    """s'_r = lambda_t f_n [m/s] at which the irregularity excites f_n (Eq. 4.9)."""
    return wavelength * natural_frequency_hz


#: below this fraction of the initial speed the train is coming to rest: a wheel that re-adheres only then
#: (Polach's friction rises as the slip velocity falls) is counted as sliding "for the rest of the journey"
REST_FRACTION = 0.05


def lock_intervals(time: np.ndarray, locked: np.ndarray) -> list[list[float]]:
    """Intervals [s] during which a wheel is locked (angular speed zero)."""
    if not locked.any():
        return []
    edges = np.flatnonzero(np.diff(np.concatenate(([0], locked.astype(np.int8), [0]))))
    return [[float(time[a]), float(time[b - 1])] for a, b in zip(edges[0::2], edges[1::2], strict=True)]


def sliding_onset(time: np.ndarray, locked: np.ndarray, speed: np.ndarray, initial_speed: float) -> float | None:
    """The thesis's t_s [s]: the start of the lock that lasts for the rest of the journey, None if none does.

    "The rest of the journey" ends when the train is below REST_FRACTION of its initial speed: a wheel that
    re-adheres only in that final creep to rest still counts as sliding from t_s on (docs/theory/braking.md).
    """
    if time.size == 0 or not locked.any():
        return None
    moving = speed > REST_FRACTION * initial_speed
    relevant = locked | ~moving
    if not relevant[-1]:
        return None
    free = np.flatnonzero(~relevant)
    start = free[-1] + 1 if free.size else 0
    run = np.flatnonzero(locked[start:])
    return float(time[start + run[0]]) if run.size else None
