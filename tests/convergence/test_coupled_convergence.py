"""3-DOF train on the rail (thesis Fig. 4.5 case): convergence of each coupling scheme in dt while the
wheel keeps contact, and what happens to the peak force once it leaves the rail."""

import numpy as np
import pytest

from railmem import load_scenario, run

BASE = ["solver.settle_time=0.5", "solver.end=0.5", "output.snapshot_times=[]", "output.every=1",
        "solver.contact_tolerance=1e-10"]


def peak(dt, scheme, amplitude=0.5e-3):
    s = load_scenario("scenarios/ch4_fig4_5.toml", [*BASE, f"solver.time_step={dt}", f'solver.scheme="{scheme}"',
                                                      f"irregularity.amplitude={amplitude}"])
    return run(s).summary["wheels"][0]["max_contact_force_N"]


@pytest.fixture(scope="module")
def reference():
    return peak(2.5e-5, "implicit")


def test_implicit_scheme_converges_second_order_in_dt(reference):
    """Average-acceleration Newmark with the contact solved exactly each step: second order while contact
    is kept. Measured slope 2.08 (errors 6.1e-3, 1.5e-3, 3.4e-4 of the peak for dt 4e-4, 2e-4, 1e-4 s)."""
    dts = np.array([4e-4, 2e-4, 1e-4])
    err = np.array([abs(peak(dt, "implicit") - reference) / reference for dt in dts])
    slope = np.polyfit(np.log(dts), np.log(err), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.3)


def test_explicit_scheme_converges_to_the_same_solution(reference):
    """The explicit fixed point converges to the same discrete solution at the steps where it converges at
    all (dt <= about 3e-4 s for this train): same peak as the implicit scheme at the same dt to 1e-8."""
    for dt in (2e-4, 1e-4):
        assert peak(dt, "explicit") == pytest.approx(peak(dt, "implicit"), rel=1e-8)


def test_after_contact_is_lost_the_landing_peak_depends_on_dt():
    """At 1.5 mm the wheel leaves the rail and lands again; the landing impact is short and its peak needs a
    much finer step than the in-contact response: measured peak/W = 5.62, 5.07, 5.00, 4.99 at dt = 4e-4, 2e-4,
    1e-4, 5e-5 s, i.e. 12 % off at 4e-4 s where the in-contact peak is 0.6 % off. Runs that lose contact are
    compared for the loss of contact, not for peak forces (docs/theory/coupling.md)."""
    W = 67382.4375
    peaks = [peak(dt, "implicit", 1.5e-3) / W for dt in (4e-4, 2e-4, 1e-4, 5e-5)]
    spread = (max(peaks) - min(peaks)) / min(peaks)
    print("landing peaks / W:", [round(p, 3) for p in peaks], "spread", round(spread, 3))
    assert spread > 0.05  # an order beyond the in-contact error at the same steps (6e-3 at 4e-4 s)
