"""The reproduction report: figures (matplotlib's Agg canvas, no pyplot) and tables of railmem's values beside
the thesis's printed ones.

This package is the only importer of matplotlib (STYLE.md). It turns the plain data returned by
``railmem.studies.chN.reproduce(quick, workers)`` into ``out_dir/index.html`` and one PNG per figure.

Adding a chapter
----------------
Write ``railmem/report/chN.py`` with four names, as :mod:`railmem.report.ch3` and :mod:`railmem.report.ch4` do:

* ``CHAPTER = N`` and ``TITLE`` (a line naming the chapter's subject);
* ``FIGURES``: a tuple of :class:`~railmem.report.spec.FigureSpec` ``(id, title, plot, key=None, caption=None,
  size=...)``; ``plot(data, fig)`` draws ``results[key or id]`` on an empty matplotlib Figure and writes
  ``<id>.png``;
* ``TABLES``: a tuple of :class:`~railmem.report.spec.TableSpec` ``(id, title, build)``; ``build(results)`` gets
  the chapter's whole result dict and returns a :class:`~railmem.report.spec.Comparison`, one
  :class:`~railmem.report.spec.Row` per printed value (helpers: ``numeric_row``, ``rounded_row``,
  ``yes_no_row``, ``claim_row``), the printed values read with :func:`railmem.report.thesis_data.read_table`.

A chapter is reported when ``railmem.studies.chN`` has ``reproduce`` and ``railmem.report.chN`` exists; nothing
else needs registering. A figure or table that fails to build is shown as an error box, the others still are.
"""

from __future__ import annotations

import importlib
import importlib.util
import io
import json
import os
import platform
import time
import traceback
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from types import ModuleType
from typing import Any

import matplotlib
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..results.io import atomic_write_bytes, atomic_write_text
from ._html import ChapterOut, FigureOut, TableOut, render_page
from .spec import FigureSpec

__all__ = ["CHAPTERS", "write_report", "reproduce", "chapter_status", "available_chapters", "report_module",
           "ReproduceOutcome"]

#: the thesis's chapters with tables and figures
CHAPTERS = (3, 4, 5, 6)
#: sub-folder of the output folder holding the studies' case folders
CASES_DIR = "cases"
DPI = 110


# ------------------------------------------------------------------------------------------- discovery
def _module_exists(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):
        return False


def report_module(chapter: int) -> ModuleType | None:
    """``railmem.report.ch<chapter>`` if it exists (it must define CHAPTER, TITLE, FIGURES, TABLES)."""
    name = f"{__name__}.ch{chapter}"
    if not _module_exists(name):
        return None
    mod = importlib.import_module(name)
    missing = [k for k in ("TITLE", "FIGURES", "TABLES") if not hasattr(mod, k)]
    if missing:
        raise AttributeError(f"{name} lacks {', '.join(missing)}")
    return mod


def chapter_status(chapter: int) -> str | None:
    """None if the chapter can be reproduced and reported, else why not (one line)."""
    if chapter not in CHAPTERS:
        return f"chapter {chapter} has no tables or figures to reproduce (chapters: {', '.join(map(str, CHAPTERS))})"
    if not _module_exists(f"{__name__}.ch{chapter}"):
        return f"chapter {chapter} has no report module yet (railmem.report.ch{chapter})"
    study = f"railmem.studies.ch{chapter}"
    if not _module_exists(study):
        return f"chapter {chapter} has no study module yet ({study})"
    try:
        mod = importlib.import_module(study)
    except Exception as err:  # a study being written may not import yet
        return f"{study} does not import: {type(err).__name__}: {err}"
    if not callable(getattr(mod, "reproduce", None)):
        return f"{study} has no reproduce(quick, workers)"
    return None


def available_chapters() -> list[int]:
    """The chapters with both a study (with ``reproduce``) and a report module."""
    return [n for n in CHAPTERS if chapter_status(n) is None]


# ------------------------------------------------------------------------------------------- writing
def _short_error(err: BaseException) -> str:
    tb = traceback.extract_tb(err.__traceback__)
    where = f" (at {Path(tb[-1].filename).name}:{tb[-1].lineno})" if tb else ""
    return f"{type(err).__name__}: {err}{where}"


def _render_figure(spec: FigureSpec, results: Mapping[str, Any], out_dir: Path) -> FigureOut:
    out = FigureOut(spec=spec)
    if spec.data_key not in results:
        out.error = f"no data: the study's result has no key {spec.data_key!r}"
        return out
    data = results[spec.data_key]
    try:
        fig = Figure(figsize=spec.size, dpi=DPI)
        FigureCanvasAgg(fig)
        spec.plot(data, fig)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI)
        atomic_write_bytes(out_dir / f"{spec.id}.png", buf.getvalue())
        out.file = f"{spec.id}.png"
        if spec.caption is not None:
            out.caption = spec.caption(data)
    except Exception as err:
        out.file = None
        out.error = _short_error(err)
    return out


def _chapter_out(chapter: int, results: Mapping[str, Any] | None, out_dir: Path, wall_time: float | None,
                 error: str | None) -> ChapterOut:
    mod = report_module(chapter)
    assert mod is not None
    ch = ChapterOut(chapter=chapter, title=mod.TITLE, wall_time_s=wall_time, error=error)
    if error is not None or results is None:
        ch.error = error or "no results"
        return ch
    ch.figures = [_render_figure(spec, results, out_dir) for spec in mod.FIGURES]
    for spec in mod.TABLES:
        t = TableOut(spec=spec)
        try:
            t.comparison = spec.build(dict(results))
        except Exception as err:
            t.error = _short_error(err)
        ch.tables.append(t)
    return ch


def _meta(quick: bool, workers: int | None, wall_times: Mapping[int, float]) -> dict[str, Any]:
    import numpy as np

    from .. import __version__

    return {
        "railmem": __version__,
        "date": datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        "mode": "quick (coarser grids of cases)" if quick else "full",
        "workers": "every core" if workers is None else workers,
        "total wall time": f"{sum(wall_times.values()):.1f} s" if wall_times else "—",
        "host": f"{platform.node()} ({os.cpu_count()} cores)",
        "Python": platform.python_version(),
        "numpy": np.__version__,
        "matplotlib": matplotlib.__version__,
    }


def _write(results_by_chapter: Mapping[int | str, Mapping[str, Any] | None], out_dir: str | os.PathLike,
           quick: bool, *, wall_times: Mapping[int, float] | None = None, errors: Mapping[int, str] | None = None,
           workers: int | None = None) -> tuple[Path, list[ChapterOut]]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    wall_times = {int(k): float(v) for k, v in (wall_times or {}).items()}
    errors = {int(k): v for k, v in (errors or {}).items()}
    results = {int(k): v for k, v in results_by_chapter.items()}
    chapters: list[ChapterOut] = []
    skipped: dict[int, str] = {}
    for n in sorted(set(results) | set(errors)):
        try:
            mod = report_module(n) if n in CHAPTERS else None
        except Exception as err:
            skipped[n] = f"railmem.report.ch{n} does not load: {_short_error(err)}"
            continue
        if mod is None:
            skipped[n] = f"no report module railmem.report.ch{n}"
            continue
        chapters.append(_chapter_out(n, results.get(n), out, wall_times.get(n), errors.get(n)))
    page = render_page(chapters, _meta(quick, workers, wall_times), skipped)
    index = out / "index.html"
    atomic_write_text(index, page)
    summary = {
        "quick": quick,
        "chapters": {str(ch.chapter): {
            "wall_time_s": ch.wall_time_s, "error": ch.error,
            "figures": {f.spec.id: f.file if f.error is None else {"error": f.error} for f in ch.figures},
            "tables": {t.spec.id: ({"passed": t.comparison.passed, "failed": t.comparison.failed,
                                    "checked": t.comparison.checked} if t.comparison else {"error": t.error})
                       for t in ch.tables},
        } for ch in chapters},
        "skipped": {str(k): v for k, v in skipped.items()},
    }
    atomic_write_text(out / "report.json", json.dumps(summary, indent=1) + "\n")
    return index, chapters


def write_report(results_by_chapter: Mapping[int | str, Mapping[str, Any] | None], out_dir: str | os.PathLike,
                 quick: bool, *, wall_times: Mapping[int, float] | None = None,
                 errors: Mapping[int, str] | None = None, workers: int | None = None) -> Path:
    """Write ``out_dir/index.html``, one ``<figure id>.png`` per registered figure and ``report.json``.

    Parameters
    ----------
    results_by_chapter : mapping
        Chapter number (3..6) -> the dict returned by ``railmem.studies.chN.reproduce``. Chapters without a
        report module are listed as not reported.
    out_dir : path
        Folder to write into (created if needed). Every file is written atomically (temporary file, then
        ``os.replace``).
    quick : bool
        Whether the studies ran with ``quick=True`` (shown in the header).
    wall_times : mapping, optional
        Chapter -> wall time of its study [s], shown in the header.
    errors : mapping, optional
        Chapter -> message of a study that failed (shown instead of its figures and tables).
    workers : int, optional
        Worker processes used by the studies (shown in the header).

    Returns
    -------
    Path
        ``out_dir/index.html``.
    """
    return _write(results_by_chapter, out_dir, quick, wall_times=wall_times, errors=errors, workers=workers)[0]


# ------------------------------------------------------------------------------------------- running
@dataclass
class ReproduceOutcome:
    """What :func:`reproduce` did: the page, the wall time per chapter [s], and the chapters' outcomes."""

    index: Path
    wall_times: dict[int, float] = field(default_factory=dict)
    chapters: list[ChapterOut] = field(default_factory=list)

    @property
    def problems(self) -> int:
        """Studies, figures and tables that failed to run or build (disagreements with the thesis are not)."""
        return sum(ch.problems for ch in self.chapters)


def reproduce(chapters: Iterable[int], out_dir: str | os.PathLike, *, quick: bool = False,
              workers: int | None = None, progress: Callable[[str], None] | None = None) -> ReproduceOutcome:
    """Run ``railmem.studies.chN.reproduce(quick, workers)`` for each chapter, then :func:`write_report`.

    The studies' runs are cases of the sweep machinery kept in ``out_dir/cases/`` (one folder per case,
    :mod:`railmem.studies._runner`): a reproduce stopped part-way, even killed, and started again on the same
    ``out_dir`` reads the finished cases back instead of running them again.

    A study that raises is reported as failed; the other chapters still run. ``progress(message)`` is called
    when a chapter starts and ends.
    """
    from ..studies._runner import cases_folder

    say = progress or (lambda _msg: None)
    results: dict[int, Any] = {}
    errors: dict[int, str] = {}
    wall: dict[int, float] = {}
    with cases_folder(Path(out_dir) / CASES_DIR):
        for n in chapters:
            say(f"chapter {n}: running{' (quick)' if quick else ''}")
            t0 = time.perf_counter()
            try:
                study = importlib.import_module(f"railmem.studies.ch{n}")
                results[n] = study.reproduce(quick=quick, workers=workers)
            except Exception as err:
                errors[n] = "".join(traceback.format_exception(err)[-6:])
            wall[n] = time.perf_counter() - t0
            say(f"chapter {n}: {'failed' if n in errors else 'done'} in {wall[n]:.1f} s")
    index, outs = _write(results, out_dir, quick, wall_times=wall, errors=errors, workers=workers)
    return ReproduceOutcome(index=index, wall_times=wall, chapters=outs)
