"""Quick-look plots of a Result for notebooks: ``result.plot.contact_force()`` and the like.

matplotlib is imported only when a plot is drawn (the ``plot`` extra); each method returns the Axes.
"""

from __future__ import annotations

from typing import Any

__all__ = ["ResultPlots"]


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=(8, 4))[1]


class ResultPlots:
    """Plots of one Result's dataset (SI units on the axes)."""

    def __init__(self, dataset: Any) -> None:
        self._ds = dataset

    def _lines(self, var: str, dim: str, ylabel: str, ax=None, scale: float = 1.0, label: str = "wheel"):
        ax = _axes(ax)
        ds = self._ds
        for i in range(ds.sizes[dim]):
            name = f"{label} {i}"
            if dim == "wheel":
                name = f"car {int(ds.wheel_car[i])}, wheel {int(ds.wheel_position[i])}"
            ax.plot(ds.time, ds[var].isel({dim: i}) * scale, lw=0.8, label=name)
        ax.set_xlabel("time after the settling phase [s]")
        ax.set_ylabel(ylabel)
        if ds.sizes[dim] <= 12:
            ax.legend(fontsize="small")
        return ax

    def contact_force(self, ax=None):
        """Wheel-rail contact forces [kN]."""
        return self._lines("contact_force", "wheel", "contact force [kN]", ax, 1e-3)

    def adhesion_force(self, ax=None):
        """Adhesion forces [kN]."""
        return self._lines("adhesion_force", "wheel", "adhesion force [kN]", ax, 1e-3)

    def wheel_angular_speed(self, ax=None):
        """Wheel angular speeds [rad/s] (zero: locked)."""
        return self._lines("wheel_angular_speed", "wheel", "angular speed [rad/s]", ax)

    def speed(self, ax=None):
        """Speed of every car [m/s]."""
        return self._lines("speed", "car", "speed [m/s]", ax, label="car")

    def acceleration(self, ax=None):
        """Acceleration of every car [m/s^2]."""
        return self._lines("acceleration", "car", "acceleration [m/s^2]", ax, label="car")

    def coupler_force(self, ax=None):
        """Coupler forces [kN], tension positive."""
        return self._lines("coupler_force", "coupler", "coupler force [kN]", ax, 1e-3, label="coupler")

    def rail_deflection(self, ax=None):
        """Rail deflection profiles [mm] at the snapshot times, in the moving coordinate r."""
        ax = _axes(ax)
        ds = self._ds
        for k in range(ds.sizes["snapshot"]):
            ax.plot(ds.r, ds.rail_deflection.isel(snapshot=k) * 1e3, label=f"t = {float(ds.snapshot[k]):g} s")
        ax.set_xlabel("r [m] (positive ahead)")
        ax.set_ylabel("rail deflection [mm] (up)")
        if ds.sizes["snapshot"]:
            ax.legend(fontsize="small")
        return ax
