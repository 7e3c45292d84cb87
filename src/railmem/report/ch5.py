"""Report of chapter 5 (:mod:`railmem.studies.ch5`): Figs. 5.3, 5.4, 5.6-5.11, Table 5.3 and the torques.

Printed values are read from the transcriptions in ``src/railmem/report/data`` (``table5_3.csv``, ``ch5_torques.csv``,
``ch5_text.csv``; :mod:`railmem.report.thesis_data`). The thesis prints no points for its figures; the figures
plot railmem's data as the thesis's figures do, and docs/thesis-ch5.md compares them with the text.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._plot import axes_row, colour, finish
from .spec import Comparison, FigureSpec, Row, TableSpec, claim_row, index_of, numeric_row
from .thesis_data import read_table

__all__ = ["CHAPTER", "TITLE", "FIGURES", "TABLES"]

CHAPTER = 5
TITLE = "A single railcar subject to braking, with wheel sliding"

#: Table 5.3: braking time within this fraction, t_s within this fraction
BRAKING_TIME_REL = 0.03
ONSET_REL = 0.10
#: optimal and critical torques (printed "approximately", to 0.5 kN m) within this [N m]
TORQUE_ABS = 1.0e3
#: the text's braking time and distance at 11 kN m within this fraction
TEXT_REL = 0.03
#: "virtually the same" (Fig. 5.3) read as a largest difference below this fraction of the largest deflection
SAME = 0.01
#: the rise of the leading wheel's DAF ("approximately 9 %") within this many percentage points
DAF_RISE_ABS = 3.0
#: wheels 1 and 3, 2 and 4 often coincide (Fig. 5.4): line styles keep them apart
WHEEL_STYLES = ("-", "--", ":", "-.")
COND_STYLE = {"dry": ("-", "tab:blue", "o"), "wet": ("--", "tab:red", "s")}
MM = 1.0e3
KNM = 1.0e-3


def _knm(torque) -> np.ndarray:
    return np.asarray(torque, dtype=float) * KNM


# ------------------------------------------------------------------------------------------- figures
def plot_fig5_3(d: dict[str, Any], fig) -> None:
    times = list(d["snapshot_times_s"])
    axes = axes_row(fig, len(times), sharey=True, titles=[f"{t:g} s after the brakes" for t in times])
    r = np.asarray(d["r"])
    for k, ax in enumerate(axes):
        ax.plot(r, np.asarray(d["fem"])[k] * MM, "s", ms=4, mfc="none", color="tab:orange", label="FEM")
        ax.plot(r, np.asarray(d["mem"])[k] * MM, "-", lw=1.2, color="tab:blue", label="MEM")
        ax.set_xlabel("r = x - s(t) [m]")
    axes[0].set_ylabel("rail deflection [mm] (up positive)")
    fig.suptitle(f"{d['torque_Nm'] * KNM:g} kN m, {d['speed_m_s']:g} m/s, dry", fontsize=10)
    finish(fig)


def caption_fig5_3(d: dict[str, Any]) -> str:
    diffs = ", ".join(f"{t:g} s: {m * 1e6:.2f} µm ({rel:.1e} of the largest deflection)"
                      for t, m, rel in zip(d["snapshot_times_s"], d["max_difference_m"], d["max_relative_difference"],
                                           strict=True))
    return (f"Largest MEM - FEM difference {diffs}. Wall time FEM {d['fem_wall_time_s']:.2f} s "
            f"({d['fem_n_dof']} DOFs) / MEM {d['mem_wall_time_s']:.2f} s ({d['mem_n_dof']} DOFs) = "
            f"{d['wall_time_ratio']:.1f} (thesis: 11.5).")


def plot_fig5_4(d: dict[str, Any], fig) -> None:
    t = np.asarray(d["time"])
    axes = axes_row(fig, 3, titles=["wheel angular speeds", "train speed", "deceleration"])
    for i, w in enumerate(np.asarray(d["wheel_angular_speed"])):
        name = {0: " (leading)", 3: " (trailing)"}.get(i, "")
        axes[0].plot(t, w, ls=WHEEL_STYLES[i % 4], lw=1.6 - 0.3 * i, color=colour(i), label=f"wheel {i + 1}{name}")
    axes[0].set_ylabel("ω [rad/s]")
    axes[1].plot(t, d["speed"], color="k", lw=1.0)
    axes[1].set_ylabel("speed [m/s]")
    axes[2].plot(t, d["deceleration"], color="0.6", lw=0.4, label="deceleration")
    axes[2].plot(t, d["mean_deceleration"], color="tab:red", lw=1.2, label=f"mean over {d['mean_window_s']:g} s")
    axes[2].set_ylabel("deceleration [m/s²]")
    for ax in axes:
        ax.set_xlabel("time after the brakes [s]")
    fig.suptitle(f"{d['torque_Nm'] * KNM:g} kN m, {d['speed_m_s']:g} m/s, dry", fontsize=10)
    finish(fig)


def caption_fig5_4(d: dict[str, Any]) -> str:
    onset = ", ".join(f"{i + 1}: {v:.2f} s" if math.isfinite(v) else f"{i + 1}: -"
                      for i, v in enumerate(np.asarray(d["sliding_onset_s"], dtype=float)))
    text = (f"Braking time {d['braking_time_s']:.2f} s, distance {d['braking_distance_m']:.1f} m (thesis: 26.6 s, "
            f"932 m). t_s per wheel {onset}.")
    mean = []
    if "early_peak_mean_deceleration_m_s2" in d:
        mean.append(f"peak {d['early_peak_mean_deceleration_m_s2']:.2f} m/s² at {d['early_peak_time_s']:.2f} s")
    for key, name in (("plateau_deceleration_m_s2", "plateau"), ("final_mean_deceleration_m_s2", "at the halt")):
        if key in d:
            mean.append(f"{name} {d[key]:.2f} m/s²")
    if mean:
        text += " Mean deceleration: " + ", ".join(mean) + "."
    return text + f" Largest deceleration {d['max_deceleration_m_s2']:.2f} m/s²."


def _by_speed(ax, d: dict[str, Any], values, ylabel: str) -> None:
    x = _knm(d["torque_Nm"])
    for i, v in enumerate(d["speeds_m_s"]):
        ax.plot(x, np.asarray(values)[i], marker="o", ms=3.5, lw=1.0, color=colour(i), label=f"{v:g} m/s")
    ax.set_xlabel("braking torque per wheel [kN m]")
    ax.set_ylabel(ylabel)


def plot_fig5_6(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, sharey=True, titles=["trailing (4th) wheel", "leading (1st) wheel"])
    _by_speed(axes[0], d, d["trailing"], "sliding duration [s]")
    _by_speed(axes[1], d, d["leading"], "")
    finish(fig)


def plot_fig5_7(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _by_speed(ax, d, d["braking_distance_m"], "braking distance [m]")
    for i, t in enumerate(d["grid_optimal_torque_Nm"]):
        ax.axvline(t * KNM, color=colour(i), lw=0.8, ls=":")
    ax.set_title("dotted: shortest distance on the grid", fontsize=9)
    finish(fig)


def caption_fig5_7(d: dict[str, Any]) -> str:
    opt = ", ".join(f"{v:g} m/s: {t * KNM:g} kN m" for v, t in zip(d["speeds_m_s"], d["grid_optimal_torque_Nm"],
                                                                   strict=True))
    return f"Grid torque of the shortest braking distance {opt} (thesis: optimal about 11, 10, 9 kN m)."


def plot_fig5_8(d: dict[str, Any], fig) -> None:
    axes = axes_row(fig, 2, sharey=True, titles=["trailing (4th) wheel", "leading (1st) wheel"])
    _by_speed(axes[0], d, d["trailing"], "DAF in contact force")
    _by_speed(axes[1], d, d["leading"], "")
    finish(fig)


def _dry_wet(ax, d: dict[str, Any], values: dict[str, Any], ylabel: str) -> None:
    x = _knm(d["torque_Nm"])
    for c, (ls, col, marker) in COND_STYLE.items():
        ax.plot(x, np.asarray(values[c]), ls=ls, marker=marker, ms=4, mfc="none", color=col, lw=1.0, label=c)
    ax.set_xlabel(f"braking torque per wheel [kN m] ({d['speed_m_s']:g} m/s)")
    ax.set_ylabel(ylabel)


def plot_fig5_9(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _dry_wet(ax, d, d, "sliding duration of the trailing wheel [s]")
    finish(fig)


def plot_fig5_10(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _dry_wet(ax, d, d, "braking distance [m]")
    for c, (_, col, _) in COND_STYLE.items():
        ax.axvline(d["grid_optimal_torque_Nm"][c] * KNM, color=col, lw=0.8, ls=":")
    ax.set_title("dotted: shortest distance on the grid", fontsize=9)
    finish(fig)


def caption_fig5_10(d: dict[str, Any]) -> str:
    g = d["grid_optimal_torque_Nm"]
    return (f"Grid torque of the shortest distance: dry {g['dry'] * KNM:g} kN m, wet {g['wet'] * KNM:g} kN m "
            "(thesis: optimal about 10 and 6 kN m).")


def plot_fig5_11(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    _dry_wet(ax, d, d, "DAF of the leading wheel")
    finish(fig)


FIGURES = (
    FigureSpec("fig5_3", "Fig. 5.3: rail deflection 0.5 s and 1.0 s after the brakes, MEM against FEM", plot_fig5_3,
               caption=caption_fig5_3, size=(12.0, 4.0)),
    FigureSpec("fig5_4", "Fig. 5.4: histories at 11 kN m (wheel spins, speed, deceleration)", plot_fig5_4,
               caption=caption_fig5_4, size=(13.0, 4.2)),
    FigureSpec("fig5_6", "Fig. 5.6: sliding duration against torque at 50, 70, 90 m/s (dry)", plot_fig5_6,
               size=(12.0, 4.2)),
    FigureSpec("fig5_7", "Fig. 5.7: braking distance against torque at 50, 70, 90 m/s (dry)", plot_fig5_7,
               caption=caption_fig5_7),
    FigureSpec("fig5_8", "Fig. 5.8: DAF in contact force against torque at 50, 70, 90 m/s (dry)", plot_fig5_8,
               size=(12.0, 4.2)),
    FigureSpec("fig5_9", "Fig. 5.9: sliding duration of the trailing wheel, dry and wet (70 m/s)", plot_fig5_9),
    FigureSpec("fig5_10", "Fig. 5.10: braking distance, dry and wet (70 m/s)", plot_fig5_10,
               caption=caption_fig5_10),
    FigureSpec("fig5_11", "Fig. 5.11: DAF of the leading wheel, dry and wet (70 m/s)", plot_fig5_11),
)


# ------------------------------------------------------------------------------------------- tables
def _printed(value: str) -> float | None:
    v = value.strip()
    return None if v in ("", "-") else float(v)


def _onset_row(label: str, slides: bool, onset: float, printed: float | None) -> Row:
    if printed is None and not slides:
        return claim_row(label, "-", "-", True, "neither slides")
    if printed is None:
        shown = f"{onset:.3f}" if math.isfinite(onset) else "slides"
        return claim_row(label, shown, "-", False, "railmem's wheel slides, the thesis's does not")
    if not slides or not math.isfinite(onset):
        return claim_row(label, "-" if not slides else "slides, no lasting lock", f"{printed:.2f}", False,
                         "the thesis's wheel slides, railmem's does not")
    return numeric_row(label, onset, printed, rel=ONSET_REL)


def table5_3(results: dict[str, Any]) -> Comparison:
    d = results["table5_3"]
    printed = read_table("table5_3")
    rows: list[Row] = []
    missing = []
    for row in printed.rows:
        tq = float(row["torque_kNm"])
        try:
            i = index_of(d["torque_Nm"], tq * 1e3)
        except ValueError:
            missing.append(f"{tq:g}")
            rows.append(Row(f"{tq:g} kN m: braking time t_b [s]", "not run", float(row["braking_time_s"]), None, None,
                            "left out by the quick mode (a ~200 s braking run)"))
            continue
        order = d["sliding_order"][i] if "sliding_order" in d else []
        note = f"s_b {float(d['braking_distance_m'][i]):.1f} m" + (
            f"; t_s order {', '.join(map(str, order))}" if order else "")
        rows.append(numeric_row(f"{tq:g} kN m: braking time t_b [s]", float(d["braking_time_s"][i]),
                                float(row["braking_time_s"]), rel=BRAKING_TIME_REL, note=note))
        for pos in (4, 3, 2, 1):
            rows.append(_onset_row(f"{tq:g} kN m: t_s wheel {pos} [s]", bool(d["sliding"][i][pos - 1]),
                                   float(d["sliding_onset_s"][i][pos - 1]), _printed(row[f"ts_wheel{pos}_s"])))
    notes = (f"Not run in this mode: {', '.join(missing)} kN m.",) if missing else ()
    return Comparison(title=f"Table 5.3: braking time and t_s per wheel ({d['speed_m_s']:g} m/s, {d['condition']})",
                      tolerance=(f"t_b within {BRAKING_TIME_REL:.0%}; t_s within {ONSET_REL:.0%} where both wheels "
                                 "slide; a wheel that slides in one and not in the other fails ('-': no sliding)"),
                      source=printed.source, rows=tuple(rows), fmt="{:.3f}", notes=notes)


def _limit_row(label: str, railmem: float | None, thesis: float | None, res: float) -> Row:
    note = (f"true value in [T, T + {res * KNM:g})" if "optimal" in label
            else f"true value in (T - {res * KNM:g}, T]")
    if thesis is None:
        shown = "—" if railmem is None else railmem * KNM
        return Row(label, shown, "not printed", None, None, "information")
    if railmem is None:
        return Row(label, "not in bracket", thesis, None, False, "not found in the bisection's bracket")
    return numeric_row(label, railmem * KNM, thesis, abs_=TORQUE_ABS * KNM, note=note)


def torques(results: dict[str, Any]) -> Comparison:
    d = results["torque_limits"]
    printed = read_table("ch5_torques")
    rows: list[Row] = []
    opt: dict[float, float | None] = {}
    crit: dict[float, float | None] = {}
    res = None
    for row in printed.rows:
        v, c = float(row["speed_m_s"]), row["condition"]
        key = f"{v:g} m/s {c}"
        if key not in d:
            rows.append(Row(f"{key}: not run", "—", row["optimal_kNm"], None, None, ""))
            continue
        r = d[key]
        res = float(r["resolution_Nm"])
        for kind, col in (("optimal", "optimal_kNm"), ("critical", "critical_kNm")):
            value = r[f"{kind}_torque_Nm"]
            rows.append(_limit_row(f"{key}: {kind} torque [kN m]", value, _printed(row[col]), res))
            if c == "dry":
                (opt if kind == "optimal" else crit)[v] = value
    for name, vals in (("optimal", opt), ("critical", crit)):
        speeds = sorted(vals)
        seq = [vals[s] for s in speeds]
        if len(seq) > 1 and None not in seq:
            falls = all(b < a for a, b in zip(seq, seq[1:], strict=False))
            rows.append(claim_row(f"dry {name} torque against speed", " > ".join(f"{x * KNM:.2f}" for x in seq),
                                  "falls as the speed rises", falls, "strictly decreasing over "
                                  + "/".join(f"{s:g}" for s in speeds) + " m/s"))
    return Comparison(title="Optimal and critical torques (sections 5.6.1-5.6.3)",
                      tolerance=(f"within {TORQUE_ABS * KNM:g} kN m (printed 'approximately', to 0.5 kN m); optimal: "
                                 "largest torque run with no wheel sliding, critical: smallest with all four"
                                 + (f"; bisection resolution {res * KNM:g} kN m" if res else "")),
                      source=printed.source, rows=tuple(rows), fmt="{:.2f}",
                      columns=("railmem", "thesis", "difference / criterion"))


def text_values(results: dict[str, Any]) -> Comparison:
    printed = {r["quantity"]: float(r["value"]) for r in read_table("ch5_text").rows}
    rows: list[Row] = []
    f4 = results.get("fig5_4")
    if f4 is not None:
        rows.append(numeric_row("Fig. 5.4: braking time at 11 kN m [s]", f4["braking_time_s"],
                                printed["braking_time_11kNm"], rel=TEXT_REL))
        rows.append(numeric_row("Fig. 5.4: braking distance at 11 kN m [m]", f4["braking_distance_m"],
                                printed["braking_distance_11kNm"], rel=TEXT_REL))
    f3 = results.get("fig5_3")
    if f3 is not None:
        rows.append(Row("Fig. 5.3: wall time FEM / MEM", float(f3["wall_time_ratio"]), printed["fem_mem_time_ratio"],
                        float(f3["wall_time_ratio"]) - printed["fem_mem_time_ratio"], None,
                        f"information: depends on the machine and the FEM's implementation "
                        f"({f3['fem_wall_time_s']:.2f} s / {f3['mem_wall_time_s']:.2f} s, "
                        f"{f3['fem_n_dof']} / {f3['mem_n_dof']} DOFs)"))
        rel = float(np.max(f3["max_relative_difference"]))
        rows.append(claim_row("Fig. 5.3: MEM vs FEM, largest difference / largest deflection", f"{rel:.1e}",
                              "virtually the same", rel < SAME, f"< {SAME:.0%}"))
    f8 = results.get("fig5_8")
    if f8 is not None:
        try:
            i = index_of(f8["speeds_m_s"], 70.0)
            j0 = index_of(f8["torque_Nm"], 0.0)
        except ValueError:
            i = j0 = None
        if i is not None:
            lead = np.asarray(f8["leading"], dtype=float)[i]
            k = int(np.nanargmax(lead))
            rise = 100.0 * (lead[k] / lead[j0] - 1.0)
            tq = float(f8["torque_Nm"][k]) * KNM
            grid = ", ".join(f"{x:g}" for x in _knm(f8["torque_Nm"]))
            pp = rise - printed["leading_daf_peak_rise"]
            rows.append(Row("Fig. 5.8 (70 m/s): rise of the leading wheel's DAF, zero torque to peak [%]", rise,
                            printed["leading_daf_peak_rise"], pp, bool(abs(pp) <= DAF_RISE_ABS),
                            f"{pp:+.1f} percentage points"))
            rows.append(numeric_row("Fig. 5.8 (70 m/s): torque of the leading wheel's DAF peak [kN m]", tq,
                                    printed["leading_daf_peak_torque"], abs_=TORQUE_ABS * KNM,
                                    note=f"on the grid {grid} kN m"))
    return Comparison(title="Values and statements of the text",
                      tolerance=(f"braking time and distance within {TEXT_REL:.0%}; DAF rise within "
                                 f"{DAF_RISE_ABS:g} percentage points, its torque within {TORQUE_ABS * KNM:g} kN m; "
                                 "the FEM / MEM wall-time ratio is shown for information only (it depends on the "
                                 "machine and on how the FEM is implemented)"),
                      source=read_table("ch5_text").source, rows=tuple(rows), fmt="{:.4g}",
                      columns=("railmem", "thesis", "difference / criterion"))


TABLES = (
    TableSpec("table5_3", "Table 5.3", table5_3),
    TableSpec("torques", "Optimal and critical torques", torques),
    TableSpec("text", "Values and statements of the text", text_values),
)
