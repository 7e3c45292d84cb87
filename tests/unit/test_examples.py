"""Smoke tests: the example scripts run (they are illustrations, not verification)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _run(name, *args):
    p = subprocess.run([sys.executable, str(ROOT / "examples" / name), *args], cwd=ROOT, capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_first_braking_run(tmp_path):
    out = _run("first_braking_run.py", "0.3")
    assert "wheel 4" in out and (ROOT / "examples" / "first_braking_run.png").exists()


def test_moving_load_vs_analytical():
    assert "of the peak" in _run("moving_load_vs_analytical.py")


def test_torque_sweep():
    out = _run("torque_sweep.py", "20000")
    assert "20.0 kN m" in out
