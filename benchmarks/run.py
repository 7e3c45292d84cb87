"""railmem benchmarks (``make bench``): wall times of the solvers, written to docs/performance.md.

Run by hand on a quiet machine; nothing here is asserted. Each figure is the best of a few repeats, with
numba's compilation kept out (the kernels are warmed up first and cached on disk).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from railmem import load_scenario, run
from railmem.longitudinal.profiles import Phase, phase_table
from railmem.solver.fem import fem_mesh, run_fem_moving_loads
from railmem.solver.mem import TimeGrid, run_mem_moving_loads, sample
from railmem.track.foundation import Track
from railmem.track.mesh import graded_mesh, uniform_mesh

ROOT = Path(__file__).resolve().parents[1]


def best(fn, repeats=3):
    out = None
    t = np.inf
    for _ in range(repeats):
        r = fn()
        w = r.wall_time_s if hasattr(r, "wall_time_s") else r.summary["wall_time_s"]
        if w < t:
            t, out = w, r
    return t, out


def mem_step_cost(rows):
    c = Track().constants()
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=-2.0),))
    rows.append("| DOF | µs per step | ns per DOF per step |")
    rows.append("|---:|---:|---:|")
    for ndof in (250, 400, 1000):
        n_el = ndof // 2 - 1
        mesh = uniform_mesh(-n_el * 0.125, n_el * 0.125, 0.25)
        grid = TimeGrid.build(dt=2e-4, settle=0.0, duration=4.0, every=100, snapshot_times=[])
        t, h = best(lambda mesh=mesh, grid=grid: run_mem_moving_loads(
            c, mesh, forces=np.array([1e3]), offsets=np.array([0.0]), table=table, grid=grid))
        rows.append(f"| {mesh.n_dof} | {t / h.steps * 1e6:.2f} | {t / h.steps / mesh.n_dof * 1e9:.1f} |")


def mem_vs_fem_loads(rows):
    """Fig. 3.2b to the halt: 1 kN from 70 m/s at 2 m/s^2 (35 s, 1225 m). Both at h = 0.25 m, dt = 5e-4 s;
    their accuracy is the error of the profile at 1 s and 20 s against the MEM at h = 0.125 m, dt = 1.25e-4 s."""
    c = Track().constants()
    table = phase_table(70.0, (Phase(duration=35.0, acceleration=-2.0),))
    back, front = -30.0, 20.0
    snaps = [1.0, 20.0]
    r = np.linspace(back + 1e-9, front - 1e-9, 801)
    loads = dict(forces=np.array([1e3]), offsets=np.array([0.0]), table=table)

    def mem(h, dt):
        mesh = graded_mesh(front=front, back=back, fine_size=h, coarse_size=4 * h, fine_from=-5, fine_to=5)
        grid = TimeGrid.build(dt=dt, settle=0.0, duration=35.0, every=1000, snapshot_times=snaps)
        res = run_mem_moving_loads(c, mesh, grid=grid, **loads)
        return res, np.array([sample(mesh, z, r) for z in res.extra["snapshot_dofs"]])

    ref, ref_prof = mem(0.125, 1.25e-4)
    t_mem, hm, pm = np.inf, None, None
    for _ in range(3):
        res, prof = mem(0.25, 5e-4)
        if res.wall_time_s < t_mem:
            t_mem, hm, pm = res.wall_time_s, res, prof
    grid = TimeGrid.build(dt=5e-4, settle=0.0, duration=35.0, every=1000, snapshot_times=snaps)
    fm = fem_mesh(table, grid, back=back, front=front, element_size=0.25)
    t_fem, hf = best(lambda: run_fem_moving_loads(c, fm, grid=grid, r_out=r, **loads), repeats=2)
    peak = np.max(np.abs(ref_prof), axis=1)
    e_mem = np.max(np.abs(pm - ref_prof), axis=1) / peak
    e_fem = np.max(np.abs(hf.snapshots - ref_prof), axis=1) / peak
    rows.append("| solver | DOF | steps | wall time [s] | error at 1 s | error at 20 s |")
    rows.append("|---|---:|---:|---:|---:|---:|")
    rows.append(f"| MEM (50 m, 0.25-1 m) | {hm.n_dof} | {hm.steps} | {t_mem:.3f} | {e_mem[0]:.1e} | {e_mem[1]:.1e} |")
    rows.append(f"| FEM (uniform 0.25 m) | {hf.n_dof} | {hf.steps} | {t_fem:.3f} | {e_fem[0]:.1e} | {e_fem[1]:.1e} |")
    rows.append("")
    rows.append(f"FEM / MEM wall time: **{t_fem / t_mem:.0f}** (thesis: 11.5 for its braking case).")


def coupled_3dof(rows):
    path = ROOT / "scenarios" / "ch4_fig4_5.toml"
    rows.append("| scheme | dt [s] | contact iterations per step | µs per step |")
    rows.append("|---|---:|---:|---:|")
    for scheme, dt in (("implicit", 5e-4), ("implicit", 2e-4), ("explicit", 2e-4), ("explicit", 1e-4)):
        s = load_scenario(path, [f'solver.scheme="{scheme}"', f"solver.time_step={dt}", "solver.end=2.0",
                                 "output.snapshot_times=[]", "output.every=100"])
        t, r = best(lambda s=s: run(s))
        rows.append(f"| {scheme} | {dt:g} | {r.summary['contact_iterations_per_step']:.2f} | "
                    f"{t / r.summary['steps'] * 1e6:.2f} |")


def braking(rows):
    s = load_scenario(None, ["output.snapshot_times=[]", "output.every=100"])
    t, r = best(lambda: run(s))
    steps, ndof = r.summary["steps"], r.summary["n_dof"]
    rows.append(f"Default case (`make run`: locomotive, 70 m/s, 11 kN m, dry, dt = 2e-4 s, implicit contact): "
                f"{steps} steps, {ndof} track DOF, braking time {r.summary['braking_time_s']:.2f} s.")
    rows.append("")
    rows.append("| stepping wall time [s] | µs per step | steps per second | ns per track DOF per step |")
    rows.append("|---:|---:|---:|---:|")
    rows.append(f"| {t:.2f} | {t / steps * 1e6:.2f} | {steps / t:,.0f} | {t / steps / ndof * 1e9:.1f} |")
    # start-up of a whole process with a warm compile cache
    cmd = [sys.executable, "-m", "railmem.cli", "run", "--out", str(ROOT / "out" / "bench_startup"),
           "--set", "solver.end=0.001", "--set", "solver.settle_time=0.0", "--set", "output.snapshot_times=[]"]
    subprocess.run(cmd, check=True, capture_output=True)
    ts = []
    for _ in range(3):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        ts.append(time.perf_counter() - t0)
    rows.append("")
    rows.append(f"Start-up of `railmem run` with a warm compile cache (whole process, a run of 5 steps): "
                f"**{min(ts):.2f} s**.")


def fem_vs_mem_braking(rows):
    base = ["output.snapshot_times=[]", "output.every=100", "motion.braking_torque=25e3"]
    tm, rm = best(lambda: run(load_scenario(None, base)), repeats=2)
    tf, rf = best(lambda: run(load_scenario(None, [*base, 'solver.method="fem"'])), repeats=1)
    rows.append("| solver | DOF | steps | wall time [s] | braking time [s] |")
    rows.append("|---|---:|---:|---:|---:|")
    for name, t, r in (("MEM", tm, rm), ("FEM", tf, rf)):
        sm = r.summary
        rows.append(f"| {name} | {sm['n_dof']} | {sm['steps']} | {t:.2f} | {sm['braking_time_s']:.3f} |")
    rows.append("")
    rows.append(f"FEM / MEM wall time for the whole braking run: **{tf / tm:.1f}** (thesis section 5.5: 11.5).")


def cars(rows):
    rows.append("| cars | track DOF | steps | wall time [s] | µs per step |")
    rows.append("|---:|---:|---:|---:|---:|")
    for n in (1, 2, 3, 4, 8):
        cars_ = [{"preset": "locomotive"}] + [{"preset": "passenger"}] * (n - 1)
        s = load_scenario({"train": {"cars": cars_}, "output": {"snapshot_times": [], "every": 100}})
        t, r = best(lambda s=s: run(s), repeats=1 if n > 3 else 2)
        rows.append(f"| {n} | {r.summary['n_dof']} | {r.summary['steps']} | {t:.2f} | "
                    f"{t / r.summary['steps'] * 1e6:.1f} |")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(ROOT / "docs" / "performance.md"))
    args = ap.parse_args(argv)
    # warm every kernel (compilation is cached on disk and kept out of the timings)
    run(load_scenario(None, ["solver.end=0.01", "output.snapshot_times=[]"]))
    sections = [
        ("MEM time step (moving load, fused kernel)", mem_step_cost),
        ("MEM vs FEM at equal accuracy: thesis Fig. 3.2b to the halt", mem_vs_fem_loads),
        ("3-DOF train on the track (Fig. 4.5 case): the two coupling schemes", coupled_3dof),
        ("Braking a 15-DOF railcar: the default run", braking),
        ("MEM vs FEM for a whole braking run (section 5.5 case, 25 kN m)", fem_vs_mem_braking),
        ("Trains of N railcars (11 kN m, dry)", cars),
    ]
    lines = ["# Performance", "",
             f"Written by `make bench` on {time.strftime('%Y-%m-%d')}: {platform.processor() or platform.machine()}, "
             f"{os.cpu_count()} cores, Python {platform.python_version()}, numba "
             f"{__import__('numba').__version__}. One run at a time on one core; best of 2-3 repeats; "
             "compilation excluded (kernels cached on disk).", ""]
    for title, fn in sections:
        t0 = time.perf_counter()
        rows: list[str] = []
        fn(rows)
        lines += [f"## {title}", "", *rows, "", f"(section measured in {time.perf_counter() - t0:.0f} s)", ""]
        print(f"{title}: done", file=sys.stderr)
    Path(args.out).write_text("\n".join(lines) + "\n")
    print(f"written {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
