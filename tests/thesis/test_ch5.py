"""Thesis chapter 5 reproduced with railmem.studies.ch5 (docs/thesis-ch5.md has the numbers and the reasons).

Asserted is what the measured values and the thesis's printed precision make defensible:
- Table 5.3 on the rows 10, 11, 13.5 and 20 kN m: braking times within 3 % (railmem is 1.0-2.2 % longer on
  every row: the thesis does not print E, G, Kalker's c11 or its Rayleigh frequencies, which set the rolling
  wheels' creep and so the mean deceleration), the set of sliding wheels and the order of their t_s (4th, 2nd,
  3rd, 1st), the first lock (4th wheel) within 5 % and, at 20 kN m, every t_s within 3 %. The later locks at
  moderate torques come where a slowly falling adhesion limit grazes the demand, so small parameter differences
  move them by up to 9 %: they are written to the report, not asserted.
- the braking distance at 11 kN m within 3 % of the printed 932 m; the DAF larger at the leading wheel;
- the optimal torque at 70 m/s, dry, within 0.5 kN m of the printed "approximately 10.0 kN m" (the critical
  torque is reported: railmem's is ~13.0 kN m, where Table 5.3 has the 1st wheel still rolling);
- MEM against FEM rail profiles 0.5 s and 1.0 s after 25 kN m brakes within 2 % (measured ~2e-4), no wheel
  locked at 0.5 s and all four locked at 1.0 s, as the text says;
- wet against dry at 70 m/s: the same distance where nothing slides, longer and with a smaller leading-wheel DAF
  where the wet wheels slide.
Every compared cell goes to ``.pytest_cache/d/thesis/ch5_agreement.md`` (printed with ``pytest -rP``).
"""

from __future__ import annotations

import numpy as np
import pytest

from railmem.report.thesis_data import table_rows as read_table
from railmem.studies import ch5

WORKERS = 2
SUBSET_KNM = (10.0, 11.0, 13.5, 20.0)
REPORT: list[str] = []


def _cell(x: str) -> float:
    return float("nan") if x.strip() in ("-", "") else float(x)


def printed_table5_3() -> dict[float, dict]:
    """torque [kN m] -> {"tb": s, "ts": array of t_s for wheel positions 1..4 (NaN: no sliding)}."""
    out = {}
    for r in read_table("table5_3"):
        ts = np.array([_cell(r[f"ts_wheel{p}_s"]) for p in (1, 2, 3, 4)])
        out[float(r["torque_kNm"])] = {"tb": float(r["braking_time_s"]), "ts": ts}
    return out


def text_value(quantity: str) -> float:
    return next(float(r["value"]) for r in read_table("ch5_text") if r["quantity"] == quantity)


@pytest.fixture(scope="module", autouse=True)
def agreement_report(request):
    yield
    if not REPORT:
        return
    text = "# railmem vs thesis chapter 5\n\n" + "\n".join(REPORT)
    out = request.config.cache.mkdir("thesis") / "ch5_agreement.md"
    out.write_text(text + "\n", encoding="utf-8")
    print(f"\n{text}\n(written to {out})")


def _fmt(x: float, nd: int = 2) -> str:
    return "-" if not np.isfinite(x) else f"{x:.{nd}f}"


@pytest.fixture(scope="module")
def table():
    return ch5.table5_3(torques=[1e3 * t for t in SUBSET_KNM], workers=WORKERS)


# ----------------------------------------------------------------------------------------- Table 5.3
def test_table5_3_report(table):
    printed = printed_table5_3()
    REPORT.append("## Table 5.3 (70 m/s, dry): thesis / railmem\n")
    REPORT.append("| T_b kN m | t_b s | t_s 4th | t_s 3rd | t_s 2nd | t_s 1st |\n|---|---|---|---|---|---|")
    for i, tq in enumerate(table["torque_Nm"] / 1e3):
        p = printed[float(tq)]
        tb = table["braking_time_s"][i]
        cells = [f"{p['tb']:.1f} / {tb:.2f} ({100 * (tb / p['tb'] - 1):+.1f} %)"]
        for pos in (4, 3, 2, 1):
            cells.append(f"{_fmt(p['ts'][pos - 1])} / {_fmt(table['sliding_onset_s'][i, pos - 1], 3)}")
        REPORT.append(f"| {tq:g} | " + " | ".join(cells) + " |")
    REPORT.append("")
    assert all(s == "halted" for s in table["status"])


def test_table5_3_braking_times_within_3_percent(table):
    printed = printed_table5_3()
    for i, tq in enumerate(table["torque_Nm"] / 1e3):
        assert table["braking_time_s"][i] == pytest.approx(printed[float(tq)]["tb"], rel=0.03), tq


def test_table5_3_sliding_wheels_and_their_order(table):
    """Which wheels slide (t_s printed or "-") and the order of their t_s: 4th, 2nd, 3rd, 1st."""
    printed = printed_table5_3()
    for i, tq in enumerate(table["torque_Nm"] / 1e3):
        ts = printed[float(tq)]["ts"]
        expect = sorted((p for p in (1, 2, 3, 4) if np.isfinite(ts[p - 1])), key=lambda p: ts[p - 1])
        assert table["sliding_order"][i] == expect, tq
        # no wheel locks for a while and re-adheres: "slides at some instant" and "has a t_s" coincide here
        np.testing.assert_array_equal(table["sliding"][i], np.isfinite(ts), err_msg=f"{tq} kN m")


def test_table5_3_first_lock_within_5_percent_and_heavy_braking_within_3_percent(table):
    printed = printed_table5_3()
    for i, tq in enumerate(table["torque_Nm"] / 1e3):
        ts = printed[float(tq)]["ts"]
        got = table["sliding_onset_s"][i]
        if np.isfinite(ts[3]):
            assert got[3] == pytest.approx(ts[3], rel=0.05), tq
        if tq == 20.0:
            np.testing.assert_allclose(got, ts, rtol=0.03)


def test_leading_wheel_daf_larger_than_trailing_under_braking(table):
    """Section 5.6.2: 'the DAF is found to be always larger at the leading wheel'."""
    assert np.all(table["daf"][:, 0] > table["daf"][:, 3])


def test_fig5_4_braking_time_distance_and_modes_at_11_kNm():
    r = ch5.fig5_4(quick=True, workers=WORKERS)
    tb, sb = text_value("braking_time_11kNm"), text_value("braking_distance_11kNm")
    REPORT.append("## Fig. 5.4 (11 kN m): thesis / railmem\n")
    REPORT.append(f"- braking time {tb:.1f} / {r['braking_time_s']:.2f} s, distance {sb:.0f} / "
                  f"{r['braking_distance_m']:.1f} m")
    REPORT.append(f"- mean deceleration: early peak {r['early_peak_mean_deceleration_m_s2']:.2f} m/s^2 at "
                  f"{r['early_peak_time_s']:.2f} s, plateau {r['plateau_deceleration_m_s2']:.2f} m/s^2\n")
    assert r["braking_distance_m"] == pytest.approx(sb, rel=0.03)
    # 4th and 2nd wheels lock early and stay locked (4th first); 1st and 3rd roll to the halt
    ts = r["sliding_onset_s"]
    assert np.isnan(ts[0]) and np.isnan(ts[2]) and ts[3] < ts[1] < 0.25 * r["braking_time_s"]
    # the speed falls almost linearly; the mean deceleration peaks early, then settles lower
    t, v = r["time"], r["speed"]
    fit = np.polyval(np.polyfit(t, v, 1), t)
    assert np.max(np.abs(fit - v)) < 0.05 * v[0]
    assert r["early_peak_mean_deceleration_m_s2"] > 1.05 * r["plateau_deceleration_m_s2"]


# ----------------------------------------------------------------------------------------- torques
def test_optimal_torque_70_dry_within_half_a_kNm():
    row = next(r for r in read_table("ch5_torques") if r["speed_m_s"] == "70" and r["condition"] == "dry")
    lim = ch5.torque_limits(cases=((70.0, "dry"),), resolution=300.0, workers=WORKERS)["70 m/s dry"]
    opt, crit = lim["optimal_torque_Nm"], lim["critical_torque_Nm"]
    REPORT.append("## Optimal / critical torque, 70 m/s dry (resolution 300 N m)\n")
    REPORT.append(f"- optimal: thesis {row['optimal_kNm']} kN m, railmem {opt / 1e3:.2f} kN m (largest torque run "
                  "with no sliding)")
    REPORT.append(f"- critical: thesis {row['critical_kNm']} kN m, railmem {crit / 1e3:.2f} kN m (smallest torque run "
                  "with all four sliding; not asserted)\n")
    assert abs(opt - 1e3 * float(row["optimal_kNm"])) <= 500.0
    assert opt < crit


# ----------------------------------------------------------------------------------------- Fig. 5.3
def test_fig5_3_mem_and_fem_profiles_agree_within_2_percent():
    r = ch5.fig5_3(quick=True)
    REPORT.append("## Fig. 5.3 (25 kN m): MEM vs FEM\n")
    REPORT.append(f"- max difference / max deflection: {r['max_relative_difference'][0]:.2e} at 0.5 s, "
                  f"{r['max_relative_difference'][1]:.2e} at 1.0 s")
    REPORT.append(f"- FEM/MEM wall time: thesis {text_value('fem_mem_time_ratio'):g}, railmem "
                  f"{r['wall_time_ratio']:.1f} ({r['fem_n_dof']} vs {r['mem_n_dof']} DOFs)\n")
    assert r["mem_status"] == r["fem_status"] == "end_time"
    assert np.all(r["max_relative_difference"] < 0.02)
    # "no occurrence of wheel sliding at the first instance ... at the second, sliding at all wheels"
    for iv in r["mem_lock_intervals_s"]:
        assert len(iv) == 1 and 0.5 < iv[0][0] < 1.0 and iv[0][1] == pytest.approx(1.0)


# ----------------------------------------------------------------------------------------- Figs. 5.9-5.11
def test_wet_against_dry_at_70_m_s():
    """4 kN m: nothing slides in either condition, distances virtually the same (Fig. 5.10); 11 kN m: the wet
    trailing wheel slides longer, the wet distance is longer and the wet leading-wheel DAF smaller (Figs.
    5.9-5.11)."""
    torques = (4.0e3, 11.0e3)
    dry, wet = (ch5.sweep((70.0,), torques, c, WORKERS) for c in ("dry", "wet"))
    REPORT.append("## Wet vs dry, 70 m/s (4 and 11 kN m)\n")
    for k in ("braking_distance_m",):
        REPORT.append(f"- {k}: dry {dry[k][0].round(1)}, wet {wet[k][0].round(1)}")
    REPORT.append(f"- trailing sliding s: dry {dry['sliding_duration_s'][0, :, 3].round(2)}, "
                  f"wet {wet['sliding_duration_s'][0, :, 3].round(2)}")
    REPORT.append(f"- leading DAF: dry {dry['daf'][0, :, 0].round(3)}, wet {wet['daf'][0, :, 0].round(3)}\n")
    assert not dry["sliding"][0, 0].any() and not wet["sliding"][0, 0].any()
    assert wet["braking_distance_m"][0, 0] == pytest.approx(dry["braking_distance_m"][0, 0], rel=0.005)
    assert wet["sliding_duration_s"][0, 1, 3] > dry["sliding_duration_s"][0, 1, 3]
    assert wet["braking_distance_m"][0, 1] > dry["braking_distance_m"][0, 1]
    assert wet["daf"][0, 1, 0] < dry["daf"][0, 1, 0]
