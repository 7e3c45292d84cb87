"""Prescribed speed profiles: the halt of a load braked at constant deceleration is at v0/a after v0^2/(2a)."""

import pytest

from railmem import load_scenario, run
from railmem.longitudinal.profiles import Phase, halt_time, phase_table, three_phase


@pytest.mark.parametrize("v0, a", [(70.0, 2.0), (50.0, 0.72)])
def test_braking_at_constant_deceleration_halts_at_the_closed_form(v0, a):
    s = load_scenario("scenarios/ch3_fig3_2b.toml", [f"motion.initial_speed={v0}", f"motion.phases=[{{duration = 1e3, "
                                                       f"acceleration = {-a}}}]", 'solver.end="halt"',
                                                       "output.every=1000", "output.snapshot_times=[]"])
    res = run(s)
    assert res.summary["status"] == "halted"
    assert res.summary["braking_time_s"] == pytest.approx(v0 / a, abs=s.solver.time_step)
    assert res.summary["braking_distance_m"] == pytest.approx(v0**2 / (2 * a), rel=1e-9)


def test_three_phase_profiles_end_at_rest():
    for case in [(20.0, 10.0, 2.0, 4.0, 6.0), (70.0, 2.222, 31.5, 33.5, 65.0), (70.0, 0.720, 98.0, 100.0, 198.0)]:
        table = phase_table(0.0, three_phase(*case))
        assert halt_time(table) == pytest.approx(case[4])
    with pytest.raises(ValueError):
        three_phase(70.0, 1.0, 10.0, 12.0, 20.0)  # reaches 10 m/s, not 70
    assert phase_table(10.0, (Phase(duration=100.0, acceleration=-1.0),))[-1, 0] == pytest.approx(10.0)
