"""The command line: one run end to end, and bad input answered with exit code 2 and one line."""

import json
import subprocess
import sys
from pathlib import Path

import xarray as xr

from railmem.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_run_writes_result_and_summary(tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["run", str(ROOT / "scenarios" / "ch3_fig3_2b.toml"), "--out", str(out), "--set", "solver.end=0.2",
               "--set", "output.snapshot_times=[0.1]"])
    assert rc == 0
    summary = json.loads((out / "summary.json").read_text())
    for key in ("braking_time_s", "braking_distance_m", "max_deceleration_m_s2", "daf_max", "contact_lost",
                "wheels", "couplers", "steps", "wall_time_s"):
        assert key in summary
    assert summary["steps"] == 400 and summary["max_deceleration_m_s2"] == 2.0
    with xr.open_dataset(out / "result.nc") as ds:
        for v in ("travel", "speed", "acceleration", "contact_force", "rail_deflection"):
            assert "units" in ds[v].attrs
        assert ds.attrs["scenario"].startswith("title")
        assert float(ds.speed.isel(car=0, time=-1)) == 70.0 - 2.0 * 0.2
    assert "status" in capsys.readouterr().out
    assert not list(out.glob(".*.tmp"))  # no temporary file left behind


def test_bad_input_exit_code_2_one_line_no_traceback(tmp_path):
    cases = [
        ["run", "--out", str(tmp_path), "--set", "track.mass=-1"],
        ["run", str(tmp_path / "missing.toml"), "--out", str(tmp_path)],
        ["run", str(ROOT / "scenarios" / "ch3_fig3_2b.toml"), "--out", str(tmp_path), "--set", "mesh.lenght=3"],
        ["run"],
    ]
    for argv in cases:
        p = subprocess.run([sys.executable, "-m", "railmem.cli", *argv], capture_output=True, text=True)
        assert p.returncode == 2, (argv, p.stderr)
        assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
        assert p.stderr.startswith("railmem: ")


def test_modes_json_lists_the_wheelset_with_its_resonant_speed(capsys):
    rc = main(["modes", str(ROOT / "scenarios" / "ch4_fig4_5.toml"), "--json", "--max-frequency", "30",
               "--set", "irregularity.wavelength=2.5"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    ws = [m for m in out["modes"] if m["dominant_dof"] == "wheelset"]
    assert len(ws) == 1 and abs(ws[0]["frequency_hz"] - 27.61) < 0.015 * 27.61
    assert ws[0]["resonant_speed_m_s"] == 2.5 * ws[0]["frequency_hz"]  # Eq. 4.9
    assert out["exciting_frequency_hz"] == 70.0 / 2.5  # Eq. 4.6
