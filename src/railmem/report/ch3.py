"""Report of chapter 3 (:mod:`railmem.studies.ch3`): Fig. 3.2 and the MEM / FEM cost.

The thesis prints no values for Fig. 3.2; its text says that all results agree well and that the FEM takes
much longer. The table checks those two statements with stated criteria.
"""

from __future__ import annotations

from typing import Any

from ._plot import axes_row, finish
from .spec import Comparison, FigureSpec, Row, TableSpec, claim_row

__all__ = ["CHAPTER", "TITLE", "FIGURES", "TABLES"]

CHAPTER = 3
TITLE = "Moving element method for a moving load at non-uniform speed (section 3.6)"

#: "good agreement" read as: largest difference below this fraction of the peak deflection
AGREEMENT = 0.02
#: "much higher" computational time read as: FEM / MEM wall time above this ratio
MUCH_HIGHER = 2.0

MM = 1.0e3


def plot_fig3_2a(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    ax.plot(d["r"], d["analytical"] * MM, "k-", lw=1.4, label="analytical (infinite beam)")
    ax.plot(d["r"], d["modal"] * MM, "--", color="tab:purple", lw=1.2,
            label=f"modal, Eq. 3.28 (L = {d['modal_length_m']:g} m, {d['modal_modes']} modes)")
    ax.plot(d["fem"]["r"], d["fem"]["deflection"] * MM, "s", ms=6, mfc="none", color="tab:orange", label="FEM")
    ax.plot(d["mem"]["r"], d["mem"]["deflection"] * MM, "o", ms=3.5, color="tab:blue", label="MEM")
    ax.set_xlim(-10.0, 10.0)
    ax.set_xlabel("r = x - s(t) [m] (positive ahead of the load)")
    ax.set_ylabel("rail deflection [mm] (up positive)")
    ax.set_title(f"constant speed {d['speed_m_s']:g} m/s, {d['load_N'] / 1e3:g} kN, t = {d['time_s']:g} s",
                 fontsize=10)
    finish(fig)


def caption_fig3_2a(d: dict[str, Any]) -> str:
    m = d["max_difference"]
    return (f"Largest difference from the analytical solution, relative to its peak "
            f"{d['peak_deflection_m'] * MM:.4f} mm: MEM {m['mem']:.2e}, FEM {m['fem']:.2e}, modal {m['modal']:.2e}; "
            f"MEM vs FEM {m['mem_vs_fem']:.2e}. Wall time MEM {d['mem']['wall_time_s']:.3f} s "
            f"({d['mem']['n_dof']} DOFs), FEM {d['fem']['wall_time_s']:.3f} s ({d['fem']['n_dof']} DOFs).")


def plot_fig3_2b(d: dict[str, Any], fig) -> None:
    (ax,) = axes_row(fig, 1)
    ax.plot(d["fem"]["r"], d["steady_state"] * MM, ":", color="0.55", lw=1.2,
            label=f"steady state at {d['speed_at_time_m_s']:g} m/s (reference)")
    ax.plot(d["fem"]["r"], d["fem"]["deflection"] * MM, "s-", ms=6, mfc="none", lw=0.8, color="tab:orange",
            label="FEM")
    ax.plot(d["mem"]["r"], d["mem"]["deflection"] * MM, "o", ms=3.5, color="tab:blue", label="MEM")
    ax.set_xlim(-10.0, 10.0)
    ax.set_xlabel("r = x - s(t) [m] (positive ahead of the load)")
    ax.set_ylabel("rail deflection [mm] (up positive)")
    ax.set_title(f"{d['time_s']:g} s after a {d['deceleration_m_s2']:g} m/s² deceleration from "
                 f"{d['initial_speed_m_s']:g} m/s", fontsize=10)
    finish(fig)


def caption_fig3_2b(d: dict[str, Any]) -> str:
    return (f"Largest MEM - FEM difference {d['max_difference']:.2e} of the peak {d['peak_deflection_m'] * MM:.4f} mm "
            f"({d['max_difference_m']:.2e} m). Speed {d['mem']['speed_m_s']:.3f} m/s, travel "
            f"{d['mem']['travel_m']:.3f} m. Wall time MEM {d['mem']['wall_time_s']:.3f} s, "
            f"FEM {d['fem']['wall_time_s']:.3f} s.")


def _agreement(label: str, value: float) -> Row:
    return claim_row(label, f"{value:.2e}", "good agreement", value < AGREEMENT, f"< {AGREEMENT:.0%} of peak")


def table_fig3_2(results: dict[str, Any]) -> Comparison:
    a, b, t = results["fig3_2a"], results["fig3_2b"], results["timing"]
    ma = a["max_difference"]
    rows = [
        _agreement("Fig. 3.2(a): MEM vs analytical", ma["mem"]),
        _agreement("Fig. 3.2(a): FEM vs analytical", ma["fem"]),
        _agreement("Fig. 3.2(a): modal vs analytical", ma["modal"]),
        _agreement("Fig. 3.2(a): MEM vs FEM", ma["mem_vs_fem"]),
        _agreement("Fig. 3.2(b): MEM vs FEM", b["max_difference"]),
    ]
    for name, d in (("Fig. 3.2(a)", a), ("Fig. 3.2(b)", b)):
        rows.append(claim_row(f"{name}: wall time MEM / FEM (1 s)",
                              f"{d['mem']['wall_time_s']:.3f} s / {d['fem']['wall_time_s']:.3f} s", "-", None,
                              "information", f"{d['mem']['n_dof']} / {d['fem']['n_dof']} DOFs"))
    rows.append(claim_row(
        f"braking from 70 m/s, {t['duration_s']:g} s: wall time FEM / MEM",
        f"{t['fem']['wall_time_s']:.2f} s / {t['mem']['wall_time_s']:.2f} s = {t['ratio']:.1f}",
        "FEM time much higher", t["ratio"] > MUCH_HIGHER, f"ratio > {MUCH_HIGHER:g}",
        f"{t['fem']['n_dof']} / {t['mem']['n_dof']} DOFs; FEM rail covers the {t['fem']['travel_m']:.0f} m travel"))
    return Comparison(
        title="Fig. 3.2: agreement of the solutions and cost of the two methods",
        tolerance=(f"'good agreement' (section 3.6) read as a largest difference below {AGREEMENT:.0%} of the peak "
                   f"deflection; 'much higher' computational time as a wall-time ratio above {MUCH_HIGHER:g}"),
        source="section 3.6, text about Figs. 3.2(a) and (b) (no values printed)",
        rows=tuple(rows), columns=("railmem", "thesis", "criterion"))


FIGURES = (
    FigureSpec("fig3_2a", "Fig. 3.2(a): rail deflection around the load at constant speed", plot_fig3_2a,
               caption=caption_fig3_2a),
    FigureSpec("fig3_2b", "Fig. 3.2(b): rail deflection 1 s into the deceleration", plot_fig3_2b,
               caption=caption_fig3_2b),
)

TABLES = (TableSpec("fig3_2", "Fig. 3.2: agreement and cost", table_fig3_2),)
