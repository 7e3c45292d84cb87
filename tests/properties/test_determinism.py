"""The same scenario gives bit-identical results twice, in two separate processes."""

import json
import subprocess
import sys

import numpy as np
import xarray as xr


def test_two_processes_give_bit_identical_results(tmp_path):
    outs = []
    for k in range(2):
        out = tmp_path / f"run{k}"
        subprocess.run([sys.executable, "-m", "railmem.cli", "run", "--out", str(out), "--set", "solver.end=0.5",
                        "--set", "motion.braking_torque=20e3", "--set", "output.every=5"], check=True,
                       capture_output=True)
        outs.append(out)
    with xr.open_dataset(outs[0] / "result.nc") as a, xr.open_dataset(outs[1] / "result.nc") as b:
        assert set(a.data_vars) == set(b.data_vars)
        for v in a.data_vars:
            assert np.array_equal(a[v].values, b[v].values, equal_nan=True), v
    sa, sb = (json.loads((o / "summary.json").read_text()) for o in outs)
    sa.pop("wall_time_s"), sb.pop("wall_time_s")
    assert sa == sb
