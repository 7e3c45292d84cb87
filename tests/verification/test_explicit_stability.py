"""The explicit contact scheme's time-step check (docs/theory/coupling.md, "When the explicit iteration
converges"): the receptances it is built from, and its boundary against where the explicit scheme really
stops converging, for the 3-DOF train (Fig. 4.5 case) and the default railcar."""

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import railmem.simulate as simulate
from railmem import load_scenario, run
from railmem.cli import main
from railmem.solver.newmark import Newmark
from railmem.solver.stability import (
    explicit_contraction,
    largest_time_step,
    rail_receptance,
    required_contraction,
    train_receptance,
)
from railmem.track.hermite import shape
from railmem.track.parts import to_dense

ROOT = Path(__file__).resolve().parents[2]
CASES = {"3dof": str(ROOT / "scenarios" / "ch4_fig4_5.toml"), "railcar": None}
# half a second of settling (the irregularity ramps in over 0.25 s), then 0.3 s: the runs that fail, fail
# while the irregularity ramps in
SHORT = ["solver.settle_time=0.5", "solver.end=0.3", "output.snapshot_times=[]", "output.every=50"]
EXPLICIT = ['solver.scheme="explicit"']
#: measured with the check switched off (default tolerance 1e-6, 200 iterations), steps of 1e-5 s: the
#: largest dt at which every step's iteration converged and the smallest at which one did not (the same for
#: 2 s of braking, and for 1 s at constant speed after the full 1 s settling). Both trains reach a DAF of
#: about 1.5 on their irregularity (0.5 mm / 0.5 m at 70 m/s; 1.5 mm / 4 m).
MEASURED = {"3dof": (3.6e-4, 3.7e-4), "railcar": (3.6e-4, 3.7e-4)}


def scenario(case, *sets):
    return load_scenario(CASES[case], [*SHORT, *EXPLICIT, *sets])


def test_rail_receptance_is_the_dense_solve_at_the_contact_points():
    s = scenario("railcar")
    c = simulate.explicit_coupling(s)
    a0, a1 = Newmark().constants(3e-4)[:2]
    pos = c.positions[0] + 0.1  # between nodes
    G = rail_receptance(c.parts, c.mesh, pos, 70.0, -1.0, a0, a1)
    M, C, K = (to_dense(B) for B in c.parts.matrices(70.0, -1.0))
    e, xi = c.mesh.locate(pos)
    N = np.zeros((pos.size, c.mesh.n_dof))
    for j, (ej, Nj) in enumerate(zip(e, shape(xi, c.mesh.lengths[e]), strict=True)):
        N[j, 2 * ej : 2 * ej + 4] = Nj
    G_ref = N @ np.linalg.solve(K + a1 * C + a0 * M, N.T)
    assert np.allclose(G, G_ref, rtol=1e-10, atol=0.0)
    # the wheels, 2.5 m apart, hardly feel each other through the rail within a step (1.5e-3 of G_jj)
    assert np.all(np.diag(G) > 0) and np.max(np.abs(G - np.diag(np.diag(G)))) < 2e-3 * G[0, 0]
    Gw = train_receptance(c.systems, a0, a1)
    sy = c.systems[0]
    assert np.allclose(Gw, np.linalg.inv(sy.K + a0 * np.diag(sy.M) + a1 * sy.C)[6:, 6:])


@pytest.mark.parametrize("case", CASES)
def test_contraction_grows_as_dt_to_a_power_between_one_and_a_half_and_two(case):
    """The wheel's receptance over a step is that of its mass (dt^2), the rail's that of the length a step
    reaches (dt^1.5)."""
    c = simulate.explicit_coupling(scenario(case))
    r1, r2 = (explicit_contraction(c, Newmark(), dt) for dt in (1e-4, 2e-4))
    assert 1.5 < np.log2(r2 / r1) < 2.0


@pytest.mark.parametrize("case", CASES)
def test_reference_where_the_explicit_scheme_stops_converging(case, monkeypatch):
    """The independent reference, with the check switched off: the explicit scheme converges every step
    at the first dt of MEASURED and fails (contact iteration not converged) at the second."""
    monkeypatch.setattr(simulate, "preflight", lambda s: None)
    ok, bad = MEASURED[case]
    good = run(scenario(case, f"solver.time_step={ok}")).summary
    assert good["status"] == "end_time" and good["contact_iterations_per_step"] < 200
    failed = run(scenario(case, f"solver.time_step={bad}")).summary
    assert failed["status"] == "diverged" and "explicit contact iteration did not converge" in failed["stop_reason"]


@pytest.mark.parametrize("case", CASES)
def test_the_criterion_lands_on_the_measured_boundary_and_the_check_keeps_its_margin_below(case):
    """With the contact stiffness at the dynamic load actually reached (1.5 W) the criterion rho <=
    tol^(1/max_iterations) falls on the measured boundary (within one 1e-5 s step); the check, at 2 W, allows
    a step 5 to 15 % smaller: below the first failing step, not far below the last converging one."""
    s = scenario(case)
    c = simulate.explicit_coupling(s)
    nm = Newmark()
    limit = required_contraction(s.solver.contact_tolerance, s.solver.max_iterations)
    ok, bad = MEASURED[case]
    at_daf = replace(c, kc=c.kc * (1.5 / simulate.EXPLICIT_LOAD_FACTOR) ** (1.0 / 3.0))
    predicted, _ = largest_time_step(at_daf, nm, limit, 2e-4, digits=3)
    assert ok - 1e-5 <= predicted <= bad
    allowed, rho = largest_time_step(c, nm, limit, 2e-4)
    assert rho <= limit and 0.85 * ok <= allowed < ok
    # the static stiffness and rho < 1 alone would allow steps that fail
    assert largest_time_step(replace(c, kc=c.kc / 2 ** (1 / 3)), nm, 1.0, 2e-4)[0] > bad


@pytest.mark.parametrize("case", CASES)
def test_cli_runs_the_largest_allowed_step_to_the_end(case, tmp_path):
    s = scenario(case)
    allowed, _ = largest_time_step(simulate.explicit_coupling(s), Newmark(),
                                   required_contraction(s.solver.contact_tolerance, s.solver.max_iterations), 2e-4)
    out = tmp_path / "out"
    argv = ["run", *([CASES[case]] if CASES[case] else []), "--out", str(out),
            *(a for x in [*SHORT, *EXPLICIT, f"solver.time_step={allowed}"] for a in ("--set", x))]
    assert main(argv) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "end_time" and summary["steps"] > 0


@pytest.mark.parametrize("case", CASES)
def test_cli_refuses_the_first_failing_step_up_front(case, tmp_path):
    """Exit code 2, one line naming solver.time_step, its value, the contraction, the largest allowed step
    and the implicit scheme; nothing is run or written."""
    s = scenario(case)
    allowed, _ = largest_time_step(simulate.explicit_coupling(s), Newmark(),
                                   required_contraction(s.solver.contact_tolerance, s.solver.max_iterations), 2e-4)
    out = tmp_path / "out"
    argv = ["run", *([CASES[case]] if CASES[case] else []), "--out", str(out),
            *(a for x in [*SHORT, *EXPLICIT, f"solver.time_step={MEASURED[case][1]}"] for a in ("--set", x))]
    p = subprocess.run([sys.executable, "-m", "railmem.cli", *argv], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    line = p.stderr.strip()
    assert line.startswith("railmem: solver.time_step = 0.00037 s is too large for solver.scheme = 'explicit'")
    assert "rho = " in line and f"allowed solver.time_step <= {allowed:.2g} s" in line
    assert "solver.scheme = 'implicit'" in line
    assert not out.exists()


def test_accepted_steps_of_the_thesis_studies_and_the_benchmarks():
    """Every place that runs the explicit scheme does so at an accepted step: dt = 2e-4 s (Fig. 4.5 study,
    tests, benchmarks, with tolerances down to 1e-10) and 1e-4 s."""
    for case in CASES:
        for dt in (1e-4, 2e-4):
            for tol in (1e-6, 1e-9, 1e-10):
                simulate.preflight(scenario(case, f"solver.time_step={dt}", f"solver.contact_tolerance={tol}"))


def test_too_few_iterations_for_the_tolerance_are_refused_too():
    """The check follows max_iterations: 50 iterations to 1e-6 need rho <= 0.759 (measured, 3-DOF: converges
    at dt = 3.2e-4 s, fails at 3.3e-4 s)."""
    s = scenario("3dof", "solver.max_iterations=50", "solver.time_step=3.3e-4")
    with pytest.raises(simulate.ScenarioError, match=r"max_iterations = 50 needs rho <= 0\.759") as e:
        simulate.preflight(s)
    assert e.value.key == "solver.time_step"
    simulate.preflight(scenario("3dof", "solver.max_iterations=50", "solver.time_step=3.0e-4"))
    with pytest.raises(simulate.ScenarioError, match="no time step >= 1e-6 s is allowed"):
        simulate.preflight(scenario("3dof", "solver.max_iterations=1", "solver.time_step=1e-4"))
