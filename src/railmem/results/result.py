"""The Result of a run: an xarray Dataset of histories with units, and the summary dict (DESIGN.md).

A run fills a :class:`Fields` (plain NumPy arrays with their dimensions and attributes); ``Result.dataset``
turns it into an ``xarray.Dataset`` on first use, and :func:`railmem.results.io.write_result` writes it to
NetCDF through netCDF4 directly. So ``railmem run`` never imports xarray (and, through it, pandas, dask and
distributed: about a second of start-up); a notebook that looks at ``result.dataset`` pays that once.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..solver.history import History, Status

__all__ = ["Result", "Fields", "to_fields"]


@dataclass(eq=False)
class Fields:
    """The content of a result dataset: ``variables`` and ``coords`` map a name to (dims, data, attrs); the
    dimension coordinates are the coords whose dims are their own name; ``attrs`` are the global attributes."""

    variables: dict[str, tuple[tuple[str, ...], np.ndarray, dict[str, str]]]
    coords: dict[str, tuple[tuple[str, ...], np.ndarray, dict[str, str]]]
    attrs: dict[str, str]

    def add(self, name: str, dims: tuple[str, ...], data, units: str, long_name: str) -> None:
        """Add (or replace) a data variable."""
        self.variables[name] = (tuple(dims), np.asarray(data), {"units": units, "long_name": long_name})

    def add_coord(self, name: str, dims: tuple[str, ...], data, attrs: dict[str, str] | None = None) -> None:
        self.coords[name] = (tuple(dims), np.asarray(data), dict(attrs or {}))

    def sizes(self) -> dict[str, int]:
        """Each dimension's length, in the order the dimensions first appear (data variables, then coords)."""
        out: dict[str, int] = {}
        for dims, data, _ in [*self.variables.values(), *self.coords.values()]:
            for d, n in zip(dims, data.shape, strict=True):
                if out.setdefault(d, n) != n:
                    raise ValueError(f"dimension {d!r} has lengths {out[d]} and {n}")
        return out

    def to_xarray(self):
        import xarray as xr

        ds = xr.Dataset({k: xr.Variable(d, a, attrs=dict(at)) for k, (d, a, at) in self.variables.items()},
                        coords={k: xr.Variable(d, a, attrs=dict(at)) for k, (d, a, at) in self.coords.items()})
        ds.attrs.update(self.attrs)
        return ds

    @classmethod
    def from_xarray(cls, ds) -> Fields:
        """The Fields of an ``xarray.Dataset`` (as :meth:`to_xarray` makes or ``result.nc`` holds): data
        variables, then coordinates, each with its dimensions, values and attributes. Strings read back from
        NetCDF (object arrays) become fixed-width string arrays again."""

        def item(v):
            a = np.asarray(v.values)
            return tuple(v.dims), (a.astype(str) if a.dtype.kind == "O" else a), dict(v.attrs)

        return cls({k: item(v) for k, v in ds.data_vars.items()}, {k: item(v) for k, v in ds.coords.items()},
                   dict(ds.attrs))


@dataclass(eq=False)
class Result:
    """What ``railmem.run`` returns: ``dataset`` (histories, an ``xarray.Dataset`` built on first use),
    ``summary`` (metrics), ``status``; ``fields`` holds the same arrays without xarray.

    A result read back from a folder (:meth:`from_folder`) holds its arrays in memory, as a run's. ``fields`` may
    be None for a Result made from a Dataset alone (``Result(None, summary, status, toml, _dataset=ds)``):
    ``dataset`` and :func:`~railmem.results.io.write_result` work on it.
    """

    fields: Fields | None
    summary: dict[str, Any]
    status: Status
    scenario_toml: str
    _dataset: Any = field(default=None, repr=False)

    @property
    def dataset(self):
        """The histories as an ``xarray.Dataset`` (dimensions time, car, wheel, coupler, snapshot, r, ...)."""
        if self._dataset is None:
            if self.fields is None:
                raise ValueError("this Result has neither fields nor a dataset")
            self._dataset = self.fields.to_xarray()
        return self._dataset

    @classmethod
    def from_folder(cls, folder) -> Result:
        """The result written to ``folder`` (``result.nc``, ``summary.json``) by ``railmem run`` or a sweep case,
        read into memory (the file is closed): :func:`railmem.results.io.read_result`."""
        from .io import read_result

        return read_result(folder)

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
    return (tuple(dims), np.asarray(data), {"units": units, "long_name": long_name})


def to_fields(h: History, *, wheel_car: np.ndarray, wheel_position: np.ndarray, n_cars: int,
              n_couplers: int, scenario_toml: str, version: str) -> Fields:
    """Histories → Fields with dimensions time, car, wheel, coupler, snapshot, r; every variable has units."""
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
    return Fields(data, coords, {"scenario": scenario_toml, "railmem_version": version,
                                 "status": h.status.value, "method": h.method})
