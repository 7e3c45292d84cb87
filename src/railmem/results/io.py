"""Writing results: the one place files are written, always atomically (temporary file, then rename)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

from .result import Result

__all__ = ["write_result", "atomic_write_text", "atomic_write_bytes", "atomic_write_dataset"]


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
    enc = {v: {"zlib": True, "complevel": 4} for v in ds.data_vars if ds[v].size > 0}
    _atomic(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", encoding=enc))


def summary_json(summary: dict[str, Any]) -> str:
    return json.dumps(summary, indent=2, allow_nan=False) + "\n"


def write_result(result: Result, out: str | Path) -> Path:
    """Write ``out/result.nc`` and ``out/summary.json`` (each atomically); returns the folder."""
    out = Path(out)
    atomic_write_dataset(out / "result.nc", result.dataset)
    atomic_write_text(out / "summary.json", summary_json(result.summary))
    return out
