"""Report of chapter 6 (:mod:`railmem.studies.ch6`): Figs. 6.5-6.15, Tables 6.1-6.3 and the text's claims.

Printed values are read from the transcriptions in ``src/railmem/report/data`` (``table6_1.csv``, ``table6_2.csv``,
``table6_3.csv``, ``ch6_printed.csv``; :mod:`railmem.report.thesis_data`). Tables 6.1 and 6.3 are inputs
(checked exactly); the thesis's figures print no points, so the text's statements about them are checked by
the criteria shown.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._plot import axes_row, colour, finish
from .spec import Comparison, FigureSpec, Row, TableSpec, claim_row, index_of, numeric_row
from .thesis_data import read_table

__all__ = ["CHAPTER", "TITLE", "FIGURES", "TABLES"]

CHAPTER = 6
TITLE = "Trains of railcars joined by couplers with slack, subject to braking"

#: optimal and critical torques (printed to 0.1 kN m, on a 0.5 kN m grid) within this [kN m]
TORQUE_ABS = 1.0
#: "virtually the same" (Fig. 6.5): largest difference below this fraction of the largest deflection
SAME = 0.01
#: Fig. 6.8's contact-force changes within this many percentage points
CONTACT_PP = 3.0
#: "approximately 4 times" (Fig. 6.10) within this fraction
RATIO_REL = 0.5
#: "approximately" a stiffness (Fig. 6.11a): within one step of Table 6.3's first-coupler stiffness [N/m]
STIFFNESS_ABS = 2.0e7
#: "virtually zero" (Fig. 6.10, 6.15): below this fraction of the peak
VIRTUALLY_ZERO = 0.1
KN = 1.0e-3
KNM = 1.0e-3
MM = 1.0e3
COND_STYLE = {"dry": ("-", "tab:blue"), "wet": ("--", "tab:red")}
MODE_STYLE = {"single": ("-", "tab:blue", "single railcar"), "train": ("--", "tab:red", "3-car train")}


def _knm(torque) -> np.ndarray:
    return np.asarray(torque, dtype=float) * KNM


def _peaks(ax, x, d: dict[str, Any], c: str, label: str, marker: str = "o") -> None:
    ax.plot(x, np.asarray(d["max_compression_N"]) * KN, "-", marker=marker, ms=3.5, color=c, lw=1.0,
            label=f"{label} compression")
    ax.plot(x, np.asarray(d["max_tension_N"]) * KN, ":", marker=marker, ms=3, mfc="none", color=c, lw=1.0,
            label=f"{label} tension")


# ------------------------------------------------------------------------------------------- figures
def plot_fig6_5(d: dict[str, Any], fig) -> None:
    times = list(d["snapshot_times_s"])
    axes = axes_row(fig, len(times), sharey=True, titles=[f"{t:g} s after the brakes" for t in times])
    r = np.asarray(d["r"])
    for k, ax in enumerate(axes):
        ax.plot(r, np.asarray(d["fem"])[k] * MM, "s", ms=3, mfc="none", color="tab:orange", label="FEM")
        ax.plot(r, np.asarray(d["mem"])[k] * MM, "-", lw=1.1, color="tab:blue", label="MEM")
        ax.set_xlabel("r = x - s(t) [m]")
    axes[0].set_ylabel("rail deflection [mm] (up positive)")
    fig.suptitle(f"{d['n_cars']} cars, {d['torque_Nm'] * KNM:g} kN m, {d['speed_m_s']:g} m/s, dry", fontsize=10)
    finish(fig)


def caption_fig6_5(d: dict[str, Any]) -> str:
    diffs = ", ".join(f"{t:g} s: {rel:.1e}" for t, rel in zip(d["snapshot_times_s"], d["max_relative_difference"],
                                                             strict=True))
    return (f"Largest MEM - FEM difference over the largest deflection {diffs}. Wall time FEM "
            f"{d['fem_wall_time_s']:.2f} s ({d['fem_n_dof']} DOFs) / MEM {d['mem_wall_time_s']:.2f} s "
            f"({d['mem_n_dof']} DOFs) = {d['wall_time_ratio']:.1f} (thesis: 11.5).")


def plot_fig6_6(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 3, titles=["first coupler force", "locomotive acceleration", "locomotive rear bogie pitch"])
    t = np.asarray(d["time"])
    for i, n in enumerate(d["n_cars"]):
        kw = {"color": colour(i), "lw": 0.8, "label": f"{n} cars"}
        axes[0].plot(t, np.asarray(d["coupler_force"])[i] * KN, **kw)
        axes[1].plot(t, np.asarray(d["acceleration"])[i], **kw)
        axes[2].plot(t, np.asarray(d["rear_bogie_pitch"])[i] * 1e3, **kw)
    for ax, lab in zip(axes, ("force [kN] (tension +)", "acceleration [m/s²]", "pitch [mrad]"), strict=True):
        ax.set_ylabel(lab)
        ax.set_xlabel("time after the brakes [s]")
    fig.suptitle(f"{d['torque_Nm'] * KNM:g} kN m, {d['speed_m_s']:g} m/s, dry", fontsize=10)
    finish(fig)


def caption_fig6_6(d: dict[str, Any]) -> str:
    parts = [f"{k.replace('_', ' ')}: " + ", ".join(f"{n} cars {x:.3f}" for n, x in zip(d["n_cars"], v, strict=True))
             for k, v in d["distance_to_4_cars"].items()]
    return (f"Relative RMS distance to the 4-car history over the first {d['window_s']:g} s: " + "; ".join(parts)
            + ".")


def _single_train(ax, t, d: dict[str, Any], scale: float = 1.0) -> None:
    for mode, (ls, c, label) in MODE_STYLE.items():
        ax.plot(t, np.asarray(d[mode]) * scale, ls=ls, color=c, lw=0.8, label=label)
    ax.set_xlabel("time after the brakes [s]")


def plot_fig6_7(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, titles=["locomotive acceleration", "locomotive rear bogie pitch"])
    t = np.asarray(d["time"])
    _single_train(axes[0], t, d["acceleration"])
    _single_train(axes[1], t, d["rear_bogie_pitch"], 1e3)
    axes[0].set_ylabel("acceleration [m/s²]")
    axes[1].set_ylabel("pitch [mrad]")
    if math.isfinite(d["first_spike_s"]):
        for ax in axes:
            ax.axvline(d["first_spike_s"], color="0.4", lw=0.8, ls=":")
    finish(fig)


def caption_fig6_7(d: dict[str, Any]) -> str:
    m = d["max_acceleration_m_s2"]
    return (f"Dotted: first compression of the first coupler at {d['first_spike_s']:.2f} s; largest |difference| of "
            f"the acceleration before it {d['max_difference_before_m_s2']:.3f} m/s². Largest acceleration: single "
            f"{m['single']:.2f}, train {m['train']:.2f} m/s².")


def plot_fig6_8(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, titles=["trailing (4th) wheel", "leading (1st) wheel"])
    t = np.asarray(d["time"])
    for ax, key in zip(axes, ("trailing", "leading"), strict=True):
        _single_train(ax, t, d[key], KN)
        ax.axvline(d["spike_time_s"], color="0.4", lw=0.8, ls=":")
    axes[0].set_ylabel("contact force [kN]")
    finish(fig)


def caption_fig6_8(d: dict[str, Any]) -> str:
    a = d["at_spike"]
    return (f"At the first large spike ({d['spike_time_s']:.2f} s, dotted) train / single - 1: trailing "
            f"{a['trailing']:+.2%}, leading {a['leading']:+.2%} (thesis: -6.75 %, +3.75 %).")


def plot_fig6_9(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, sharey=True, titles=["trailing (4th) wheel", "leading (1st) wheel"])
    x = _knm(d["torque_Nm"])
    for ax, key in zip(axes, ("trailing", "leading"), strict=True):
        for mode, (ls, c, label) in MODE_STYLE.items():
            ax.plot(x, np.asarray(d[mode][key]), ls=ls, marker="o", ms=3.5, color=c, lw=1.0, label=label)
        ax.set_xlabel("braking torque per wheel [kN m]")
    axes[0].set_ylabel("sliding duration of the locomotive's wheel [s]")
    finish(fig)


def plot_fig6_10(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    x = _knm(d["torque_Nm"])
    _peaks(ax, x, d, "tab:blue", "1st coupler")
    _peaks(ax, x, d["second_coupler"], "tab:green", "2nd coupler", marker="s")
    ax.set_xlabel("braking torque per wheel [kN m] (3 cars, 70 m/s, dry)")
    ax.set_ylabel("largest coupler force [kN]")
    finish(fig)


def caption_fig6_10(d: dict[str, Any]) -> str:
    return (f"Largest compression {d['peak_compression_N'] * KN:.1f} kN at {d['peak_torque_Nm'] * KNM:g} kN m; "
            f"compression / tension there {d['compression_to_tension_at_peak']:.2f}, over the grid "
            f"{d['compression_to_tension_overall']:.2f}; at 18 kN m and above "
            f"{d['high_torque_relative_force']:.2f} of the peak. Runs end: {d['end']}.")


def plot_fig6_11(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, titles=["locomotive's largest acceleration (signed)", "first coupler's compression"])
    k = np.asarray(d["first_stiffness_N_m"]) * 1e-7
    for i, g in enumerate(d["gap_m"]):
        kw = {"marker": "o", "ms": 3.5, "lw": 1.0, "color": colour(i), "label": f"gap {g * MM:g} mm"}
        axes[0].plot(k, np.asarray(d["max_acceleration_m_s2"])[i], **kw)
        axes[1].plot(k, np.asarray(d["max_compression_N"])[i] * KN, **kw)
    axes[0].axhline(3.0, color="k", lw=0.8, ls="--", label="comfort limit 3 m/s²")
    axes[0].set_ylabel("acceleration [m/s²]")
    axes[1].set_ylabel("compression [kN]")
    for ax in axes:
        ax.set_xlabel(f"first coupler stiffness [1e7 N/m] (Table 6.3, {d['torque_Nm'] * KNM:g} kN m)")
    finish(fig)


def plot_fig6_12(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    x = _knm(d["torque_Nm"])
    for i, key in enumerate(k for k in d if k.endswith(" kN")):
        _peaks(ax, x, d[key], colour(i), f"passenger {key}")
    loco = d.get("locomotive_wheel_load_N")
    ax.set_xlabel("braking torque per wheel [kN m]" + (f" (locomotive {loco * KN:g} kN)" if loco else ""))
    ax.set_ylabel("largest first-coupler force [kN]")
    finish(fig)


def plot_fig6_13(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, sharey=True, titles=["dry", "wet"])
    for ax, c in zip(axes, ("dry", "wet"), strict=True):
        _peaks(ax, _knm(d[c]["torque_Nm"]), d[c], COND_STYLE[c][1], "1st coupler")
        ax.axvline(d[c]["peak_torque_Nm"] * KNM, color="0.4", lw=0.8, ls=":")
        ax.set_xlabel("braking torque per wheel [kN m]")
    axes[0].set_ylabel("largest first-coupler force [kN]")
    finish(fig)


def caption_fig6_13(d: dict[str, Any]) -> str:
    return (f"Grid torque of the largest compression: dry {d['dry']['peak_torque_Nm'] * KNM:g} kN m, wet "
            f"{d['wet']['peak_torque_Nm'] * KNM:g} kN m (thesis: 13.5 and 7.5 kN m).")


def plot_fig6_14(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    x = _knm(d["torque_Nm"])
    for i, v in enumerate(d["speeds_m_s"]):
        ax.plot(x, np.asarray(d["max_compression_N"])[i] * KN, marker="o", ms=3.5, lw=1.0, color=colour(i),
                label=f"{v:g} m/s")
    ax.set_xlabel("braking torque per wheel [kN m] (3 cars, dry)")
    ax.set_ylabel("largest first-coupler compression [kN]")
    finish(fig)


def plot_fig6_15(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    x = _knm(d["torque_Nm"])
    for i, key in enumerate(k for k in d if k != "torque_Nm"):
        _peaks(ax, x, d[key], colour(i), key)
    ax.set_xlabel("braking torque per braked wheel [kN m] (3 cars, 70 m/s, dry)")
    ax.set_ylabel("largest first-coupler force [kN]")
    finish(fig)


FIGURES = (
    FigureSpec("fig6_5", "Fig. 6.5: rail deflection 0.5 s and 1.0 s after the brakes, 2 cars, MEM against FEM",
               plot_fig6_5, caption=caption_fig6_5, size=(12.0, 4.0)),
    FigureSpec("fig6_6", "Fig. 6.6: trains of 2, 3 and 4 cars at 13 kN m", plot_fig6_6, caption=caption_fig6_6,
               size=(13.0, 4.2)),
    FigureSpec("fig6_7", "Fig. 6.7: single railcar against the locomotive of the 3-car train", plot_fig6_7,
               caption=caption_fig6_7, size=(12.0, 4.2)),
    FigureSpec("fig6_8", "Fig. 6.8: contact forces of the locomotive's trailing and leading wheels", plot_fig6_8,
               caption=caption_fig6_8, size=(12.0, 4.2)),
    FigureSpec("fig6_9", "Fig. 6.9: sliding duration against torque, single railcar and 3-car train", plot_fig6_9,
               size=(12.0, 4.2)),
    FigureSpec("fig6_10", "Fig. 6.10: largest coupler forces against torque", plot_fig6_10,
               caption=caption_fig6_10),
    FigureSpec("fig6_11", "Fig. 6.11: coupler stiffness (Table 6.3) and gap", plot_fig6_11, size=(12.0, 4.2)),
    FigureSpec("fig6_12", "Fig. 6.12: empty and full passenger cars", plot_fig6_12),
    FigureSpec("fig6_13", "Fig. 6.13: dry and wet contact", plot_fig6_13, caption=caption_fig6_13,
               size=(12.0, 4.2)),
    FigureSpec("fig6_14", "Fig. 6.14: initial speeds 50, 70, 90 m/s", plot_fig6_14),
    FigureSpec("fig6_15", "Fig. 6.15: partial failure of the brakes", plot_fig6_15),
)


# ------------------------------------------------------------------------------------------- tables
def _input_row(label: str, railmem: float, thesis: str) -> Row:
    return numeric_row(label, float(railmem), float(thesis), rel=1e-9, note="input")


def table6_1(results: dict[str, Any]) -> Comparison:
    d = results["table6_1"]
    printed = read_table("table6_1")
    rows = []
    for key, row in zip(("first", "passenger"), printed.rows, strict=True):
        for col, name, unit in (("stiffness_N_m", "stiffness", "N/m"), ("damping_N_s_m", "damping", "N s/m"),
                                ("gap_m", "gap", "m")):
            rows.append(_input_row(f"{row['coupler']}: {name} [{unit}]", d[key][name], row[col]))
    return Comparison(title="Table 6.1: the parameters of the couplers (inputs)", tolerance="exact (inputs as run)",
                      source=printed.source, rows=tuple(rows), fmt="{:.4g}")


def table6_3(results: dict[str, Any]) -> Comparison:
    d = results["table6_3"]
    printed = read_table("table6_3")
    cols = ("first_stiffness_N_m", "first_damping_N_s_m", "passenger_stiffness_N_m", "passenger_damping_N_s_m")
    rows = []
    for row in printed.rows:
        i = index_of(d["case"], float(row["case"]))
        for col in cols:
            rows.append(_input_row(f"case {row['case']}: {col.replace('_N_s_m', ' [N s/m]').replace('_N_m', ' [N/m]')}"
                                   .replace("_", " "), np.asarray(d[col])[i], row[col]))
    return Comparison(title="Table 6.3: properties of the couplers of Fig. 6.11 (inputs)",
                      tolerance="exact (inputs as run)", source=printed.source, rows=tuple(rows), fmt="{:.4g}")


TABLE6_2_COLUMNS = (("single", "single_railcar_kNm", "single railcar"),
                    ("second", "second_passenger_railcar_kNm", "2nd passenger car"),
                    ("first", "first_passenger_railcar_kNm", "1st passenger car"),
                    ("locomotive", "locomotive_kNm", "locomotive"))


def table6_2(results: dict[str, Any]) -> Comparison:
    d = results["table6_2"]
    printed = read_table("table6_2")
    res = float(d["resolution_Nm"])
    rows: list[Row] = []
    for row in printed.rows:
        kind = row["torque"]
        for key, col, name in TABLE6_2_COLUMNS:
            value = d["rows"][kind][key]
            label = f"{kind} torque, {name} [kN m]"
            if value is None:
                rows.append(Row(label, "not in bracket", float(row[col]), None, False,
                                "not found in the bisection's bracket"))
            else:
                rows.append(numeric_row(label, float(value) * KNM, float(row[col]), abs_=TORQUE_ABS))
    thesis_pct = {r["quantity"]: r["value"] for r in read_table("ch6_printed").rows}
    for kind, q in (("optimal", "passenger_optimal_below_locomotive"),
                    ("critical", "passenger_critical_below_locomotive")):
        pct = d["passenger_below_locomotive_percent"][kind]
        rows.append(claim_row(f"{kind}: 1st passenger car below the locomotive [%]",
                              "—" if pct is None else f"{pct:.1f}", f"about {thesis_pct[q]} lower",
                              None if pct is None else pct > 0.0, "lower (> 0 %)",
                              f"the bisection's resolution {res * KNM:g} kN m quantizes the percentage"))
    return Comparison(title=f"Table 6.2: optimal and critical torques ({d['speed_m_s']:g} m/s, {d['condition']})",
                      tolerance=(f"within {TORQUE_ABS:g} kN m (printed on a 0.5 kN m grid); optimal: largest torque "
                                 "run with no wheel of the car (or the single railcar) sliding, critical: smallest "
                                 f"with all of its wheels; bisection resolution {res * KNM:g} kN m "
                                 f"({d['runs']} runs)"),
                      source=printed.source, rows=tuple(rows), fmt="{:.2f}",
                      columns=("railmem", "thesis", "difference / criterion"))


def _value(printed: dict[str, dict[str, str]], q: str) -> float:
    return float(printed[q]["value"])


def text_values(results: dict[str, Any]) -> Comparison:
    printed = {r["quantity"]: r for r in read_table("ch6_printed").rows}
    rows: list[Row] = []
    f5 = results.get("fig6_5")
    if f5 is not None:
        rows.append(Row("Fig. 6.5: wall time FEM / MEM", float(f5["wall_time_ratio"]),
                        _value(printed, "fem_mem_wall_time_ratio"),
                        float(f5["wall_time_ratio"]) - _value(printed, "fem_mem_wall_time_ratio"), None,
                        f"information: depends on the machine and the FEM's implementation "
                        f"({f5['fem_n_dof']} / {f5['mem_n_dof']} DOFs)"))
        rel = float(np.max(f5["max_relative_difference"]))
        rows.append(claim_row("Fig. 6.5: MEM vs FEM, largest difference / largest deflection", f"{rel:.1e}",
                              "virtually the same", rel < SAME, f"< {SAME:.0%}"))
        locked = np.asarray(f5["mem_locked_at_snapshot"], dtype=bool)
        ok = bool(not locked[0].any() and locked[-1].all())
        rows.append(claim_row("Fig. 6.5: wheels locked at 0.5 s / 1.0 s",
                              f"{int(locked[0].sum())} / {int(locked[-1].sum())} of {locked.shape[1]}",
                              "none / all", ok, "none at 0.5 s, all at 1.0 s"))
    f6 = results.get("fig6_6")
    if f6 is not None:
        n = list(np.asarray(f6["n_cars"]).tolist())
        for k, v in f6["distance_to_4_cars"].items():
            d2, d3 = float(v[n.index(2)]), float(v[n.index(3)])
            rows.append(claim_row(f"Fig. 6.6: {k.replace('_', ' ')}, distance to 4 cars: 3 cars / 2 cars",
                                  f"{d3:.3f} / {d2:.3f}", "3 and 4 cars virtually the same, 2 cars differ",
                                  d3 < d2, "3 cars closer than 2 cars"))
    f8 = results.get("fig6_8")
    if f8 is not None:
        for wheel, q in (("trailing", "contact_force_trailing_multi_vs_single"),
                         ("leading", "contact_force_leading_multi_vs_single")):
            rows.append(numeric_row(f"Fig. 6.8: {wheel} wheel's contact force, train / single - 1 [%]",
                                    100.0 * f8["at_spike"][wheel], _value(printed, q), abs_=CONTACT_PP,
                                    note=f"at {f8['spike_time_s']:.2f} s"))
    f10 = results.get("fig6_10")
    if f10 is not None:
        rows.append(numeric_row("Fig. 6.10: compression / tension at the peak", f10["compression_to_tension_at_peak"],
                                _value(printed, "compression_to_tension_peak_ratio"), rel=RATIO_REL))
        rows.append(numeric_row("Fig. 6.10: torque of the largest compression [kN m]", f10["peak_torque_Nm"] * KNM,
                                _value(printed, "fig6_10_peak_torque"), abs_=TORQUE_ABS, note="grid torque"))
        hi = float(f10["high_torque_relative_force"])
        rows.append(claim_row("Fig. 6.10: largest force at >= 18 kN m / peak", f"{hi:.3f}", "virtually zero",
                              None if not math.isfinite(hi) else hi < VIRTUALLY_ZERO, f"< {VIRTUALLY_ZERO:g}"))
    cl = results.get("comfort_limit")
    if cl is not None:
        crit = cl["stiffness"]["critical_stiffness_N_m"]
        for gap in ("20 mm", "40 mm"):
            q = f"critical_coupler_stiffness_gap_{gap.replace(' ', '')}"
            label = f"Fig. 6.11a: first-coupler stiffness where the spike passes 3 m/s², gap {gap} [N/m]"
            if gap not in crit:
                rows.append(Row(label, "not run", _value(printed, q), None, None, ""))
            elif crit[gap] is None:
                rows.append(Row(label, "never", _value(printed, q), None, False, "the spike stays below 3 m/s²"))
            else:
                rows.append(numeric_row(label, crit[gap], _value(printed, q), abs_=STIFFNESS_ABS))
        if "5 mm" in crit:
            rows.append(claim_row("Fig. 6.11a: gap 5 mm passes 3 m/s²", "never" if crit["5 mm"] is None
                                  else f"at {crit['5 mm']:.3g} N/m", "never", crit["5 mm"] is None,
                                  "never over Table 6.3"))
    f13 = results.get("fig6_13")
    if f13 is not None:
        for c, q in (("dry", "dry_peak_torque"), ("wet", "wet_peak_torque")):
            rows.append(numeric_row(f"Fig. 6.13: torque of the largest compression, {c} [kN m]",
                                    f13[c]["peak_torque_Nm"] * KNM, _value(printed, q), abs_=TORQUE_ABS,
                                    note="grid torque"))
    f14 = results.get("fig6_14")
    if f14 is not None:
        pk = np.asarray(f14["peak_compression_N"], dtype=float)
        rows.append(claim_row("Fig. 6.14: peak compression at 50 / 70 / 90 m/s [kN]",
                              " / ".join(f"{x * KN:.1f}" for x in pk), "falls as the speed rises",
                              bool(np.all(np.diff(pk) < 0)), "strictly decreasing"))
    f15 = results.get("fig6_15")
    if f15 is not None:
        x = np.asarray(f15["torque_Nm"], dtype=float)
        for case in ("all cars", "locomotive only"):
            if case not in f15:
                continue
            comp = np.asarray(f15[case]["max_compression_N"], dtype=float)
            rows.append(numeric_row(f"Fig. 6.15 ({case}): torque of the largest compression [kN m]",
                                    float(x[int(np.argmax(comp))]) * KNM,
                                    _value(printed, "partial_failure_peak_torque"), abs_=TORQUE_ABS,
                                    note="grid torque"))
            low = x <= _value(printed, "partial_failure_no_force_below") * 1e3 + 1e-6
            if low.any():
                big = max(float(comp.max()), 1.0)
                rel = float(max(comp[low].max(), np.asarray(f15[case]["max_tension_N"])[low].max())) / big
                rows.append(claim_row(f"Fig. 6.15 ({case}): largest force at <= 8.5 kN m / peak", f"{rel:.3f}",
                                      "virtually no coupler force", rel < VIRTUALLY_ZERO, f"< {VIRTUALLY_ZERO:g}"))
            else:
                rows.append(Row(f"Fig. 6.15 ({case}): force below 8.5 kN m", "no grid torque <= 8.5 kN m",
                                "virtually no coupler force", None, None, "not on this grid"))
    f12 = results.get("fig6_12")
    if f12 is not None:
        for q, key in (("empty_passenger_wheel_load", "55 kN"), ("full_passenger_wheel_load", "69 kN")):
            rows.append(claim_row(f"Fig. 6.12: passenger wheel load {key} (input)", "run" if key in f12 else "absent",
                                  f"{printed[q]['value']} kN", key in f12, "run"))
        loco = f12.get("locomotive_wheel_load_N")
        if loco is not None:
            rows.append(numeric_row("Fig. 6.12: locomotive wheel load [kN] (input)", loco * KN,
                                    _value(printed, "locomotive_wheel_load_fig6_12"), rel=1e-9, note="input"))
    return Comparison(title="Values and statements of the text",
                      tolerance=(f"torques within {TORQUE_ABS:g} kN m (on the study's grid); contact-force changes "
                                 f"within {CONTACT_PP:g} percentage points; 'approximately 4 times' within "
                                 f"{RATIO_REL:.0%}; 'approximately' stiffnesses within {STIFFNESS_ABS:.0e} N/m (a step "
                                 f"of Table 6.3); 'virtually zero' below {VIRTUALLY_ZERO:g} of the peak; the FEM / MEM "
                                 "wall-time ratio is information only (machine and FEM implementation)"),
                      source=read_table("ch6_printed").source, rows=tuple(rows), fmt="{:.4g}",
                      columns=("railmem", "thesis", "difference / criterion"))


TABLES = (
    TableSpec("table6_1", "Table 6.1", table6_1),
    TableSpec("table6_2", "Table 6.2", table6_2),
    TableSpec("table6_3", "Table 6.3", table6_3),
    TableSpec("text", "Values and statements of the text", text_values),
)
