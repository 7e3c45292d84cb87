"""The Result of a run: an xarray Dataset of histories with units, and the summary dict (DESIGN.md)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from ..solver.history import History, Status

__all__ = ["Result", "to_dataset"]


@dataclass(eq=False)
class Result:
    """What ``railmem.run`` returns: ``dataset`` (histories), ``summary`` (metrics), ``status``."""

    dataset: xr.Dataset
    summary: dict[str, Any]
    status: Status
    scenario_toml: str

    @property
    def plot(self):
        """Quick-look plots: ``result.plot.contact_force()``, ``.speed()``, ``.wheel_angular_speed()``,
        ``.adhesion_force()``, ``.acceleration()``, ``.coupler_force()``, ``.rail_deflection()``."""
        from .plot import ResultPlots

        return ResultPlots(self.dataset)

    def __repr__(self) -> str:
        s = self.summary
        return (f"Result(status={self.status.value}, steps={s.get('steps')}, "
                f"wall_time_s={s.get('wall_time_s'):.3g}, method={s.get('method')!r})")


def _var(dims, data, units, long_name):
    return xr.Variable(dims, np.asarray(data), attrs={"units": units, "long_name": long_name})


def to_dataset(h: History, *, wheel_car: np.ndarray, wheel_position: np.ndarray, n_cars: int,
               n_couplers: int, scenario_toml: str, version: str) -> xr.Dataset:
    """Histories → Dataset with dimensions time, car, wheel, coupler, snapshot, r; every variable has units."""
    n_t = h.time.size
    n_w = h.rail_at_load.shape[0]
    extra = h.extra
    nan_w = np.full((n_w, n_t), np.nan)
    data = {
        "travel": _var(("car", "time"), h.travel, "m", "travel s of the car's centre since t = 0"),
        "speed": _var(("car", "time"), h.speed, "m/s", "speed s'"),
        "acceleration": _var(("car", "time"), h.acceleration, "m/s^2", "acceleration s''"),
        "contact_force": _var(("wheel", "time"), h.load_force, "N", "wheel-rail contact force (or applied load)"),
        "adhesion_force": _var(("wheel", "time"), extra.get("adhesion_force", nan_w), "N",
                               "wheel-rail adhesion force (NaN: no wheel)"),
        "wheel_angular_speed": _var(("wheel", "time"), extra.get("wheel_angular_speed", nan_w), "rad/s",
                                    "wheel angular speed (NaN: no wheel)"),
        "coupler_force": _var(("coupler", "time"), extra.get("coupler_force", np.zeros((n_couplers, n_t))), "N",
                              "coupler force, tension positive"),
        "rail_deflection": _var(("snapshot", "r"), h.snapshots, "m", "rail deflection, positive up"),
        "rail_deflection_at_wheel": _var(("wheel", "time"), h.rail_at_load, "m",
                                         "rail deflection under each wheel or load, positive up"),
    }
    coords = {
        "time": _var(("time",), h.time, "s", "time after the settling phase"),
        "car": _var(("car",), np.arange(n_cars), "1", "car index, front to back"),
        "wheel": _var(("wheel",), np.arange(n_w), "1", "global wheel index, front to back"),
        "wheel_car": _var(("wheel",), wheel_car, "1", "car of each wheel"),
        "wheel_position": _var(("wheel",), wheel_position, "1", "position 1..4 within its railcar"),
        "coupler": _var(("coupler",), np.arange(n_couplers), "1", "coupler between car i and i + 1"),
        "snapshot": _var(("snapshot",), h.snapshot_times, "s", "snapshot time after t = 0"),
        "r": _var(("r",), h.r, "m", "moving coordinate, positive ahead, origin at the leading car or load"),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({"scenario": scenario_toml, "railmem_version": version, "status": h.status.value,
                     "method": h.method})
    return ds
