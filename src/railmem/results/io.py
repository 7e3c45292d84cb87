"""Writing results: the one place files are written, always atomically (temporary file, then rename)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from ..solver.history import Status
from .result import Fields, Result

__all__ = ["write_result", "read_result", "read_fields", "atomic_write_text", "atomic_write_bytes",
           "atomic_write_dataset", "atomic_write_fields"]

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
    fields = result.fields if result.fields is not None else Fields.from_xarray(result.dataset)
    atomic_write_fields(out / "result.nc", fields)
    atomic_write_text(out / "summary.json", summary_json(result.summary))
    return out


def read_fields(path: str | Path) -> Fields:
    """The :class:`Fields` of a ``result.nc`` (as :func:`atomic_write_fields` or xarray writes it), every array
    read into memory and the file closed, without importing xarray: the data variables and coordinates in the
    file's order (a coordinate is a variable named as its dimension, or one that a ``coordinates`` attribute
    lists), their attributes but the encoding ones (``_FillValue``, ``coordinates``), the global attributes."""
    import netCDF4

    with netCDF4.Dataset(path, "r") as nc:
        nc.set_auto_mask(False)  # NaN stays NaN (the fill value), as xarray decodes it
        named = set()
        for v in [nc, *nc.variables.values()]:
            if "coordinates" in v.ncattrs():
                named.update(v.getncattr("coordinates").split())
        variables, coords = {}, {}
        for name, v in nc.variables.items():
            data = v[...] if v.size else np.zeros(v.shape, dtype=v.dtype if v.dtype is not str else object)
            data = np.asarray(data)
            if data.dtype.kind == "O":
                data = data.astype(str)
            attrs = {k: v.getncattr(k) for k in v.ncattrs() if k not in ("_FillValue", "coordinates")}
            target = coords if (v.dimensions == (name,) or name in named) else variables
            target[name] = (tuple(v.dimensions), data, attrs)
        attrs = {k: nc.getncattr(k) for k in nc.ncattrs() if k != "coordinates"}
    return Fields(variables, coords, attrs)


def read_result(folder: str | Path) -> Result:
    """The :class:`Result` in ``folder`` (``result.nc`` and ``summary.json``, as :func:`write_result` or a sweep
    case writes them), read into memory and the file closed (:func:`read_fields`): ``result.dataset`` is then
    built from its fields as for a run in this process. The scenario text is the file's own record of it."""
    folder = Path(folder)
    summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    fields = read_fields(folder / "result.nc")
    return Result(fields=fields, summary=summary, status=Status(summary["status"]),
                  scenario_toml=str(fields.attrs.get("scenario", "")))
