"""Compiled time loop of a train of railcars braking on the rail (thesis chapters 5 and 6).

Per step, from the state at t_n (docs/theory/braking.md):
1. the track's matrices take the speed and deceleration predicted for t_{n+1} (s'_n + dt s''_n, s''_n),
   and each car's pitch equations the deceleration, running resistance, adhesion and coupler forces of
   the last pass (lagged one step when ``passes = 1``; ``passes = 2`` repeats the step with the values just
   found, and the tests show what that changes);
2. rail, car bodies, bogies and wheels are solved with the normal contact forces (implicit: Newton on the
   contact forces with the rail's receptances, refreshed every ``refresh`` steps; explicit: fixed point);
3. the longitudinal motion, implicit (backward Euler) in every car's speed and every wheel's spin, with
   Polach's adhesion at the new normal forces, the brake's lock (a locked wheel stays locked while the
   adhesion moment is below the brake torque), running resistance and couplers with slack.
Status: 0 end, 1 halted (every car below stop_speed), 2 diverged, 3 contact iteration not converged.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..wheelrail._laws import (
    contact_force,
    contact_stiffness,
    irregularity_height,
    polach_core,
)
from ..wheelrail._laws import ramp as _ramp
from ._coupled import _locate, _solve_small, contact_stats
from ._kernels import hermite_n
from ._track import N_FAC, _back, factor_forward, factor_only, history_rhs, newmark_constants, newmark_update, resolve

__all__ = ["railcar_train", "coupler_force"]

_OPTS = dict(cache=True, fastmath={"contract", "arcp", "reassoc", "nsz"}, nogil=True)


@njit(**_OPTS)
def coupler_force(k, c, gap, symmetric, delta, rate):  # pragma: no cover - compiled
    """Coupler force [N], positive in compression, for delta = s_rear - s_front [m] (relative travel since
    the start, 0 = taut) and its rate [m/s] (Eqs. 6.24-6.25 as read in docs/theory/couplers.md).

    Asymmetric (default): tension for delta <= 0, free for 0 < delta <= gap, compression beyond.
    Symmetric: the slack is centred, free for |delta| <= gap / 2. A spring-damper in contact never pulls
    in compression nor pushes in tension."""
    lo = -0.5 * gap if symmetric else 0.0
    hi = 0.5 * gap if symmetric else gap
    if delta <= lo:
        return min(0.0, k * (delta - lo) + c * rate)
    if delta > hi:
        return max(0.0, k * (delta - hi) + c * rate)
    return 0.0


@njit(**_OPTS)
def _spin(J, R, Tb, dt, om_n, om_start, F, V, kA, kS, mu0, A, B, kappa):  # pragma: no cover - compiled
    """Backward-Euler spin of one wheel: J (om - om_n)/dt = R f(V - R om) - Tb, with om >= 0 (the brake
    cannot drive the wheel backwards: a locked wheel stays locked while R f <= Tb). Newton from
    ``om_start`` inside the bracket [0, max(om_n, V/R) + 1], where the residual changes sign. Returns (om, f)."""
    if F <= 0.0:  # no contact, no adhesion: the brake alone acts on the wheel
        return max(om_n - dt * Tb / J, 0.0), 0.0
    Cc = kappa / (max(V, 1.0e-6) * F ** (1.0 / 3.0))
    if Tb > 0.0:
        f0, _ = polach_core(F, Cc, V, kA, kS, mu0, A, B)
        if -J * om_n / dt - R * f0 + Tb >= 0.0:
            return 0.0, f0
    lo = 0.0
    hi = max(om_n, V / R) + 1.0  # there w < 0, so f <= 0 and the residual is > 0
    om = min(max(om_start, 0.0), hi)
    f = 0.0
    for _ in range(60):
        f, df = polach_core(F, Cc, V - R * om, kA, kS, mu0, A, B)
        r = J * (om - om_n) / dt - R * f + Tb
        if r > 0.0:
            hi = om
        else:
            lo = om
        slope = J / dt + R * R * df
        nxt = om - r / slope if slope > 0.0 else 0.5 * (lo + hi)
        if not (lo <= nxt <= hi):
            nxt = 0.5 * (lo + hi)
        if abs(nxt - om) <= 1.0e-12 * max(1.0, om):
            # converged: the force at nxt differs from f by slope x 1e-12 om, far below round-off of the sum
            return nxt, f
        om = nxt
    f, _ = polach_core(F, Cc, V - R * om, kA, kS, mu0, A, B)
    return om, f


@njit(**_OPTS)
def railcar_train(
    pk, fixed_frame, mesh_x, beta, gamma, dt,
    Kinv, Mt, Ct, gt, hs, hr, Hf, hc, mass, res,
    wheel_r0, wheel_car, Kc, law, Rw, Jw, Tb, adh, kappa, cpl,
    irr_a, irr_l, irr_ramp, scheme, tol, fref, max_iter, passes, refresh,
    v0, stop_speed, n_settle, n_prescribed, t_start, step_offset, n_steps, rec_start, every, snap_steps,
    z, zd, zdd, u, ud, udd, F, s, V, acc, om, fa, Pc,
    out_t, out_s, out_v, out_a, out_F, out_f, out_om, out_yr, out_u, out_P, snaps, snap_s, info, fstat,
):  # pragma: no cover - compiled
    """Railcars (nc) braking on the rail; see the module docstring. Arrays per car: Kinv (nc, 10, 10),
    Mt, gt, hs, hr, hc (nc, 10), Ct (nc, 10, 10), Hf (nc, 10, 4), mass (nc,) [kg]; res (3,) Davis
    coefficients per kg; per wheel (4 nc): wheel_r0 [m], wheel_car, Kc, Rw [m], Jw [kg m^2], Tb [N m],
    kappa; adh = (k_A, k_S, mu_0, A, B); cpl (nc - 1, 4) = stiffness, damping, gap, symmetric (0/1). State arrays are
    updated in place. Steps up to ``n_settle`` settle (results start after them); up to ``n_prescribed`` the
    speed is held at v0 with the brakes off. ``t_start`` [s] is the time of the run's first step and
    ``step_offset`` the run's step number of this call's step 0 (a run goes in chunks: every time is computed
    from the run's step number, so the chunking does not change the result); ``fref`` [N] is the force scale
    of the contact tolerance. Returns (n_records, last step, status)."""
    n = pk.shape[1]
    ndof = 2 * n
    nc = mass.size
    nw = wheel_r0.size
    ncp = nc - 1
    a0, a1, a2, a3, a4, a5 = newmark_constants(beta, gamma, dt)
    kA, kS, mu0, A, B = adh[0], adh[1], adh[2], adh[3], adh[4]
    fac = np.zeros((n, N_FAC))
    h = np.zeros(ndof)
    p = np.zeros(ndof)
    x = np.zeros(ndof)
    xcol = np.zeros((nw, ndof))
    Nw = np.zeros((nw, 4))
    dofw = np.zeros(nw, dtype=np.int64)
    yt = np.zeros(nw)
    yr = np.zeros(nw)
    Gr = np.zeros((nw, nw))
    Jm = np.zeros((nw, nw))
    R = np.zeros(nw)
    Fk = np.zeros(nw)
    u0 = np.zeros((nc, 10))
    unew = np.zeros((nc, 10))
    rt = np.zeros(10)
    wt = np.zeros(10)
    Vp = np.zeros(nc)
    ap = np.zeros(nc)
    sp = np.zeros(nc)
    Vn = np.zeros(nc)
    omn = np.zeros(nw)
    fan = np.zeros(nw)
    Pn = np.zeros(max(ncp, 1))
    fsum = np.zeros(nc)
    if fixed_frame:
        if not factor_only(pk, 0.0, 0.0, fac):
            return 0, 0, 2
    n_rec = 0
    i_snap = 0
    status = 0
    step = 0
    total_it = 0
    worst_it = 0
    long_it_total = 0
    have_cols = False
    while True:
        t = t_start + (step_offset + step) * dt
        if step >= rec_start and (step - rec_start) % every == 0 and n_rec < out_t.size:
            out_t[n_rec] = t
            for c in range(nc):
                out_s[c, n_rec] = s[c]
                out_v[c, n_rec] = V[c]
                out_a[c, n_rec] = acc[c]
                for i in range(10):
                    out_u[10 * c + i, n_rec] = u[c, i]
            for j in range(nw):
                xw = wheel_r0[j] + s[wheel_car[j]] - (0.0 if fixed_frame else s[0])
                e = _locate(mesh_x, xw)
                L = mesh_x[e + 1] - mesh_x[e]
                hermite_n((xw - mesh_x[e]) / L, L, Nw[j])
                y = 0.0
                for q in range(4):
                    y += Nw[j, q] * z[2 * e + q]
                out_yr[j, n_rec] = y
                out_F[j, n_rec] = F[j]
                out_f[j, n_rec] = fa[j]
                out_om[j, n_rec] = om[j]
            for c in range(ncp):
                out_P[c, n_rec] = Pc[c]
            n_rec += 1
        while i_snap < snap_steps.size and snap_steps[i_snap] == step:
            snaps[i_snap, :] = z
            snap_s[i_snap] = s[0]
            i_snap += 1
        if step == n_steps or status != 0:
            break
        step += 1
        settle = step <= n_prescribed  # speed prescribed (settling, or a constant-speed run)
        ramp = _ramp((step_offset + step) * dt, irr_ramp)
        for c in range(nc):
            Vp[c] = v0 if settle else max(V[c] + dt * acc[c], 0.0)
            ap[c] = 0.0 if settle else acc[c]
        for ps in range(passes):
            for c in range(nc):
                sp[c] = s[c] + 0.5 * dt * (V[c] + Vp[c])
            # ---- contact points, irregularity
            for j in range(nw):
                xw = wheel_r0[j] + sp[wheel_car[j]] - (0.0 if fixed_frame else sp[0])
                if xw < mesh_x[0] or xw > mesh_x[mesh_x.size - 1]:
                    status = 2  # a wheel left the rail domain (FEM pads too short, or cars drifted apart)
                e = _locate(mesh_x, xw)
                L = mesh_x[e + 1] - mesh_x[e]
                hermite_n((xw - mesh_x[e]) / L, L, Nw[j])
                dofw[j] = 2 * e
                yt[j] = ramp * irregularity_height(irr_a, irr_l, wheel_r0[j] + sp[wheel_car[j]])
            # ---- free response of each car (contact forces zero), lagged longitudinal forcing
            for c in range(nc):
                # while the speed is held, the cruising train's traction balances its resistance: no
                # longitudinal force pitches the cars before the brakes are applied
                fr = 0.0 if settle else mass[c] * (res[0] + res[1] * Vp[c] + res[2] * Vp[c] * Vp[c])
                pnet = 0.0
                if c > 0:
                    pnet -= Pc[c - 1]
                if c < ncp:
                    pnet += Pc[c]
                for i in range(10):
                    acc_i = gt[c, i] + Mt[c, i] * (a0 * u[c, i] + a2 * ud[c, i] + a3 * udd[c, i])
                    acc_i += hs[c, i] * ap[c] + hr[c, i] * fr + hc[c, i] * pnet
                    for q in range(4):
                        acc_i += Hf[c, i, q] * fa[4 * c + q]
                    rt[i] = acc_i
                    wt[i] = a1 * u[c, i] + a4 * ud[c, i] + a5 * udd[c, i]
                for i in range(10):
                    acc_i = rt[i]
                    for k in range(10):
                        acc_i += Ct[c, i, k] * wt[k]
                    rt[i] = acc_i
                for i in range(10):
                    acc_i = 0.0
                    for k in range(10):
                        acc_i += Kinv[c, i, k] * rt[k]
                    u0[c, i] = acc_i
            # ---- rail with the current contact forces as first guess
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
                if not factor_forward(pk, Vp[0], ap[0], p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x):
                    status = 2
                    break
                _back(fac, x)
            if scheme == 1 and (not have_cols or (step - 1) % refresh == 0):
                for k in range(nw):
                    col = xcol[k]
                    for i in range(ndof):
                        col[i] = 0.0
                    for q in range(4):
                        col[dofw[k] + q] = -Nw[k, q]
                    resolve(fac, col, col)
                for j in range(nw):
                    for k in range(nw):
                        g = 0.0
                        for q in range(4):
                            g -= Nw[j, q] * xcol[k, dofw[j] + q]
                        Gr[j, k] = g
                have_cols = True
            # ---- contact iteration
            converged = False
            its = 0
            while its < max_iter:
                its += 1
                dmax = 0.0
                for j in range(nw):
                    y = 0.0
                    for q in range(4):
                        y += Nw[j, q] * x[dofw[j] + q]
                    yr[j] = y
                    c = wheel_car[j]
                    uw = u0[c, 6 + j - 4 * c]
                    for q in range(4):
                        uw += Kinv[c, 6 + j - 4 * c, 6 + q] * F[4 * c + q]
                    d = y + yt[j] - uw
                    Fk[j] = contact_force(law, Kc[j], d)
                    R[j] = F[j] - Fk[j]
                    dmax = max(dmax, abs(R[j]))
                    if scheme == 1:
                        kc = contact_stiffness(law, Kc[j], d)
                        for k in range(nw):
                            gw = Kinv[c, 6 + j - 4 * c, 6 + k - 4 * c] if wheel_car[k] == c else 0.0
                            Jm[j, k] = kc * (Gr[j, k] + gw)
                        Jm[j, j] += 1.0
                if dmax <= tol * fref:
                    converged = True
                    break
                if scheme == 1:
                    _solve_small(Jm, R, nw)
                    for j in range(nw):
                        F[j] = max(F[j] - R[j], 0.0)
                else:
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
                status = 3
            for c in range(nc):
                for i in range(10):
                    acc_i = u0[c, i]
                    for q in range(4):
                        acc_i += Kinv[c, i, 6 + q] * F[4 * c + q]
                    unew[c, i] = acc_i
            # ---- longitudinal motion (implicit): speeds, spins, adhesion, couplers
            if settle:
                for c in range(nc):
                    Vn[c] = v0
                for j in range(nw):
                    omn[j] = v0 / Rw[j]
                    fan[j] = 0.0
                for c in range(ncp):
                    Pn[c] = 0.0
            else:
                for c in range(nc):
                    Vn[c] = Vp[c]
                for it in range(100):
                    long_it_total += 1
                    for c in range(ncp):
                        dl = (s[c + 1] + 0.5 * dt * (V[c + 1] + Vn[c + 1])) - (s[c] + 0.5 * dt * (V[c] + Vn[c]))
                        Pn[c] = coupler_force(cpl[c, 0], cpl[c, 1], cpl[c, 2], cpl[c, 3] > 0.5, dl, Vn[c + 1] - Vn[c])
                    for c in range(nc):
                        fsum[c] = 0.0
                    for j in range(nw):
                        c = wheel_car[j]
                        Vc = max(Vn[c], 1.0e-6)
                        start = omn[j] if it > 0 else om[j]
                        omj, fj = _spin(Jw[j], Rw[j], Tb[j], dt, om[j], start, F[j], Vc, kA, kS, mu0, A, B, kappa[j])
                        omn[j] = omj
                        fan[j] = fj
                        fsum[c] += fj
                    dv = 0.0
                    for c in range(nc):
                        fr = mass[c] * (res[0] + res[1] * Vn[c] + res[2] * Vn[c] * Vn[c])
                        pnet = 0.0
                        if c > 0:
                            pnet -= Pn[c - 1]
                        if c < ncp:
                            pnet += Pn[c]
                        vnew = V[c] + dt / mass[c] * (pnet - fsum[c] - fr)
                        dv = max(dv, abs(vnew - Vn[c]))
                        Vn[c] = vnew
                    if dv <= 1.0e-11 * max(v0, 1.0):
                        break
            for c in range(nc):
                Vp[c] = Vn[c]
                ap[c] = (Vn[c] - V[c]) / dt
            if ps + 1 < passes:
                for c in range(ncp):
                    Pc[c] = Pn[c]
                for j in range(nw):
                    fa[j] = fan[j]
        if status == 2:
            continue
        # ---- accept the step
        bad = False
        for c in range(nc):
            for i in range(10):
                acc_i = a0 * (unew[c, i] - u[c, i]) - a2 * ud[c, i] - a3 * udd[c, i]
                ud[c, i] += dt * ((1.0 - gamma) * udd[c, i] + gamma * acc_i)
                udd[c, i] = acc_i
                u[c, i] = unew[c, i]
                if not (abs(u[c, i]) < 10.0):
                    bad = True
        if newmark_update(z, zd, zdd, x, dt, gamma, a0, a2, a3, 1.0):
            bad = True
        halted = not settle
        for c in range(nc):
            s[c] += 0.5 * dt * (V[c] + Vn[c])
            acc[c] = (Vn[c] - V[c]) / dt
            V[c] = Vn[c]
            if V[c] > stop_speed:
                halted = False
        for j in range(nw):
            om[j] = omn[j]
            fa[j] = fan[j]
        for c in range(ncp):
            Pc[c] = Pn[c]
        if step > n_settle:
            contact_stats(F, fstat)
        if bad or not math.isfinite(V[0]):
            status = 2
        elif halted and status == 0:
            status = 1
    info[0] = total_it
    info[1] = worst_it
    info[2] = long_it_total
    return n_rec, step, status
