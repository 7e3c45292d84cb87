"""Railcars braking on the rail: lower the train to arrays, start from static equilibrium, run in chunks."""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, replace

import numpy as np

from ..track.foundation import TrackConstants
from ..track.mesh import Mesh
from ..track.parts import assemble_parts, constrain
from ..train.bodies import VerticalSystem
from ._railcar import railcar_train
from ._track import pack_parts
from .coupled import ContactLaw, static_equilibrium
from .history import History, Status
from .mem import _WARM, end_constraints, initial_acceleration, load_vector, sample, stack_parts
from .newmark import Newmark

__all__ = ["TrainArrays", "run_railcars", "combine_systems"]

_STATUS = {0: Status.END_TIME, 1: Status.HALTED, 2: Status.DIVERGED, 3: Status.DIVERGED}


@dataclass(frozen=True, slots=True, eq=False)
class TrainArrays:
    """A train of railcars as arrays: per-car systems and longitudinal terms, per-wheel brake and adhesion."""

    systems: tuple[VerticalSystem, ...]
    hs: np.ndarray  # (nc, 10)
    hr: np.ndarray  # (nc, 10)
    Hf: np.ndarray  # (nc, 10, 4)
    hc: np.ndarray  # (nc, 10): pitch moment per unit net coupler force [m]
    mass: np.ndarray  # (nc,) [kg]
    wheel_radius: np.ndarray  # (nw,) [m]
    wheel_inertia: np.ndarray  # (nw,) [kg m^2]
    brake_torque: np.ndarray  # (nw,) [N m]
    kappa: np.ndarray  # (nw,) [N^(1/3)]
    adhesion: np.ndarray  # (5,) k_A, k_S, mu_0, A, B
    resistance: np.ndarray  # (3,) per kg
    couplers: np.ndarray  # (nc - 1, 4) stiffness, damping, gap, symmetric slack (0/1)

    @property
    def n_cars(self) -> int:
        return len(self.systems)


def combine_systems(systems: tuple[VerticalSystem, ...]) -> VerticalSystem:
    """The block-diagonal vertical system of several cars (for the static equilibrium)."""
    n = sum(s.n for s in systems)
    M, C, K, g = np.zeros(n), np.zeros((n, n)), np.zeros((n, n)), np.zeros(n)
    wd, off = [], 0
    for s in systems:
        sl = slice(off, off + s.n)
        M[sl], C[sl, sl], K[sl, sl], g[sl] = s.M, s.C, s.K, s.g
        wd.append(s.wheel_dof + off)
        off += s.n
    cat = np.concatenate
    return VerticalSystem(M=M, C=C, K=K, g=g, wheel_dof=cat(wd), wheel_r=cat([s.wheel_r for s in systems]),
                          static_wheel_load=cat([s.static_wheel_load for s in systems]),
                          dof_body=tuple(b for s in systems for b in s.dof_body),
                          wheel_car=cat([s.wheel_car for s in systems]),
                          wheel_position=cat([s.wheel_position for s in systems]))


def run_railcars(
    track: TrackConstants,
    mesh: Mesh,
    train: TrainArrays,
    law: ContactLaw,
    *,
    v0: float,
    dt: float,
    settle: float,
    end: float | None,
    stop_speed: float,
    every: int,
    snapshot_times: np.ndarray,
    irregularity: tuple[float, float],
    irregularity_ramp: float = 0.0,
    scheme: str = "explicit",
    tol: float = 1e-8,
    max_iter: int = 200,
    passes: int = 1,
    refresh: int = 20,
    newmark: Newmark = Newmark(),
    method: str = "mem",
    end_condition: str = "clamped",
    r_out: np.ndarray | None = None,
    max_duration: float = 2000.0,
    chunk: float = 5.0,
    progress=None,
    constant_speed: bool = False,
) -> History:
    """Railcars braking from ``v0`` [m/s]: settle ``settle`` s at v0 with the brakes off, then brake until
    every car is below ``stop_speed`` (``end`` None) or for ``end`` s. ``method`` "mem" or "fem" (``mesh``
    fixed). Runs the compiled loop in chunks of ``chunk`` s, calling ``progress(t, speed)`` after each."""
    key = ("railcars", method, scheme)
    if key not in _WARM:
        _WARM.add(key)
        tiny_mesh = Mesh(np.linspace(-30.0, 30.0, 61) if method != "fem" else np.linspace(-35.0, 35.0, 71))
        run_railcars(track, tiny_mesh, replace(train, systems=train.systems[:1], couplers=train.couplers[:0],
                                                hs=train.hs[:1], hr=train.hr[:1], Hf=train.Hf[:1], hc=train.hc[:1],
                                                mass=train.mass[:1], wheel_radius=train.wheel_radius[:4],
                                                wheel_inertia=train.wheel_inertia[:4],
                                                brake_torque=train.brake_torque[:4], kappa=train.kappa[:4]),
                     law, v0=v0, dt=dt, settle=dt, end=2 * dt, stop_speed=stop_speed, every=1,
                     snapshot_times=np.zeros(0), irregularity=irregularity, scheme=scheme, tol=tol,
                     max_iter=max_iter, passes=passes, refresh=refresh, newmark=newmark, method=method,
                     end_condition="clamped")
    wall0 = _time.perf_counter()
    fixed = method == "fem"
    nc = train.n_cars
    whole = combine_systems(train.systems)
    nw = whole.n_wheels
    parts = constrain(assemble_parts(mesh, track), end_constraints(mesh, end_condition))
    a0n, a1n = newmark.constants(dt)[:2]
    pk = pack_parts(stack_parts(parts), a0n, a1n, piecewise=method == "mem_piecewise")
    Kc = law.constants(whole.static_wheel_load)
    n_settle = int(round(settle / dt))
    s_start = -v0 * n_settle * dt
    pos = whole.wheel_r + (s_start if fixed else 0.0)
    z, uu, F = static_equilibrium(parts, mesh, whole, law, Kc, pos, v0)
    zd = np.zeros_like(z)
    if fixed:
        from .fem import fixed_frame_velocity

        zd = fixed_frame_velocity(parts, mesh, z, v0, end_condition)
    zdd = initial_acceleration(parts, load_vector(mesh, pos, F), z, zd, 0.0 if fixed else v0, 0.0)
    u = np.ascontiguousarray(uu.reshape(nc, 10))
    ud, udd = np.zeros_like(u), np.zeros_like(u)
    Kinv = np.stack([np.linalg.inv(s.K + a0n * np.diag(s.M) + a1n * s.C) for s in train.systems])
    Mt = np.stack([s.M for s in train.systems])
    Ct = np.stack([s.C for s in train.systems])
    gt = np.stack([s.g for s in train.systems])
    wheel_car = whole.wheel_car.astype(np.int64)
    s = np.full(nc, s_start)
    V = np.full(nc, float(v0))
    acc = np.zeros(nc)
    om = v0 / train.wheel_radius
    fa = np.zeros(nw)
    Pc = np.zeros(max(nc - 1, 0))
    # wheel j sits at r0_j + s_car - s_0 in the moving frame (MEM), at x = r0_j + s_car on the fixed rail (FEM)
    r0 = whole.wheel_r.astype(float)
    t0 = -n_settle * dt
    total_steps = None if end is None else n_settle + int(math.ceil(end / dt - 1e-9))
    n_prescribed = total_steps if constant_speed and total_steps is not None else n_settle
    cap = n_settle + int(math.ceil(max_duration / dt))
    snap_steps_all = np.clip(n_settle + np.round(np.asarray(snapshot_times) / dt).astype(np.int64), 0, None)
    rec = {k: [] for k in ("t", "s", "v", "a", "F", "f", "om", "yr", "u", "P")}
    snaps, snap_s = [], []
    info = np.zeros(3, dtype=np.int64)
    info_tot = np.zeros(3, dtype=np.int64)
    fstat = np.tile([-np.inf, np.inf, 0.0], (nw, 1))
    step0 = 0
    status = 0
    # chunks are whole multiples of the receptance refresh (a chunk starts on a refresh step) and the contact
    # tolerance's force scale is the static load's, fixed before the first chunk: the result does not depend
    # on the chunk length (tests/unit/test_chunked_runs.py)
    chunk_steps = refresh * max(1, int(round(chunk / dt / refresh)))
    fref = max(1.0, float(np.max(np.abs(F)))) if F.size else 1.0
    # the state arrays carry over from chunk to chunk; each chunk starts at step0 and records from its start
    while True:
        last = min(step0 + chunk_steps, cap if total_steps is None else total_steps)
        n_local = last - step0
        # local step k is global step step0 + k; record where the global step is on the output grid
        lo = max(0, n_settle - step0)
        rec_start_local = lo + (-(step0 + lo - n_settle)) % every
        skip0 = step0 > 0 and rec_start_local == 0  # recorded already as the previous chunk's last step
        nr = (n_local - rec_start_local) // every + 1 if n_local >= rec_start_local else 0
        g = snap_steps_all
        sel = g[((g > step0) | ((step0 == 0) & (g == 0))) & (g <= last)] - step0
        o = {k: np.zeros(nr) for k in ("t",)}
        o_s, o_v, o_a = np.zeros((nc, nr)), np.zeros((nc, nr)), np.zeros((nc, nr))
        o_F, o_f, o_om, o_yr = (np.zeros((nw, nr)) for _ in range(4))
        o_u, o_P = np.zeros((10 * nc, nr)), np.zeros((max(nc - 1, 0), nr))
        sn, sn_s = np.zeros((sel.size, mesh.n_dof)), np.zeros(sel.size)
        n_rec, steps, status = railcar_train(
            pk, fixed, mesh.x, newmark.beta, newmark.gamma, dt,
            Kinv, Mt, Ct, gt, train.hs, train.hr, train.Hf, train.hc, train.mass, train.resistance,
            r0, wheel_car, Kc, law.code, train.wheel_radius, train.wheel_inertia, train.brake_torque,
            train.adhesion, train.kappa, train.couplers.reshape(-1, 4),
            float(irregularity[0]), float(irregularity[1]), irregularity_ramp, 1 if scheme == "implicit" else 0,
            tol, fref, max_iter, passes, refresh, float(v0), stop_speed, n_settle - step0, n_prescribed - step0, t0,
            step0, n_local,
            rec_start_local, every, sel.astype(np.int64),
            z, zd, zdd, u, ud, udd, F, s, V, acc, om, fa, Pc,
            o["t"], o_s, o_v, o_a, o_F, o_f, o_om, o_yr, o_u, o_P, sn, sn_s, info, fstat,
        )
        a = 1 if skip0 else 0
        for k, arr in zip(("t", "s", "v", "a", "F", "f", "om", "yr", "u", "P"),
                          (o["t"], o_s, o_v, o_a, o_F, o_f, o_om, o_yr, o_u, o_P), strict=True):
            rec[k].append(arr[..., a:n_rec])
        n_snap_done = int(np.searchsorted(sel, steps, side="right"))
        snaps.append(sn[:n_snap_done])
        snap_s.append(sn_s[:n_snap_done])
        info_tot[0] += info[0]  # contact iterations, summed
        info_tot[1] = max(info_tot[1], info[1])  # the most iterations one step took
        info_tot[2] += info[2]  # longitudinal iterations, summed
        step0 += steps
        if progress is not None:
            progress(t0 + step0 * dt, float(V[0]))
        if status != 0 or (total_steps is not None and step0 >= total_steps) or step0 >= cap:
            break
    wall = _time.perf_counter() - wall0
    cat = lambda k: np.concatenate(rec[k], axis=-1)  # noqa: E731
    snaps_a = np.concatenate(snaps, axis=0) if snaps else np.zeros((0, mesh.n_dof))
    snap_s_a = np.concatenate(snap_s)
    r = mesh.x.copy() if r_out is None else np.asarray(r_out, dtype=float)
    if fixed:
        prof = np.array([sample(mesh, snaps_a[i], snap_s_a[i] + r) for i in range(snaps_a.shape[0])])
        prof = prof.reshape(snaps_a.shape[0], r.size)
    else:
        prof = snaps_a[:, 0::2].copy() if r_out is None else sample(mesh, snaps_a, r)
    reason = None
    if status == 3:
        reason = (f"the {scheme} contact iteration did not converge within {max_iter} iterations at dt = {dt:g} s"
                  + ("; the explicit scheme needs a smaller time step (or use scheme = 'implicit')"
                     if scheme == "explicit" else ""))
    elif status == 2:
        reason = "the state became non-finite or ran away"
    elif status == 0 and end is None:
        status = 2
        reason = f"the train did not halt within {max_duration:g} s"
    times = cat("t")
    return History(
        time=times, travel=cat("s"), speed=cat("v"), acceleration=cat("a"), rail_at_load=cat("yr"),
        load_force=cat("F"), r=r, snapshot_times=np.asarray(snapshot_times, dtype=float)[: snaps_a.shape[0]],
        snapshots=prof, status=_STATUS[status], steps=int(step0), wall_time_s=wall, method=method,
        n_dof=mesh.n_dof,
        extra={"adhesion_force": cat("f"), "wheel_angular_speed": cat("om"), "train_dofs": cat("u"),
               "coupler_force": -cat("P"), "contact_iterations": int(info_tot[0]),
               "max_iterations": int(info_tot[1]), "longitudinal_iterations": int(info_tot[2]),
               "stop_reason": reason, "halt_time_s": float(t0 + step0 * dt) if status == 1 else None,
               "contact_stats": fstat, "dt": dt},
    )
