"""Train-track coupling through the contact law: static equilibrium, lowering, and the coupled run."""

from __future__ import annotations

import time as _time

import numpy as np

from ..track.foundation import TrackConstants
from ..track.hermite import shape
from ..track.mesh import Mesh
from ..track.parts import Parts, assemble_parts, constrain
from ..train.bodies import VerticalSystem
from ..wheelrail._laws import HERTZ, LINEAR_HERTZ
from ._banded import factor_solve, new_factors
from ._coupled import coupled_vertical, force_scale
from ._track import pack_parts
from .history import History, Status
from .mem import (
    _WARM,
    CHUNK,
    TimeGrid,
    end_constraints,
    initial_acceleration,
    load_vector,
    run_chunks,
    sample,
    stack_parts,
)
from .newmark import Newmark

__all__ = ["ContactLaw", "static_equilibrium", "run_coupled"]

_STATUS = {0: Status.END_TIME, 1: Status.HALTED, 2: Status.DIVERGED, 3: Status.DIVERGED}


class ContactLaw:
    """The contact law of a run lowered to (law code, constant per wheel)."""

    def __init__(self, law: str, K_H: float, K_L_of_load) -> None:
        self.code = HERTZ if law == "hertz" else LINEAR_HERTZ
        self.K_H = K_H
        self.K_L_of_load = K_L_of_load

    def constants(self, static_loads: np.ndarray) -> np.ndarray:
        if self.code == HERTZ:
            return np.full(static_loads.size, self.K_H)
        return np.array([self.K_L_of_load(w) for w in static_loads])

    def force(self, K: np.ndarray, d: np.ndarray) -> np.ndarray:
        dp = np.maximum(d, 0.0)
        return K * dp**1.5 if self.code == HERTZ else K * dp

    def stiffness(self, K: np.ndarray, d: np.ndarray) -> np.ndarray:
        dp = np.maximum(d, 0.0)
        return 1.5 * K * np.sqrt(dp) if self.code == HERTZ else np.where(d > 0, K, 0.0)

    def indentation(self, K: np.ndarray, F: np.ndarray) -> np.ndarray:
        return (F / K) ** (2.0 / 3.0) if self.code == HERTZ else F / K


def _rail_columns(parts: Parts, mesh: Mesh, positions: np.ndarray, v: float) -> tuple[np.ndarray, np.ndarray]:
    """Steady rail deflection per unit downward load at each contact point: columns (n_w, n_dof) and the
    receptance matrix G[j, k] = -y at point j under unit load at k [m/N]."""
    _, _, K = parts.matrices(v, 0.0)
    K = np.ascontiguousarray(K)
    e, xi = mesh.locate(positions)
    N = shape(xi, mesh.lengths[e])
    cols = np.zeros((positions.size, mesh.n_dof))
    fac = new_factors(mesh.n_nodes)
    for k in range(positions.size):
        rhs = np.zeros(mesh.n_dof)
        rhs[2 * e[k] : 2 * e[k] + 4] = -N[k]
        if not factor_solve(K, fac, rhs, cols[k]):
            raise FloatingPointError("singular rail matrix in the static equilibrium")
    idx = 2 * e[:, None] + np.arange(4)
    G = -np.einsum("jq,kjq->jk", N, cols[:, idx])
    return cols, G


def static_equilibrium(parts: Parts, mesh: Mesh, train: VerticalSystem, law: ContactLaw, Kc: np.ndarray,
                       positions: np.ndarray, speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Train and rail at rest in the frame moving at ``speed`` on a smooth rail: (z, u, F).

    Solves K_t u = g + B F, rail z = sum F_k col_k (steady at ``speed``), F_j = H(y_r,j - u_w,j) by Newton
    on (u, F), from the start where each wheel carries its static load.
    """
    cols, Gs = _rail_columns(parts, mesh, positions, speed)
    nt, nw = train.n, train.n_wheels
    wd = train.wheel_dof
    B = np.zeros((nt, nw))
    B[wd, np.arange(nw)] = 1.0
    F = train.static_wheel_load.astype(float).copy()
    # start: wheels at the indentation of their static load below the deflected rail, others by statics
    u = np.zeros(nt)
    u[wd] = -Gs @ F - law.indentation(Kc, F)
    free = np.setdiff1d(np.arange(nt), wd)
    rhs = train.g + B @ F - train.K[:, wd] @ u[wd]
    u[free] = np.linalg.solve(train.K[np.ix_(free, free)], rhs[free])
    for _ in range(100):
        d = -Gs @ F - u[wd]
        r1 = train.K @ u - B @ F - train.g
        r2 = F - law.force(Kc, d)
        kc = law.stiffness(Kc, d)
        Jac = np.block([[train.K, -B], [_wheel_rows(kc, wd, nt), np.eye(nw) + kc[:, None] * Gs]])
        delta = np.linalg.solve(Jac, np.concatenate([r1, r2]))
        u -= delta[:nt]
        F -= delta[nt:]
        if np.max(np.abs(delta[nt:])) < 1e-10 * max(1.0, np.max(np.abs(F))):
            break
    else:
        raise FloatingPointError("static equilibrium of train and track did not converge")
    z = F @ cols
    return z, u, F


def _wheel_rows(kc: np.ndarray, wd: np.ndarray, nt: int) -> np.ndarray:
    rows = np.zeros((kc.size, nt))
    rows[np.arange(kc.size), wd] = kc
    return rows


def run_coupled(
    track: TrackConstants,
    mesh: Mesh,
    train: VerticalSystem,
    law: ContactLaw,
    *,
    table: np.ndarray,
    grid: TimeGrid,
    irregularity: tuple[float, float],
    irregularity_ramp: float = 0.0,
    scheme: str = "implicit",
    tol: float = 1e-8,
    max_iter: int = 100,
    newmark: Newmark = Newmark(),
    method: str = "mem",
    end_condition: str = "clamped",
    r_out: np.ndarray | None = None,
    chunk: float = CHUNK,
    progress=None,
) -> History:
    """A train on the rail, coupled through the contact law, with the motion prescribed by ``table``.

    ``method``: "mem" (moving mesh), "mem_piecewise" (no s'' terms), or "fem" (``mesh`` fixed; wheels at
    x = s + r). Starts from the static equilibrium at the initial speed on a smooth rail; the irregularity
    (amplitude [m], wavelength [m]) is felt from the first step. Runs the compiled loop in chunks of
    ``chunk`` s, calling ``progress(t, speed)`` after each.
    """
    if ("coupled", method) not in _WARM:  # compile (or load from cache) outside the measured time
        _WARM.add(("coupled", method))
        # the tiny run starts at t = 0 (no settling phase): its FEM rail lies around the travel s(0)
        tiny = Mesh(np.linspace(-4.0, 4.0, 9) + (_motion0(table, 0.0)[0] if method == "fem" else 0.0))
        run_coupled(track, tiny, _tiny_train(train), law, table=table, irregularity=irregularity, scheme=scheme,
                    grid=TimeGrid.build(dt=grid.dt, settle=0.0, duration=grid.dt, every=1, snapshot_times=[]),
                    newmark=newmark, method=method, end_condition="clamped", tol=tol, max_iter=max_iter)
        run_coupled(track, tiny, _tiny_train(train), law, table=table, irregularity=irregularity,
                    scheme="explicit" if scheme == "implicit" else "implicit",
                    grid=TimeGrid.build(dt=grid.dt, settle=0.0, duration=grid.dt, every=1, snapshot_times=[]),
                    newmark=newmark, method=method, end_condition="clamped", tol=tol, max_iter=max_iter)
    wall0 = _time.perf_counter()
    fixed = method == "fem"
    parts = constrain(assemble_parts(mesh, track), end_constraints(mesh, end_condition))
    a0n, a1n = newmark.constants(grid.dt)[:2]
    pk = pack_parts(stack_parts(parts), a0n, a1n, piecewise=method == "mem_piecewise")
    Kc = law.constants(train.static_wheel_load)
    s0, v0, a_0 = _motion0(table, grid.t0)
    pos = train.wheel_r + (s0 if fixed else 0.0)
    z, u, F = static_equilibrium(parts, mesh, train, law, Kc, pos, v0)
    zd = np.zeros_like(z)
    if fixed:  # the steady wave seen from the fixed frame: z' = -s' y_r (projected)
        from .fem import fixed_frame_velocity

        zd = fixed_frame_velocity(parts, mesh, z, v0, end_condition)
    p0 = load_vector(mesh, pos, F)
    zdd = initial_acceleration(parts, p0, z, zd, 0.0 if fixed else v0, 0.0 if fixed or method == "mem_piecewise"
                               else a_0)
    ud = np.zeros(train.n)
    udd = np.zeros(train.n)
    Kinv = np.linalg.inv(train.K + a0n * np.diag(train.M) + a1n * train.C)
    nr, nw, nt = grid.n_records, train.n_wheels, train.n
    out = {k: np.zeros(nr) for k in ("t", "s", "v", "a")}
    out_F, out_y, out_u = np.zeros((nw, nr)), np.zeros((nw, nr)), np.zeros((nt, nr))
    snap_steps = grid.snapshot_steps()
    snaps = np.zeros((snap_steps.size, mesh.n_dof))
    snap_s = np.zeros(snap_steps.size)
    info = np.zeros(2, dtype=np.int64)
    fstat = np.tile([-np.inf, np.inf, 0.0], (nw, 1))
    state = np.zeros(4, dtype=np.int64)  # step, records, snapshots, status: carried from chunk to chunk
    Mt, Ct, gt = train.M.astype(float), train.C.astype(float), train.g.astype(float)
    wheel_dof, wheel_r = train.wheel_dof.astype(np.int64), train.wheel_r.astype(float)
    code = 1 if scheme == "implicit" else 0
    fref = force_scale(F)  # the tolerance's scale, from the static contact forces (the same for every chunk)
    wall_setup = _time.perf_counter()
    n_rec, steps, status = run_chunks(lambda last: coupled_vertical(
        pk, fixed, mesh.x, newmark.beta, newmark.gamma, grid.dt,
        Kinv, Mt, Ct, gt, wheel_dof, wheel_r, law.code, Kc,
        float(irregularity[0]), float(irregularity[1]), irregularity_ramp, code,
        tol, max_iter,
        table, grid.t0, last, grid.rec_start, grid.every, snap_steps, fref,
        z, zd, zdd, u, ud, udd, F,
        out["t"], out["s"], out["v"], out["a"], out_F, out_y, out_u, snaps, snap_s, info, fstat, state,
    ), state, grid, table, chunk, progress)
    wall = _time.perf_counter() - wall0
    n_snap = int(np.searchsorted(snap_steps, steps, side="right")) if status >= 2 else snap_steps.size
    r = mesh.x.copy() if r_out is None else np.asarray(r_out, dtype=float)
    if fixed:
        prof = np.array([sample(mesh, snaps[i], snap_s[i] + r) for i in range(n_snap)]).reshape(n_snap, r.size)
    else:
        prof = snaps[:n_snap, 0::2].copy() if r_out is None else sample(mesh, snaps[:n_snap], r)
    reason = {2: "the state became non-finite or ran away", 3: (
        f"the {scheme} contact iteration did not converge within {max_iter} iterations at dt = {grid.dt:g} s"
        + ("; the explicit scheme needs a smaller time step (or use scheme = 'implicit')"
           if scheme == "explicit" else ""))}.get(status)
    return History(
        time=out["t"][:n_rec], travel=out["s"][None, :n_rec], speed=out["v"][None, :n_rec],
        acceleration=out["a"][None, :n_rec], rail_at_load=out_y[:, :n_rec], load_force=out_F[:, :n_rec],
        r=r, snapshot_times=grid.snapshot_times[:n_snap], snapshots=prof, status=_STATUS[status],
        steps=int(steps), wall_time_s=wall, method=method, n_dof=mesh.n_dof,
        extra={"train_dofs": out_u[:, :n_rec], "contact_iterations": int(info[0]), "max_iterations": int(info[1]),
               "stop_reason": reason, "setup_time_s": wall_setup - wall0, "contact_stats": fstat,
               "dt": grid.dt},
    )


def _tiny_train(train: VerticalSystem) -> VerticalSystem:
    from dataclasses import replace

    return replace(train, wheel_r=np.zeros(train.n_wheels))


def _motion0(table: np.ndarray, t0: float):
    from ..longitudinal.profiles import motion_at

    return motion_at(table, t0)
