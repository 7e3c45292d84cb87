"""Run many scenarios on every core (a process pool). The Dask-based, resumable sweep lives in
:mod:`railmem.studies.sweep`; studies use this lighter path for their grids of cases."""

from __future__ import annotations

import os
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor

from ..results.result import Result
from ..scenario import Scenario

__all__ = ["run_many", "default_workers"]


def default_workers() -> int:
    """Worker processes: RAILMEM_WORKERS if set, else the number of cores."""
    env = os.environ.get("RAILMEM_WORKERS")
    return max(1, int(env)) if env else max(1, os.cpu_count() or 1)


def _run_one(s: Scenario) -> Result:
    from ..simulate import run

    return run(s)


def run_many(scenarios: Sequence[Scenario], workers: int | None = None) -> list[Result]:
    """Results of ``scenarios`` in order; ``workers`` processes (1: in this process)."""
    workers = default_workers() if workers is None else workers
    if workers <= 1 or len(scenarios) <= 1:
        return [_run_one(s) for s in scenarios]
    with ProcessPoolExecutor(max_workers=min(workers, len(scenarios))) as pool:
        return list(pool.map(_run_one, scenarios, chunksize=1))
