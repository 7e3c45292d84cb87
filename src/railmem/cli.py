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
    m = sub.add_parser("modes", help="natural frequencies of the linearized train-track system (Eq. 4.8)")
    m.add_argument("scenario", nargs="?", help="scenario TOML file")
    m.add_argument("--json", action="store_true", help="print JSON")
    m.add_argument("--max-frequency", type=float, default=100.0, help="highest frequency listed [Hz] (100)")
    m.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE")
    q = sub.add_parser("torques", help="optimal and critical braking torques (bisection on full runs)")
    q.add_argument("scenario", nargs="?", help="scenario TOML file (default: the thesis's single railcar)")
    q.add_argument("--json", action="store_true", help="print JSON")
    q.add_argument("--resolution", type=float, default=100.0, help="bracket width at the end [N m] (100)")
    q.add_argument("--workers", type=int, default=None, help="parallel runs (default: every core)")
    q.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE")
    w = sub.add_parser("sweep", help="the cartesian product of --vary values, on Dask, resumable")
    w.add_argument("scenario", help="base scenario TOML file")
    w.add_argument("--vary", action="append", required=True, metavar="KEY=V1,V2,...",
                   help="a dotted key and its values (each parsed like a --set value); repeat for more keys")
    w.add_argument("--out", required=True, help="folder of the sweep: one sub-folder per case, and sweep.csv")
    w.add_argument("--cluster", default=None, metavar="local:N | tcp://host:port",
                   help="a local cluster of N worker processes (default: one per core) or a Dask scheduler")
    w.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="override a field of the base scenario by dotted path")
    e = sub.add_parser("reproduce", help="the thesis's tables and figures, chapters 3 to 6, as an HTML report")
    e.add_argument("chapters", nargs="*", metavar="CHAPTER", help="chapters to reproduce: 3 4 5 6 (default: all "
                   "available)")
    e.add_argument("--quick", action="store_true", help="coarser grids of cases, same figures")
    e.add_argument("--workers", type=int, default=None, help="parallel runs (default: every core)")
    e.add_argument("--out", required=True, help="folder for index.html, the figures' PNG files and the runs "
                   "(cases/, one folder per run: the same command again resumes, finished runs are reused)")
    return p


def _cmd_reproduce(args: argparse.Namespace) -> int:
    try:
        from . import report
    except ImportError as err:  # matplotlib is the optional extra "plot"
        raise ScenarioError(f"reproduce needs matplotlib (pip install 'railmem[plot]'): {err}") from None
    if args.workers is not None and args.workers < 1:
        raise ScenarioError(f"--workers = {args.workers}: must be >= 1")
    if args.chapters:
        chapters = []
        for text in args.chapters:
            n = int(text) if text.strip().isdigit() else None
            if n is None or n not in report.CHAPTERS:
                ok = ", ".join(map(str, report.available_chapters())) or "none"
                raise ScenarioError(f"unknown chapter {text!r}: the thesis's chapters with tables and figures are "
                                    f"{', '.join(map(str, report.CHAPTERS))}; available now: {ok}")
            why = report.chapter_status(n)
            if why is not None:
                ok = ", ".join(map(str, report.available_chapters())) or "none"
                raise ScenarioError(f"{why}; available now: {ok}")
            if n not in chapters:
                chapters.append(n)
    else:
        chapters = report.available_chapters()
        for n in report.CHAPTERS:
            if n not in chapters:
                print(f"railmem: skipping chapter {n}: {report.chapter_status(n)}", file=sys.stderr)
        if not chapters:
            raise ScenarioError("no chapter can be reproduced (no study with a report module)")
    outcome = report.reproduce(chapters, args.out, quick=args.quick, workers=args.workers,
                               progress=lambda msg: print(f"  {msg}", file=sys.stderr, flush=True))
    for ch in outcome.chapters:
        checks = ch.passed + ch.failed
        print(f"  chapter {ch.chapter}  {ch.wall_time_s:7.1f} s  figures {sum(f.error is None for f in ch.figures)}"
              f"/{len(ch.figures)}  table cells {ch.passed}/{checks} pass"
              + (f"  {ch.problems} problem(s)" if ch.problems else ""))
    print(f"  written to {outcome.index} (the runs in {Path(args.out) / report.CASES_DIR})")
    if outcome.problems:
        print(f"railmem: {outcome.problems} study, figure or table could not be made; see {outcome.index}",
              file=sys.stderr)
        return 1
    return 0


def _cmd_sweep(args: argparse.Namespace) -> int:
    from .studies.sweep import run_sweep

    bar = None

    def progress(finished: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            from tqdm import tqdm

            bar = tqdm(total=total, initial=finished, unit="case", desc="sweep", file=sys.stderr,
                       dynamic_ncols=True)
        else:
            bar.update(finished - bar.n)

    try:
        summary = run_sweep(args.scenario, args.vary, args.out, cluster=args.cluster, sets=args.sets,
                            progress=progress)
    except KeyboardInterrupt:
        if bar is not None:
            bar.close()
            bar = None
        print("railmem: sweep interrupted; finished cases are kept, run the same sweep again to resume",
              file=sys.stderr)
        return 130
    finally:
        if bar is not None:
            bar.close()
    for row in summary.rows:
        if row["status"] == "error":
            print(f"railmem: case {row['case']} failed: {row['message']}", file=sys.stderr)
    print(f"  {summary}")
    return 1 if summary.failed else 0


def _cmd_torques(args: argparse.Namespace) -> int:
    import json

    from . import load_scenario
    from .studies.torques import optimal_and_critical_torques

    if not args.resolution > 0:
        raise ScenarioError(f"--resolution = {args.resolution:g} N m: must be > 0")
    if args.workers is not None and args.workers < 1:
        raise ScenarioError(f"--workers = {args.workers}: must be >= 1")
    s = load_scenario(args.scenario, args.sets)
    if s.train.cars[0].model != "railcar" or s.motion.kind != "braking":
        raise ScenarioError("torques needs a braking railcar scenario (train.cars.*.model = 'railcar', "
                            "motion.kind = 'braking')")
    out = optimal_and_critical_torques(s, resolution=args.resolution, workers=args.workers)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        fmt = lambda v: "-" if v is None else f"{v / 1e3:.1f} kN m"  # noqa: E731
        print(f"  train   optimal {fmt(out['optimal_torque_Nm'])}   critical {fmt(out['critical_torque_Nm'])}")
        for i, c in enumerate(out["cars"]):
            print(f"  car {i}   optimal {fmt(c['optimal_torque_Nm'])}   critical {fmt(c['critical_torque_Nm'])}")
    return 0


def _cmd_modes(args: argparse.Namespace) -> int:
    import json

    from . import load_scenario
    from .simulate import modes

    if not args.max_frequency > 0:
        raise ScenarioError(f"--max-frequency = {args.max_frequency:g} Hz: must be > 0")
    scenario = load_scenario(args.scenario, args.sets)
    result = {"modes": modes(scenario, args.max_frequency)}
    irr = scenario.irregularity
    if irr.active:  # Eqs. 4.6 and 4.9: the excitation at the initial speed and each mode's resonant speed
        result["exciting_frequency_hz"] = scenario.motion.initial_speed / irr.wavelength
        for mo in result["modes"]:
            mo["resonant_speed_m_s"] = irr.wavelength * mo["frequency_hz"]
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"  {'f [Hz]':>10}  {'damping':>8}  {'v_res [m/s]':>11}  dominant")
        for mo in result["modes"]:
            vr = mo.get("resonant_speed_m_s")
            vtxt = "-" if vr is None else f"{vr:.2f}"
            print(f"  {mo['frequency_hz']:10.3f}  {mo['damping_ratio']:8.4f}  {vtxt:>11}  {mo['dominant_dof']}")
        if "exciting_frequency_hz" in result:
            print(f"  exciting frequency at the initial speed: {result['exciting_frequency_hz']:.2f} Hz")
    return 0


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


class _Progress:
    """A one-line progress bar on stderr (terminals only), shown once a run has taken more than a second."""

    def __init__(self, initial_speed: float, end: float | None) -> None:
        import time

        self.t0 = time.perf_counter()
        self.v0 = max(initial_speed, 1e-9)
        self.end = end
        self.shown = False

    def __call__(self, t: float, speed: float) -> None:
        import time

        if not sys.stderr.isatty() or time.perf_counter() - self.t0 < 1.0:
            return
        done = t / self.end if self.end else 1.0 - speed / self.v0
        done = min(max(done, 0.0), 1.0)
        bar = "#" * int(30 * done)
        sys.stderr.write(f"\r  [{bar:<30}] t = {t:7.2f} s  speed {speed:6.2f} m/s")
        sys.stderr.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")


def _cmd_run(args: argparse.Namespace) -> int:
    from . import load_scenario, run, write_result
    from .solver.history import Status

    scenario = load_scenario(args.scenario, args.sets)
    end = scenario.solver.end
    progress = _Progress(scenario.motion.initial_speed, None if end == "halt" else float(end))
    try:
        result = run(scenario, progress=progress)
    finally:
        progress.close()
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
        return {"run": _cmd_run, "modes": _cmd_modes, "torques": _cmd_torques,
                "sweep": _cmd_sweep, "reproduce": _cmd_reproduce}[args.command](args)
    except ScenarioError as err:
        print("railmem: " + " ".join(str(err).split()), file=sys.stderr)  # always one line
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
