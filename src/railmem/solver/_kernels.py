"""The compiled time loops: combine, factor, solve, record, into preallocated arrays.

They take plain arrays and scalars only (lowered by :mod:`railmem.solver.mem` and :mod:`railmem.solver.fem`)
and allocate their workspace once, before the loop. Each call runs the steps from ``state[0]`` to ``n_steps``
and can be called again to go on: everything a later step needs is in the arrays passed in (the Newmark
state, the outputs) and in ``state`` = (step, records written, snapshots taken, status), int64, updated in
place. The drivers call them in chunks of simulated time and report progress in between; a run in many
chunks is bit-identical to a run in one, since every step is computed from the global step index and the
same state. Step 0 is recorded by the call that starts there; a call that starts at a later step (where the
previous one ended, recorded then) goes on from the step after it.

Newmark's constants follow Eqs. 3.14-3.20: a0 = 1/(beta dt^2), a1 = gamma/(beta dt), a2 = 1/(beta dt),
a3 = 1/(2 beta) - 1, a4 = gamma/beta - 1, a5 = dt (gamma/(2 beta) - 1).

Status codes: 0 = reached the end time, 1 = halted, 2 = diverged (non-finite or runaway state).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..longitudinal.profiles import motion_at
from ._track import N_FAC, factor_only, factor_solve_step, history_rhs, newmark_constants, newmark_update, resolve

__all__ = ["mem_moving_loads", "fem_moving_loads", "hermite_n", "STATUS_END", "STATUS_HALTED", "STATUS_DIVERGED"]

STATUS_END, STATUS_HALTED, STATUS_DIVERGED = 0, 1, 2
#: a rail deflection beyond this [m] is a blow-up, not a response
RUNAWAY_DEFLECTION = 1.0

_OPTS = dict(cache=True, fastmath={"contract", "arcp", "reassoc", "nsz"}, nogil=True)


@njit(**_OPTS)
def hermite_n(xi, L, out):  # pragma: no cover - compiled
    """Hermite shape functions N (4,) at local coordinate xi in [0, 1] of an element of length L [m]."""
    x2 = xi * xi
    x3 = x2 * xi
    out[0] = 1.0 - 3.0 * x2 + 2.0 * x3
    out[1] = L * (xi - 2.0 * x2 + x3)
    out[2] = 3.0 * x2 - 2.0 * x3
    out[3] = L * (x3 - x2)


@njit(**_OPTS)
def mem_moving_loads(
    pk, beta, gamma, dt, load_dof, load_n, load_f, table, t0, n_steps, rec_start, every, snap_steps,
    z, zd, zdd, out_t, out_s, out_v, out_a, out_y, snaps, state,
):  # pragma: no cover - compiled
    """MEM time loop for point loads fixed in the moving frame, speed prescribed by ``table``.

    pk: the packed parts (_track.pack_parts) for this dt. load_dof: first DOF of each load's element;
    load_n: (n_loads, 4) shape functions there; load_f: loads [N], positive downwards.
    Step 0 is the initial state at time t0 [s]; from step ``rec_start`` on, every ``every``-th
    step is recorded into out_*, and the whole deflection at the steps in ``snap_steps`` into ``snaps``.
    Runs from step ``state[0]`` up to step ``n_steps`` (see the module docstring).
    Returns (n_records, last step, status).
    """
    n = pk.shape[1]
    ndof = 2 * n
    a0, a1, a2, a3, a4, a5 = newmark_constants(beta, gamma, dt)
    fac = np.zeros((n, N_FAC))
    h = np.zeros(ndof)
    p = np.zeros(ndof)
    for j in range(load_f.size):
        for q in range(4):
            p[load_dof[j] + q] -= load_f[j] * load_n[j, q]
    znew = np.empty(ndof)
    step = state[0]
    n_rec = state[1]
    i_snap = state[2]
    status = state[3]
    recorded = step > 0  # the first step of a later chunk was the last one of the chunk before
    s, v, a = motion_at(table, t0 + step * dt if step > 0 else t0)
    while True:
        t = t0 + step * dt
        if recorded:
            recorded = False
        else:
            if step >= rec_start and (step - rec_start) % every == 0 and n_rec < out_t.size:
                out_t[n_rec] = t
                out_s[n_rec] = s
                out_v[n_rec] = v
                out_a[n_rec] = a
                for j in range(load_f.size):
                    y = 0.0
                    for q in range(4):
                        y += load_n[j, q] * z[load_dof[j] + q]
                    out_y[j, n_rec] = y
                n_rec += 1
            while i_snap < snap_steps.size and snap_steps[i_snap] == step:
                snaps[i_snap, :] = z
                i_snap += 1
        if step >= n_steps or status != STATUS_END:
            break
        step += 1
        s, v, a = motion_at(table, t0 + step * dt)
        ok = factor_solve_step(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, znew)
        if not ok or newmark_update(z, zd, zdd, znew, dt, gamma, a0, a2, a3, RUNAWAY_DEFLECTION):
            status = STATUS_DIVERGED
    state[0] = step
    state[1] = n_rec
    state[2] = i_snap
    state[3] = status
    return n_rec, step, status


@njit(**_OPTS)
def fem_moving_loads(
    pk, beta, gamma, dt, x0, h, load_r, load_f, table, t0, n_steps, rec_start, every, snap_steps,
    z, zd, zdd, out_t, out_s, out_v, out_a, out_y, snaps, snap_s, state,
):  # pragma: no cover - compiled
    """Fixed-frame FEM time loop on a uniform mesh (first node x0 [m], element size h [m]).

    The loads sit at x = s(t) + load_r and are spread on their element through the shape functions
    (thesis section 3.6); the matrices are constant (the packed parts at s' = s'' = 0), factorised once
    per call. Runs from step ``state[0]`` up to step ``n_steps`` like :func:`mem_moving_loads`.
    """
    n = pk.shape[1]
    ndof = 2 * n
    a0, a1, a2, a3, a4, a5 = newmark_constants(beta, gamma, dt)
    fac = np.zeros((n, N_FAC))
    step = state[0]
    n_rec = state[1]
    i_snap = state[2]
    status = state[3]
    if not factor_only(pk, 0.0, 0.0, fac):
        state[3] = STATUS_DIVERGED
        return n_rec, step, STATUS_DIVERGED
    rhs = np.empty(ndof)
    znew = np.empty(ndof)
    nv = np.empty(4)
    n_el = n - 1
    recorded = step > 0  # the first step of a later chunk was the last one of the chunk before
    s, v, a = motion_at(table, t0 + step * dt if step > 0 else t0)
    while True:
        t = t0 + step * dt
        if recorded:
            recorded = False
        else:
            if step >= rec_start and (step - rec_start) % every == 0 and n_rec < out_t.size:
                out_t[n_rec] = t
                out_s[n_rec] = s
                out_v[n_rec] = v
                out_a[n_rec] = a
                for j in range(load_f.size):
                    x = s + load_r[j]
                    e = min(max(int((x - x0) / h), 0), n_el - 1)
                    hermite_n((x - x0 - e * h) / h, h, nv)
                    y = 0.0
                    for q in range(4):
                        y += nv[q] * z[2 * e + q]
                    out_y[j, n_rec] = y
                n_rec += 1
            while i_snap < snap_steps.size and snap_steps[i_snap] == step:
                snaps[i_snap, :] = z
                snap_s[i_snap] = s
                i_snap += 1
        if step >= n_steps or status != STATUS_END:
            break
        step += 1
        s, v, a = motion_at(table, t0 + step * dt)
        history_rhs(pk, 0.0, z, zd, zdd, a0, a2, a3, a1, a4, a5, rhs)
        for j in range(load_f.size):
            x = s + load_r[j]
            e = int(np.floor((x - x0) / h))
            if e < 0 or e >= n_el:
                status = STATUS_DIVERGED  # a load left the FEM domain: pads too short
                break
            hermite_n((x - x0 - e * h) / h, h, nv)
            for q in range(4):
                rhs[2 * e + q] -= load_f[j] * nv[q]
        if status != STATUS_END:
            break  # the state stays at the last step computed, which is not recorded again
        resolve(fac, rhs, znew)
        if newmark_update(z, zd, zdd, znew, dt, gamma, a0, a2, a3, RUNAWAY_DEFLECTION):
            status = STATUS_DIVERGED
    state[0] = step
    state[1] = n_rec
    state[2] = i_snap
    state[3] = status
    return n_rec, step, status
