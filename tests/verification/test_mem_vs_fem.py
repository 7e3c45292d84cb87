"""MEM against the fixed-frame FEM for loads whose speed changes (thesis section 3.6, Fig. 3.2b; the heavy
beam of section 4.4, Lei and Wang 2013, on a soft foundation, braked through its critical speed).

The FEM is the reference: fixed mesh, constant matrices, the load spread through the shape functions, so
no moving-frame term at all. Its own accuracy is checked first against the exact steady state.
"""

import numpy as np
import pytest

from railmem.longitudinal.profiles import Phase, phase_table
from railmem.solver.analytical import infinite_beam_steady_state
from railmem.solver.fem import fem_mesh, run_fem_moving_loads
from railmem.solver.mem import TimeGrid, run_mem_moving_loads, sample
from railmem.track.foundation import Track
from railmem.track.mesh import Mesh, graded_mesh

F = 1.0e3
DT = 5e-4  # thesis section 3.6
TABLE_3_1 = Track()
HEAVY = Track(
    bending_stiffness=6.12e6, mass=3675.0, foundation_stiffness=4.27e5, shear_stiffness=0.0, damping_ratio=0.1
)


def moving_mesh(back: float, front: float, fine: float = 0.25, coarse: float = 1.0) -> Mesh:
    return graded_mesh(front=front, back=back, fine_size=fine, coarse_size=coarse, fine_from=-5.0, fine_to=5.0)


def r_between(back: float, front: float, n: int) -> np.ndarray:
    """n points on [back, front], the two ends moved 1 nm inwards (mesh ends carry rounding)."""
    r = np.linspace(back, front, n)
    r[0] += 1e-9
    r[-1] -= 1e-9
    return r


def run_pair(track: Track, mesh: Mesh, table: np.ndarray, grid: TimeGrid, r: np.ndarray, *, fem_h: float,
             fem_pad: float, piecewise: bool = False):
    """(MEM history, MEM profile at the snapshot, FEM history) on the same points r of the moving frame."""
    c = track.constants()
    loads = dict(forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid)
    hm = run_mem_moving_loads(c, mesh, piecewise=piecewise, **loads)
    assert hm.status.value == "end_time"
    fm = fem_mesh(table, grid, back=float(mesh.x[0]), front=float(mesh.x[-1]), element_size=fem_h, pad=fem_pad)
    hf = run_fem_moving_loads(c, fm, r_out=r, **loads)
    assert hf.status.value == "end_time"
    return hm, sample(mesh, hm.extra["snapshot_dofs"][-1], r), hf


# ----------------------------------------------------------------- the reference's own accuracy
def test_fem_at_constant_speed_equals_exact_steady_state():
    """FEM (0.25 m, Table 3.1) at a constant 70 m/s started from the moving steady state.

    Profile at 0.5 s vs the residue solution: 1.7e-5 of the peak (measured). Deflection under the load
    over the run: should be steady up to the FEM's error for a load between two nodes, 3.3e-4 of the
    peak; measured 7.9e-3 with the current src, a decaying 65 Hz transient, because the FEM starts
    with zero velocity and acceleration (see the report: initial_acceleration / fem.py's projection).
    Bounds: profile 1e-4, history 1e-3.
    """
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=0.0),))
    grid = TimeGrid.build(dt=DT, settle=0.0, duration=0.5, every=1, snapshot_times=[0.5])
    c = TABLE_3_1.constants()
    kw = dict(EI=c.EI, m=c.m, k=c.k, k_sm=c.k_sm, alpha=c.alpha, lam=c.lam, phi=c.phi, speed=70.0, loads=(F,))
    r = r_between(-29.0, 19.0, 481)
    fm = fem_mesh(table, grid, back=-30.0, front=20.0, element_size=0.25)
    h = run_fem_moving_loads(c, fm, forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid, r_out=r)
    ref = infinite_beam_steady_state(r, **kw)
    peak = np.abs(ref).max()
    assert np.abs(h.snapshots[-1] - ref).max() < 1e-4 * peak
    y0 = infinite_beam_steady_state(0.0, **kw)
    assert np.abs(h.rail_at_load[0] - y0).max() < 1e-3 * peak


# ----------------------------------------------------------------- (a) thesis Fig. 3.2b
@pytest.fixture(scope="module")
def fig_3_2b():
    """70 m/s, braking at 2 m/s^2 from t = 0; MEM 50 m (20 m ahead), FEM 0.25 m over the MEM's extents."""
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=-2.0),))
    grid = TimeGrid.build(dt=DT, settle=0.0, duration=1.0, every=1, snapshot_times=[1.0])
    mesh = moving_mesh(-30.0, 20.0)
    r = r_between(-30.0, 20.0, 501)
    return run_pair(TABLE_3_1, mesh, table, grid, r, fem_h=0.25, fem_pad=0.0)


def test_fig_3_2b_profiles_after_one_second(fig_3_2b):
    """Profiles 1 s after braking starts: MEM vs FEM differ by 1.2e-5 of the peak (measured), i.e. the
    two discretisation errors (~1e-5 each, see test_static_and_steady.py and the test above). Bound 1e-4;
    the required 2 % is 200x looser."""
    hm, ym, hf = fig_3_2b
    yf = hf.snapshots[-1]
    assert hf.travel[0, -1] == pytest.approx(70.0 - 1.0)  # s(1 s) = 70 t - t^2
    assert hm.speed[0, -1] == pytest.approx(68.0)
    assert np.abs(ym - yf).max() < 1e-4 * np.abs(yf).max()


def test_fig_3_2b_history_under_the_load(fig_3_2b):
    """Deflection under the load over the whole second. Measured: 7.9e-3 of the peak with the current src,
    all of it in the first 0.05 s (the FEM's start transient, as above); after 0.5 s 3.2e-4, the FEM's
    load-between-nodes error. With the initial velocity and acceleration fixed the whole history agrees
    to 3.2e-4 (measured with a patched src). Bound 1e-3."""
    hm, _, hf = fig_3_2b
    ym, yf = hm.rail_at_load[0], hf.rail_at_load[0]
    assert ym.shape == yf.shape
    peak = np.abs(yf).max()
    assert np.abs(ym - yf)[hm.time > 0.5].max() < 1e-3 * peak
    assert np.abs(ym - yf).max() < 1e-3 * peak


# ----------------------------------------------------------------- (b) heavy beam through its critical speed
BACK, FRONT = -80.0, 40.0  # 120 m: the wave ahead needs ~40 m (front 20 m: 1 % errors at the load)
WINDOW = -60.0  # compared on r >= -60 m; see test_heavy_beam_clamped_back_end_cuts_the_wake


@pytest.fixture(scope="module")
def heavy_braking():
    """m = 3675 kg/m on k = 4.27e5 N/m^2 (v_cr = 29.7 m/s), 70 m/s braking at 10 m/s^2; t = 4 s: 30 m/s."""
    table = phase_table(70.0, (Phase(duration=100.0, acceleration=-10.0),))
    grid = TimeGrid.build(dt=DT, settle=0.0, duration=4.0, every=10, snapshot_times=[4.0])
    r = r_between(BACK, FRONT, 1201)
    c = HEAVY.constants()
    loads = dict(forces=np.array([F]), offsets=np.array([0.0]), table=table, grid=grid)

    def mem(mesh, piecewise=False):
        h = run_mem_moving_loads(c, mesh, piecewise=piecewise, **loads)
        assert h.status.value == "end_time"
        return h, sample(mesh, h.extra["snapshot_dofs"][-1], r)

    mesh = moving_mesh(BACK, FRONT)
    hm, ym = mem(mesh)
    _, yp = mem(mesh, piecewise=True)
    _, yfine = mem(moving_mesh(BACK, FRONT, fine=0.125, coarse=0.5))
    # FEM padded by 40 m so that its own ends stay away (pad 0 changes it by 4.9e-4 of the peak)
    fm = fem_mesh(table, grid, back=BACK, front=FRONT, element_size=0.25, pad=40.0)
    hf = run_fem_moving_loads(c, fm, r_out=r, **loads)
    assert hf.status.value == "end_time"
    assert hm.speed[0, -1] == pytest.approx(30.0)
    return r, ym, yp, yfine, hf.snapshots[-1]


def test_heavy_beam_mem_matches_fem(heavy_braking):
    """MEM vs FEM at 4 s (30 m/s, just above v_cr = 29.66 m/s), r in [-60, 40] m.

    Measured: 1.4e-3 of the peak (0.14 %); the finer MEM (0.125-0.5 m) gives 1.4e-3 too, and the two MEMs
    agree to 1.6e-4: what is left is the truncation of the moving domain, not the mesh. The FEM itself
    moves by < 2e-5 with dt halved and < 1e-5 with 0.125 m elements (measured once, too slow to keep).
    Bound 5e-3, inside the required 2 %.
    """
    r, ym, _, yfine, yf = heavy_braking
    peak = np.abs(yf).max()
    w = r >= WINDOW
    assert np.abs(ym - yf)[w].max() < 5e-3 * peak
    assert np.abs(yfine - yf)[w].max() < 5e-3 * peak
    assert np.abs(yfine - ym)[w].max() < 5e-4 * peak


def test_heavy_beam_piecewise_method_is_clearly_worse(heavy_braking):
    """Koh et al.'s piecewise method (no s'' term) on the same mesh and window: 3.9 % of the peak from the
    FEM against the MEM's 0.14 % (measured; 27x). Asserted: > 2 % and > 3x the MEM's error."""
    r, ym, yp, _, yf = heavy_braking
    peak = np.abs(yf).max()
    w = r >= WINDOW
    err_mem = np.abs(ym - yf)[w].max() / peak
    err_pw = np.abs(yp - yf)[w].max() / peak
    assert err_pw > 0.02
    assert err_pw > 3.0 * err_mem


def test_heavy_beam_clamped_back_end_cuts_the_wake(heavy_braking):
    """Why the window stops 20 m short of the back end: near v_cr the wake decays over ~v/(xi omega)
    = 30-45 m, so 80 m behind the load the FEM still has 1.6 % of the peak, which the clamped end
    forces to 0. Over the whole 120 m the MEM is 2.6 % from the FEM (measured), all of it within 20 m
    of the back end; no split of 120 m tried (back -70 ... -110 m) was under 2.5 % over the whole domain.
    """
    r, ym, _, _, yf = heavy_braking
    peak = np.abs(yf).max()
    near_end = r < WINDOW
    assert np.abs(yf[0]) > 0.01 * peak  # the wake is still there at the back end
    assert abs(ym[0]) < 1e-6 * peak  # the MEM's clamped end
    err = np.abs(ym - yf)
    assert err.argmax() in np.flatnonzero(near_end)
    assert err[~near_end].max() < 0.2 * err[near_end].max()
