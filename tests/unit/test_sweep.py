"""railmem sweep: cartesian product on a real Dask LocalCluster (2 worker processes), one folder per case,
resumable after SIGKILL, failures recorded without stopping the sweep, bad --vary answered with exit code 2."""

import csv
import hashlib
import logging
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr

from railmem import load_scenario
from railmem.cli import main
from railmem.studies.sweep import build_cases, parse_vary, run_sweep

distributed = pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[2]
FIG32 = str(ROOT / "scenarios" / "ch3_fig3_2b.toml")
FIG45 = str(ROOT / "scenarios" / "ch4_fig4_5.toml")
FAST = ["solver.end=0.05", "output.snapshot_times=[]"]  # a moving load decelerating at 2 m/s^2
GRID = ["motion.initial_speed=50,70", "train.cars.0.load=1e3,2e3"]


@pytest.fixture(scope="module")
def scheduler():
    """An existing scheduler (tcp://...) of 2 single-threaded worker processes, shared by the tests."""
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=logging.ERROR) as cluster:
        yield cluster.scheduler_address


@pytest.fixture(scope="module")
def grid(tmp_path_factory, scheduler):
    out = tmp_path_factory.mktemp("grid")
    return out, run_sweep(FIG32, GRID, out, cluster=scheduler, sets=FAST)


def _folders(out: Path) -> list[Path]:
    return sorted(p for p in out.iterdir() if p.is_dir())


def _rows(out: Path) -> list[dict]:
    with open(out / "sweep.csv", newline="") as f:
        return list(csv.DictReader(f))


def _stamp(folder: Path) -> dict:
    """Bytes and mtime of every file of a case folder."""
    return {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in folder.iterdir()}


def test_grid_2x2_writes_four_case_folders_and_a_four_row_table(grid):
    out, summary = grid
    assert (summary.total, summary.done, summary.skipped, summary.failed) == (4, 4, 0, 0)
    folders = _folders(out)
    assert len(folders) == 4
    for folder in folders:
        assert sorted(p.name for p in folder.iterdir()) == ["result.nc", "scenario.toml", "summary.json"]
        text = (folder / "scenario.toml").read_text()
        assert folder.name == hashlib.sha256(text.encode()).hexdigest()[:16]
        with xr.open_dataset(folder / "result.nc") as ds:
            assert ds.attrs["scenario"] == text  # the run's own record of its scenario
    rows = _rows(out)
    assert len(rows) == 4
    pairs = [(float(r["motion.initial_speed"]), float(r["train.cars.0.load"])) for r in rows]
    assert pairs == [(50.0, 1e3), (50.0, 2e3), (70.0, 1e3), (70.0, 2e3)]  # product order, last key fastest
    for r in rows:
        assert r["status"] == "ok" and r["message"] == ""
        for key in ("braking_time_s", "braking_distance_m", "max_deceleration_m_s2", "daf_max", "contact_lost",
                    "steps", "wall_time_s"):
            assert key in r
        assert int(r["steps"]) == 100  # 0.05 s at dt = 5e-4 s
        # each folder holds the case of its row: the speed after 0.05 s at -2 m/s^2 starts from the varied value
        s = load_scenario(str(out / r["case"] / "scenario.toml"))
        assert s.motion.initial_speed == float(r["motion.initial_speed"])
        assert s.train.cars[0].load == float(r["train.cars.0.load"])
        assert float(r["final_speed_m_s"]) == pytest.approx(float(r["motion.initial_speed"]) - 2.0 * 0.05)


def test_rerun_skips_every_complete_case(grid, scheduler):
    out, _ = grid
    before = {f.name: _stamp(f) for f in _folders(out)}
    again = run_sweep(FIG32, GRID, out, cluster=scheduler, sets=FAST)
    assert (again.total, again.done, again.skipped, again.failed) == (4, 0, 4, 0)
    assert {f.name: _stamp(f) for f in _folders(out)} == before  # not one file rewritten
    assert len(_rows(out)) == 4


def test_incomplete_case_is_run_again_and_its_leftovers_removed(grid, scheduler, tmp_path):
    out = tmp_path / "sweep"
    shutil.copytree(grid[0], out)  # copy2: mtimes kept
    folders = _folders(out)
    broken = folders[0]
    (broken / "summary.json").unlink()  # killed between result.nc and summary.json ...
    (broken / "result.nc").write_bytes(b"CDF\x01 truncated")  # ... with a damaged result, and a killed writer's
    (broken / ".summary.json.x1y2z3.tmp").write_text('{"steps": ')  # temporary file
    (out / ".sweep.csv.a1b2c3.tmp").write_text("partial")
    kept = {f.name: _stamp(f) for f in folders[1:]}
    again = run_sweep(FIG32, GRID, out, cluster=scheduler, sets=FAST)
    assert (again.done, again.skipped, again.failed) == (1, 3, 0)
    assert {f.name: _stamp(f) for f in folders[1:]} == kept
    assert sorted(p.name for p in broken.iterdir()) == ["result.nc", "scenario.toml", "summary.json"]
    with xr.open_dataset(broken / "result.nc") as ds:
        assert ds.sizes["time"] > 0
    assert not list(out.rglob(".*.tmp"))


def test_failing_case_is_recorded_and_the_sweep_goes_on(tmp_path, scheduler, capsys):
    # one Newton iteration per step cannot converge the contact forces (status diverged); one case's folder
    # with 200 is blocked by a file, so its worker fails to write it (status error)
    sets = ["solver.time_step=5e-3", "solver.end=0.2", "solver.settle_time=0", "output.snapshot_times=[]"]
    vary = ["solver.max_iterations=200,1", "output.every=1,2"]
    out = tmp_path / "sweep"
    out.mkdir()
    blocked = build_cases(FIG45, parse_vary(vary), sets)[0]
    (out / blocked.id).write_text("not a folder")
    rc = main(["sweep", FIG45, "--out", str(out), "--cluster", scheduler,
               *(a for v in vary for a in ("--vary", v)), *(a for s in sets for a in ("--set", s))])
    assert rc == 1  # a case failed
    err = capsys.readouterr().err
    assert f"case {blocked.id} failed" in err
    rows = _rows(out)
    assert [r["status"] for r in rows] == ["error", "ok", "diverged", "diverged"]
    assert rows[0]["message"] and rows[0]["steps"] == ""
    assert rows[2]["run_status"] == "diverged" and "did not converge within 1 iterations" in rows[2]["stop_reason"]
    # the next sweep runs the failed case again (diverged cases are complete: skipped)
    (out / blocked.id).unlink()
    again = run_sweep(FIG45, vary, out, cluster=scheduler, sets=sets)
    assert (again.done, again.skipped, again.failed, again.diverged) == (1, 3, 0, 2)
    assert [r["status"] for r in _rows(out)] == ["ok", "ok", "diverged", "diverged"]


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def test_sweep_killed_by_sigkill_resumes_and_loses_nothing(tmp_path, scheduler):
    """Guarantee: after SIGKILL, every case with a summary.json is complete (its result.nc opens) and is never
    rewritten; a resumed sweep runs the others, removes every temporary file (.*.tmp) the killed run left in
    the sweep's folders, and ends with every case complete."""
    out = tmp_path / "sweep"
    sets = ["solver.end=0.3", "solver.time_step=1e-5", "output.snapshot_times=[]"]  # 30000 steps: ~0.3 s a case
    vary = ["motion.initial_speed=40,50,60,70", "train.cars.0.load=1e3,2e3"]
    argv = ["sweep", FIG32, "--out", str(out), "--cluster", "local:2",
            *(a for v in vary for a in ("--vary", v)), *(a for s in sets for a in ("--set", s))]
    p = subprocess.Popen([sys.executable, "-m", "railmem.cli", *argv], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 90
        while not list(out.glob("*/summary.json")) and p.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        p.send_signal(signal.SIGKILL)
        p.wait()
        deadline = time.monotonic() + 20  # its worker processes exit when their parent dies
        while _group_alive(p.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:
        if _group_alive(p.pid):
            os.killpg(p.pid, signal.SIGKILL)
    finished = {f.name: _stamp(f) for f in _folders(out) if (f / "summary.json").exists()}
    assert 1 <= len(finished) < 8, "the sweep was not killed part-way"
    for name in finished:  # complete cases are complete even now: no temporary file, result.nc readable
        assert not list((out / name).glob(".*.tmp"))
        with xr.open_dataset(out / name / "result.nc") as ds:
            assert ds.sizes["time"] > 0

    again = run_sweep(FIG32, vary, out, cluster=scheduler, sets=sets)
    assert (again.total, again.done, again.skipped, again.failed) == (8, 8 - len(finished), len(finished), 0)
    assert {n: _stamp(out / n) for n in finished} == finished  # same bytes, same mtimes
    folders = _folders(out)
    assert len(folders) == 8
    for folder in folders:
        assert sorted(p.name for p in folder.iterdir()) == ["result.nc", "scenario.toml", "summary.json"]
        with xr.open_dataset(folder / "result.nc") as ds:
            assert ds.sizes["time"] > 0
    assert not list(out.rglob(".*.tmp"))
    rows = _rows(out)
    assert len(rows) == 8 and all(r["status"] == "ok" for r in rows)


@pytest.mark.parametrize(("vary", "named"), [
    ("motion.initial_speed", "--vary 'motion.initial_speed'"),          # no '='
    ("motion.initial_speed=", "--vary 'motion.initial_speed='"),        # no values
    ("motion.initial_speed=50,,70", "--vary 'motion.initial_speed=50,,70'"),
    ("=50,70", "--vary '=50,70'"),
    ("mesh.lenght=40,50", "mesh.lenght"),                               # unknown key
    ("motion.initial_speed=50,-1", "motion.initial_speed"),             # the second value is out of range
])
def test_bad_vary_exit_code_2_one_line_before_anything_runs(tmp_path, capsys, vary, named):
    out = tmp_path / "sweep"
    rc = main(["sweep", FIG32, "--out", str(out), "--vary", vary, *(a for s in FAST for a in ("--set", s))])
    assert rc == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("railmem: ") and named in err[0], err
    assert not out.exists() or not any(p.is_dir() for p in out.iterdir())


def test_a_step_the_explicit_scheme_cannot_resolve_is_refused_before_anything_runs(tmp_path, capsys):
    out = tmp_path / "sweep"
    rc = main(["sweep", FIG45, "--out", str(out), "--vary", "solver.scheme=implicit,explicit",
               "--set", "solver.time_step=5e-3", "--set", "solver.end=0.2"])
    assert rc == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("railmem: --vary solver.scheme=explicit: solver.time_step = 0.005 s is too large"), err
    assert not out.exists() or not any(p.is_dir() for p in out.iterdir())


def test_bad_cluster_and_missing_vary_exit_code_2(tmp_path, capsys):
    assert main(["sweep", FIG32, "--out", str(tmp_path), "--vary", "motion.initial_speed=50",
                 "--cluster", "local:0"]) == 2
    assert "--cluster" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["sweep", FIG32, "--out", str(tmp_path)])
    assert exc.value.code == 2


def test_vary_values_are_parsed_like_set_values():
    parsed = parse_vary(["output.snapshot_times=[0.01, 0.02],[0.03]", "title='a, b',\"c\"", "x.y=1e3,true"])
    assert parsed == [("output.snapshot_times", ["[0.01, 0.02]", "[0.03]"]), ("title", ["'a, b'", '"c"']),
                      ("x.y", ["1e3", "true"])]
    cases = build_cases(FIG32, parsed[:2], FAST)
    assert [c.scenario.output.snapshot_times for c in cases] == [(0.01, 0.02)] * 2 + [(0.03,)] * 2
    assert [c.scenario.title for c in cases] == ["a, b", "c"] * 2
    assert len({c.id for c in cases}) == 4
    # a preset is applied before the fields, as by `railmem run --set` (replace_path would keep the old fields)
    masses = [c.scenario.train.cars[0].car_body_mass
              for c in build_cases(None, parse_vary(["train.cars.0.preset=locomotive,passenger"]))]
    assert masses == [23.4e3, 20875.0]  # Table 5.1
