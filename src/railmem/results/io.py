"""Writing results: the one place files are written, always atomically (temporary file, then rename)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from .result import Fields, Result

__all__ = ["write_result", "atomic_write_text", "atomic_write_bytes", "atomic_write_dataset", "atomic_write_fields"]

#: compression of the data variables (coordinates are stored plain), as xarray's encoding {"zlib", "complevel"}
COMPRESSION = {"zlib": True, "complevel": 4, "shuffle": True}


def _publish(tmp: str, path: Path) -> None:
    """Give the temporary file the usual permissions, flush it, rename it over ``path``, flush the folder."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    fd = os.open(tmp, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)
    try:
        dfd = os.open(path.parent, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory descriptors
        return
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


def _atomic(path: Path, write) -> None:
    """Create ``path``'s folder, call ``write(tmp_path)`` on a temporary file beside it, then publish it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        _publish(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and an atomic rename."""
    _atomic(path, lambda tmp: Path(tmp).write_bytes(data))


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` through a temporary file in the same folder and an atomic rename."""
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_dataset(path: Path, ds: Any) -> None:
    """Write an xarray Dataset as compressed NetCDF-4, atomically (flushed to disk before the rename)."""
    enc = {v: {"zlib": True, "complevel": COMPRESSION["complevel"]} for v in ds.data_vars if ds[v].size > 0}
    _atomic(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", encoding=enc))


def _write_fields(tmp: str, fields: Fields) -> None:
    """NetCDF-4 file of ``fields`` laid out as xarray's ``to_netcdf`` lays out the same Dataset (same
    dimensions, variable order, dtypes, ``_FillValue`` NaN on floats, ``coordinates`` attributes, compression):
    ``xarray.open_dataset`` cannot tell the two apart (tests/unit/test_results_io.py checks it)."""
    import netCDF4

    nondim = [k for k, (dims, _, _) in fields.coords.items() if dims != (k,)]
    attached: set[str] = set()
    with netCDF4.Dataset(tmp, "w", format="NETCDF4") as nc:
        for d, n in fields.sizes().items():
            nc.createDimension(d, n)
        for is_data, items in ((True, fields.variables), (False, fields.coords)):
            for name, (dims, data, attrs) in items.items():
                kind = data.dtype.kind
                if kind == "f":
                    v = nc.createVariable(name, data.dtype, dims, fill_value=np.nan,
                                          **(COMPRESSION if is_data and data.size else {}))
                elif kind in "iu":
                    v = nc.createVariable(name, data.dtype, dims, **(COMPRESSION if is_data and data.size else {}))
                elif kind == "U":
                    v = nc.createVariable(name, str, dims)
                    data = data.astype(object)
                else:
                    raise TypeError(f"{name}: cannot write dtype {data.dtype} to NetCDF")
                for k, val in attrs.items():
                    v.setncattr(k, val)
                if is_data:
                    coords = [c for c in nondim if set(fields.coords[c][0]) <= set(dims)]
                    attached.update(coords)
                    if coords:
                        v.setncattr("coordinates", " ".join(coords))
                if data.size:
                    v[...] = data
        for k, val in fields.attrs.items():
            nc.setncattr(k, val)
        rest = [c for c in nondim if c not in attached]
        if rest:
            nc.setncattr("coordinates", " ".join(rest))


def atomic_write_fields(path: Path, fields: Fields) -> None:
    """Write a result's :class:`Fields` as compressed NetCDF-4, atomically, without importing xarray."""
    _atomic(path, lambda tmp: _write_fields(tmp, fields))


def summary_json(summary: dict[str, Any]) -> str:
    return json.dumps(summary, indent=2, allow_nan=False) + "\n"


def write_result(result: Result, out: str | Path) -> Path:
    """Write ``out/result.nc`` and ``out/summary.json`` (each atomically); returns the folder."""
    out = Path(out)
    atomic_write_fields(out / "result.nc", result.fields)
    atomic_write_text(out / "summary.json", summary_json(result.summary))
    return out
