"""Thesis chapter 3 reproduced with railmem.studies.ch3 (Fig. 3.2: a 1 kN load at 70 m/s, Table 3.1 track).

The thesis prints no values for Fig. 3.2, only that the analytical, modal, FEM and MEM results agree well.
The bounds below are the agreement the verification tests establish (tests/verification/test_mem_vs_fem.py,
test_analytical.py: about 1e-5 of the peak for the two meshes, 3e-5 for 3000 modes), with margin; the report's
own criterion for "good agreement" is the looser 2 % of the peak.
"""

from __future__ import annotations

import pytest

from railmem.studies import ch3


@pytest.fixture(scope="module")
def fig_a():
    return ch3.fig3_2a(quick=True, workers=1)


def test_fig3_2a_all_four_solutions_agree(fig_a):
    d = fig_a["max_difference"]
    assert d["mem"] < 1e-4 and d["fem"] < 1e-4 and d["mem_vs_fem"] < 1e-4
    assert d["modal"] < 5e-3  # truncation of the modal series (test_modal_matches_residue_on_long_beam)
    assert fig_a["mem"]["status"] == fig_a["fem"]["status"] == "end_time"
    assert fig_a["mem"]["n_dof"] < fig_a["fem"]["n_dof"]  # the FEM's rail covers the travel too


def test_fig3_2b_mem_and_fem_agree_one_second_into_the_deceleration():
    d = ch3.fig3_2b(quick=True, workers=1)
    assert d["mem"]["speed_m_s"] == pytest.approx(68.0) and d["fem"]["travel_m"] == pytest.approx(69.0)
    assert d["max_difference"] < 1e-4
    # 1 s of braking changes the profile only slightly from the steady state at the speed reached
    assert d["steady_state_difference"] < 1e-2
