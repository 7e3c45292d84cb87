"""The thesis's printed tables, as transcribed in ``railmem/report/data/*.csv`` (STYLE.md section 5).

Each file starts with a ``#`` comment naming the table, its page and its printed precision, then a CSV header.
The files are package data (they ship in the wheel, so an installed ``railmem reproduce`` can compare);
the environment variable ``RAILMEM_THESIS_DATA`` points the report at another folder of transcriptions.
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass
from pathlib import Path

__all__ = ["ThesisTable", "ThesisDataMissing", "data_dir", "read_table", "table_rows"]

ENV = "RAILMEM_THESIS_DATA"


class ThesisDataMissing(FileNotFoundError):
    """The transcribed table is not where the report looks for it."""


@dataclass(frozen=True, slots=True)
class ThesisTable:
    """A transcribed table: ``source`` is its header comment, ``rows`` its lines as dicts of strings."""

    name: str
    source: str
    rows: tuple[dict[str, str], ...]


def data_dir() -> Path:
    """The folder of the transcribed tables (it may not exist)."""
    env = os.environ.get(ENV)
    if env:
        return Path(env)
    return Path(__file__).resolve().parent / "data"


def read_table(name: str) -> ThesisTable:
    """The table ``name`` (``"table4_4"``); ThesisDataMissing if its file is not found."""
    path = data_dir() / f"{name}.csv"
    if not path.is_file():
        raise ThesisDataMissing(f"thesis table {name}: {path} not found (set {ENV} to the folder of the "
                                "transcribed tables)")
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    comments = [ln.lstrip("#").strip() for ln in lines if ln.startswith("#")]
    rows = tuple(csv.DictReader(ln for ln in lines if ln.strip() and not ln.startswith("#")))
    return ThesisTable(name=name, source=" ".join(comments), rows=rows)


def table_rows(name: str) -> list[dict[str, str]]:
    """The rows of the table ``name`` as a list of dicts of strings."""
    return list(read_table(name).rows)
