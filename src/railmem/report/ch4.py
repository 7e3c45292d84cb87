"""Report of chapter 4 (:mod:`railmem.studies.ch4`): Figs. 4.5-4.12 and Tables 4.3-4.8.

Printed tables are read from the transcriptions in ``src/railmem/report/data`` (:mod:`railmem.report.thesis_data`);
values printed in the text (the wheel-set frequency) and statements of the text that the tests check are in
a table of their own.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._plot import PHASE_COLOURS, axes_row, colour, finish
from .spec import (
    Comparison,
    FigureSpec,
    Row,
    TableSpec,
    claim_row,
    index_of,
    numeric_row,
    rounded_row,
    yes_no_row,
)
from .thesis_data import read_table

__all__ = ["CHAPTER", "TITLE", "FIGURES", "TABLES"]

CHAPTER = 4
TITLE = "The 3-DOF train at constant and non-uniform speed"

PHASES = ("acceleration", "constant", "deceleration")
LAW_STYLE = {"hertz": ("-", "nonlinear Hertz"), "linear_hertz": ("--", "linearized Hertz")}
#: wheel-set natural frequency printed in section 4.6.1.1 [Hz], and the tolerance of tests/thesis/test_ch4.py
WHEELSET_HZ = 27.61
WHEELSET_REL = 0.015
MM = 1.0e3


# ------------------------------------------------------------------------------------------- figures
def plot_fig4_5(d: dict[str, Any], fig) -> None:
    """(a) the whole recorded history, (b) its last 50 ms, where the two schemes can be told apart."""
    t_end = float(np.asarray(d["implicit"]["time"])[-1])
    axes = axes_row(fig, 2, titles=[f"{d['speed_m_s']:g} m/s, {d['amplitude_m'] * MM:g} mm / {d['wavelength_m']:g} m",
                                    "last 50 ms"])
    for ax, lo in zip(axes, (-np.inf, t_end - 0.05), strict=True):
        for name, style, c in (("explicit", "-", "tab:orange"), ("implicit", "--", "tab:blue")):
            r = d[name]
            t = np.asarray(r["time"])
            m = t >= lo
            ax.plot(t[m], np.asarray(r["contact_force"])[m] / 1e3, style, color=c, lw=0.9,
                    label=f"{name}, dt = {r['time_step_s']:g} s (DAF {r['daf']:.3f})")
        ax.set_xlabel("time [s]")
    axes[0].set_ylabel("contact force [kN]")
    axes[0].legend(fontsize=7, loc="lower left")
    finish(fig, legend=False)


def caption_fig4_5(d: dict[str, Any]) -> str:
    i, e = d["implicit"], d["explicit"]
    return (f"Largest difference on common instants {d['max_difference_N']:.0f} N = "
            f"{d['max_relative_difference']:.2%} of the static load. Wall time implicit {i['wall_time_s']:.3f} s "
            f"({i['steps']} steps), explicit {e['wall_time_s']:.3f} s ({e['steps']} steps).")


def _daf_by_speed(ax, x, d, xscale=1.0) -> None:
    for i, v in enumerate(d["speeds_m_s"]):
        for law, (style, name) in LAW_STYLE.items():
            ax.plot(np.asarray(x) * xscale, d["daf"][law][i], style, color=colour(i), marker=".", ms=3, lw=1.0,
                    label=f"{v:g} m/s, {name}")
    ax.set_ylabel("DAF")


def plot_fig4_6(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _daf_by_speed(ax, d["amplitude_m"], d, MM)
    ax.set_xlabel(f"irregularity amplitude [mm] (wavelength {d['wavelength_m']:g} m)")
    finish(fig)


def plot_fig4_7(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _daf_by_speed(ax, d["wavelength_m"], d)
    ax.set_xlabel(f"irregularity wavelength [m] (amplitude {d['amplitude_m'] * MM:g} mm)")
    finish(fig)


def plot_fig4_8(d: dict[str, Any], fig) -> None:
    speeds = d["speeds_m_s"]
    axes = axes_row(fig, len(speeds), titles=[f"{v:g} m/s" for v in speeds])
    amp = np.asarray(d["amplitude_m"]) * MM
    for i, ax in enumerate(axes):
        for j, w in enumerate(d["wheel_loads_N"]):
            for law, (style, name) in LAW_STYLE.items():
                ax.plot(amp, d["daf"][law][i, j], style, color=colour(j), marker=".", ms=3, lw=1.0,
                        label=f"{w / 1e3:g} kN, {name}")
        ax.set_xlabel("amplitude [mm]")
    axes[0].set_ylabel("DAF")
    finish(fig)


def _loss_lines(ax, metrics: dict[str, Any]) -> None:
    for ph in PHASES:
        m = metrics.get(ph, {})
        for key in ("loss_first_s", "loss_last_s"):
            if m.get(key) is not None:
                ax.axvline(m[key], color=PHASE_COLOURS[ph], lw=0.8, ls=":")


def plot_fig4_9(d: dict[str, Any], fig) -> None:
    """(a) Case 2, whole run, vertical lines where jumping starts and ends; (b)-(d) blow-ups of the
    acceleration phase at the onset, in the sustained part and at the end of the jumping; (e) Case 1."""
    c2 = d["Case 2"]
    t, ff = np.asarray(c2["time"]), np.asarray(c2["force_factor"])
    acc = c2["phases"].get("acceleration", {})
    gs = fig.add_gridspec(3, 3)
    ax_a = fig.add_subplot(gs[0, :])
    ax_a.plot(t, ff, lw=0.3, color="tab:blue")
    _loss_lines(ax_a, c2["phases"])
    ax_a.set_title("(a) Case 2: force factor; dotted lines: first and last loss of contact per phase", fontsize=9)
    first, last = acc.get("loss_first_s"), acc.get("loss_last_s")
    if first is not None and last is not None:
        mid = 0.5 * (first + last)
        windows = (("(b) onset", first - 0.3, first + 0.3), ("(c) sustained", mid - 0.15, mid + 0.15),
                   ("(d) ending", last - 0.3, last + 0.3))
    else:
        windows = ()
    for k, (title, lo, hi) in enumerate(windows):
        ax = fig.add_subplot(gs[1, k])
        m = (t >= lo) & (t <= hi)
        ax.plot(t[m], ff[m], lw=0.7, color="tab:blue")
        ax.set_title(f"{title}, Case 2 acceleration", fontsize=9)
        ax.set_xlabel("time [s]", fontsize=8)
    ax_e = fig.add_subplot(gs[2, :])
    c1 = d.get("Case 1")
    if c1 is not None:
        ax_e.plot(c1["time"], c1["force_factor"], lw=0.3, color="tab:red")
        _loss_lines(ax_e, c1["phases"])
        ax_e.set_title("(e) Case 1: force factor", fontsize=9)
    ax_e.set_xlabel("time [s]")
    for ax in (ax_a, ax_e):
        ax.set_ylabel("FF = F/W - 1")
    finish(fig, legend=False)


def caption_fig4_9(d: dict[str, Any]) -> str:
    parts = []
    for case in ("Case 2", "Case 1"):
        ph = d[case]["phases"]
        acc, dec = ph["acceleration"], ph["deceleration"]
        parts.append(f"{case}: without contact {acc['loss_time_s']:.2f} s (acceleration) / "
                     f"{dec['loss_time_s']:.2f} s (deceleration), max FF {max(acc['daf'], dec['daf']) - 1:.3f}")
    return "; ".join(parts) + "."


#: acceleration and deceleration often coincide: different line styles and markers keep both visible
PHASE_STYLE = {"acceleration": ("-", "o"), "constant": ("-", "s"), "deceleration": ("--", "x")}


def _phase_lines(ax, x, phases) -> None:
    for ph in PHASES:
        ls, marker = PHASE_STYLE[ph]
        ax.plot(x, np.asarray(phases[ph]["daf"]), ls=ls, marker=marker, ms=4, mfc="none", lw=1.0,
                color=PHASE_COLOURS[ph], label=ph)


def plot_fig4_10(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _phase_lines(ax, np.asarray(d["amplitude_m"]) * MM, d["phases"])
    ax.set_xlabel(f"irregularity amplitude [mm] (wavelength {d['wavelength_m']:g} m, {d['case']})")
    ax.set_ylabel("DAF")
    finish(fig)


def plot_fig4_11(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _phase_lines(ax, d["wavelength_m"], d["phases"])
    ax.set_xlabel(f"irregularity wavelength [m] (amplitude {d['amplitude_m'] * MM:g} mm, {d['case']})")
    ax.set_ylabel("DAF")
    finish(fig)


def plot_fig4_12(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, len(PHASES), sharey=True, titles=list(PHASES))
    amp = np.asarray(d["amplitude_m"]) * MM
    for ax, ph in zip(axes, PHASES, strict=True):
        for j, w in enumerate(d["wheel_loads_N"]):
            ax.plot(amp, np.asarray(d["phases"][ph]["daf"])[j], marker=".", ms=3, lw=1.0, color=colour(j),
                    label=f"W = {w / 1e3:g} kN")
        ax.set_xlabel("amplitude [mm]")
    axes[0].set_ylabel(f"DAF ({d['case']}, wavelength {d['wavelength_m']:g} m)")
    finish(fig)


FIGURES = (
    FigureSpec("fig4_5", "Fig. 4.5: contact force, implicit against explicit coupling", plot_fig4_5,
               caption=caption_fig4_5, size=(12.0, 4.0)),
    FigureSpec("fig4_6", "Fig. 4.6: DAF against irregularity amplitude and speed", plot_fig4_6, size=(7.5, 4.8)),
    FigureSpec("fig4_7", "Fig. 4.7: DAF against irregularity wavelength and speed", plot_fig4_7, size=(7.5, 4.8)),
    FigureSpec("fig4_8", "Fig. 4.8: DAF against amplitude for wheel loads 55 and 75 kN", plot_fig4_8,
               size=(12.0, 4.0)),
    FigureSpec("fig4_9", "Fig. 4.9: force factor history on 2 mm / 1 m", plot_fig4_9, caption=caption_fig4_9,
               size=(11.0, 8.0)),
    FigureSpec("fig4_10", "Fig. 4.10: DAF per phase against amplitude (Case 1)", plot_fig4_10),
    FigureSpec("fig4_11", "Fig. 4.11: DAF per phase against wavelength (Case 1)", plot_fig4_11),
    FigureSpec("fig4_12", "Fig. 4.12: DAF per phase against amplitude, wheel loads 55 and 75 kN (Case 1)",
               plot_fig4_12, size=(12.0, 4.0)),
)


# ------------------------------------------------------------------------------------------- tables
def table4_3(results: dict[str, Any]) -> Comparison:
    d = results["table4_3"]
    printed = read_table("table4_3")
    rows = []
    for row in printed.rows:
        i = index_of(d["speeds_m_s"], float(row["speed_m_s"]))
        for key, value in list(row.items())[1:]:
            j = index_of(d["wavelength_m"], float(key))
            rows.append(rounded_row(f"{float(row['speed_m_s']):g} m/s, {float(key):g} m",
                                    float(d["frequency_hz"][i, j]), float(value), 1))
    return Comparison(title="Table 4.3: exciting frequencies f_e [Hz]", tolerance="exact to the printed 0.1 Hz",
                      source=printed.source, rows=tuple(rows), fmt="{:.3f}")


def _jumping_note(d: dict[str, Any], idx) -> str:
    return f"min F/W {float(d['min_force_ratio'][idx]):.3f}; DAF {float(d['daf'][idx]):.2f}"


def _constant_speed_jumping(name: str, results: dict[str, Any], column: str, key: str, unit: str,
                            scale: float) -> Comparison:
    d = results[name]
    printed = read_table(name)
    rows = []
    for row in printed.rows:
        i = index_of(d["speeds_m_s"], float(row["speed_m_s"]))
        j = index_of(d["wheel_loads_N"], float(row["wheel_load_kN"]) * 1e3)
        k = index_of(d[key], float(row[column]) * scale)
        idx = (i, j, k)
        rows.append(yes_no_row(f"{float(row['speed_m_s']):g} m/s, {float(row[column]):g} {unit}, "
                               f"{float(row['wheel_load_kN']):g} kN", bool(d["jumping"][idx]), row["jumping"],
                               _jumping_note(d, idx)))
    fixed = (f"wavelength {float(d['wavelength_m']):g} m" if key == "amplitude_m"
             else f"amplitude {float(d['amplitude_m']) * MM:g} mm")
    return Comparison(title=f"Table {name[5]}.{name[7:]}: jumping wheel at constant speed, {fixed}",
                      tolerance="Y/N agree per cell (Y: contact lost after the settling time)",
                      source=printed.source, rows=tuple(rows), verdicts=("agree", "disagree"))


def table4_4(results: dict[str, Any]) -> Comparison:
    return _constant_speed_jumping("table4_4", results, "amplitude_mm", "amplitude_m", "mm", 1e-3)


def table4_5(results: dict[str, Any]) -> Comparison:
    return _constant_speed_jumping("table4_5", results, "wavelength_m", "wavelength_m", "m", 1.0)


def _phase_jumping(name: str, results: dict[str, Any], column: str, key: str, unit: str, scale: float,
                   title: str) -> Comparison:
    d = results[name]
    printed = read_table(name)
    rows = []
    for row in printed.rows:
        ph = row["phase"]
        k = index_of(d[key], float(row[column]) * scale)
        note = (f"min F/W {float(d['min_force_ratio'][ph][k]):.3f}; DAF {float(d['daf'][ph][k]):.2f}; "
                f"without contact {float(d['loss_time_s'][ph][k]):.2f} s")
        rows.append(yes_no_row(f"{ph}, {float(row[column]):g} {unit}", bool(d["jumping"][ph][k]), row["jumping"],
                               note))
    return Comparison(title=title, tolerance="Y/N agree per cell (Y: contact lost during the phase)",
                      source=printed.source, rows=tuple(rows), verdicts=("agree", "disagree"))


def table4_7(results: dict[str, Any]) -> Comparison:
    d = results["table4_7"]
    return _phase_jumping("table4_7", results, "amplitude_mm", "amplitude_m", "mm", 1e-3,
                          f"Table 4.7: jumping wheel per phase, {d['case']}, wavelength {d['wavelength_m']:g} m")


def table4_8(results: dict[str, Any]) -> Comparison:
    d = results["table4_8"]
    return _phase_jumping("table4_8", results, "wavelength_m", "wavelength_m", "m", 1.0,
                          f"Table 4.8: jumping wheel per phase, {d['case']}, amplitude {d['amplitude_m'] * MM:g} mm")


#: Table 4.6 as printed (section 4.6.2): maximum velocity [m/s], acceleration magnitude [m/s^2], t1, t2, t3 [s]
TABLE_4_6 = {"Case 1": (70.0, 0.720, 98.0, 100.0, 198.0), "Case 2": (70.0, 2.222, 31.5, 33.5, 65.0)}


def table4_6(results: dict[str, Any]) -> Comparison:
    d = results["table4_6"]
    rows: list[Row] = []
    for case, (vmax, acc, t1, t2, t3) in TABLE_4_6.items():
        c = d[case]
        for label, r, t in (("acceleration [m/s²]", c["acceleration_m_s2"], acc), ("t1 [s]", c["t1_s"], t1),
                            ("t2 [s]", c["t2_s"], t2), ("t3 [s]", c["t3_s"], t3)):
            rows.append(numeric_row(f"{case}: {label} (input)", r, t, abs_=1e-9))
        note = "" if abs(c["speed_at_t1_m_s"] - vmax) <= 0.5 else (
            f"printed values inconsistent: {acc:g} m/s² x {t1:g} s = {acc * t1:.2f} m/s")
        rows.append(numeric_row(f"{case}: speed reached at t1 [m/s]", c["speed_at_t1_m_s"], vmax, abs_=0.5,
                                note=note))
        rows.append(numeric_row(f"{case}: speed at t3 [m/s] (at rest)", c["speed_at_t3_m_s"], 0.0, abs_=0.5))
    return Comparison(title="Table 4.6: speed profiles, as run",
                      tolerance="inputs exact; speeds within half the printed precision of the maximum velocity "
                                "(0.5 m/s)",
                      source="thesis Table 4.6, section 4.6.2, as printed", rows=tuple(rows), fmt="{:.4g}")


def text_values(results: dict[str, Any]) -> Comparison:
    rows = [numeric_row("wheel-set natural frequency f_n at 70 m/s [Hz] (Eq. 4.8)",
                        results["wheelset_frequency_hz"], WHEELSET_HZ, rel=WHEELSET_REL)]
    f5 = results.get("fig4_5")
    if f5 is not None:
        rows.append(claim_row("Fig. 4.5: implicit vs explicit, largest difference / W",
                              f"{f5['max_relative_difference']:.2%}", "virtually the same",
                              f5["max_relative_difference"] < 0.03, "< 3 % of W"))
    f9 = results.get("fig4_9")
    if f9 is not None:
        p1, p2 = f9["Case 1"]["phases"], f9["Case 2"]["phases"]
        for ph in ("acceleration", "deceleration"):
            t1, t2 = p1[ph]["loss_time_s"], p2[ph]["loss_time_s"]
            ratio = t1 / t2 if t2 else float("inf")
            rows.append(claim_row(f"Fig. 4.9 ({ph}): time without contact, Case 1 / Case 2",
                                  f"{t1:.2f} s / {t2:.2f} s = {ratio:.2f}", "longer in Case 1", ratio > 2.0,
                                  "ratio > 2"))
        ff1 = max(p1[ph]["daf"] for ph in ("acceleration", "deceleration")) - 1.0
        ff2 = max(p2[ph]["daf"] for ph in ("acceleration", "deceleration")) - 1.0
        rel = abs(ff1 / ff2 - 1.0)
        rows.append(claim_row("Fig. 4.9: max FF, Case 1 / Case 2", f"{ff1:.3f} / {ff2:.3f}",
                              "virtually the same", rel < 0.05, "within 5 %"))
    return Comparison(title="Values and statements of the text",
                      tolerance="f_n within 1.5 % (tests/thesis/test_ch4.py); statements by the criteria shown",
                      source="section 4.6.1.1 (f_n = 27.61 Hz), sections 4.5.2 and 4.6.2.1 (statements)",
                      rows=tuple(rows), fmt="{:.4g}", columns=("railmem", "thesis", "difference / criterion"))


TABLES = (
    TableSpec("table4_3", "Table 4.3", table4_3),
    TableSpec("table4_4", "Table 4.4", table4_4),
    TableSpec("table4_5", "Table 4.5", table4_5),
    TableSpec("table4_6", "Table 4.6", table4_6),
    TableSpec("table4_7", "Table 4.7", table4_7),
    TableSpec("table4_8", "Table 4.8", table4_8),
    TableSpec("text", "Values and statements of the text", text_values),
)
