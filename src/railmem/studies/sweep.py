"""Parameter sweeps on Dask: the cartesian product of a few varied keys, one folder per case, resumable.

A sweep takes a base scenario (a TOML file or dict, plus ``--set`` overrides) and, for every combination of
the ``--vary`` values, runs the base with those dotted keys set, exactly as ``railmem run --set`` would.
Each case lives in ``DIR/<id>/``, ``<id>`` the first 16 hex digits of the sha256 of the case's full scenario
TOML (:func:`case_id`), and holds ``scenario.toml``, ``result.nc`` and, written last, ``summary.json``.

Resumability: every file is written through a temporary file in the same folder, flushed to disk and
renamed. ``summary.json`` is renamed into place only after ``result.nc`` is complete on disk, so a case
whose ``summary.json`` exists (and parses) is complete, and is skipped by the next sweep. A sweep killed at
any moment (even by SIGKILL) therefore loses at most the cases that were running; the next sweep on the
same ``DIR`` removes the temporary files they left (``.*.tmp``) and runs them again. A lock on
``DIR/.railmem-sweep.lock`` keeps two sweeps from working in the same folder at once.

Cases run on Dask: a ``distributed.LocalCluster`` of single-threaded worker processes by default, or an
existing scheduler (``tcp://host:port``) whose workers see ``DIR`` at the same path. A case that raises
inside its worker is recorded with status ``"error"`` (its traceback in ``DIR/<id>/error.txt``) and the
sweep goes on; it is run again by the next sweep. ``DIR/sweep.csv`` tables every case.

The thesis studies run their scenarios through the same case folders and worker function
(:func:`railmem.studies._runner.run_many`).
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import itertools
import json
import logging
import os
import traceback
import uuid
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .._validate import ScenarioError
from ..results.io import atomic_write_fields, atomic_write_text, summary_json
from ..scenario import Scenario, _parse_value, load_scenario, scenario_to_toml

__all__ = ["Case", "SweepSummary", "parse_vary", "build_cases", "case_id", "is_complete", "run_sweep",
           "SUMMARY_FIELDS"]

log = logging.getLogger(__name__)

#: scalar summary fields that come first in ``sweep.csv`` (any other scalar field follows them).
SUMMARY_FIELDS = ("braking_time_s", "braking_distance_m", "max_deceleration_m_s2", "daf_max", "contact_lost",
                  "steps", "wall_time_s")
_LOCK_NAME = ".railmem-sweep.lock"


@dataclass(frozen=True, slots=True)
class Case:
    """One point of the sweep: the varied keys' values, the full scenario and its folder name."""

    values: tuple[tuple[str, Any], ...]
    scenario: Scenario
    id: str

    def label(self) -> str:
        return ", ".join(f"{k}={_cell(v)}" for k, v in self.values)


@dataclass(frozen=True, slots=True)
class SweepSummary:
    """What a sweep did: ``done`` cases run now, ``skipped`` (complete on disk), ``failed`` (errors).

    ``diverged`` counts the cases (run now or skipped) whose run diverged; they are complete and not failed.
    ``rows`` are the rows of ``sweep.csv``, in the order of the cartesian product.
    """

    total: int
    done: int
    skipped: int
    failed: int
    diverged: int
    out: Path
    rows: list[dict[str, Any]] = field(repr=False)

    def __str__(self) -> str:
        text = (f"sweep of {self.total} cases: {self.done} done, {self.skipped} skipped (already complete), "
                f"{self.failed} failed")
        if self.diverged:
            text += f", {self.diverged} diverged"
        return f"{text}; table in {self.out / 'sweep.csv'}"


# ------------------------------------------------------------------------------------------- cases

def _split_values(text: str) -> list[str]:
    """Split ``v1,v2,...`` at the commas outside brackets, braces and quotes (``[0.1,0.2],[0.3]`` is two)."""
    out, depth, quote, start = [], 0, "", 0
    for i, ch in enumerate(text):
        if quote:
            if ch == quote:
                quote = ""
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append(text[start:i].strip())
            start = i + 1
    out.append(text[start:].strip())
    return out


def parse_vary(items: Sequence[str]) -> list[tuple[str, list[str]]]:
    """``["key=v1,v2", ...]`` → ``[(key, ["v1", "v2"]), ...]``; each value is later parsed like a --set value.

    Raises
    ------
    ScenarioError
        Naming the argument: no ``=``, an empty key, no values, an empty value, a key given twice.
    """
    out: list[tuple[str, list[str]]] = []
    for item in items:
        if "=" not in item:
            raise ScenarioError(f"--vary {item!r}: must be key=v1,v2,..., e.g. motion.braking_torque=9e3,11e3",
                                key=item)
        key, text = (part.strip() for part in item.split("=", 1))
        if not key or not all(key.split(".")):
            raise ScenarioError(f"--vary {item!r}: empty key in the dotted path", key=item)
        if not text:
            raise ScenarioError(f"--vary {item!r}: no values after '=' (give key=v1,v2,...)", key=key)
        values = _split_values(text)
        if not all(values):
            raise ScenarioError(f"--vary {item!r}: empty value in the list", key=key)
        if any(k == key for k, _ in out):
            raise ScenarioError(f"--vary {key}: given twice (list all its values in one --vary)", key=key)
        out.append((key, values))
    if not out:
        raise ScenarioError("--vary: at least one key=v1,v2,... is needed")
    return out


def case_id(scenario: Scenario) -> str:
    """The case's folder name: the first 16 hex digits of the sha256 of its full scenario TOML."""
    return hashlib.sha256(scenario_to_toml(scenario).encode("utf-8")).hexdigest()[:16]


def build_cases(source: str | Path | dict | None, vary: Sequence[tuple[str, Sequence[str]]],
                sets: Sequence[str] = ()) -> list[Case]:
    """Every case of the cartesian product (the last key varying fastest), each one validated.

    ``source`` and ``sets`` are the base scenario as for :func:`railmem.load_scenario`; each case adds
    ``key=value`` for its values of ``vary``, after ``sets``.

    Raises
    ------
    ScenarioError
        Before anything runs: a bad base scenario, or a bad key or value (the message names the --vary
        assignment) or a case refused by :func:`railmem.simulate.preflight` (e.g. a time step the explicit
        contact scheme cannot resolve), or two combinations that give the same scenario.
    """
    from ..simulate import preflight

    load_scenario(source, list(sets))  # the base alone first, so that its errors read as they do for `run`
    keys = [k for k, _ in vary]
    cases: list[Case] = []
    seen: dict[str, Case] = {}
    for combo in itertools.product(*(values for _, values in vary)):
        assignment = [f"{k}={v}" for k, v in zip(keys, combo, strict=True)]
        try:
            s = load_scenario(source, [*sets, *assignment])
            preflight(s)
        except ScenarioError as e:
            raise ScenarioError(f"--vary {', '.join(assignment)}: {e}", key=e.key, detail=e.detail) from None
        case = Case(values=tuple((k, _parse_value(v)) for k, v in zip(keys, combo, strict=True)), scenario=s,
                    id=case_id(s))
        if case.id in seen:
            raise ScenarioError(f"--vary: {seen[case.id].label()} and {case.label()} give the same scenario "
                                "(a value listed twice?)")
        seen[case.id] = case
        cases.append(case)
    return cases


# ------------------------------------------------------------------------------------------- on disk

def _read_summary(folder: Path) -> dict[str, Any] | None:
    try:
        summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return summary if isinstance(summary, dict) else None


def is_complete(folder: Path) -> bool:
    """A case folder is complete when its ``summary.json`` parses and ``result.nc`` is there."""
    return _read_summary(folder) is not None and (folder / "result.nc").is_file()


def _remove_temporaries(folder: Path) -> int:
    """Remove the ``.*.tmp`` files a killed writer left in ``folder``; returns how many."""
    n = 0
    if folder.is_dir():
        for tmp in folder.glob(".*.tmp"):
            with contextlib.suppress(OSError):
                tmp.unlink()
                n += 1
    return n


def _fsync(path: Path) -> None:
    """Flush a file's (or a folder's entries') data to disk; a no-op where folders cannot be opened."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def _lock(out: Path) -> Iterator[None]:
    """Hold ``out/.railmem-sweep.lock`` (released by the OS even if the process is killed)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX: no lock
        yield
        return
    with open(out / _LOCK_NAME, "a+", encoding="utf-8") as f:
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.seek(0)
            pid = f.read().strip() or "?"
            raise ScenarioError(f"--out {out}: another railmem sweep or study (pid {pid}) is working in this "
                                "folder") from None
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        try:
            yield
        finally:
            fcntl.flock(f.fileno(), fcntl.LOCK_UN)


def _run_case(scenario: Scenario, toml_text: str, folder: str) -> dict[str, Any]:
    """Run one case and write its folder; runs inside a Dask worker and never raises."""
    from ..simulate import run

    path = Path(folder)
    try:
        path.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path / "scenario.toml", toml_text)
        result = run(scenario)
        atomic_write_fields(path / "result.nc", result.fields)
        _fsync(path / "result.nc")  # on disk before summary.json says the case is complete
        _fsync(path)
        atomic_write_text(path / "summary.json", summary_json(result.summary))
        _fsync(path)
        (path / "error.txt").unlink(missing_ok=True)
        return {"summary": result.summary}
    except Exception as e:  # a failing case must not stop the sweep
        with contextlib.suppress(OSError):
            atomic_write_text(path / "error.txt", traceback.format_exc())
        return {"error": _one_line(e)}


def _one_line(e: BaseException) -> str:
    return " ".join(f"{type(e).__name__}: {e}".split())


# ------------------------------------------------------------------------------------------- table

def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, list | tuple | dict):
        return json.dumps(v)
    return str(v)


def _row(case: Case, status: str, message: str, summary: dict[str, Any] | None) -> dict[str, Any]:
    row: dict[str, Any] = dict(case.values)
    row.update({"case": case.id, "status": status, "message": message})
    if summary is not None:
        for k in SUMMARY_FIELDS:
            row[k] = summary.get(k)
        for k, v in summary.items():
            name = "run_status" if k == "status" else k
            if name not in row and (v is None or isinstance(v, bool | int | float | str)):
                row[name] = v
    return row


def _status(summary: dict[str, Any]) -> str:
    return "diverged" if summary.get("status") == "diverged" else "ok"


def _csv_text(rows: list[dict[str, Any]], keys: Sequence[str]) -> str:
    columns = [*keys, "case", "status", "message", *SUMMARY_FIELDS]
    for row in rows:
        columns.extend(k for k in row if k not in columns)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        w.writerow([_cell(row.get(c)) for c in columns])
    return buf.getvalue()


# ------------------------------------------------------------------------------------------- Dask

def _parse_cluster(cluster: str | None) -> tuple[str, int | str]:
    """``None`` / ``"local"`` / ``"local:N"`` → ("local", N or 0 = every core); ``tcp://h:p`` → ("address", it)."""
    if cluster is None or cluster == "local":
        return "local", 0
    if cluster.startswith("local:"):
        n = cluster.split(":", 1)[1]
        if not n.isdigit() or int(n) < 1:
            raise ScenarioError(f"--cluster {cluster!r}: local:N needs a whole number of workers N >= 1")
        return "local", int(n)
    if cluster.startswith(("tcp://", "tls://")) and len(cluster) > 6:
        return "address", cluster
    raise ScenarioError(f"--cluster {cluster!r}: must be local, local:N or the address of a Dask scheduler "
                        "(tcp://host:port)")


@contextlib.contextmanager
def _client(kind: str, arg: int | str, pending: int) -> Iterator[Any]:
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - the dask extra is missing
        raise ScenarioError("railmem sweep needs Dask: pip install 'railmem[dask]'") from None
    if kind == "address":
        try:
            client = Client(arg, timeout=10)
        except (OSError, TimeoutError) as e:
            raise ScenarioError(f"--cluster {arg}: cannot connect to the Dask scheduler ({_one_line(e)})") from None
        with client:
            yield client
        return
    from ._runner import default_workers

    n = min(int(arg) or default_workers(), pending)
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as local, Client(local) as client:
        yield client


def run_sweep(
    source: str | Path | dict | None,
    vary: Sequence[str] | Sequence[tuple[str, Sequence[str]]],
    out: str | Path,
    *,
    cluster: str | None = None,
    sets: Sequence[str] = (),
    progress: Callable[[int, int], None] | None = None,
) -> SweepSummary:
    """Run every case of the sweep that is not complete in ``out`` and write ``out/sweep.csv``.

    Parameters
    ----------
    source : the base scenario: a TOML file, a dict, or None (the thesis's default case).
    vary : ``["key=v1,v2,...", ...]`` (or already parsed by :func:`parse_vary`).
    out : the sweep's folder; one sub-folder per case.
    cluster : None or "local" (a LocalCluster with a worker per core), "local:N" (N workers) or the address
        of a running Dask scheduler ("tcp://host:port") whose workers can write ``out`` at the same path.
    sets : ``key=value`` overrides of the base scenario, as for ``railmem run --set``.
    progress : optional ``progress(finished, total)``, called once at the start (complete cases count as
        finished) and after each case.

    Raises
    ------
    ScenarioError
        Bad --vary, base scenario, case or --cluster, before anything runs; or ``out`` in use by another sweep.
    """
    parsed = parse_vary(vary) if all(isinstance(v, str) for v in vary) else [(k, list(v)) for k, v in vary]
    kind, arg = _parse_cluster(cluster)
    cases = build_cases(source, parsed, sets)
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    keys = [k for k, _ in parsed]
    rows: dict[str, dict[str, Any]] = {}
    with _lock(out):
        _remove_temporaries(out)
        pending = []
        for case in cases:
            folder = out / case.id
            summary = _read_summary(folder) if (folder / "result.nc").is_file() else None
            if summary is not None:
                rows[case.id] = _row(case, _status(summary), "", summary)
            else:
                _remove_temporaries(folder)
                pending.append(case)
        skipped = len(rows)
        log.info("sweep of %d cases in %s: %d complete, %d to run", len(cases), out, skipped, len(pending))
        if progress is not None:
            progress(skipped, len(cases))
        if pending:
            with _client(kind, arg, len(pending)) as client:
                _run_pending(client, pending, out, rows, lambda: progress and progress(len(rows), len(cases)))
        ordered = [rows[c.id] for c in cases]
        atomic_write_text(out / "sweep.csv", _csv_text(ordered, keys))
    failed = sum(r["status"] == "error" for r in ordered)
    return SweepSummary(total=len(cases), done=len(pending) - failed, skipped=skipped, failed=failed,
                        diverged=sum(r["status"] == "diverged" for r in ordered), out=out, rows=ordered)


def _run_pending(client: Any, pending: list[Case], out: Path, rows: dict[str, dict[str, Any]],
                 tick: Callable[[], Any]) -> None:
    from distributed import as_completed

    tag = uuid.uuid4().hex[:8]
    futures = {}
    for case in pending:
        f = client.submit(_run_case, case.scenario, scenario_to_toml(case.scenario), str(out / case.id),
                          key=f"railmem-case-{case.id}-{tag}", pure=False)
        futures[f] = case
    for f in as_completed(futures):
        case = futures[f]
        try:
            answer = f.result()
        except Exception as e:  # the worker died (KilledWorker) or the task could not run at all
            answer = {"error": _one_line(e)}
        if "error" in answer:
            log.warning("case %s (%s) failed: %s", case.id, case.label(), answer["error"])
            rows[case.id] = _row(case, "error", answer["error"], None)
        else:
            rows[case.id] = _row(case, _status(answer["summary"]), "", answer["summary"])
        f.release()
        tick()
