"""Run the studies' scenarios through the sweep's machinery (:mod:`railmem.studies.sweep`).

Every scenario is a case: it runs in its own folder ``<cases>/<case_id>/`` (``scenario.toml``, ``result.nc``,
then ``summary.json``), written by the sweep's own :func:`~railmem.studies.sweep._run_case`, so a complete
folder is never run again: a study killed part-way resumes where it stopped, and cases shared by several
figures (or found by ``railmem sweep`` in the same folder) run once. The studies get back :class:`Result`
objects read from the folders (:func:`railmem.results.io.read_result`: summary and histories in memory).

``<cases>`` is the folder set by :func:`cases_folder` (``railmem reproduce --out DIR`` sets ``DIR/cases``),
else a temporary folder of this process, removed when it exits. Cases run on a Dask ``LocalCluster`` of
single-threaded worker processes started on the first call that needs one and kept for every later call
(closed at exit, or by :func:`close_cluster`); one case, or ``workers`` = 1, runs in this process, through the
same folder. Without Dask installed (or if no cluster can start), a process pool runs the same cases.
"""

from __future__ import annotations

import atexit
import contextlib
import logging
import os
import shutil
import sys
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from ..results.io import read_result
from ..results.result import Result
from ..scenario import Scenario, scenario_to_toml
from .sweep import Case, _lock, _remove_temporaries, _run_case, case_id, is_complete
from .sweep import _run_pending as _run_on_dask

__all__ = ["run_many", "default_workers", "cases_folder", "cases_dir", "close_cluster"]

log = logging.getLogger(__name__)

#: the folder of case folders set by :func:`cases_folder`; else a temporary one (``_TEMP``)
_CASES: Path | None = None
_TEMP: Path | None = None
#: the shared Dask LocalCluster and its client, and how many workers it has
_DASK: dict[str, Any] = {"cluster": None, "client": None, "workers": 0}


def default_workers() -> int:
    """Worker processes: RAILMEM_WORKERS if set, else the number of cores."""
    env = os.environ.get("RAILMEM_WORKERS")
    return max(1, int(env)) if env else max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def cases_folder(path: str | os.PathLike) -> Iterator[Path]:
    """Within the block, :func:`run_many` keeps its case folders in ``path`` (created if needed)."""
    global _CASES
    folder = Path(path).resolve()
    folder.mkdir(parents=True, exist_ok=True)
    previous, _CASES = _CASES, folder
    try:
        yield folder
    finally:
        _CASES = previous


def cases_dir() -> Path:
    """Where :func:`run_many` keeps its case folders now (see :func:`cases_folder`)."""
    global _TEMP
    if _CASES is not None:
        return _CASES
    if _TEMP is None:
        _TEMP = Path(tempfile.mkdtemp(prefix="railmem-cases-")).resolve()
        atexit.register(shutil.rmtree, _TEMP, ignore_errors=True)
    return _TEMP


def close_cluster() -> None:
    """Close the shared Dask client and LocalCluster, if one was started (also done at exit)."""
    client, cluster = _DASK["client"], _DASK["cluster"]
    _DASK.update(cluster=None, client=None, workers=0)
    for thing in (client, cluster):
        if thing is not None:
            with contextlib.suppress(Exception):
                thing.close()


@contextlib.contextmanager
def _main_script_hidden() -> Iterator[None]:
    """Worker processes are spawned: Python would run the main script again in each (as ``__mp_main__``), and a
    script that calls a study at its top level, without ``if __name__ == "__main__":``, would start studies
    in its workers. They only run railmem's own functions, so hide the script from them while they start
    (as for an interactive session); a main module run by name (``python -m``, pytest) is left as it is."""
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    if main is None or path is None or getattr(main, "__spec__", None) is not None:
        yield
        return
    del main.__file__
    try:
        yield
    finally:
        main.__file__ = path


def _client(workers: int) -> Any:
    """The shared client of a LocalCluster of ``workers`` processes (started, or restarted at another size);
    None if no cluster can be started (then a process pool runs the cases)."""
    client = _DASK["client"]
    if client is not None and _DASK["workers"] == workers and client.status == "running":
        return client
    close_cluster()
    if _DASK.get("broken"):
        return None
    from distributed import Client, LocalCluster

    try:
        with _main_script_hidden():
            # CRITICAL: a worker busy in a long compiled run misses heartbeats and may log a closed connection
            # when the cluster shuts down; a case that really fails comes back as its future's exception
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                                   silence_logs=logging.CRITICAL)
    except Exception as e:  # e.g. no local sockets: the studies still run
        _DASK["broken"] = True
        log.warning("cannot start a Dask LocalCluster (%s: %s); the studies run on a process pool",
                    type(e).__name__, e)
        return None
    _DASK.update(cluster=cluster, client=Client(cluster), workers=workers)
    if not _DASK.get("atexit"):
        atexit.register(close_cluster)
        _DASK["atexit"] = True
    log.info("started a Dask LocalCluster of %d workers for the studies", workers)
    return _DASK["client"]


def _have_dask() -> bool:
    try:
        import distributed  # noqa: F401
    except ImportError:
        return False
    return True


def _run_pending(pending: list, root: Path, workers: int) -> dict[str, str]:
    """Run the incomplete cases into their folders; returns {case id: error} of those that failed."""
    if workers <= 1 or len(pending) == 1:
        answers = {c.id: _run_case(c.scenario, scenario_to_toml(c.scenario), str(root / c.id)) for c in pending}
        return {k: a["error"] for k, a in answers.items() if "error" in a}
    client = _client(workers) if _have_dask() else None
    if client is not None:
        rows: dict[str, dict[str, Any]] = {}
        _run_on_dask(client, pending, root, rows, lambda: None)
        return {k: r["message"] for k, r in rows.items() if r["status"] == "error"}
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(workers, len(pending))) as pool:
        futures = {c.id: pool.submit(_run_case, c.scenario, scenario_to_toml(c.scenario), str(root / c.id))
                   for c in pending}
        answers = {k: f.result() for k, f in futures.items()}
    return {k: a["error"] for k, a in answers.items() if "error" in a}


def run_many(scenarios: Sequence[Scenario], workers: int | None = None) -> list[Result]:
    """Results of ``scenarios`` in order, each run as a case of :func:`cases_dir` (complete cases are read back,
    not run again) on ``workers`` processes (default :func:`default_workers`; 1: in this process).

    Raises
    ------
    RuntimeError
        If a case fails (its traceback is in its folder's ``error.txt``); the other cases are still run and
        kept.
    """
    workers = default_workers() if workers is None else workers
    if not scenarios:
        return []
    root = cases_dir()
    ids = [case_id(s) for s in scenarios]
    cases = {i: Case(values=(), scenario=s, id=i) for i, s in zip(ids, scenarios, strict=True)}
    with _lock(root):
        pending = [c for c in cases.values() if not is_complete(root / c.id)]
        log.info("%d cases in %s: %d complete, %d to run", len(cases), root, len(cases) - len(pending), len(pending))
        for c in pending:
            _remove_temporaries(root / c.id)
        errors = _run_pending(pending, root, workers) if pending else {}
        if errors:
            k, msg = next(iter(errors.items()))
            raise RuntimeError(f"{len(errors)} of {len(cases)} cases failed; case {k} ({cases[k].scenario.title}): "
                               f"{msg} (traceback in {root / k / 'error.txt'})")
        results = {i: read_result(root / i) for i in cases}
    return [results[i] for i in ids]
