"""The report package and ``railmem reproduce``: on fabricated study data of the right shapes (no physics run).

What is checked: index.html and one PNG per registered figure are written (atomically, no temporary files
left), the tables carry pass/fail cells, a disagreement with a printed cell is flagged, a figure whose data
is broken becomes an error box without stopping the rest, and a bad chapter on the command line gives exit
code 2 and one line.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from railmem import report  # noqa: E402
from railmem.cli import main  # noqa: E402
from railmem.report import ch3 as rep3  # noqa: E402
from railmem.report import ch4 as rep4  # noqa: E402
from railmem.report.thesis_data import read_table  # noqa: E402
from railmem.studies import ch4  # noqa: E402

PHASES = ("acceleration", "constant", "deceleration")
LAWS = ("hertz", "linear_hertz")
rng = np.random.default_rng(0)


# ------------------------------------------------------------------------------------------- fake data
def fake_ch3() -> dict:
    nodes = np.linspace(-30.0, 20.0, 87)
    r = np.linspace(-30.0, 20.0, 201)

    def shape(x):
        return -3.3e-5 * np.exp(-0.8 * np.abs(x)) * (np.cos(0.8 * x) + np.sin(0.8 * np.abs(x)))

    def run(x):
        return {"r": x, "deflection": shape(x) * (1 + 1e-5), "wall_time_s": 0.05, "steps": 2000, "n_dof": 174,
                "status": "end_time", "speed_m_s": 68.0, "travel_m": 69.0}

    diff = {"mem": 8e-6, "fem": 1.7e-5, "modal": 3.2e-5, "mem_vs_fem": 1e-5}
    a = {"speed_m_s": 70.0, "load_N": 1e3, "time_s": 1.0, "r": r, "analytical": shape(r), "modal": shape(r),
         "modal_length_m": 400.0, "modal_modes": 3000, "peak_deflection_m": 3.3e-5, "max_difference": diff,
         "max_difference_m": {k: v * 3.3e-5 for k, v in diff.items()}, "mem": run(nodes), "fem": run(nodes)}
    b = {"initial_speed_m_s": 70.0, "deceleration_m_s2": 2.0, "load_N": 1e3, "time_s": 1.0,
         "speed_at_time_m_s": 68.0, "peak_deflection_m": 3.3e-5, "max_difference": 9e-6, "max_difference_m": 3e-10,
         "steady_state": shape(nodes), "steady_state_difference": 1.6e-5, "mem": run(nodes), "fem": run(nodes)}
    t = {"duration_s": 5.0, "ratio": 6.0,
         "mem": {"wall_time_s": 0.3, "steps": 10000, "n_dof": 174, "travel_m": 325.0, "status": "end_time"},
         "fem": {"wall_time_s": 1.8, "steps": 10000, "n_dof": 3002, "travel_m": 325.0, "status": "end_time"}}
    return {"fig3_2a": a, "fig3_2b": b, "timing": t}


def _metrics(shape) -> dict:
    return {"daf": 1 + rng.random(shape), "min_force_ratio": rng.random(shape), "jumping": rng.random(shape) > 0.5,
            "loss_time_s": rng.random(shape)}


def _printed_flags(name: str, column: str, values, scale: float, by_phase: bool):
    """The thesis's own Y/N cells of a transcribed table, as railmem-shaped boolean arrays."""
    rows = read_table(name).rows
    if by_phase:
        out = {p: np.zeros(len(values), bool) for p in PHASES}
        for row in rows:
            out[row["phase"]][int(np.argmin(np.abs(np.asarray(values) - float(row[column]) * scale)))] = (
                row["jumping"] == "Y")
        return out
    out = np.zeros((3, 2, len(values)), bool)
    for row in rows:
        i = list(ch4.SPEEDS).index(float(row["speed_m_s"]))
        j = [55.0, 75.0].index(float(row["wheel_load_kN"]))
        k = int(np.argmin(np.abs(np.asarray(values) - float(row[column]) * scale)))
        out[i, j, k] = row["jumping"] == "Y"
    return out


def _history(t_end: float) -> dict:
    t = np.linspace(0.0, t_end, 4001)
    ff = np.clip(3.5 * np.sin(2 * np.pi * 5 * t) * np.exp(-((t - 0.3 * t_end) / (0.1 * t_end)) ** 2), -1, None)
    phase = {"daf": 4.5, "min_force_ratio": 0.0, "jumping": True, "loss_first_s": 0.2 * t_end,
             "loss_last_s": 0.4 * t_end, "loss_time_s": 0.05 * t_end, "loss_events": 10}
    return {"time": t, "speed": np.linspace(0, 70, t.size), "force_factor": ff, "static_load_N": 67.38e3,
            "phases": {p: dict(phase) for p in PHASES} | {"status": "end_time"}}


def fake_ch4() -> dict:
    amps = np.arange(0.0, 2.0001, 0.5) * 1e-3
    lams = np.array([0.5, 1.0, 2.5, 5.0])
    t = np.linspace(0, 0.5, 501)
    scheme = {"time_step_s": 5e-4, "time": t, "contact_force": 67e3 * (1 + 0.3 * np.sin(2 * np.pi * 140 * t)),
              "daf": 1.3, "steps": 1000, "wall_time_s": 0.03, "status": "end_time",
              "contact_iterations_per_step": 3.8}
    out = {
        "wheelset_frequency_hz": 27.65, "table4_3": ch4.table4_3(), "table4_6": ch4.table4_6(),
        "fig4_5": {"speed_m_s": 70.0, "amplitude_m": 5e-4, "wavelength_m": 0.5, "static_load_N": 67.38e3,
                   "implicit": scheme, "explicit": dict(scheme, time_step_s=2e-4), "max_difference_N": 900.0,
                   "max_relative_difference": 0.013},
        "fig4_6": {"speeds_m_s": np.array(ch4.SPEEDS), "amplitude_m": amps, "wavelength_m": 0.5,
                   "daf": {law: 1 + rng.random((3, amps.size)) for law in LAWS}},
        "fig4_7": {"speeds_m_s": np.array(ch4.SPEEDS), "wavelength_m": lams, "amplitude_m": 1.5e-3,
                   "daf": {law: 1 + rng.random((3, lams.size)) for law in LAWS}},
        "fig4_8": {"speeds_m_s": np.array(ch4.SPEEDS), "wheel_loads_N": np.array([55e3, 75e3]), "amplitude_m": amps,
                   "wavelength_m": 0.5, "daf": {law: 1 + rng.random((3, 2, amps.size)) for law in LAWS}},
        "fig4_9": {"amplitude_m": 2e-3, "wavelength_m": 1.0, "Case 2": _history(65.0), "Case 1": _history(198.0)},
        "fig4_10": {"case": "Case 1", "amplitude_m": amps, "wavelength_m": 1.0,
                    "phases": {p: _metrics(amps.size) for p in PHASES}},
        "fig4_11": {"case": "Case 1", "wavelength_m": lams, "amplitude_m": 2e-3,
                    "phases": {p: _metrics(lams.size) for p in PHASES}},
        "fig4_12": {"case": "Case 1", "amplitude_m": amps, "wavelength_m": 1.0, "wheel_loads_N": np.array([55e3, 75e3]),
                    "phases": {p: _metrics((2, amps.size)) for p in PHASES}},
    }
    out["fig4_9"]["Case 1"]["phases"]["acceleration"]["loss_time_s"] *= 3  # "longer in Case 1"
    out["fig4_9"]["Case 1"]["phases"]["deceleration"]["loss_time_s"] *= 3
    a44, l45 = np.array([0.01, 1.0, 2.0]) * 1e-3, np.array([0.5, 2.5, 4.0])
    for name, key, values, column, scale, fixed in (
            ("table4_4", "amplitude_m", a44, "amplitude_mm", 1e-3, ("wavelength_m", 0.5)),
            ("table4_5", "wavelength_m", l45, "wavelength_m", 1.0, ("amplitude_m", 2e-3))):
        m = _metrics((3, 2, values.size))
        m["jumping"] = _printed_flags(name, column, values, scale, by_phase=False)
        out[name] = {"speeds_m_s": np.array(ch4.SPEEDS), "wheel_loads_N": np.array([55e3, 75e3]), key: values,
                     fixed[0]: fixed[1], **m}
    out["table4_4"]["jumping"][0, 0, 0] = True  # one deliberate disagreement (the thesis prints N)
    for name, key, values, column, scale, fixed in (
            ("table4_7", "amplitude_m", np.array(ch4.TABLE_4_7_AMPLITUDES), "amplitude_mm", 1e-3,
             ("wavelength_m", 1.0)),
            ("table4_8", "wavelength_m", np.array(ch4.TABLE_4_8_WAVELENGTHS), "wavelength_m", 1.0,
             ("amplitude_m", 2e-3))):
        per = {p: _metrics(values.size) for p in PHASES}
        out[name] = {"case": "Case 1", key: values, fixed[0]: fixed[1],
                     "jumping": _printed_flags(name, column, values, scale, by_phase=True),
                     **{k: {p: per[p][k] for p in PHASES} for k in ("daf", "min_force_ratio", "loss_time_s")}}
    return out


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    index = report.write_report({3: fake_ch3(), 4: fake_ch4()}, out, quick=True, wall_times={3: 1.5, 4: 60.0})
    return out, index, index.read_text(encoding="utf-8")


# ------------------------------------------------------------------------------------------- tests
def test_index_written_atomically_with_header(written):
    out, index, page = written
    assert index == out / "index.html" and page.startswith("<!DOCTYPE html>")
    from railmem import __version__

    assert f"railmem: <b>{__version__}</b>" in page and "quick" in page
    assert "1.5 s" in page and "1 min 0 s" in page  # wall time per chapter
    assert not list(out.glob(".*.tmp"))
    assert 'class="error"' not in page  # every figure and table of the fake data built


def test_every_registered_figure_has_its_png(written):
    out, _, page = written
    for spec in (*rep3.FIGURES, *rep4.FIGURES):
        png = out / f"{spec.id}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", spec.id
        assert f'<img src="{spec.id}.png"' in page


def test_tables_have_pass_and_fail_cells(written):
    out, _, page = written
    assert page.count('class="pass"') > 50
    assert ">disagree<" in page  # the flipped Table 4.4 cell
    assert ">agree<" in page
    summary = json.loads((out / "report.json").read_text())
    t44 = summary["chapters"]["4"]["tables"]["table4_4"]
    assert t44 == {"passed": 17, "failed": 1, "checked": 18}
    assert summary["chapters"]["4"]["tables"]["table4_3"] == {"passed": 30, "failed": 0, "checked": 30}


def test_every_printed_cell_has_a_row():
    data = fake_ch4()
    for name in ("table4_3", "table4_4", "table4_5", "table4_7", "table4_8"):
        table = read_table(name)
        n = len(table.rows) * (len(table.rows[0]) - 1 if name == "table4_3" else 1)
        c = getattr(rep4, name)(data)
        assert len(c.rows) == n, name
        assert all(r.ok is not None for r in c.rows)


def test_table4_3_exact_to_printed_precision():
    c = rep4.table4_3({"table4_3": ch4.table4_3()})
    assert c.passed == 30 and c.failed == 0
    wrong = ch4.table4_3()
    wrong["frequency_hz"] = wrong["frequency_hz"] + 0.1  # one printed digit off everywhere
    assert rep4.table4_3({"table4_3": wrong}).failed == 30


def test_broken_figure_data_is_an_error_box_not_a_crash(tmp_path):
    data = fake_ch3()
    del data["fig3_2b"]["mem"]
    page = report.write_report({3: data}, tmp_path, quick=False).read_text()
    assert page.count('class="error"') == 2  # the figure and the table that need it
    assert (tmp_path / "fig3_2a.png").exists() and not (tmp_path / "fig3_2b.png").exists()
    assert "full" in page


def test_chapter_without_report_module_is_listed_as_not_reported(tmp_path):
    page = report.write_report({7: {}}, tmp_path, quick=True).read_text()
    assert "not reported" in page


def test_available_chapters():
    assert {3, 4} <= set(report.available_chapters())
    assert report.chapter_status(7) is not None and report.chapter_status(2) is not None


def test_cli_reproduce_with_a_stubbed_study(tmp_path, monkeypatch, capsys):
    from railmem.studies import ch3

    monkeypatch.setattr(ch3, "reproduce", lambda quick, workers: fake_ch3())
    assert main(["reproduce", "3", "--quick", "--workers", "1", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "index.html").exists() and (tmp_path / "fig3_2a.png").exists()
    assert "written to" in capsys.readouterr().out


def test_cli_bad_chapter_exit_code_2_one_line(tmp_path):
    p = subprocess.run([sys.executable, "-m", "railmem.cli", "reproduce", "7", "--out", str(tmp_path / "r")],
                       capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert p.stderr.startswith("railmem: unknown chapter '7'")
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("argv", [["x"], ["3", "2"], ["3", "--workers", "0"], ["--quick"]])
def test_cli_bad_arguments_exit_code_2_one_line(tmp_path, capsys, argv):
    args = ["reproduce", *argv] + (["--out", str(tmp_path / "r")] if argv != ["--quick"] else [])
    try:
        rc = main(args)
    except SystemExit as exc:  # argparse errors (missing --out)
        rc = exc.code
    assert rc == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("railmem: "), err
    assert not (tmp_path / "r").exists()


# ------------------------------------------------------------------------------------------- chapters 5 and 6
def _curve(n_rows: int, torques) -> np.ndarray:
    return 1.2 + 0.1 * rng.random((n_rows, len(torques)))


def _profiles(n: int = 60) -> dict:
    r = np.linspace(-40.0, 30.0, n)
    w = -3.6e-3 * np.exp(-0.3 * np.abs(r))
    w2 = np.stack([w, w])
    return {"torque_Nm": 25e3, "speed_m_s": 70.0, "snapshot_times_s": np.array([0.5, 1.0]), "r": r, "mem": w2,
            "fem": w2 * (1 + 1e-4), "max_difference_m": np.array([5e-7, 6e-7]),
            "max_relative_difference": np.array([1.4e-4, 1.6e-4]), "mem_wall_time_s": 0.2, "fem_wall_time_s": 0.7,
            "mem_n_dof": 330, "fem_n_dof": 1670, "wall_time_ratio": 3.5}


def fake_ch5() -> dict:
    """Chapter-5 data of the study's shapes; Table 5.3 and the torques are the thesis's own printed values."""
    printed = read_table("table5_3").rows
    torques = np.array([float(r["torque_kNm"]) * 1e3 for r in printed])
    onset = np.array([[float(r[f"ts_wheel{p}_s"]) if r[f"ts_wheel{p}_s"] != "-" else np.nan for p in (1, 2, 3, 4)]
                      for r in printed])
    t5_3 = {"speed_m_s": 70.0, "condition": "dry", "torque_Nm": torques,
            "braking_time_s": np.array([float(r["braking_time_s"]) for r in printed]),
            "braking_distance_m": 35.0 * torques / 1e3, "sliding_onset_s": onset, "sliding": np.isfinite(onset),
            "sliding_order": [[p + 1 for p in np.argsort(o) if np.isfinite(o[p])] for o in onset]}
    grid = np.array([0.0, 4e3, 8e3, 11e3, 14e3, 20e3])
    speeds = np.array([50.0, 70.0, 90.0])
    t = np.linspace(0.0, 27.0, 500)
    sweep = {"speeds_m_s": speeds, "torque_Nm": grid}
    limits = {}
    for r in read_table("ch5_torques").rows:
        crit = float(r["critical_kNm"]) * 1e3 if r["critical_kNm"] else 7.1e3
        limits[f"{float(r['speed_m_s']):g} m/s {r['condition']}"] = {
            "speed_m_s": float(r["speed_m_s"]), "condition": r["condition"], "resolution_Nm": 500.0, "runs": 12,
            "optimal_torque_Nm": float(r["optimal_kNm"]) * 1e3, "critical_torque_Nm": crit, "bracket_Nm": (4e3, 25e3)}
    lead70 = np.array([1.347, 1.40, 1.45, 1.47, 1.46, 1.44])
    return {
        "table5_3": t5_3,
        "fig5_3": _profiles(),
        "fig5_4": {"torque_Nm": 11e3, "speed_m_s": 70.0, "time": t, "speed": 70.0 * (1 - t / 27.0),
                   "deceleration": 2.6 + 0.1 * np.sin(t * 50), "mean_deceleration": np.full(t.size, 2.6),
                   "mean_window_s": 0.5, "wheel_angular_speed": np.stack([152.0 * (1 - t / 27.0)] * 4),
                   "braking_time_s": 26.9, "braking_distance_m": 940.0,
                   "sliding_onset_s": np.array([np.nan, 3.7, np.nan, 3.4]), "early_peak_mean_deceleration_m_s2": 2.9,
                   "early_peak_time_s": 0.3, "plateau_deceleration_m_s2": 2.5, "final_mean_deceleration_m_s2": 3.1,
                   "max_deceleration_m_s2": 3.5},
        "fig5_6": {**sweep, "trailing": 30 * rng.random((3, 6)), "leading": 30 * rng.random((3, 6))},
        "fig5_7": {**sweep, "braking_distance_m": 1000 + 500 * rng.random((3, 6)),
                   "grid_optimal_torque_Nm": np.array([11e3, 11e3, 8e3])},
        "fig5_8": {**sweep, "trailing": _curve(3, grid), "leading": np.stack([lead70 - 0.2, lead70, lead70 + 0.6])},
        "fig5_9": {"speed_m_s": 70.0, "torque_Nm": grid, "dry": 30 * rng.random(6), "wet": 50 * rng.random(6)},
        "fig5_10": {"speed_m_s": 70.0, "torque_Nm": grid, "dry": 1000 + 500 * rng.random(6),
                    "wet": 1500 + 500 * rng.random(6), "grid_optimal_torque_Nm": {"dry": 11e3, "wet": 4e3}},
        "fig5_11": {"speed_m_s": 70.0, "torque_Nm": grid, "dry": lead70, "wet": lead70 - 0.05},
        "torque_limits": limits,
    }


def _peaks(grid) -> dict:
    comp = 100e3 * np.exp(-(((np.asarray(grid) - 13e3) / 2e3) ** 2))
    return {"torque_Nm": np.asarray(grid), "max_tension_N": comp / 4, "max_compression_N": comp}


def fake_ch6() -> dict:
    """Chapter-6 data of the study's shapes; Tables 6.1-6.3 are the thesis's printed values."""
    t61 = read_table("table6_1").rows
    t63 = read_table("table6_3").rows
    cols = ("first_stiffness_N_m", "first_damping_N_s_m", "passenger_stiffness_N_m", "passenger_damping_N_s_m")
    t62 = {r["torque"]: r for r in read_table("table6_2").rows}
    names = {"single": "single_railcar_kNm", "second": "second_passenger_railcar_kNm",
             "first": "first_passenger_railcar_kNm", "locomotive": "locomotive_kNm"}
    grid = np.array([9e3, 11e3, 12.5e3, 13.5e3, 15e3, 18e3])
    t = np.linspace(0.0, 10.0, 400)
    hist = np.stack([np.sin(t + k) for k in range(3)])
    pair = {"single": np.sin(t), "train": np.sin(t) + 0.1}
    stiff = np.array([3.9e7, 6.05e7, 10e7, 14e7, 18e7])
    return {
        "table6_1": {k: {"stiffness": float(r["stiffness_N_m"]), "damping": float(r["damping_N_s_m"]),
                         "gap": float(r["gap_m"])} for k, r in zip(("first", "passenger"), t61, strict=True)},
        "table6_3": {"case": np.arange(1, 9), **{c: np.array([float(r[c]) for r in t63]) for c in cols}},
        "table6_2": {"speed_m_s": 70.0, "condition": "dry", "resolution_Nm": 750.0, "runs": 20,
                     "rows": {k: {n: float(t62[k][c]) * 1e3 for n, c in names.items()} for k in t62},
                     "passenger_below_locomotive_percent": {"optimal": 5.0, "critical": 7.4}},
        "fig6_5": {**_profiles(), "n_cars": 2, "mem_locked_at_snapshot": np.array([[False] * 8, [True] * 8])},
        "fig6_6": {"torque_Nm": 13e3, "speed_m_s": 70.0, "n_cars": np.array([2, 3, 4]), "time": t,
                   "coupler_force": 1e5 * hist, "acceleration": hist, "rear_bogie_pitch": 1e-3 * hist,
                   "window_s": 10.0, "distance_to_4_cars": {k: np.array([0.5, 0.05, 0.0]) for k in
                                                            ("coupler_force", "acceleration", "rear_bogie_pitch")}},
        "fig6_7": {"time": t, "acceleration": pair, "rear_bogie_pitch": {k: 1e-3 * v for k, v in pair.items()},
                   "first_spike_s": 2.0, "max_difference_before_m_s2": 0.01,
                   "max_acceleration_m_s2": {"single": 0.5, "train": 3.2}},
        "fig6_8": {"time": t, "trailing": {k: 7e4 + 1e4 * v for k, v in pair.items()},
                   "leading": {k: 7e4 + 1e4 * v for k, v in pair.items()}, "spike_time_s": 2.1,
                   "at_spike": {"trailing": -0.06, "leading": 0.04}},
        "fig6_9": {"torque_Nm": grid, **{m: {"trailing": 30 * rng.random(6), "leading": 30 * rng.random(6)}
                                         for m in ("single", "train")}},
        "fig6_10": {**_peaks(grid), "second_coupler": _peaks(grid), "peak_torque_Nm": 13.5e3,
                    "peak_compression_N": 1e5, "compression_to_tension_at_peak": 4.0,
                    "compression_to_tension_overall": 4.0, "high_torque_relative_force": 0.02, "end": 10.0},
        "fig6_11": {"torque_Nm": 13e3, "gap_m": np.array([0.0, 0.005, 0.02, 0.04]), "case": np.array([1, 2, 4, 6, 8]),
                    "first_stiffness_N_m": stiff, "max_acceleration_m_s2": np.outer([0.5, 1, 2, 3], stiff / 6e7),
                    "max_compression_N": np.outer([1, 2, 3, 4], stiff / 1e3)},
        "fig6_12": {"torque_Nm": grid, "locomotive_wheel_load_N": 75e3, "55 kN": _peaks(grid), "69 kN": _peaks(grid)},
        "fig6_13": {"dry": {**_peaks(grid), "peak_torque_Nm": 13.5e3},
                    "wet": {**_peaks(grid), "peak_torque_Nm": 7.5e3}},
        "fig6_14": {"speeds_m_s": np.array([50.0, 70.0, 90.0]), "torque_Nm": grid,
                    "max_compression_N": np.stack([_peaks(grid)["max_compression_N"] * f for f in (1.2, 1.0, 0.8)]),
                    "peak_compression_N": np.array([1.2e5, 1e5, 0.8e5])},
        "fig6_15": {"torque_Nm": grid, "all cars": _peaks(grid), "locomotive only": _peaks(grid)},
        "comfort_limit": {"stiffness": {"critical_stiffness_N_m": {"0 mm": None, "5 mm": None, "20 mm": 1.2e8,
                                                                   "40 mm": 8e7}}},
    }


def test_ch5_ch6_pages_from_fabricated_data(tmp_path):
    from railmem.report import ch5 as rep5
    from railmem.report import ch6 as rep6

    d5, d6 = fake_ch5(), fake_ch6()
    page = report.write_report({5: d5, 6: d6}, tmp_path, quick=True).read_text(encoding="utf-8")
    assert 'class="error"' not in page
    for spec in (*rep5.FIGURES, *rep6.FIGURES):
        assert (tmp_path / f"{spec.id}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", spec.id
    assert [s.id for s in rep5.FIGURES] == ["fig5_3", "fig5_4", *(f"fig5_{n}" for n in range(6, 12))]
    assert [s.id for s in rep6.FIGURES] == [f"fig6_{n}" for n in range(5, 16)]
    # the thesis's own values pass everywhere; one cell per printed value of Table 5.3
    t53 = rep5.table5_3(d5)
    assert len(t53.rows) == 9 * 5 and t53.failed == 0 and t53.passed == 45
    tq = rep5.torques(d5)
    assert tq.failed == 0 and sum(r.ok is None for r in tq.rows) == 1  # the wet critical torque: not printed
    text5 = rep5.text_values(d5)
    ratio = next(r for r in text5.rows if "wall time" in r.label)
    assert ratio.ok is None  # information, not pass/fail
    for name in ("table6_1", "table6_2", "table6_3"):
        c = getattr(rep6, name)(d6)
        assert c.failed == 0 and c.passed > 0, name
    assert rep6.table6_3(d6).passed == 32
    # a wheel that slides in railmem and not in the thesis, and a braking time 5 % off, fail
    d5["table5_3"]["sliding"][0, 0] = True
    d5["table5_3"]["sliding_onset_s"][0, 0] = 100.0
    d5["table5_3"]["braking_time_s"][1] *= 1.05
    assert rep5.table5_3(d5).failed == 2
    # quick mode leaves out 1 kN m: its row is shown as not run, not as a failure
    d5 = fake_ch5()
    t = d5["table5_3"]
    keep = t["torque_Nm"] > 2e3
    d5["table5_3"] = {k: (v[keep] if isinstance(v, np.ndarray) else [x for x, m in zip(v, keep, strict=True) if m]
                          if isinstance(v, list) else v) for k, v in t.items()}
    t53 = rep5.table5_3(d5)
    assert t53.failed == 0 and t53.rows[0].railmem == "not run" and t53.rows[0].ok is None


def test_thesis_tables_are_package_data(monkeypatch):
    """The report's printed tables live inside the package (hatch puts every file under src/railmem in the
    wheel), so an installed railmem can compare; RAILMEM_THESIS_DATA still overrides the folder."""
    from pathlib import Path

    import railmem
    from railmem.report import thesis_data

    monkeypatch.delenv(thesis_data.ENV, raising=False)
    folder = thesis_data.data_dir()
    assert Path(railmem.__file__).parent in folder.parents
    names = {p.stem for p in folder.glob("*.csv")}
    assert {"table4_3", "table4_4", "table5_3", "table6_1", "ch5_torques", "ch6_printed"} <= names
    for name in names:
        t = thesis_data.read_table(name)
        assert t.rows and t.source  # a header comment naming the table, and rows
    monkeypatch.setenv(thesis_data.ENV, "/nonexistent")
    with pytest.raises(thesis_data.ThesisDataMissing, match="RAILMEM_THESIS_DATA"):
        thesis_data.read_table("table4_3")
