"""result.nc written through netCDF4 directly (no xarray in ``railmem run``) is the file xarray would write."""

from __future__ import annotations

from pathlib import Path

import netCDF4
import numpy as np
import pytest
import xarray as xr

import railmem
from railmem.results.io import atomic_write_dataset, atomic_write_fields


def _layout(path):
    """Everything a reader can see of a NetCDF file except the values: format, dimensions, variables in order
    with dtype, dimensions, attributes (repr, so NaN fill values compare), filters and chunking."""
    with netCDF4.Dataset(path) as nc:
        rows = [nc.data_model, [(d.name, d.size, d.isunlimited()) for d in nc.dimensions.values()],
                {k: nc.getncattr(k) for k in nc.ncattrs()}]
        for name, v in nc.variables.items():
            rows.append((name, str(v.dtype), v.dimensions, [(k, repr(v.getncattr(k))) for k in v.ncattrs()],
                         v.filters(), v.chunking()))
    return rows


SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


@pytest.mark.parametrize("source, sets", [
    (None, ["solver.end=0.01", "solver.settle_time=0.0"]),  # a railcar: wheels, no couplers, string coordinate
    ("ch3_fig3_2b.toml", ["solver.end=0.01"]),  # a moving load with snapshots
    ("ch6_three_cars.toml", ["solver.end=0.01", "solver.settle_time=0.0"]),  # couplers
])
def test_direct_writer_equals_xarray(tmp_path, source, sets):
    r = railmem.run(railmem.load_scenario(source and SCENARIOS / source, sets))
    atomic_write_fields(tmp_path / "direct.nc", r.fields)
    atomic_write_dataset(tmp_path / "xarray.nc", r.dataset)
    assert _layout(tmp_path / "direct.nc") == _layout(tmp_path / "xarray.nc")
    with xr.open_dataset(tmp_path / "direct.nc") as a, xr.open_dataset(tmp_path / "xarray.nc") as b:
        xr.testing.assert_identical(a, b)
        xr.testing.assert_equal(a, r.dataset)  # and the values are the run's own


def test_fields_reject_inconsistent_dimensions():
    from railmem.results.result import Fields

    f = Fields({}, {}, {})
    f.add("a", ("time",), np.zeros(3), "m", "a")
    f.add("b", ("time",), np.zeros(4), "m", "b")
    with pytest.raises(ValueError, match="time"):
        f.sizes()
