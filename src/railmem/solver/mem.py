"""The moving element method (thesis section 3.2): lower the model to arrays and call the compiled loop."""

from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np

from ..track.foundation import TrackConstants
from ..track.hermite import shape
from ..track.mesh import Mesh
from ..track.parts import Parts, assemble_parts, constrain
from . import _kernels
from ._banded import factor_solve, matvec_add, new_factors
from ._track import pack_parts
from .history import History, Status
from .newmark import Newmark

__all__ = ["TimeGrid", "stack_parts", "end_constraints", "steady_state", "run_mem_moving_loads", "sample", "run_chunks"]

_STATUS = {0: Status.END_TIME, 1: Status.HALTED, 2: Status.DIVERGED}


@dataclass(frozen=True, slots=True)
class TimeGrid:
    """Steps of a run: step 0 at ``t0`` [s] (= -settle time), results from step ``rec_start`` (t = 0)."""

    dt: float
    t0: float
    n_steps: int
    rec_start: int
    every: int
    snapshot_times: np.ndarray

    @classmethod
    def build(cls, *, dt: float, settle: float, duration: float, every: int, snapshot_times) -> TimeGrid:
        rec_start = int(round(settle / dt))
        n_steps = rec_start + int(np.ceil(duration / dt - 1e-9))
        snaps = np.asarray(sorted(snapshot_times), dtype=float)
        return cls(dt, -rec_start * dt, n_steps, rec_start, max(1, int(every)), snaps)

    @property
    def n_records(self) -> int:
        return (self.n_steps - self.rec_start) // self.every + 1

    def snapshot_steps(self) -> np.ndarray:
        return np.clip(self.rec_start + np.round(self.snapshot_times / self.dt).astype(np.int64), 0, self.n_steps)


def stack_parts(p: Parts) -> np.ndarray:
    """(7, 4, n, 2, 2) array M, C0, C1, K0, K1, K2, K3 for the kernels."""
    return np.ascontiguousarray(np.stack([p.M, p.C0, p.C1, p.K0, p.K1, p.K2, p.K3]))


def end_constraints(mesh: Mesh, end_condition: str) -> list[tuple[int, int]]:
    """DOFs fixed by the end condition: 'clamped' fixes deflection and slope at both ends, 'free' none."""
    if end_condition == "free":
        return []
    last = mesh.n_nodes - 1
    return [(0, 0), (0, 1), (last, 0), (last, 1)]


def load_vector(mesh: Mesh, positions: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """Consistent nodal load vector [N] of downward point loads ``forces`` at ``positions`` [m]."""
    e, xi = mesh.locate(positions)
    N = shape(xi, mesh.lengths[e])
    p = np.zeros(mesh.n_dof)
    for j in range(len(forces)):
        p[2 * e[j] : 2 * e[j] + 4] -= forces[j] * N[j]
    return p


def steady_state(parts: Parts, p: np.ndarray, speed: float) -> np.ndarray:
    """The deflection [m] at rest in the moving frame at constant ``speed``: K(v, 0) z = p."""
    _, _, K = parts.matrices(speed, 0.0)
    z = np.zeros_like(p)
    if not factor_solve(np.ascontiguousarray(K), new_factors(K.shape[1]), p, z):
        raise FloatingPointError("singular steady-state matrix")
    return z


def initial_acceleration(parts: Parts, p: np.ndarray, z: np.ndarray, zd: np.ndarray, v: float, a: float):
    """z'' from the equation of motion at the first instant: M z'' = p - C z' - K z."""
    M, C, K = parts.matrices(v, a)
    r = p.copy()
    matvec_add(np.ascontiguousarray(C), zd, r, -1.0)
    matvec_add(np.ascontiguousarray(K), z, r, -1.0)
    zdd = np.zeros_like(r)
    if not factor_solve(np.ascontiguousarray(M), new_factors(M.shape[1]), r, zdd):
        raise FloatingPointError("singular mass matrix in the initial acceleration")
    return zdd


def sample(mesh: Mesh, z: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Deflection [m] at points ``r`` [m] of the DOF vector(s) ``z`` (..., n_dof) through the shape functions."""
    e, xi = mesh.locate(r)
    N = shape(xi, mesh.lengths[e])
    idx = 2 * e[:, None] + np.arange(4)
    return np.einsum("...pq,pq->...p", z[..., idx], N)


_WARM: set[str] = set()

#: simulated time [s] a compiled kernel runs between two progress reports
CHUNK = 0.5


def run_chunks(kernel, state: np.ndarray, grid: TimeGrid, table: np.ndarray, chunk: float, progress):
    """Call ``kernel(last_step)`` (a compiled loop that goes on from step ``state[0]``) in chunks of about
    ``chunk`` s of simulated time up to the grid's last step or a status other than 0, calling
    ``progress(t, speed)`` after each chunk when given. Returns the last call's (n_records, step, status)."""
    per = max(1, int(round(chunk / grid.dt)))
    while True:
        n_rec, steps, status = kernel(min(int(state[0]) + per, grid.n_steps))
        if progress is not None:
            t = grid.t0 + steps * grid.dt
            progress(t, float(_kernels.motion_at(table, t)[1]))
        if status != 0 or steps >= grid.n_steps:
            return n_rec, steps, status


def run_mem_moving_loads(
    track: TrackConstants,
    mesh: Mesh,
    *,
    forces: np.ndarray,
    offsets: np.ndarray,
    table: np.ndarray,
    grid: TimeGrid,
    newmark: Newmark = Newmark(),
    piecewise: bool = False,
    end_condition: str = "clamped",
    upwind_jumps: bool = True,
    chunk: float = CHUNK,
    progress=None,
) -> History:
    """Point loads ``forces`` [N, down] at ``offsets`` [m] in the moving frame, speed from ``table``.
    Runs the compiled loop in chunks of ``chunk`` s, calling ``progress(t, speed)`` after each."""
    if "mem_moving_loads" not in _WARM:
        _WARM.add("mem_moving_loads")
        tiny = Mesh(np.array([-1.0, 0.0, 1.0]))
        run_mem_moving_loads(track, tiny, forces=np.array([1.0]), offsets=np.array([0.0]), table=table,
                             grid=TimeGrid.build(dt=grid.dt, settle=0.0, duration=grid.dt, every=1,
                                                 snapshot_times=[0.0]), end_condition="free")
    wall0 = _time.perf_counter()
    parts = constrain(assemble_parts(mesh, track, upwind_jumps=upwind_jumps), end_constraints(mesh, end_condition))
    a0n, a1n = newmark.constants(grid.dt)[:2]
    pk = pack_parts(stack_parts(parts), a0n, a1n, piecewise=piecewise)
    forces = np.asarray(forces, dtype=float)
    offsets = np.asarray(offsets, dtype=float)
    e, xi = mesh.locate(offsets)
    load_n = np.ascontiguousarray(shape(xi, mesh.lengths[e]))
    load_dof = (2 * e).astype(np.int64)
    p = load_vector(mesh, offsets, forces)
    s0, v0, a0 = _kernels.motion_at(table, grid.t0)
    z = steady_state(parts, p, v0)
    zd = np.zeros_like(z)
    zdd = initial_acceleration(parts, p, z, zd, v0, 0.0 if piecewise else a0)
    nr = grid.n_records
    out = {k: np.zeros(nr) for k in ("t", "s", "v", "a")}
    out_y = np.zeros((forces.size, nr))
    snap_steps = grid.snapshot_steps()
    snaps = np.zeros((snap_steps.size, mesh.n_dof))
    state = np.zeros(4, dtype=np.int64)  # step, records, snapshots, status: carried from chunk to chunk
    n_rec, steps, status = run_chunks(lambda last: _kernels.mem_moving_loads(
        pk, newmark.beta, newmark.gamma, grid.dt, load_dof, load_n, forces, table, grid.t0,
        last, grid.rec_start, grid.every, snap_steps, z, zd, zdd,
        out["t"], out["s"], out["v"], out["a"], out_y, snaps, state,
    ), state, grid, table, chunk, progress)
    wall = _time.perf_counter() - wall0
    n_snap = int(np.searchsorted(snap_steps, steps, side="right")) if status == 2 else snap_steps.size
    return History(
        time=out["t"][:n_rec], travel=out["s"][None, :n_rec], speed=out["v"][None, :n_rec],
        acceleration=out["a"][None, :n_rec], rail_at_load=out_y[:, :n_rec],
        load_force=np.repeat(forces[:, None], n_rec, axis=1), r=mesh.x.copy(),
        snapshot_times=grid.snapshot_times[:n_snap], snapshots=snaps[:n_snap, 0::2].copy(),
        status=_STATUS[status], steps=int(steps), wall_time_s=wall,
        method="mem_piecewise" if piecewise else "mem", n_dof=mesh.n_dof,
        extra={"z_final": z, "snapshot_dofs": snaps[:n_snap]},
    )
