"""Validation helpers shared by every model: one error type, one way to say what is allowed.

Every physical parameter class calls :func:`check` in ``__post_init__`` so that a bad value is refused
at construction with a message naming the field, its value, its unit and the allowed range.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["ScenarioError", "check", "check_choice"]


class ScenarioError(ValueError):
    """Bad input: a message naming the offending field, its value and what is allowed.

    ``key`` is the field's name and ``detail`` the rest of the message, so that the scenario loader can
    name the field by its full TOML path. The command line prints it on one line and exits with code 2.
    """

    def __init__(self, message: str, *, key: str | None = None, detail: str | None = None) -> None:
        super().__init__(message)
        self.key = key
        self.detail = detail


def _fail(obj: Any, field: str, detail: str) -> ScenarioError:
    return ScenarioError(f"{_name(obj, field)} {detail}", key=field, detail=detail)


def _name(obj: Any, field: str) -> str:
    return f"{type(obj).__name__}.{field}" if obj is not None else field


def check(
    obj: Any,
    field: str,
    *,
    unit: str = "",
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    value: Any = None,
    allow_none: bool = False,
) -> None:
    """Check that ``obj.field`` (or ``value``) is a finite real number inside the given bounds.

    Raises
    ------
    ScenarioError
        Naming the field, the value, the unit and the allowed range.
    """
    v = getattr(obj, field) if value is None and obj is not None else value
    if v is None:
        if allow_none:
            return
        raise _fail(obj, field, "is missing: a number is required")
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise _fail(obj, field, f"= {v!r}: must be a number{f' [{unit}]' if unit else ''}")
    u = f" {unit}" if unit else ""
    if not math.isfinite(v):
        raise _fail(obj, field, f"= {v}{u}: must be finite")
    bounds = []
    if gt is not None:
        bounds.append(f"> {gt:g}")
    if ge is not None:
        bounds.append(f">= {ge:g}")
    if lt is not None:
        bounds.append(f"< {lt:g}")
    if le is not None:
        bounds.append(f"<= {le:g}")
    ok = (
        (gt is None or v > gt)
        and (ge is None or v >= ge)
        and (lt is None or v < lt)
        and (le is None or v <= le)
    )
    if not ok:
        raise _fail(obj, field, f"= {v:g}{u}: must be {' and '.join(bounds)}")


def check_choice(obj: Any, field: str, choices: tuple[str, ...]) -> None:
    """Check that ``obj.field`` is one of ``choices``."""
    v = getattr(obj, field)
    if not isinstance(v, str) or v not in choices:
        allowed = ", ".join(repr(c) for c in choices)
        raise _fail(obj, field, f"= {v!r}: must be one of {allowed}")
