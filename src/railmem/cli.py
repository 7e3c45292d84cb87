"""The command line: parse, call the layers below, print, set the exit code. No physics here."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from ._validate import ScenarioError

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit code 2, no usage dump
        print(f"railmem: {message}", file=sys.stderr)
        raise SystemExit(2)


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="railmem", description="High-speed rail under train braking (moving element method).")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="run one scenario")
    r.add_argument("scenario", nargs="?", help="scenario TOML file (default: the thesis's single railcar)")
    r.add_argument("--out", required=True, help="folder for result.nc and summary.json")
    r.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario field by dotted path, e.g. motion.braking_torque=9e3")
    return p


def _print_summary(summary: dict, out: Path) -> None:
    rows = [(k, summary[k]) for k in ("status", "method", "braking_time_s", "braking_distance_m",
                                      "max_deceleration_m_s2", "daf_max", "contact_lost", "final_speed_m_s",
                                      "travel_m", "max_rail_deflection_m", "n_dof", "steps", "wall_time_s")
            if k in summary]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        text = "-" if v is None else (f"{v:.6g}" if isinstance(v, float) else str(v))
        print(f"  {k:<{width}}  {text}")
    print(f"  written to {out}/result.nc and {out}/summary.json")


def _cmd_run(args: argparse.Namespace) -> int:
    from . import load_scenario, run, write_result
    from .solver.history import Status

    scenario = load_scenario(args.scenario, args.sets)
    result = run(scenario)
    out = write_result(result, args.out)
    _print_summary(result.summary, out)
    if result.status is Status.DIVERGED:
        reason = result.summary.get("stop_reason") or "the state became non-finite"
        print(f"railmem: the simulation diverged ({reason}); what was computed before is saved", file=sys.stderr)
        return 1
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return {"run": _cmd_run}[args.command](args)
    except ScenarioError as err:
        print(f"railmem: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
