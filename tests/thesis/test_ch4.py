"""Thesis chapter 4 reproduced with railmem.studies.ch4 (docs/thesis-ch4.md has the numbers and the reasons).

What is asserted is what the thesis's own argument makes robust: Table 4.3 exactly (a formula), the wheel-set
frequency, the near-smooth cells of the jumping tables "N" and the severe or resonant ones "Y", linear and
nonlinear Hertz agreeing on mild irregularity and parting (linear smaller) beyond the printed thresholds.
Every printed Y/N cell is compared and the agreement written to a report (``.pytest_cache/d/thesis/
ch4_agreement.md``, also printed with ``pytest -rP``) instead of being asserted cell by cell: the moderate
cells sit close to zero minimum contact force and the thesis does not print enough (rail mass, Young's
modulus, Rayleigh frequencies) to make them defensible one by one.
"""

from __future__ import annotations

import numpy as np
import pytest

from railmem.report.thesis_data import table_rows as read_table
from railmem.studies import ch4

WORKERS = 2
REPORT: list[str] = []


@pytest.fixture(scope="module", autouse=True)
def agreement_report(request):
    yield
    if not REPORT:
        return
    text = "# railmem vs thesis chapter 4: cell-by-cell agreement of the jumping-wheel tables\n\n" + "\n".join(REPORT)
    out = request.config.cache.mkdir("thesis") / "ch4_agreement.md"
    out.write_text(text + "\n", encoding="utf-8")
    print(f"\n{text}\n(written to {out})")


def yn(flag) -> str:
    return "Y" if bool(flag) else "N"


def record(title: str, rows: list[tuple[str, str, str, float]]) -> None:
    """rows: (cell label, thesis Y/N, railmem Y/N, railmem min contact force / static load)."""
    agree = sum(t == r for _, t, r, _ in rows)
    REPORT.append(f"## {title}: {agree}/{len(rows)} cells agree\n")
    REPORT.append("| cell | thesis | railmem | min F / W |\n|---|---|---|---|")
    for label, t, r, m in rows:
        REPORT.append(f"| {label} | {t} | {r}{'' if t == r else ' (differs)'} | {m:.3f} |")
    REPORT.append("")


# ----------------------------------------------------------------------------------------- Table 4.3
def test_table4_3_exciting_frequencies_reproduced_to_printed_precision():
    t = ch4.table4_3()
    rows = read_table("table4_3")
    printed = np.array([[float(r[k]) for k in list(r)[1:]] for r in rows])
    assert [float(r["speed_m_s"]) for r in rows] == list(t["speeds_m_s"])
    assert [float(k) for k in list(rows[0])[1:]] == list(t["wavelength_m"])
    np.testing.assert_array_equal(np.round(t["frequency_hz"], 1), printed)


def test_wheelset_frequency_close_to_thesis():
    """Eq. 4.8 at 70 m/s: thesis 27.61 Hz (section 4.6.1.1); railmem 27.65 Hz (+0.14 %)."""
    f = ch4.wheelset_frequency(70.0)
    assert abs(f / 27.61 - 1.0) < 0.015


# ----------------------------------------------------------------------------------------- Fig. 4.5
def test_fig4_5_implicit_and_explicit_schemes_virtually_the_same():
    """Implicit dt 5e-4 s vs explicit dt 2e-4 s at 70 m/s, 0.5 mm / 0.5 m: largest difference on common
    instants measured 1.3 % of the static load, DAF 1.515 vs 1.502. Bounds: 3 % of W, DAF within 2 %."""
    r = ch4.fig4_5(quick=True, workers=WORKERS)
    assert r["implicit"]["status"] == r["explicit"]["status"] == "end_time"
    assert r["max_relative_difference"] < 0.03
    assert r["implicit"]["daf"] == pytest.approx(r["explicit"]["daf"], rel=0.02)


# ----------------------------------------------------------------------------------------- Figs. 4.6-4.8
def _daf(speed: float, amps_mm, law: str, wheel_load=None, wavelength: float = 0.5) -> np.ndarray:
    scen = [ch4.constant_speed_scenario(speed, a * 1e-3, wavelength, law, wheel_load=wheel_load) for a in amps_mm]
    return np.array([m["daf"] for m in ch4.run_constant(scen, WORKERS)])


def test_smooth_track_daf_is_one():
    for v in ch4.SPEEDS:
        for law in ch4.LAWS:
            assert _daf(v, [0.0], law)[0] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize(
    ("speed", "agree_up_to_mm", "part_from_mm"),
    [(70.0, 0.9, 1.2), (90.0, 0.6, 0.8)],
)
def test_fig4_6_linear_and_nonlinear_hertz_agree_then_part(speed, agree_up_to_mm, part_from_mm):
    """Thesis: good agreement below about 1.2 mm at 70 m/s and 0.8 mm at 90 m/s, the linear law smaller beyond.

    Measured (0.5 m, W = 67.38 kN): relative difference <= 0.2 % up to 0.9 mm at 70 m/s (-1.8 % at 1.0 mm,
    -11 % at 1.2 mm), <= 0.7 % up to 0.6 mm at 90 m/s (-4.7 % at 0.7 mm, -9.7 % at 0.8 mm). Beyond, the
    peaks are impacts after loss of contact and scatter from amplitude to amplitude (smallest gap measured:
    -3.3 % at 1.7 mm, 70 m/s). Bounds: within 2 % below; beyond, linear smaller at every amplitude by more
    than 2 % and by more than 8 % on average.
    """
    mild = np.round(np.arange(0.1, agree_up_to_mm + 1e-9, 0.1), 3)
    severe = np.round(np.arange(part_from_mm, 2.0 + 1e-9, 0.1), 3)
    amps = np.concatenate([mild, severe])
    h, lin = _daf(speed, amps, "hertz"), _daf(speed, amps, "linear_hertz")
    rel = lin / h - 1.0
    n = mild.size
    assert np.all(np.abs(rel[:n]) < 0.02), rel[:n]
    assert np.all(rel[n:] < -0.02), rel[n:]
    assert rel[n:].mean() < -0.08, rel[n:]


def test_fig4_6_mild_irregularity_laws_within_2_percent():
    """0.2 mm / 0.5 m at 70 m/s (the brief's example): measured 0.04 %."""
    h, lin = _daf(70.0, [0.2], "hertz")[0], _daf(70.0, [0.2], "linear_hertz")[0]
    assert lin == pytest.approx(h, rel=0.02)


def test_fig4_6_low_speed_laws_agree_at_every_amplitude():
    """Thesis: good agreement at low speed regardless of amplitude. 50 m/s, 0..2 mm: measured <= 0.7 %."""
    amps = np.arange(0.25, 2.0 + 1e-9, 0.25)
    h, lin = _daf(50.0, amps, "hertz"), _daf(50.0, amps, "linear_hertz")
    assert np.all(np.abs(lin / h - 1.0) < 0.02)


def test_fig4_7_resonance_peaks_at_the_bold_wavelengths_of_table4_3():
    """Local peaks of the DAF over wavelength (1.5 mm, beyond the short-wavelength rise, nonlinear Hertz) where
    the exciting frequency meets the wheel-set's 27.6 Hz: on Table 4.3's 0.5 m grid at the bold 2.0, 2.5 and
    3.5 m for 50, 70 and 90 m/s (measured: the same; runner-up 1.5, 3.0, 3.0 m at 80 %, 80 %, 90 % of the
    peak). On a 0.25 m grid the peaks are at 1.75, 2.5, 3.25 m, f_e = 28.6, 28.0, 27.7 Hz. Bound: f_e at the
    fine peak within 10 % of the wheel-set frequency."""
    fn = ch4.wheelset_frequency(70.0)
    lams = np.round(np.arange(1.5, 5.0 + 1e-9, 0.25), 3)
    for v, bold in ((50.0, 2.0), (70.0, 2.5), (90.0, 3.5)):
        scen = [ch4.constant_speed_scenario(v, 1.5e-3, lam) for lam in lams]
        d = np.array([m["daf"] for m in ch4.run_constant(scen, WORKERS)])
        coarse = np.isclose(lams % 0.5, 0.0)
        assert lams[coarse][np.argmax(d[coarse])] == bold, (v, d)
        assert abs(v / lams[np.argmax(d)] / fn - 1.0) < 0.10, (v, lams[np.argmax(d)])


def test_fig4_8_larger_wheel_load_smaller_daf_and_closer_laws():
    """Fig. 4.8 at 70 m/s, 0.5 m: for each amplitude the 75 kN wheel has the smaller DAF (nonlinear Hertz),
    and at 1.4-2 mm, where the 55 kN wheel already jumps, the linear law is below the nonlinear one."""
    amps = np.array([0.4, 0.8, 1.4, 2.0])
    h55, h75 = _daf(70.0, amps, "hertz", 55e3), _daf(70.0, amps, "hertz", 75e3)
    l55 = _daf(70.0, amps, "linear_hertz", 55e3)
    assert np.all(h75 < h55)
    assert np.all(l55[2:] < h55[2:])


# ----------------------------------------------------------------------------------------- Tables 4.4, 4.5
def test_table4_4_jumping_wheel():
    """Asserted: near-smooth 0.01 mm all N; severe 2 mm Y at 70 and 90 m/s for both wheel loads. Reported:
    every cell (measured: 18/18 agree; closest call 50 m/s, 2 mm, 75 kN, N with min F/W = 0.068)."""
    t = ch4.table4_4(workers=WORKERS)
    rows = []
    for p in read_table("table4_4"):
        i = list(t["speeds_m_s"]).index(float(p["speed_m_s"]))
        j = list(t["wheel_loads_N"]).index(float(p["wheel_load_kN"]) * 1e3)
        k = int(np.argmin(np.abs(t["amplitude_m"] - float(p["amplitude_mm"]) * 1e-3)))
        ours = yn(t["jumping"][i, j, k])
        rows.append((f"{p['speed_m_s']} m/s, {p['amplitude_mm']} mm, {p['wheel_load_kN']} kN", p["jumping"], ours,
                     float(t["min_force_ratio"][i, j, k])))
        a, v = float(p["amplitude_mm"]), float(p["speed_m_s"])
        if a == 0.01 or (a == 2.0 and v >= 70.0):
            assert ours == p["jumping"], rows[-1]
    record("Table 4.4 (0.5 m)", rows)


def test_table4_5_jumping_wheel():
    """Asserted: severe 0.5 m Y at 70 and 90 m/s; resonant 2.5 m (28 Hz) Y at 70 m/s; 4 m (12.5, 17.5 Hz, far
    from 27.6 Hz) N at 50 and 70 m/s. Reported: every cell (measured 18/18; closest call 50 m/s, 2.5 m, 55 kN,
    N with min F/W = 0.009)."""
    t = ch4.table4_5(workers=WORKERS)
    rows = []
    for p in read_table("table4_5"):
        i = list(t["speeds_m_s"]).index(float(p["speed_m_s"]))
        j = list(t["wheel_loads_N"]).index(float(p["wheel_load_kN"]) * 1e3)
        k = list(t["wavelength_m"]).index(float(p["wavelength_m"]))
        ours = yn(t["jumping"][i, j, k])
        rows.append((f"{p['speed_m_s']} m/s, {p['wavelength_m']} m, {p['wheel_load_kN']} kN", p["jumping"], ours,
                     float(t["min_force_ratio"][i, j, k])))
        lam, v = float(p["wavelength_m"]), float(p["speed_m_s"])
        if (lam == 0.5 and v >= 70.0) or (lam == 2.5 and v == 70.0) or (lam == 4.0 and v <= 70.0):
            assert ours == p["jumping"], rows[-1]
    record("Table 4.5 (2 mm)", rows)


# ----------------------------------------------------------------------------------------- Case 1 / Case 2
@pytest.mark.slow
def test_table4_7_jumping_wheel_per_phase():
    """Case 1, 1 m. Asserted: no jumping in any phase at 0.01 and 0.4 mm (near smooth) nor ever at constant
    speed (70 Hz excitation, far from 27.6 Hz); jumping while accelerating and decelerating through the
    resonant speed (27.6 m/s) at 1.6 and 2 mm. Reported: every cell (measured 18/18)."""
    t = ch4.table4_7(workers=WORKERS)
    rows = []
    for p in read_table("table4_7"):
        k = int(np.argmin(np.abs(t["amplitude_m"] - float(p["amplitude_mm"]) * 1e-3)))
        ours = yn(t["jumping"][p["phase"]][k])
        rows.append((f"{p['phase']}, {p['amplitude_mm']} mm", p["jumping"], ours,
                     float(t["min_force_ratio"][p["phase"]][k])))
        a = float(p["amplitude_mm"])
        if a <= 0.4 or p["phase"] == "constant" or a >= 1.6:
            assert ours == p["jumping"], rows[-1]
    record("Table 4.7 (Case 1, 1 m)", rows)


@pytest.mark.slow
def test_table4_8_jumping_wheel_per_phase():
    """Case 1, 2 mm. Asserted: all phases Y at 0.5 m (severe) and N at 3.5 and 4 m (the resonant speed,
    97-110 m/s, is above the 70 m/s reached; f_e <= 20 Hz); acceleration and deceleration Y at 1-2.5 m
    (the resonant speed 27.6-69 m/s is crossed). Reported: every cell (measured 24/24)."""
    t = ch4.table4_8(workers=WORKERS)
    rows = []
    for p in read_table("table4_8"):
        k = list(t["wavelength_m"]).index(float(p["wavelength_m"]))
        ours = yn(t["jumping"][p["phase"]][k])
        rows.append((f"{p['phase']}, {p['wavelength_m']} m", p["jumping"], ours,
                     float(t["min_force_ratio"][p["phase"]][k])))
        lam = float(p["wavelength_m"])
        if lam == 0.5 or lam >= 3.5 or (p["phase"] != "constant" and 1.0 <= lam <= 2.5):
            assert ours == p["jumping"], rows[-1]
    record("Table 4.8 (Case 1, 2 mm)", rows)


@pytest.mark.slow
def test_fig4_9_jumping_lasts_longer_in_case1_with_the_same_peak():
    """Section 4.6.2.1 (2 mm / 1 m): the time without contact is longer in Case 1 (smaller acceleration) and the
    maximum force factor virtually the same. Measured: acceleration phase 9.8 s vs 3.1 s without contact,
    max FF 3.517 vs 3.496. Bounds: Case 1 at least twice as long in each of the two phases; max FF within 5 %."""
    r = ch4.fig4_9(quick=True, workers=WORKERS)
    c1, c2 = r["Case 1"]["phases"], r["Case 2"]["phases"]
    for ph in ("acceleration", "deceleration"):
        assert c1[ph]["jumping"] and c2[ph]["jumping"]
        assert c1[ph]["loss_time_s"] > 2.0 * c2[ph]["loss_time_s"]
        assert c1[ph]["daf"] == pytest.approx(c2[ph]["daf"], rel=0.05)
        # jumping happens around the resonant speed 27.6 m/s (1 m x 27.65 Hz)
        lo, hi = c2[ph]["loss_speed_range_m_s"]
        assert lo < 27.6 < hi
    assert not c1["constant"]["jumping"] and not c2["constant"]["jumping"]
    ff = r["Case 2"]["force_factor"]
    assert ff.min() == pytest.approx(-1.0)
