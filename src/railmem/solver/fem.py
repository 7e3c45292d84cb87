"""Fixed-frame finite element reference (thesis section 3.6): a uniform mesh long enough for the travel.

The rail is meshed uniformly in x over the whole stretch the loads travel on, padded at both ends; the
matrices are constant and factorised once, and the loads are spread on the element under them through the
shape functions at every step. It exists to verify the MEM and to time it against; its results are
reported in the moving coordinate r = x - s(t), like the MEM's.
"""

from __future__ import annotations

import time as _time

import numpy as np

from ..longitudinal.profiles import motion_at
from ..track.foundation import TrackConstants
from ..track.mesh import Mesh, uniform_mesh
from ..track.parts import assemble_parts, constrain
from . import _kernels
from ._banded import factor_solve, matvec_add, new_factors
from ._track import pack_parts
from .history import History
from .mem import (
    _STATUS,
    _WARM,
    CHUNK,
    TimeGrid,
    end_constraints,
    initial_acceleration,
    load_vector,
    run_chunks,
    sample,
    stack_parts,
    steady_state,
)

__all__ = ["fem_mesh", "run_fem_moving_loads"]


def fem_mesh(
    table: np.ndarray, grid: TimeGrid, *, back: float, front: float, element_size: float, pad: float = 0.0
) -> Mesh:
    """Uniform mesh [m] covering every position of the domain [s + back, s + front] during the run, plus
    ``pad`` [m] at each end. ``back`` < 0 < ``front`` are the extents of the moving domain it matches."""
    s_start = motion_at(table, grid.t0)[0]
    s_end = motion_at(table, grid.t0 + grid.n_steps * grid.dt)[0]
    return uniform_mesh(s_start + back - pad, s_end + front + pad, element_size)


def run_fem_moving_loads(
    track: TrackConstants,
    mesh: Mesh,
    *,
    forces: np.ndarray,
    offsets: np.ndarray,
    table: np.ndarray,
    grid: TimeGrid,
    r_out: np.ndarray,
    newmark=None,
    end_condition: str = "clamped",
    chunk: float = CHUNK,
    progress=None,
) -> History:
    """Point loads ``forces`` [N, down] at ``offsets`` [m] from the travel s(t), on the fixed uniform ``mesh``.

    The run starts from the state that is steady in the frame moving at the initial speed (solved on this
    mesh), with the fixed-frame velocity -s' y_r (L2-projected), so that it matches the MEM's start.
    Snapshots are sampled at ``r_out`` [m] relative to the travel. Runs the compiled loop in chunks of
    ``chunk`` s, calling ``progress(t, speed)`` after each.
    """
    from .newmark import Newmark

    newmark = newmark or Newmark()
    if "fem_moving_loads" not in _WARM:
        _WARM.add("fem_moving_loads")
        tiny = Mesh(np.linspace(-2.0, 2.0, 5))
        run_fem_moving_loads(track, tiny, forces=np.array([1.0]), offsets=np.array([0.0]), table=table,
                             grid=TimeGrid.build(dt=grid.dt, settle=0.0, duration=grid.dt, every=1, snapshot_times=[]),
                             r_out=np.array([0.0]), newmark=newmark, end_condition="free")
    wall0 = _time.perf_counter()
    h = float(mesh.lengths[0])
    forces = np.asarray(forces, dtype=float)
    offsets = np.asarray(offsets, dtype=float)
    cons = end_constraints(mesh, end_condition)
    # the parts at s' = s'' = 0 are the fixed-frame matrices; those in s' give the initial steady state
    parts = constrain(assemble_parts(mesh, track), cons)
    s0, v0, a0 = motion_at(table, grid.t0)
    p = load_vector(mesh, s0 + offsets, forces)
    z = steady_state(parts, p, v0)
    zd = fixed_frame_velocity(parts, mesh, z, v0, end_condition)
    zdd = initial_acceleration(parts, p, z, zd, 0.0, 0.0)
    a0n, a1n = newmark.constants(grid.dt)[:2]
    P = pack_parts(stack_parts(parts), a0n, a1n)
    nr = grid.n_records
    out = {k: np.zeros(nr) for k in ("t", "s", "v", "a")}
    out_y = np.zeros((forces.size, nr))
    snap_steps = grid.snapshot_steps()
    snaps = np.zeros((snap_steps.size, mesh.n_dof))
    snap_s = np.zeros(snap_steps.size)
    state = np.zeros(4, dtype=np.int64)  # step, records, snapshots, status: carried from chunk to chunk
    n_rec, steps, status = run_chunks(lambda last: _kernels.fem_moving_loads(
        P, newmark.beta, newmark.gamma, grid.dt, float(mesh.x[0]), h, offsets, forces, table, grid.t0,
        last, grid.rec_start, grid.every, snap_steps, z, zd, zdd,
        out["t"], out["s"], out["v"], out["a"], out_y, snaps, snap_s, state,
    ), state, grid, table, chunk, progress)
    wall = _time.perf_counter() - wall0
    n_snap = int(np.searchsorted(snap_steps, steps, side="right")) if status == 2 else snap_steps.size
    prof = np.array([sample(mesh, snaps[i], snap_s[i] + r_out) for i in range(n_snap)]).reshape(n_snap, r_out.size)
    return History(
        time=out["t"][:n_rec], travel=out["s"][None, :n_rec], speed=out["v"][None, :n_rec],
        acceleration=out["a"][None, :n_rec], rail_at_load=out_y[:, :n_rec],
        load_force=np.repeat(forces[:, None], n_rec, axis=1), r=np.asarray(r_out, dtype=float),
        snapshot_times=grid.snapshot_times[:n_snap], snapshots=prof,
        status=_STATUS[status], steps=int(steps), wall_time_s=wall, method="fem", n_dof=mesh.n_dof,
        extra={"fem_x": mesh.x},
    )


def fixed_frame_velocity(parts, mesh: Mesh, z: np.ndarray, speed: float, end_condition: str) -> np.ndarray:
    """The fixed-frame velocity of a deflection that is steady in a frame moving at ``speed`` [m/s]:
    y_t = -s' y_r, L2-projected on the mesh: M z' = -s' m ∫N^T N_r z = (s'/2) C1 z (C1 = -2 m ∫N^T N_r)."""
    rhs = np.zeros_like(z)
    matvec_add(np.ascontiguousarray(parts.C1), z, rhs, 0.5 * speed)
    zd = np.zeros_like(z)
    if not factor_solve(np.ascontiguousarray(parts.M), new_factors(mesh.n_nodes), rhs, zd):
        raise FloatingPointError("singular mass matrix in the FEM's initial velocity")
    return zd


def constrain_rows(B: np.ndarray, dofs: list[tuple[int, int]]) -> np.ndarray:
    """Zero the rows of constrained DOFs of a block-banded matrix."""
    B = B.copy()
    for node, c in dofs:
        B[:, node, c, :] = 0.0
    return B
