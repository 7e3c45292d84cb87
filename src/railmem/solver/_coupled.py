"""Compiled time loop of a train coupled to the rail through nonlinear wheel-rail contact (thesis ch. 4).

The train's vertical system is linear, M_t u'' + C_t u' + K_t u = g_t + B F, with constant matrices, so
its Newmark step is u = u0 + Q F with Q = K^_t^-1 B precomputed. The rail's step is linear in the contact
forces too: x = x0 + sum_k F_k X_k. Contact closes the step: F_j = H(d_j), d_j = y_r,j + y_t,j - u_w,j.

Two schemes (docs/theory/coupling.md):
- implicit (``scheme = 1``): the rail's receptances at the contact points, X_k = K_eff^-1 (-N_k), one
  extra solve per wheel, make d linear in F, d = d0 - G F, and Newton-Raphson solves the n_w contact
  equations exactly (the thesis's Eqs. 3.21-3.25, written on the contact forces);
- explicit (``scheme = 0``): the rail and the train are loaded with the contact forces of the last
  iterate, solved, and the forces updated from the new indentation, until they stop changing. It converges
  only when the contact spring is soft against the inertia of rail and wheel over a step (small dt).
Both converge to the same discrete solution.

Status: 0 end, 1 halted, 2 diverged (non-finite or runaway), 3 the contact iteration did not converge.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..longitudinal.profiles import motion_at
from ..wheelrail._laws import contact_force, contact_stiffness, irregularity_height
from ..wheelrail._laws import ramp as _ramp
from ._kernels import hermite_n
from ._track import N_FAC, _back, factor_forward, factor_only, history_rhs, newmark_constants, newmark_update, resolve

__all__ = ["coupled_vertical", "contact_stats", "force_scale", "STATUS_NOT_CONVERGED"]

STATUS_NOT_CONVERGED = 3
_OPTS = dict(cache=True, fastmath={"contract", "arcp", "reassoc", "nsz"}, nogil=True)


@njit(**_OPTS)
def _locate(x, r):  # pragma: no cover - compiled
    """Element index of the point r in the sorted node array x (clipped to the mesh)."""
    lo = 0
    hi = x.size - 1
    if r <= x[0]:
        return 0
    if r >= x[hi]:
        return hi - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if x[mid] <= r:
            lo = mid
        else:
            hi = mid
    return lo


@njit(**_OPTS)
def _solve_small(A, b, n):  # pragma: no cover - compiled
    """Solve A x = b in place (x in b) for a small dense n x n system, partial pivoting."""
    for c in range(n):
        p = c
        for r in range(c + 1, n):
            if abs(A[r, c]) > abs(A[p, c]):
                p = r
        if p != c:
            for k in range(n):
                A[c, k], A[p, k] = A[p, k], A[c, k]
            b[c], b[p] = b[p], b[c]
        for r in range(c + 1, n):
            f = A[r, c] / A[c, c]
            for k in range(c, n):
                A[r, k] -= f * A[c, k]
            b[r] -= f * b[c]
    for c in range(n - 1, -1, -1):
        s = b[c]
        for k in range(c + 1, n):
            s -= A[c, k] * b[k]
        b[c] = s / A[c, c]


@njit(**_OPTS)
def contact_stats(F, fstat):  # pragma: no cover - compiled
    """Every step's contact forces into (max [N], min [N], steps without contact) per wheel."""
    for j in range(F.size):
        if F[j] > fstat[j, 0]:
            fstat[j, 0] = F[j]
        if F[j] < fstat[j, 1]:
            fstat[j, 1] = F[j]
        if F[j] <= 0.0:
            fstat[j, 2] += 1.0


@njit(**_OPTS)
def coupled_vertical(
    pk, fixed_frame, mesh_x, beta, gamma, dt,
    Kinv, Mt, Ct, gt, wheel_dof, wheel_r, law, Kc, irr_a, irr_l, irr_ramp,
    scheme, tol, max_iter,
    table, t0, n_steps, rec_start, every, snap_steps, fref,
    z, zd, zdd, u, ud, udd, F,
    out_t, out_s, out_v, out_a, out_F, out_yr, out_u, snaps, snap_s, info, fstat, state,
):  # pragma: no cover - compiled
    """Train + rail time loop with prescribed motion ``table``; returns (n_records, last step, status).

    pk: packed rail parts; fixed_frame: False = MEM (mesh moves with s), True = FEM (mesh fixed, wheels
    at x = s + r). Kinv: inverse of the train's effective Newmark matrix; Mt (diagonal), Ct: train mass
    and damping; gt: gravity forces; wheel_dof: train DOF of each wheel; wheel_r: wheel positions in the
    moving frame [m]; law/Kc: contact law and constant per wheel; irr_a/irr_l: irregularity [m]; fref [N]:
    the scale of the contact iteration's tolerance (the largest initial contact force, :func:`force_scale`).
    info accumulates (total contact iterations, largest per step); fstat (n_w, 3) the contact forces'
    maximum, minimum and the number of steps without contact, over every step from ``rec_start`` on.
    Like the moving-load kernels (_kernels.py) it runs from step ``state[0]`` up to step ``n_steps`` and
    can be called again to go on: the contact forces F (the next step's first iterate) carry over with the
    Newmark states of rail and train, and state = (step, records, snapshots, status) is updated in place.
    """
    n = pk.shape[1]
    ndof = 2 * n
    nt = Mt.size
    nw = wheel_r.size
    a0, a1, a2, a3, a4, a5 = newmark_constants(beta, gamma, dt)
    fac = np.zeros((n, N_FAC))
    h = np.zeros(ndof)
    p = np.zeros(ndof)
    x = np.zeros(ndof)
    xcol = np.zeros((nw, ndof))
    Nw = np.zeros((nw, 4))
    dofw = np.zeros(nw, dtype=np.int64)
    yt = np.zeros(nw)
    d0 = np.zeros(nw)
    G = np.zeros((nw, nw))
    J = np.zeros((nw, nw))
    R = np.zeros(nw)
    Fk = np.zeros(nw)
    rt = np.zeros(nt)
    wt = np.zeros(nt)
    u0 = np.zeros(nt)
    unew = np.zeros(nt)
    step = state[0]
    n_rec = state[1]
    i_snap = state[2]
    status = state[3]
    total_it = info[0]
    worst_it = info[1]
    if fixed_frame:
        if not factor_only(pk, 0.0, 0.0, fac):
            state[3] = 2
            return n_rec, step, 2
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
                for j in range(nw):
                    xw = (s if fixed_frame else 0.0) + wheel_r[j]
                    e = _locate(mesh_x, xw)
                    L = mesh_x[e + 1] - mesh_x[e]
                    hermite_n((xw - mesh_x[e]) / L, L, Nw[j])
                    y = 0.0
                    for q in range(4):
                        y += Nw[j, q] * z[2 * e + q]
                    out_F[j, n_rec] = F[j]
                    out_yr[j, n_rec] = y
                for i in range(nt):
                    out_u[i, n_rec] = u[i]
                n_rec += 1
            while i_snap < snap_steps.size and snap_steps[i_snap] == step:
                snaps[i_snap, :] = z
                snap_s[i_snap] = s
                i_snap += 1
        if step >= n_steps or status != 0:
            break
        step += 1
        s, v, a = motion_at(table, t0 + step * dt)
        # contact points on the rail mesh, irregularity under each wheel
        for j in range(nw):
            xw = (s if fixed_frame else 0.0) + wheel_r[j]
            e = _locate(mesh_x, xw)
            L = mesh_x[e + 1] - mesh_x[e]
            hermite_n((xw - mesh_x[e]) / L, L, Nw[j])
            dofw[j] = 2 * e
            yt[j] = _ramp(step * dt, irr_ramp) * irregularity_height(irr_a, irr_l, s + wheel_r[j])
        # the train's free response u0 (contact forces zero) and its history terms
        for i in range(nt):
            rt[i] = gt[i] + Mt[i] * (a0 * u[i] + a2 * ud[i] + a3 * udd[i])
            wt[i] = a1 * u[i] + a4 * ud[i] + a5 * udd[i]
        for i in range(nt):
            acc = 0.0
            for k in range(nt):
                acc += Ct[i, k] * wt[k]
            rt[i] += acc
        for i in range(nt):
            acc = 0.0
            for k in range(nt):
                acc += Kinv[i, k] * rt[k]
            u0[i] = acc
        converged = False
        its = 0
        if scheme == 1:
            # implicit: free rail response x0, receptance columns X_k, Newton on the contact forces
            for i in range(ndof):
                p[i] = 0.0
            if fixed_frame:
                history_rhs(pk, 0.0, z, zd, zdd, a0, a2, a3, a1, a4, a5, h)
                resolve(fac, h, x)
            else:
                if not factor_forward(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):
                    status = 2
                    continue
                _back(fac, x)
            for k in range(nw):
                col = xcol[k]
                for i in range(ndof):
                    col[i] = 0.0
                for q in range(4):
                    col[dofw[k] + q] = -Nw[k, q]
                resolve(fac, col, col)
            for j in range(nw):
                y = 0.0
                for q in range(4):
                    y += Nw[j, q] * x[dofw[j] + q]
                d0[j] = y + yt[j] - u0[wheel_dof[j]]
                for k in range(nw):
                    g = 0.0
                    for q in range(4):
                        g -= Nw[j, q] * xcol[k, dofw[j] + q]
                    G[j, k] = g + Kinv[wheel_dof[j], wheel_dof[k]]
            while its < max_iter:
                its += 1
                for j in range(nw):
                    dj = d0[j]
                    for k in range(nw):
                        dj -= G[j, k] * F[k]
                    R[j] = F[j] - contact_force(law, Kc[j], dj)
                    kc = contact_stiffness(law, Kc[j], dj)
                    for k in range(nw):
                        J[j, k] = kc * G[j, k]
                    J[j, j] += 1.0
                _solve_small(J, R, nw)
                dmax = 0.0
                for j in range(nw):
                    F[j] -= R[j]
                    if F[j] < 0.0:
                        F[j] = 0.0
                    dmax = max(dmax, abs(R[j]))
                if dmax <= tol * fref:
                    converged = True
                    break
            for k in range(nw):
                fk = F[k]
                col = xcol[k]
                for i in range(ndof):
                    x[i] += fk * col[i]
        else:
            # explicit: load rail and train with the last iterate, update from the new indentation
            for i in range(ndof):
                p[i] = 0.0
            for k in range(nw):
                for q in range(4):
                    p[dofw[k] + q] -= F[k] * Nw[k, q]
            if fixed_frame:
                history_rhs(pk, 0.0, z, zd, zdd, a0, a2, a3, a1, a4, a5, h)
                for i in range(ndof):
                    x[i] = h[i] + p[i]
                resolve(fac, x, x)
            else:
                if not factor_forward(pk, v, a, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):
                    status = 2
                    continue
                _back(fac, x)
            while its < max_iter:
                its += 1
                dmax = 0.0
                for j in range(nw):
                    y = 0.0
                    for q in range(4):
                        y += Nw[j, q] * x[dofw[j] + q]
                    uw = u0[wheel_dof[j]]
                    for k in range(nw):
                        uw += Kinv[wheel_dof[j], wheel_dof[k]] * F[k]
                    Fk[j] = contact_force(law, Kc[j], y + yt[j] - uw)
                    dmax = max(dmax, abs(Fk[j] - F[j]))
                if dmax <= tol * fref:
                    converged = True
                    break
                for j in range(nw):
                    F[j] = Fk[j]
                for i in range(ndof):
                    x[i] = h[i]
                for k in range(nw):
                    for q in range(4):
                        x[dofw[k] + q] -= F[k] * Nw[k, q]
                resolve(fac, x, x)
        total_it += its
        worst_it = max(worst_it, its)
        if not converged:
            status = STATUS_NOT_CONVERGED
        # train: u = u0 + Q F; Newmark updates of train and rail
        for i in range(nt):
            acc = u0[i]
            for k in range(nw):
                acc += Kinv[i, wheel_dof[k]] * F[k]
            unew[i] = acc
        bad = False
        for i in range(nt):
            acc = a0 * (unew[i] - u[i]) - a2 * ud[i] - a3 * udd[i]
            ud[i] += dt * ((1.0 - gamma) * udd[i] + gamma * acc)
            udd[i] = acc
            u[i] = unew[i]
            if not (abs(u[i]) < 10.0):
                bad = True
        if newmark_update(z, zd, zdd, x, dt, gamma, a0, a2, a3, 1.0):
            bad = True
        if bad:
            status = 2
        if step >= rec_start:
            contact_stats(F, fstat)
    info[0] = total_it
    info[1] = worst_it
    state[0] = step
    state[1] = n_rec
    state[2] = i_snap
    state[3] = status
    return n_rec, step, status


def force_scale(F: np.ndarray) -> float:
    """The contact iteration's force scale [N]: the largest initial contact force (1 N if none)."""
    fref = float(np.max(np.abs(F))) if F.size else 0.0
    return fref if fref > 0.0 else 1.0
