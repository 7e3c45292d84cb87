"""The HTML page: one self-contained file (inline CSS), figures as <img> next to it, coloured verdicts."""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, field
from typing import Any

from .spec import Comparison, FigureSpec, TableSpec

__all__ = ["FigureOut", "TableOut", "ChapterOut", "render_page"]

#: figures wider than this [in] take the page's whole width, the others half of it
WIDE_INCHES = 9.0

CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 1.5em auto; max-width: 1300px;
       padding: 0 1em; color: #222; line-height: 1.35; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.3em; border-bottom: 2px solid #345; padding-bottom: 0.15em; margin-top: 1.8em; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.3em; }
.meta { color: #555; font-size: 0.92em; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.4em 0 0.8em; }
th, td { border: 1px solid #ccc; padding: 2px 7px; text-align: left; vertical-align: top; }
th { background: #e8edf2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.pass { background: #d4f0d9; color: #14532d; font-weight: 600; }
td.fail { background: #fbd5d5; color: #7f1d1d; font-weight: 600; }
td.info { background: #f1f1f1; color: #555; }
.crit { font-size: 0.85em; color: #444; margin: 0.1em 0; }
.error { background: #fbd5d5; border: 1px solid #d33; padding: 0.5em; white-space: pre-wrap; font-family: monospace;
         font-size: 0.85em; }
.figures, .tables { display: flex; flex-wrap: wrap; gap: 0.6em 2%; align-items: flex-start; }
.tables > div { flex: 1 1 560px; max-width: 100%; overflow-x: auto; }
figure { margin: 0.6em 0 1.2em; flex: 0 0 49%; }
figure.wide { flex-basis: 100%; }
figure img { width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.88em; color: #333; margin-top: 0.3em; }
figcaption b { color: #123; }
details > summary { cursor: pointer; font-weight: 600; }
"""


@dataclass
class FigureOut:
    spec: FigureSpec
    file: str | None = None
    caption: str = ""
    error: str | None = None


@dataclass
class TableOut:
    spec: TableSpec
    comparison: Comparison | None = None
    error: str | None = None


@dataclass
class ChapterOut:
    chapter: int
    title: str = ""
    wall_time_s: float | None = None
    figures: list[FigureOut] = field(default_factory=list)
    tables: list[TableOut] = field(default_factory=list)
    error: str | None = None

    @property
    def passed(self) -> int:
        return sum(t.comparison.passed for t in self.tables if t.comparison)

    @property
    def failed(self) -> int:
        return sum(t.comparison.failed for t in self.tables if t.comparison)

    @property
    def problems(self) -> int:
        """Figures or tables that could not be made, plus a failed study."""
        return (self.error is not None) + sum(f.error is not None for f in self.figures) + sum(
            t.error is not None for t in self.tables)


def _e(x: Any) -> str:
    return html.escape(str(x))


def _cell(value: Any, fmt: str) -> tuple[str, str]:
    """(text, css class) of a value."""
    if value is None:
        return "—", ""
    if isinstance(value, bool):
        return ("Y" if value else "N"), ""
    if isinstance(value, int | float):
        if isinstance(value, float) and not math.isfinite(value):
            return str(value), "num"
        return fmt.format(value), "num"
    return str(value), ""


def _duration(s: float | None) -> str:
    if s is None:
        return "—"
    if s < 60:
        return f"{s:.1f} s"
    return f"{int(s // 60)} min {s % 60:.0f} s"


def _comparison(c: Comparison, anchor: str) -> str:
    ok_word, bad_word = c.verdicts
    head = "".join(f"<th>{_e(h)}</th>" for h in ("cell", *c.columns, "verdict", "note"))
    body = []
    for r in c.rows:
        tds = [f"<td>{_e(r.label)}</td>"]
        for v in (r.railmem, r.thesis, r.difference):
            text, cls = _cell(v, c.fmt)
            tds.append(f'<td class="{cls}">{_e(text)}</td>')
        if r.ok is None:
            tds.append('<td class="info">info</td>')
        else:
            tds.append(f'<td class="{"pass" if r.ok else "fail"}">{_e(ok_word if r.ok else bad_word)}</td>')
        tds.append(f"<td>{_e(r.note)}</td>")
        body.append("<tr>" + "".join(tds) + "</tr>")
    counts = f"{c.passed}/{c.checked} {ok_word}" if c.checked else "no criterion"
    notes = "".join(f'<p class="crit">{_e(n)}</p>' for n in c.notes)
    return (f'<h3 id="{_e(anchor)}">{_e(c.title)} — {_e(counts)}</h3>'
            f'<p class="crit"><b>Criterion:</b> {_e(c.tolerance)}</p>'
            + (f'<p class="crit"><b>Thesis values:</b> {_e(c.source)}</p>' if c.source else "") + notes
            + f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>")


def _table_summary(ch: ChapterOut) -> str:
    """One line per table: its title and its count of passing cells, coloured, linking to the table."""
    items = []
    for t in ch.tables:
        anchor = f"ch{ch.chapter}-{t.spec.id}"
        c = t.comparison
        if t.error or c is None:
            cls, text = "fail", "could not be built"
        elif not c.checked:
            cls, text = "info", "information"
        else:
            cls, text = ("pass" if not c.failed else "fail"), f"{c.passed}/{c.checked} {c.verdicts[0]}"
        title = c.title if c is not None else t.spec.title
        items.append(f'<tr><td><a href="#{anchor}">{_e(title)}</a></td><td class="{cls}">{_e(text)}</td></tr>')
    return f"<table><thead><tr><th>table</th><th>cells</th></tr></thead><tbody>{''.join(items)}</tbody></table>"


def _figure(f: FigureOut) -> str:
    wide = ' class="wide"' if f.spec.size[0] > WIDE_INCHES else ""
    if f.error:
        return (f'<figure id="{_e(f.spec.id)}"{wide}><figcaption><b>{_e(f.spec.title)}</b></figcaption>'
                f'<div class="error">{_e(f.error)}</div></figure>')
    cap = f" {_e(f.caption)}" if f.caption else ""
    return (f'<figure id="{_e(f.spec.id)}"{wide}><img src="{_e(f.file)}" alt="{_e(f.spec.title)}">'
            f"<figcaption><b>{_e(f.spec.title)}.</b>{cap}</figcaption></figure>")


def _chapter(ch: ChapterOut) -> str:
    out = [f'<h2 id="ch{ch.chapter}">Chapter {ch.chapter}: {_e(ch.title)}</h2>',
           f'<p class="meta">Wall time of the study: {_duration(ch.wall_time_s)}. Table cells: {ch.passed} pass, '
           f"{ch.failed} fail.</p>"]
    if ch.error:
        out.append(f'<div class="error">The study failed:\n{_e(ch.error)}</div>')
        return "\n".join(out)
    if ch.tables:
        out.append(_table_summary(ch))
    if ch.figures:
        out.append('<div class="figures">' + "".join(_figure(f) for f in ch.figures) + "</div>")
    if ch.tables:
        blocks = []
        for t in ch.tables:
            anchor = f"ch{ch.chapter}-{t.spec.id}"
            if t.error or t.comparison is None:
                blocks.append(f'<div><h3 id="{anchor}">{_e(t.spec.title)}</h3>'
                              f'<div class="error">{_e(t.error)}</div></div>')
            else:
                blocks.append(f"<div>{_comparison(t.comparison, anchor)}</div>")
        out.append('<div class="tables">' + "".join(blocks) + "</div>")
    return "\n".join(out)


def render_page(chapters: list[ChapterOut], meta: dict[str, Any], skipped: dict[int, str]) -> str:
    """The whole page; ``meta``: version, date, mode, workers, total wall time, software versions."""
    rows = []
    for ch in chapters:
        status = "failed" if ch.error else ("problems" if ch.problems else "ok")
        cls = "fail" if ch.error or ch.problems else "pass"
        checks = f"{ch.passed}/{ch.passed + ch.failed}" if ch.passed + ch.failed else "—"
        rows.append(f'<tr><td><a href="#ch{ch.chapter}">Chapter {ch.chapter}</a></td><td>{_e(ch.title)}</td>'
                    f'<td class="num">{_duration(ch.wall_time_s)}</td>'
                    f'<td class="num">{sum(f.error is None for f in ch.figures)}/{len(ch.figures)}</td>'
                    f'<td class="num">{checks}</td><td class="{cls}">{status}</td></tr>')
    for n, why in sorted(skipped.items()):
        rows.append(f'<tr><td>Chapter {n}</td><td colspan="4">{_e(why)}</td><td class="info">not reported</td></tr>')
    summary = ("<table><thead><tr><th>chapter</th><th>subject</th><th>wall time</th><th>figures</th>"
               "<th>table cells passing</th><th>run</th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>")
    info = " · ".join(f"{_e(k)}: <b>{_e(v)}</b>" for k, v in meta.items())
    body = "\n".join(_chapter(ch) for ch in chapters)
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>railmem: thesis reproduction</title><style>{CSS}</style></head><body>"
            "<h1>railmem: reproduction of the thesis, chapters 3 to 6</h1>"
            f'<p class="meta">{info}</p>{summary}\n{body}\n</body></html>\n')
