"""The studies run through the sweep's machinery (railmem.studies._runner.run_many): one hash-named case folder
per scenario, written by the sweep's _run_case, on a shared Dask LocalCluster; finished cases are read back,
not run again; the numbers are exactly those of railmem.run."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import railmem
from railmem.results.io import read_result, write_result
from railmem.scenario import scenario_to_toml
from railmem.studies import _runner, ch3
from railmem.studies.sweep import case_id

pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[2]
FIG32 = ROOT / "scenarios" / "ch3_fig3_2b.toml"


def _grid() -> list[railmem.Scenario]:
    """A small study grid: the moving load of Fig. 3.2(b) at two speeds and two loads, 0.05 s each."""
    return [railmem.load_scenario(FIG32, ["solver.end=0.05", "output.snapshot_times=[0.02]",
                                          f"motion.initial_speed={v}", f"train.cars.0.load={p}"])
            for v in (50.0, 70.0) for p in (1e3, 2e3)]


def _same(a: railmem.Result, b: railmem.Result) -> None:
    """Bit for bit the same histories and summary (but the wall time)."""
    da, db = a.dataset, b.dataset
    assert list(da.variables) == list(db.variables)
    for k in da.variables:
        np.testing.assert_array_equal(da[k].values, db[k].values, err_msg=k)
    assert da.attrs == db.attrs
    strip = lambda s: {k: v for k, v in s.items() if k != "wall_time_s"}  # noqa: E731
    assert strip(a.summary) == strip(b.summary)
    assert a.status is b.status


def _stamps(root: Path) -> dict:
    return {p.relative_to(root): (p.read_bytes(), p.stat().st_mtime_ns) for p in root.rglob("*") if p.is_file()
            and not p.name.startswith(".")}


@pytest.fixture(scope="module")
def on_cluster(tmp_path_factory):
    """The grid run once through run_many on a LocalCluster of 2 workers, in a folder of its own."""
    root = tmp_path_factory.mktemp("cases")
    with _runner.cases_folder(root):
        results = _runner.run_many(_grid(), workers=2)
    return root, results


def test_grid_runs_on_a_two_worker_local_cluster_into_hash_named_folders(on_cluster):
    root, results = on_cluster
    client = _runner._DASK["client"]
    assert client is not None and _runner._DASK["workers"] == 2
    assert len(client.scheduler_info()["workers"]) == 2
    scen = _grid()
    assert sorted(p.name for p in root.iterdir() if p.is_dir()) == sorted(case_id(s) for s in scen)
    for s, r in zip(scen, results, strict=True):
        folder = root / case_id(s)
        assert sorted(p.name for p in folder.iterdir()) == ["result.nc", "scenario.toml", "summary.json"]
        assert railmem.load_scenario(folder / "scenario.toml") == s
        assert r.scenario_toml == scenario_to_toml(s)
        assert r.summary["final_speed_m_s"] == pytest.approx(s.motion.initial_speed - 2.0 * 0.05)


def test_results_are_bit_identical_to_runs_in_this_process(on_cluster):
    _, results = on_cluster
    for s, r in zip(_grid(), results, strict=True):
        _same(r, railmem.run(s))


def test_second_call_reads_the_finished_cases_back_without_running_them(on_cluster, monkeypatch):
    root, first = on_cluster
    before = _stamps(root)

    def no_run(*a, **k):
        raise AssertionError("a finished case ran again")

    monkeypatch.setattr(_runner, "_run_pending", no_run)
    with _runner.cases_folder(root):
        again = _runner.run_many(list(reversed(_grid())), workers=2)
    assert _stamps(root) == before  # not one file rewritten
    for a, b in zip(reversed(first), again, strict=True):
        _same(a, b)
        assert a.summary["wall_time_s"] == b.summary["wall_time_s"]  # the summary read back, not a new run


def test_only_the_new_cases_of_a_call_run(on_cluster, tmp_path):
    root, _ = on_cluster
    shutil_copy(root, tmp_path)
    before = _stamps(tmp_path)
    extra = railmem.load_scenario(FIG32, ["solver.end=0.05", "output.snapshot_times=[]", "motion.initial_speed=60"])
    with _runner.cases_folder(tmp_path):
        res = _runner.run_many([*_grid(), extra], workers=1)  # one in this process
    after = _stamps(tmp_path)
    assert {k: v for k, v in after.items() if k in before} == before
    assert {k.parts[0] for k in after if k not in before} == {case_id(extra)}
    _same(res[-1], railmem.run(extra))


def shutil_copy(src: Path, dst: Path) -> None:
    import shutil

    shutil.copytree(src, dst, dirs_exist_ok=True)  # copy2: mtimes kept


def test_a_study_gives_the_numbers_of_direct_runs(monkeypatch, tmp_path):
    """ch3.fig3_2b through the case folders (2 workers) equals ch3.fig3_2b with runs made here, as the old
    process pool made them (railmem.run on each scenario)."""
    with _runner.cases_folder(tmp_path):
        new = ch3.fig3_2b(workers=2)
    monkeypatch.setattr(ch3, "run_many", lambda scen, workers=None: [railmem.run(s) for s in scen])
    old = ch3.fig3_2b(workers=2)

    def compare(a, b, path=""):
        if isinstance(a, dict):
            assert a.keys() == b.keys(), path
            for k in a:
                if k != "wall_time_s":
                    compare(a[k], b[k], f"{path}.{k}")
        else:
            np.testing.assert_array_equal(a, b, err_msg=path)

    compare(new, old)


def test_a_failing_case_raises_after_the_others_are_kept(tmp_path):
    good, bad = _grid()[:2]
    (tmp_path / case_id(bad)).write_text("a file where the case folder should be")
    with _runner.cases_folder(tmp_path), pytest.raises(RuntimeError, match="1 of 2 cases failed"):
        _runner.run_many([good, bad], workers=1)
    assert (tmp_path / case_id(good) / "summary.json").is_file()


def test_result_from_a_folder_is_the_run_and_writes_again(on_cluster, tmp_path):
    root, results = on_cluster
    s = _grid()[0]
    folder = root / case_id(s)
    r = railmem.Result.from_folder(folder)
    assert r.summary == results[0].summary
    xr.testing.assert_identical(r.dataset, railmem.run(s).dataset)  # dtypes, attributes, order: all the run's
    with xr.open_dataset(folder / "result.nc") as b:
        xr.testing.assert_identical(r.dataset, b)  # and what xarray reads
    # a Result with a dataset and no fields (made from xarray) is written as the run would write it
    bare = railmem.Result(fields=None, summary=r.summary, status=r.status, scenario_toml=r.scenario_toml,
                          _dataset=xr.load_dataset(folder / "result.nc"))
    write_result(bare, tmp_path)
    with xr.open_dataset(tmp_path / "result.nc") as a, xr.open_dataset(folder / "result.nc") as b:
        xr.testing.assert_identical(a, b)
    _same(read_result(tmp_path), r)


def test_reproduce_keeps_its_cases_under_out_and_resumes(monkeypatch, tmp_path):
    """`railmem reproduce --out DIR`: the runs are DIR/cases/<id>/; the same command again runs none of them."""
    from railmem import report

    calls = []

    def fake_reproduce(quick=False, workers=None):
        res = _runner.run_many(_grid()[:2], workers=1)
        calls.append(_runner.cases_dir())
        return {"fig3_2a": {}, "fig3_2b": {}, "timing": {}, "n": len(res)}

    monkeypatch.setattr(ch3, "reproduce", fake_reproduce)
    report.reproduce([3], tmp_path, quick=True, workers=1)
    cases = tmp_path / "cases"
    assert calls == [cases.resolve()]
    assert sorted(p.name for p in cases.iterdir() if p.is_dir()) == sorted(case_id(s) for s in _grid()[:2])
    before = _stamps(cases)
    monkeypatch.setattr(_runner, "_run_pending", lambda *a: pytest.fail("a finished case ran again"))
    report.reproduce([3], tmp_path, quick=True, workers=1)
    assert _stamps(cases) == before
    assert _runner.cases_dir() != cases.resolve()  # outside reproduce: the process's temporary folder


def test_a_script_without_a_main_guard_runs_cases_on_the_cluster(tmp_path):
    """Dask's worker processes are spawned; the script that starts them is not run again in them."""
    script = tmp_path / "study.py"
    script.write_text(textwrap.dedent(f"""
        import railmem
        from railmem.studies import _runner
        scen = [railmem.load_scenario({str(FIG32)!r}, ["solver.end=0.02", "output.snapshot_times=[]",
                                                         f"train.cars.0.load={{p}}"]) for p in (1e3, 2e3)]
        with _runner.cases_folder({str(tmp_path / 'cases')!r}):
            res = _runner.run_many(scen, workers=2)
        print("workers", _runner._DASK["workers"], [r.summary["steps"] for r in res])
        """))
    p = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "workers 2 [40, 40]" in p.stdout
