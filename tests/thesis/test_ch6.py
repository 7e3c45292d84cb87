"""Thesis chapter 6 reproduced with railmem.studies.ch6 (docs/thesis-ch6.md has the numbers and the reasons).

What is asserted is what the thesis's argument makes robust, each bound set from a measurement stated in the
test: 3 and 4 cars alike and 2 cars not (Fig. 6.6), the ordering of the optimal and critical torques (Table
6.2), the trend of the first coupler's force against torque (Fig. 6.10) and the larger force when the
passenger cars' brakes fail (Fig. 6.15). Where railmem and the thesis disagree, the numbers are written to a
report (``.pytest_cache/d/thesis/ch6_agreement.md``, also printed with ``pytest -rP``) instead of asserted.
"""

from __future__ import annotations

import numpy as np
import pytest

from railmem.report.thesis_data import table_rows as read_table
from railmem.studies import ch6
from railmem.train.couplers import Coupler

WORKERS = 2
REPORT: list[str] = []


def printed(quantity: str) -> float:
    return float(next(r["value"] for r in read_table("ch6_printed") if r["quantity"] == quantity))


@pytest.fixture(scope="module", autouse=True)
def agreement_report(request):
    yield
    if not REPORT:
        return
    text = "# railmem vs thesis chapter 6\n\n" + "\n".join(REPORT)
    out = request.config.cache.mkdir("thesis") / "ch6_agreement.md"
    out.write_text(text + "\n", encoding="utf-8")
    print(f"\n{text}\n(written to {out})")


def kn(x) -> str:
    return "-" if x is None else f"{x / 1e3:.2f}"


@pytest.fixture(scope="module")
def torques():
    """Table 6.2 at 250 N m resolution (full runs to the halt)."""
    return ch6.table6_2(workers=WORKERS, resolution=250.0)


# ----------------------------------------------------------------------------------------- Tables 6.1, 6.3
def test_table6_1_transcription_is_what_the_study_and_the_core_use():
    rows = read_table("table6_1")
    got = [(float(r["stiffness_N_m"]), float(r["damping_N_s_m"]), float(r["gap_m"])) for r in rows]
    assert got == [(c["stiffness"], c["damping"], c["gap"]) for c in ch6.TABLE_6_1]
    core = Coupler()  # the core's default is the first coupler of Table 6.1
    assert (core.stiffness, core.damping, core.gap) == got[0]


def test_table6_3_transcription_is_what_the_study_uses():
    rows = read_table("table6_3")
    got = tuple(tuple(float(r[k]) for k in list(r)[1:]) for r in rows)
    assert got == ch6.TABLE_6_3
    t = np.array(got)
    np.testing.assert_allclose(t[:, 1] / t[:, 0], 1e-2)  # damping proportional to stiffness
    np.testing.assert_allclose(t[:, 3] / t[:, 2], 1e-2)


# ----------------------------------------------------------------------------------------- Fig. 6.6
def test_fig6_6_three_and_four_cars_alike_two_cars_not():
    """Measure: RMS of the difference from the 4-car history over the first 10 s after the brakes, relative to
    the RMS of the 4-car history's fluctuation (ch6.fig6_6). Measured (2 / 3 cars): first coupler's force
    0.910 / 0.565, locomotive's acceleration 0.811 / 0.501, rear bogie pitch 0.395 / 0.149, i.e. 3 cars are
    1.6, 1.6 and 2.6 times closer than 2. Bound: at least 1.25 times closer for each quantity.
    Compression spikes of the first coupler (peaks, kN): 2 cars 135.5, 51.4, 2.5; 3 cars 134.4, 101.6, 16.0;
    4 cars 134.6, 103.1, 67.7. Bounds: the first two spikes of 3 and 4 cars within 5 % (measured 0.2 %, 1.5 %),
    the second of 2 cars more than 30 % below the 4-car one (measured -50 %). The third spike differs between 3
    and 4 cars (recorded, not asserted)."""
    r = ch6.fig6_6(quick=True, workers=WORKERS)
    d = r["distance_to_4_cars"]
    i2, i3 = list(r["n_cars"]).index(2), list(r["n_cars"]).index(3)
    REPORT.append("## Fig. 6.6: distance to the 4-car train (relative RMS over 10 s)\n")
    REPORT.append("| quantity | 2 cars | 3 cars |\n|---|---|---|")
    for k, v in d.items():
        REPORT.append(f"| {k} | {v[i2]:.3f} | {v[i3]:.3f} |")
    spikes = r["compression_spikes"]
    REPORT.append("\ncompression spikes of the first coupler (kN): "
                  + "; ".join(f"{n} cars {np.round(s['peak_N'][:4] / 1e3, 1).tolist()}"
                              for n, s in zip(r["n_cars"], spikes, strict=True)) + "\n")
    for k, v in d.items():
        assert v[i3] * 1.25 < v[i2], (k, v)
    p2, p3, p4 = (s["peak_N"] for s in spikes)
    assert p3.size >= 2 and p4.size >= 2
    np.testing.assert_allclose(p3[:2], p4[:2], rtol=0.05)
    assert p2[1] < 0.7 * p4[1]


# ----------------------------------------------------------------------------------------- Table 6.2
def test_table6_2_passenger_cars_brake_at_lower_torques_than_the_locomotive(torques):
    """Thesis: locomotive 10.0 / 13.5 kN m (single railcar the same), passenger cars 9.5 / 12.5 kN m.
    Asserted: every torque found inside the bracket; the passenger cars' critical torques below the
    locomotive's by more than the resolution; their optimal torques not above it; the locomotive of the train
    within one resolution step of the single railcar (the thesis: the same); every value within 1 kN m of the
    thesis. The measured values are in docs/thesis-ch6.md and the report."""
    res = torques["resolution_Nm"]
    rows = torques["rows"]
    thesis = {r["torque"]: r for r in read_table("table6_2")}
    cols = (("single", "single_railcar_kNm"), ("second", "second_passenger_railcar_kNm"),
            ("first", "first_passenger_railcar_kNm"), ("locomotive", "locomotive_kNm"))
    REPORT.append(f"## Table 6.2 (kN m; railmem at {res:g} N m resolution: optimal = largest torque run without"
                  " sliding, critical = smallest with all wheels sliding)\n")
    REPORT.append("| torque | " + " | ".join(c for c, _ in cols) + " |\n|---|---|---|---|---|")
    for kind in ("optimal", "critical"):
        cells = [f"{kn(rows[kind][c])} ({thesis[kind][col]})" for c, col in cols]
        REPORT.append(f"| {kind} | " + " | ".join(cells) + " |")
    pct = torques["passenger_below_locomotive_percent"]
    REPORT.append(f"\npassenger cars below the locomotive: optimal {pct['optimal']:.1f} % (thesis 5.0 %), "
                  f"critical {pct['critical']:.1f} % (thesis 7.4 %)\n")
    for kind in ("optimal", "critical"):
        for c, col in cols:
            v = rows[kind][c]
            assert v is not None, (kind, c)
            assert abs(v / 1e3 - float(thesis[kind][col])) <= 1.0, (kind, c, v)
    for p in ("first", "second"):
        assert rows["critical"][p] < rows["critical"]["locomotive"] - res
        assert rows["optimal"][p] <= rows["optimal"]["locomotive"]
    for kind in ("optimal", "critical"):
        assert abs(rows[kind]["locomotive"] - rows[kind]["single"]) <= res + 1e-9


# ----------------------------------------------------------------------------------------- Fig. 6.10
def test_fig6_10_coupler_force_trend(torques):
    """Thesis: virtually no force below the optimal torque, a peak at 13.0 kN m between the passenger cars'
    and the locomotive's critical torques, compression about 4 times the tension, virtually zero above about
    18 kN m. Measured (quick grid 9, 11, 12.5, 13.5, 15, 18 kN m; first 10 s): compression 0, 0, 150.6, 86.6,
    24.7, 7.0 kN, tension 7.3, 37.7, 5.2, 9.3, 3.3, 0 kN; peak at 12.5 kN m; compression / tension 29 at the
    peak, 4.0 between the largest of each over the grid; at 18 kN m 4.6 % of the peak.
    Bounds: at 9 kN m (no wheel slides) compression below 1 % and tension below 10 % of the peak; the peak's
    torque between the passenger cars' and the locomotive's critical torques (Table 6.2, to its resolution);
    compression at least 3 times the tension at the peak and at least 2 times over the grid; at and above
    18 kN m below 10 % of the peak. Not asserted: railmem's compression vanishes again at 11 kN m (the cars
    slide the same wheels, 2 of 4 each, and decelerate alike), a dip the thesis's curve does not show."""
    r = ch6.fig6_10(quick=True, workers=WORKERS)
    T, comp, tens = r["torque_Nm"], r["max_compression_N"], r["max_tension_N"]
    peak = r["peak_compression_N"]
    REPORT.append("## Fig. 6.10: first coupler against torque (3 cars, first 10 s)\n")
    REPORT.append("| torque kN m | " + " | ".join(f"{t / 1e3:g}" for t in T) + " |\n" + "|---" * (len(T) + 1) + "|")
    REPORT.append("| compression kN | " + " | ".join(kn(c) for c in comp) + " |")
    REPORT.append("| tension kN | " + " | ".join(kn(c) for c in tens) + " |")
    REPORT.append("| sliding wheels (loco, 1st, 2nd) | " + " | ".join(
        "/".join(str(int(n)) for n in r["n_sliding"][:, i]) for i in range(len(T))) + " |")
    REPORT.append(f"\npeak {kn(peak)} kN at {r['peak_torque_Nm'] / 1e3:g} kN m (thesis 13.0); compression / "
                  f"tension at the peak {r['compression_to_tension_at_peak']:.1f}, over the grid "
                  f"{r['compression_to_tension_overall']:.1f} (thesis about 4)\n")
    low = T == 9.0e3
    assert r["n_sliding"][:, low].sum() == 0
    assert comp[low][0] < 0.01 * peak and tens[low][0] < 0.10 * peak
    rows, res = torques["rows"]["critical"], torques["resolution_Nm"]
    passenger = max(rows["first"], rows["second"])
    assert passenger - res <= r["peak_torque_Nm"] <= rows["locomotive"] + 1e-9
    assert r["compression_to_tension_at_peak"] >= 3.0
    assert r["compression_to_tension_overall"] >= 2.0
    high = T >= 18.0e3
    assert high.any() and np.all(np.maximum(comp[high], tens[high]) < 0.10 * peak)


# ----------------------------------------------------------------------------------------- Fig. 6.15
def test_fig6_15_failed_passenger_brakes_raise_the_coupler_force():
    """Thesis: with the locomotive alone braking (Case 2) the compression is larger than with every car braked
    (Case 1) and over a wider range of torques; both virtually zero below about 8.5 kN m. Measured (quick
    grid, first 10 s): Case 2 361, 389, 395, 393, 382, 354 kN at 9 ... 18 kN m, Case 1 0 ... 151 kN.
    Bounds: Case 2 larger than Case 1 at every torque, its largest more than 1.5 times Case 1's (measured
    2.6). Recorded, not asserted: railmem's Case 2 is far from zero at 9 kN m: the unbraked passenger cars run
    into the locomotive when it starts braking, closing the 40 mm slack within 0.2 s."""
    cases = {k: ch6.BRAKE_CASES[k] for k in ("all cars", "locomotive only")}
    r = ch6.fig6_15(quick=True, workers=WORKERS, cases=cases)
    c1, c2 = r["all cars"]["max_compression_N"], r["locomotive only"]["max_compression_N"]
    REPORT.append("## Fig. 6.15: first coupler's compression (kN), all cars braked vs the locomotive only\n")
    REPORT.append("| torque kN m | " + " | ".join(f"{t / 1e3:g}" for t in r["torque_Nm"]) + " |\n"
                  + "|---" * (len(c1) + 1) + "|")
    REPORT.append("| Case 1, all cars | " + " | ".join(kn(c) for c in c1) + " |")
    REPORT.append("| Case 2, locomotive only | " + " | ".join(kn(c) for c in c2) + " |")
    below = r["torque_Nm"] < printed("partial_failure_no_force_below") * 1e3 + 1.0e3
    REPORT.append(f"\nthesis: virtually no force below 8.5 kN m in both cases; railmem Case 2 at "
                  f"{r['torque_Nm'][below][0] / 1e3:g} kN m: {kn(c2[below][0])} kN (differs)\n")
    assert np.all(c2 > c1)
    assert c2.max() > 1.5 * c1.max()
