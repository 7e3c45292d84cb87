"""Metrics of a run, computed from its recorded histories (DESIGN.md, "summary.json")."""

from __future__ import annotations

import numpy as np

__all__ = ["max_deceleration", "daf", "loss_intervals", "force_factor", "exciting_frequency", "resonant_speed"]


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
