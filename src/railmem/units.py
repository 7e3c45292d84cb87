"""Physical constants and unit helpers for scripts. railmem works in SI units throughout."""

from __future__ import annotations

__all__ = ["G", "kmh", "to_kmh"]

#: gravitational acceleration [m/s^2]
G = 9.81


def kmh(speed_kmh: float) -> float:
    """Speed in km/h to m/s."""
    return speed_kmh / 3.6


def to_kmh(speed_m_s: float) -> float:
    """Speed in m/s to km/h."""
    return speed_m_s * 3.6
