"""What a chapter's report module declares: its figures, its comparison tables, and the rows of those tables.

A chapter module ``railmem.report.chN`` holds four names (see :mod:`railmem.report`):
``CHAPTER`` (int), ``TITLE`` (str), ``FIGURES`` (a tuple of :class:`FigureSpec`) and ``TABLES`` (a tuple of
:class:`TableSpec`). A figure's ``plot(data, fig)`` draws ``results[key]`` on an empty matplotlib Figure; a
table's ``build(results)`` turns the chapter's whole result dict into a :class:`Comparison`. The row helpers
below apply the usual criteria: a numeric tolerance, exact to the printed precision, Y/N agreement, and a claim
of the thesis's text checked by a stated test.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = ["FigureSpec", "TableSpec", "Row", "Comparison", "numeric_row", "rounded_row", "yes_no_row",
           "claim_row", "yn", "index_of"]


@dataclass(frozen=True, slots=True)
class FigureSpec:
    """One figure: ``id`` names the PNG (``<id>.png``); ``plot(data, fig)`` draws ``results[key or id]``.

    ``caption(data)``, if given, returns a line of key numbers printed under the figure.
    ``size`` is the figure size in inches (width, height).
    """

    id: str
    title: str
    plot: Callable[[Any, Any], None]
    key: str | None = None
    caption: Callable[[Any], str] | None = None
    size: tuple[float, float] = (7.0, 4.2)

    @property
    def data_key(self) -> str:
        return self.key or self.id


@dataclass(frozen=True, slots=True)
class TableSpec:
    """One comparison table: ``build(results)`` gets the chapter's whole result dict."""

    id: str
    title: str
    build: Callable[[dict[str, Any]], Comparison]


@dataclass(frozen=True, slots=True)
class Row:
    """One compared cell: railmem's value, the thesis's, their difference, and the verdict.

    ``ok`` is True (pass / agree), False (fail / disagree) or None (shown for information, no criterion).
    Values are numbers or short strings; numbers are shown with the table's ``fmt``.
    """

    label: str
    railmem: Any
    thesis: Any
    difference: Any = None
    ok: bool | None = None
    note: str = ""


@dataclass(frozen=True, slots=True)
class Comparison:
    """A table of railmem's values beside the thesis's printed ones.

    ``tolerance`` states the criterion in words, ``source`` where the thesis's values come from (table, page,
    printed precision), ``fmt`` the format of numeric values (``"{:.3g}"``), ``verdicts`` the words shown for
    ``ok`` True / False (``("pass", "fail")`` or ``("agree", "disagree")``).
    """

    title: str
    tolerance: str
    rows: tuple[Row, ...]
    source: str = ""
    fmt: str = "{:.4g}"
    verdicts: tuple[str, str] = ("pass", "fail")
    columns: tuple[str, str, str] = ("railmem", "thesis", "difference")
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def passed(self) -> int:
        return sum(r.ok is True for r in self.rows)

    @property
    def failed(self) -> int:
        return sum(r.ok is False for r in self.rows)

    @property
    def checked(self) -> int:
        return self.passed + self.failed


def yn(flag: Any) -> str:
    """'Y' or 'N' (the thesis's notation for a jumping wheel)."""
    return "Y" if bool(flag) else "N"


def index_of(values: Sequence[float], value: float, *, rtol: float = 1e-9, atol: float = 1e-12) -> int:
    """Index of ``value`` in ``values`` (floats compared with a tolerance); ValueError if absent."""
    for i, v in enumerate(values):
        if math.isclose(float(v), float(value), rel_tol=rtol, abs_tol=atol):
            return i
    raise ValueError(f"{value!r} not in {list(values)!r}")


def _finite(x: Any) -> bool:
    return isinstance(x, int | float) and math.isfinite(x)


def numeric_row(label: str, railmem: float, thesis: float, *, rel: float | None = None, abs_: float | None = None,
                note: str = "") -> Row:
    """Pass if |railmem - thesis| <= abs_ or <= rel |thesis| (either given criterion suffices)."""
    if not (_finite(railmem) and _finite(thesis)):
        return Row(label, railmem, thesis, None, False, note or "not a finite value")
    d = float(railmem) - float(thesis)
    ok = (abs_ is not None and abs(d) <= abs_) or (rel is not None and abs(d) <= rel * abs(float(thesis)))
    parts = [f"{d / thesis:+.2%}"] if thesis and d else []
    return Row(label, float(railmem), float(thesis), d, bool(ok), "; ".join(parts + ([note] if note else [])))


def rounded_row(label: str, railmem: float, thesis: float, decimals: int, note: str = "") -> Row:
    """Pass if railmem's value rounded to the printed ``decimals`` equals the printed value."""
    if not (_finite(railmem) and _finite(thesis)):
        return Row(label, railmem, thesis, None, False, note or "not a finite value")
    ok = round(float(railmem), decimals) == round(float(thesis), decimals)
    return Row(label, float(railmem), float(thesis), float(railmem) - float(thesis), ok, note)


def yes_no_row(label: str, railmem: Any, thesis: str, note: str = "") -> Row:
    """Agree if railmem's flag (bool or 'Y'/'N') equals the thesis's printed 'Y'/'N'."""
    r = railmem if isinstance(railmem, str) else yn(railmem)
    t = thesis.strip().upper()
    return Row(label, r, t, "agree" if r == t else "disagree", r == t, note)


def claim_row(label: str, railmem: Any, thesis: str, ok: bool | None, criterion: str, note: str = "") -> Row:
    """A statement of the thesis's text (``thesis``) checked by ``criterion`` on railmem's value."""
    return Row(label, railmem, thesis, criterion, ok, note)
