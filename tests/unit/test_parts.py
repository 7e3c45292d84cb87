"""The MEM matrix parts (track/parts.py, track/hermite.py) and the block-banded LU (solver/_banded.py).

The references are built here independently: the textbook Hermite beam element matrices written out by
hand, a dense assembly loop, the interface terms of the internal damping written from their definition,
and scipy / numpy pivoted dense and banded solvers.
"""

import numpy as np
import pytest
import scipy.linalg

from railmem.solver._banded import factor, factor_solve, matvec_add, new_factors
from railmem.solver._track import factor_solve_step, new_workspace, pack_parts
from railmem.solver.mem import end_constraints, stack_parts
from railmem.solver.newmark import Newmark
from railmem.track.foundation import Track, TrackConstants
from railmem.track.hermite import element_integrals
from railmem.track.mesh import Mesh, graded_mesh
from railmem.track.parts import assemble_parts, constrain, jump_matrix, to_dense

HEAVY = Track(
    bending_stiffness=6.12e6, mass=3675.0, foundation_stiffness=4.27e5, shear_stiffness=0.0, damping_ratio=0.1
)
# a track with all three damping mechanisms clearly present (phi large, so that its terms are not
# hidden by rounding in the comparisons)
DAMPED = TrackConstants(EI=6.12e6, m=60.21, k=1.0e7, k_sm=8.12e6, alpha=4.9e3, lam=3.0e3, phi=1.0e-3)

# round-off of a sum of O(1e2) terms of size |A|: 1e-12 relative to the largest entry is ~1e4 eps
EXACT = 1e-12


@pytest.fixture(scope="module")
def mesh() -> Mesh:
    """A non-uniform mesh: every element has its own length, so that a wrong per-element scaling shows."""
    rng = np.random.default_rng(20240611)
    return Mesh(np.concatenate(([-3.0], -3.0 + np.cumsum(rng.uniform(0.2, 1.1, 11)))))


# ----------------------------------------------------------------- textbook element matrices
def textbook(L: float) -> dict[str, np.ndarray]:
    """Element integrals of the Hermite cubic written out by hand (Przemieniecki; Koh et al. 2003)."""
    NN = L / 420.0 * np.array(
        [
            [156, 22 * L, 54, -13 * L],
            [22 * L, 4 * L**2, 13 * L, -3 * L**2],
            [54, 13 * L, 156, -22 * L],
            [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
        ]
    )
    N1N1 = 1.0 / (30.0 * L) * np.array(
        [
            [36, 3 * L, -36, 3 * L],
            [3 * L, 4 * L**2, -3 * L, -(L**2)],
            [-36, -3 * L, 36, -3 * L],
            [3 * L, -(L**2), -3 * L, 4 * L**2],
        ]
    )
    N2N2 = 1.0 / L**3 * np.array(
        [
            [12, 6 * L, -12, 6 * L],
            [6 * L, 4 * L**2, -6 * L, 2 * L**2],
            [-12, -6 * L, 12, -6 * L],
            [6 * L, 2 * L**2, -6 * L, 4 * L**2],
        ]
    )
    NN1 = 1.0 / 60.0 * np.array(
        [
            [-30, 6 * L, 30, -6 * L],
            [-6 * L, 0, 6 * L, -(L**2)],
            [-30, -6 * L, 30, 6 * L],
            [6 * L, L**2, -6 * L, 0],
        ]
    )
    N1N2 = 1.0 / L**2 * np.array(
        [
            [0, L, 0, -L],
            [-L, -(L**2) / 2, L, -(L**2) / 2],
            [0, -L, 0, L],
            [L, L**2 / 2, -L, L**2 / 2],
        ]
    )
    # N_rrr is constant and ∫N_rr dr = [N_r]_0^L = (0, -1, 0, 1)
    N2N3 = np.outer([0.0, -1.0, 0.0, 1.0], [12 / L**3, 6 / L**2, -12 / L**3, 6 / L**2])
    return {"NN": NN, "NN1": NN1, "N1N1": N1N1, "N1N2": N1N2, "N2N2": N2N2, "N2N3": N2N3}


def d2(xi: float, L: float) -> np.ndarray:
    """N_rr of the textbook Hermite cubic at local coordinate xi."""
    return np.array([(-6 + 12 * xi) / L**2, (-4 + 6 * xi) / L, (6 - 12 * xi) / L**2, (-2 + 6 * xi) / L])


def dense_assemble(mesh: Mesh, element) -> np.ndarray:
    """Plain dense assembly of element(L) (4x4) over the mesh."""
    n = mesh.n_dof
    A = np.zeros((n, n))
    for e, L in enumerate(mesh.lengths):
        A[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += element(L)
    return A


def dense_jump(mesh: Mesh) -> np.ndarray:
    """J = sum over interior nodes j of a_j (b_j - a_j)^T, from the definition (w'' from behind, upwind)."""
    n = mesh.n_dof
    J = np.zeros((n, n))
    L = mesh.lengths
    for j in range(1, mesh.n_nodes - 1):
        a = np.zeros(n)
        b = np.zeros(n)
        a[2 * j - 2 : 2 * j + 2] = d2(1.0, L[j - 1])  # N_rr at the front end of the element behind node j
        b[2 * j : 2 * j + 4] = d2(0.0, L[j])  # N_rr at the rear end of the element ahead of node j
        J += np.outer(a, b - a)
    return J


def dense_jump_penalty(mesh: Mesh) -> np.ndarray:
    """sum over interior nodes of (b_j - a_j)(b_j - a_j)^T: the squared jump of y'' (symmetric, PSD)."""
    n = mesh.n_dof
    P = np.zeros((n, n))
    L = mesh.lengths
    for j in range(1, mesh.n_nodes - 1):
        g = np.zeros(n)
        g[2 * j - 2 : 2 * j + 2] -= d2(1.0, L[j - 1])
        g[2 * j : 2 * j + 4] += d2(0.0, L[j])
        P += np.outer(g, g)
    return P


def boundary(mesh: Mesh) -> dict[str, np.ndarray]:
    """[N^T N], [N_r^T N_r], [N_rr^T N_rr] evaluated between the two ends of the domain (last minus first)."""
    n = mesh.n_dof
    Bw = np.zeros((n, n))
    Bw[0, 0], Bw[-2, -2] = -1.0, 1.0
    Bt = np.zeros((n, n))
    Bt[1, 1], Bt[-1, -1] = -1.0, 1.0
    first = np.zeros(n)
    last = np.zeros(n)
    first[0:4] = d2(0.0, mesh.lengths[0])
    last[-4:] = d2(1.0, mesh.lengths[-1])
    return {"w": Bw, "theta": Bt, "rr": np.outer(last, last) - np.outer(first, first)}


def rel(A: np.ndarray, B: np.ndarray) -> float:
    return float(np.abs(A - B).max() / np.abs(B).max())


# ----------------------------------------------------------------- element integrals
@pytest.mark.parametrize("L", [0.25, 0.7, 1.3])
def test_element_integrals_equal_textbook(L):
    g = element_integrals(np.array([L]))
    for name, ref in textbook(L).items():
        # hermite.py integrates by 5-point Gauss (exact for these degree <= 6 products): round-off only
        assert np.allclose(getattr(g, name)[0], ref, rtol=0.0, atol=EXACT * np.abs(ref).max()), name


@pytest.mark.parametrize("L", [0.25, 1.3])
def test_element_integrals_boundary_identities(L):
    """Integration by parts on one element: I_ij + I_ji^T = [N^(i)T N^(j)]_0^L, with N^(j) = N^(i)'."""
    g = element_integrals(np.array([L]))
    tol = EXACT * 12 / L**5
    assert np.allclose(g.NN1[0] + g.NN1[0].T, np.diag([-1.0, 0.0, 1.0, 0.0]), atol=EXACT)
    assert np.allclose(g.N1N2[0] + g.N1N2[0].T, np.diag([0.0, -1.0, 0.0, 1.0]), atol=EXACT / L)
    ends = np.outer(d2(1.0, L), d2(1.0, L)) - np.outer(d2(0.0, L), d2(0.0, L))
    assert np.allclose(g.N2N3[0] + g.N2N3[0].T, ends, atol=tol)
    for name in ("NN", "N1N1", "N2N2"):
        M = getattr(g, name)[0]
        assert np.array_equal(M, M.T) or np.allclose(M, M.T, atol=EXACT * np.abs(M).max()), name


def test_element_integrals_scale_with_length():
    """Dimensional scaling: with lengths times c, I_ij -> c^(1-i-j) S I_ij S, S = diag(1, c, 1, c)."""
    L = np.array([0.3, 0.8, 1.7])
    c = 2.5
    S = np.diag([1.0, c, 1.0, c])
    g, gc = element_integrals(L), element_integrals(c * L)
    for name, (i, j) in {"NN": (0, 0), "NN1": (0, 1), "N1N1": (1, 1), "N1N2": (1, 2), "N2N2": (2, 2),
                         "N2N3": (2, 3)}.items():
        ref = c ** (1 - i - j) * S @ getattr(g, name) @ S
        assert rel(getattr(gc, name), ref) < EXACT, name


# ----------------------------------------------------------------- global parts
def test_parts_at_rest_equal_fixed_frame_fem(mesh):
    """At s' = s'' = 0, K, C, M are the fixed-frame FEM matrices of Eq. 2.12 (textbook, dense assembly)."""
    t = DAMPED
    P = assemble_parts(mesh, t)
    M, C, K = (to_dense(X) for X in P.matrices(0.0, 0.0))
    tb = lambda name: dense_assemble(mesh, lambda L: textbook(L)[name])  # noqa: E731
    assert rel(M, t.m * tb("NN")) < EXACT
    assert rel(K, t.EI * tb("N2N2") + t.k_sm * tb("N1N1") + t.k * tb("NN")) < EXACT
    assert rel(C, t.phi * t.EI * tb("N2N2") + t.lam * tb("N1N1") + t.alpha * tb("NN")) < EXACT


def test_rayleigh_damping_matrix_is_a0_M_plus_a1_K(mesh):
    """Eq. 3.6: with the coefficients of Eq. 3.7 the damping matrix at rest is a0 M + a1 K."""
    from railmem.track.foundation import default_rayleigh_frequencies, rayleigh_coefficients

    tr = Track()
    t = tr.constants()
    a0, a1 = rayleigh_coefficients(0.1, *default_rayleigh_frequencies(t.EI, t.m, t.k, t.k_sm))
    P = assemble_parts(mesh, t)
    assert rel(to_dense(P.C0), a0 * to_dense(P.M) + a1 * to_dense(P.K0)) < EXACT


def test_moving_frame_parts_equal_textbook(mesh):
    """The s' and s'' parts, from the textbook element matrices and the interface terms' definition."""
    t = DAMPED
    P = assemble_parts(mesh, t)
    tb = lambda name: dense_assemble(mesh, lambda L: textbook(L)[name])  # noqa: E731
    assert rel(to_dense(P.C1), -2.0 * t.m * tb("NN1")) < EXACT
    assert rel(to_dense(P.K2), -t.m * tb("N1N1")) < EXACT
    assert rel(to_dense(P.K3), -t.m * tb("NN1")) < EXACT
    K1 = -(t.alpha * tb("NN1") + t.lam * tb("N1N2") + t.phi * t.EI * (tb("N2N3") + dense_jump(mesh)))
    assert rel(to_dense(P.K1), K1) < EXACT
    assert rel(to_dense(jump_matrix(mesh)), dense_jump(mesh)) < EXACT
    plain = assemble_parts(mesh, t, upwind_jumps=False)
    K1_plain = -(t.alpha * tb("NN1") + t.lam * tb("N1N2") + t.phi * t.EI * tb("N2N3"))
    assert rel(to_dense(plain.K1), K1_plain) < EXACT


def test_symmetries(mesh):
    """M, C0, K0, K2 symmetric; M and K0 positive definite; C1, K3 antisymmetric up to the end terms."""
    t = DAMPED
    P = assemble_parts(mesh, t)
    B = boundary(mesh)
    for name in ("M", "C0", "K0", "K2"):
        A = to_dense(getattr(P, name))
        assert np.abs(A - A.T).max() <= EXACT * np.abs(A).max(), name
    assert np.linalg.eigvalsh(to_dense(P.M)).min() > 0.0
    assert np.linalg.eigvalsh(to_dense(P.K0)).min() > 0.0
    # C1 = -2 m ∫N^T N_r: interior nodes cancel, the ends leave -2 m diag(-1, 0, ..., 1, 0)
    C1 = to_dense(P.C1)
    assert np.abs(C1 + C1.T - (-2.0 * t.m * B["w"])).max() <= EXACT * np.abs(C1).max()
    K3 = to_dense(P.K3)
    assert np.abs(K3 + K3.T - (-t.m * B["w"])).max() <= EXACT * np.abs(K3).max()


def test_k1_symmetric_part_is_end_terms_plus_upwind_jump_penalty(mesh):
    """What is true of K1 (the s' part of K):

    alpha ∫N^T N_r and lam ∫N_r^T N_rr are antisymmetric up to the end terms, but phi EI ∫N_rr^T N_rrr is
    not (N_rr jumps at the nodes). With the upwind interface terms J the symmetric part becomes

        K1 + K1^T = -(alpha [N^T N] + lam [N_r^T N_r] + phi EI [N_rr^T N_rr])_ends
                    + phi EI sum_j (b_j - a_j)(b_j - a_j)^T,

    a positive semi-definite penalty on the jumps of y'': for s' > 0 the convection term dissipates.
    Without J the interior nodes leave the indefinite sum of (a_j a_j^T - b_j b_j^T) instead.
    """
    t = DAMPED
    B = boundary(mesh)
    ends = -(t.alpha * B["w"] + t.lam * B["theta"] + t.phi * t.EI * B["rr"])
    pen = dense_jump_penalty(mesh)
    K1 = to_dense(assemble_parts(mesh, t).K1)
    scale = np.abs(K1).max()
    assert np.abs(K1 + K1.T - (ends + t.phi * t.EI * pen)).max() <= EXACT * scale
    assert np.linalg.eigvalsh(pen).min() > -EXACT * np.abs(pen).max()
    # without the jumps: the same end terms, but an indefinite interior part
    K1p = to_dense(assemble_parts(mesh, t, upwind_jumps=False).K1)
    interior = K1p + K1p.T - ends
    assert np.abs(interior).max() > 1e-3 * scale  # not antisymmetric
    ev = np.linalg.eigvalsh(interior)
    assert ev.min() < -1e-3 * np.abs(ev).max() and ev.max() > 1e-3 * np.abs(ev).max()
    # with phi = 0, K1 is antisymmetric up to the end terms alone
    t0 = TrackConstants(EI=t.EI, m=t.m, k=t.k, k_sm=t.k_sm, alpha=t.alpha, lam=t.lam, phi=0.0)
    K10 = to_dense(assemble_parts(mesh, t0).K1)
    assert np.abs(K10 + K10.T + t.alpha * B["w"] + t.lam * B["theta"]).max() <= EXACT * np.abs(K10).max()


def test_units_by_dimensional_scaling(mesh):
    """Each part has the units of its place in M z'' + C z' + K z = P.

    Scale the base units (length by cL, time by cT, mass by cM): every coefficient scales by its unit,
    the mesh by cL, s' by cL/cT, s'' by cL/cT^2. Then M must scale like kg, C like kg/s and K like
    kg/s^2 = N/m (= k ∫N^T N), each (w, theta) entry with one more cL per slope index (S = diag(1, cL)).
    A coefficient multiplied into the wrong integral (e.g. phi without EI, or lam with N2N3) fails this.
    """
    cL, cT, cM = 1.7, 2.3, 3.1
    t = DAMPED
    ts = TrackConstants(
        EI=t.EI * cM * cL**3 / cT**2, m=t.m * cM / cL, k=t.k * cM / (cL * cT**2), k_sm=t.k_sm * cM * cL / cT**2,
        alpha=t.alpha * cM / (cL * cT), lam=t.lam * cM * cL / cT, phi=t.phi * cT,
    )
    P, Ps = assemble_parts(mesh, t), assemble_parts(Mesh(cL * mesh.x), ts)
    S = np.diag(np.tile([1.0, cL], mesh.n_nodes))
    kg, per_s, per_v, per_a = cM, 1.0 / cT, cT / cL, cT**2 / cL
    expected = {
        "M": kg, "C0": kg * per_s, "C1": kg * per_s * per_v, "K0": kg * per_s**2,
        "K1": kg * per_s**2 * per_v, "K2": kg * per_s**2 * per_v**2, "K3": kg * per_s**2 * per_a,
    }
    for name, factor_ in expected.items():
        A, As = to_dense(getattr(P, name)), to_dense(getattr(Ps, name))
        assert rel(As, factor_ * S @ A @ S) < 1e-11, name


# ----------------------------------------------------------------- block-banded kernels
def banded_storage(D: np.ndarray, lower: int, upper: int) -> np.ndarray:
    n = D.shape[0]
    ab = np.zeros((lower + upper + 1, n))
    for j in range(n):
        for i in range(max(0, j - upper), min(n, j + lower + 1)):
            ab[upper + i - j, j] = D[i, j]
    return ab


def test_matvec(mesh):
    P = assemble_parts(mesh, DAMPED)
    out = np.ascontiguousarray(P.matrices(120.0, -7.0)[2])
    x = np.random.default_rng(3).standard_normal(mesh.n_dof)
    y = np.ones(mesh.n_dof)
    matvec_add(out, x, y, -2.0)
    assert rel(y, 1.0 - 2.0 * to_dense(out) @ x) < EXACT


def _keff_cases():
    for name in ("table3.1", "heavy"):
        for end in ("clamped", "free"):
            for frac in (0.0, 0.3, 0.6, 0.9):
                for dt in (1e-4, 3e-4, 1e-3):
                    for acc in (0.0, -10.0):
                        yield pytest.param(name, end, frac, dt, acc, id=f"{name}-{end}-{frac}vcr-dt{dt}-a{acc}")


@pytest.fixture(scope="module")
def track_parts():
    out = {}
    for name, tr, ext in (("table3.1", Track(), (20.0, -30.0)), ("heavy", HEAVY, (40.0, -80.0))):
        m = graded_mesh(front=ext[0], back=ext[1], fine_size=0.25, coarse_size=1.0, fine_from=-5, fine_to=5)
        for end in ("clamped", "free"):
            out[name, end] = (tr, m, constrain(assemble_parts(m, tr.constants()), end_constraints(m, end)))
    return out


@pytest.mark.parametrize("name,end,frac,dt,acc", list(_keff_cases()))
def test_block_lu_agrees_with_pivoted_solvers(track_parts, name, end, frac, dt, acc):
    """factor_solve on K_eff = K(v, a) + 4/dt^2 M + 2/dt C(v) (average acceleration) up to 0.9 v_cr.

    Measured: relative difference (max norm) to scipy's banded (pivoted) solver and to numpy's dense LU
    <= 2.1e-14 over all 96 cases (cond(K_eff) <= 1e4 for the free-end matrices, so the backward-stable
    references are themselves good to ~1e-12); the bound 1e-10 is the requirement. The pivot blocks
    D'_i keep det(D'_i) / det(A_ii) in [0.071, 1.17] (measured): far from singular, no pivoting needed;
    0.02 leaves a factor 3.5 of margin.
    """
    tr, m, P = track_parts[name, end]
    v = frac * tr.critical_speed()
    M, C, K = P.matrices(v, acc)
    A = np.ascontiguousarray(K + 4.0 / dt**2 * M + 2.0 / dt * C)
    D = to_dense(A)
    rng = np.random.default_rng(int(1e6 * frac + 1e4 * dt) + 7)
    f = rng.standard_normal(m.n_dof)
    for node, c in end_constraints(m, end):
        f[2 * node + c] = 0.0
    x = np.zeros_like(f)
    F = new_factors(m.n_nodes)
    assert factor_solve(A, F, f, x)
    x_banded = scipy.linalg.solve_banded((3, 5), banded_storage(D, 3, 5), f)
    x_dense = np.linalg.solve(D, f)
    assert rel(x, x_banded) < 1e-10
    assert rel(x, x_dense) < 1e-10
    # the pivots: non-singular, and not much smaller than the diagonal blocks they come from
    assert factor(A, F)
    det_ratio = (1.0 / np.linalg.det(F[1])) / np.linalg.det(A[1])
    assert np.all(np.isfinite(det_ratio))
    assert det_ratio.min() > 0.02, det_ratio.min()


@pytest.mark.parametrize("name", ["table3.1", "heavy"])
@pytest.mark.parametrize("piecewise", [False, True])
def test_fused_track_step_agrees_with_dense_newmark(track_parts, name, piecewise):
    """The MEM hot path (_track.factor_solve_step on pack_parts) is one Newmark step:
    K_eff(v, a) x = P + M (a0 z + a2 z' + a3 z'') + C(v) (a1 z + a4 z' + a5 z''), with the s'' part dropped
    for the piecewise method. Dense reference with numpy; measured: history part 3.3e-16, solution
    2.7e-14 relative (the conditioning of the test above); bound 1e-10. Keeping the s'' part in the
    piecewise case would be off by ~ m |s''| / k = 6e-5 (Table 3.1) and fail.
    """
    tr, m, P = track_parts[name, "clamped"]
    fixed = [2 * n + c for n, c in end_constraints(m, "clamped")]
    rng = np.random.default_rng(11)
    state = [rng.standard_normal(m.n_dof) * s for s in (1e-5, 1e-3, 1e-1)]
    for x_ in state:
        x_[fixed] = 0.0
    p = rng.standard_normal(m.n_dof)
    p[fixed] = 0.0
    for dt in (1e-4, 1e-3):
        a0, a1, a2, a3, a4, a5 = Newmark().constants(dt)
        pk = pack_parts(stack_parts(P), a0, a1, piecewise=piecewise)
        for frac in (0.0, 0.5, 0.9):
            v, acc = frac * tr.critical_speed(), -10.0
            M, C, K = (to_dense(X) for X in P.matrices(v, 0.0 if piecewise else acc))
            z, zd, zdd = state
            h_ref = M @ (a0 * z + a2 * zd + a3 * zdd) + C @ (a1 * z + a4 * zd + a5 * zdd)
            x_ref = np.linalg.solve(K + a0 * M + a1 * C, p + h_ref)
            fac, h = new_workspace(m.n_nodes)
            x = np.zeros(m.n_dof)
            assert factor_solve_step(pk, v, acc, p, z, zd, zdd, a0, a2, a3, a1, a4, a5, fac, h, x)
            assert rel(h, h_ref) < 1e-10
            assert rel(x, x_ref) < 1e-10


def test_block_lu_reports_a_singular_pivot():
    """factor must say so when a pivot block is singular (here: a zero diagonal block), not return junk."""
    m = Mesh(np.linspace(0.0, 2.0, 5))
    A = np.ascontiguousarray(assemble_parts(m, DAMPED).M.copy())
    A[1, 2] = 0.0
    A[0, 2] = 0.0
    A[2, 1] = 0.0
    A[0, 3] = 0.0
    A[2, 2] = 0.0 * A[2, 2]
    F = new_factors(m.n_nodes)
    assert not factor(A, F)
