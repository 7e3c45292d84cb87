"""Analytical reference solutions for a beam on a damped two-parameter foundation.

Sign convention: deflection ``y`` is positive UPWARD and a load ``F > 0``
pushes DOWN, so the governing equation is (thesis Eq. 2.12)

    EI y_xxxx + phi EI y_xxxxt - lam y_xxt - k_sm y_xx + m y_tt + alpha y_t + k y
        = -F delta(x - s(t)).

With ``r = x - s(t)`` and constant speed ``v`` the steady state solves

    EI y'''' - phi EI v y''''' + lam v y''' + (m v^2 - k_sm) y'' - alpha v y' + k y
        = -F delta(r).

Using ``y(r) = 1/(2 pi) int Y(xi) exp(i xi r) dxi`` (so ``d/dr -> i xi``) gives
``Y = -F / D(xi)`` with

    D(xi) = EI xi^4 + (k_sm - m v^2) xi^2 + k - i (phi EI v xi^5 + lam v xi^3 + alpha v xi).
"""

import numpy as np

__all__ = [
    "characteristic_roots", "critical_speed", "infinite_beam_steady_state",
    "modal_steady_state", "pasternak_static", "winkler_static",
]

_REAL_AXIS_TOL = 1e-7  # |Im xi| / |xi| below this counts as a root on the real axis
_SIMPLE_ROOT_TOL = 1e-6  # relative root separation below this counts as a repeated root


def _load_group(loads, offsets):
    loads = np.atleast_1d(np.asarray(loads, dtype=float))
    offsets = np.atleast_1d(np.asarray(offsets, dtype=float))
    if loads.ndim != 1 or loads.shape != offsets.shape:
        raise ValueError("loads and offsets must be 1-D sequences of equal length")
    return loads, offsets


def _as_output(values, like):
    return values[()] if np.ndim(like) == 0 else values


def critical_speed(*, EI, m, k, k_sm=0.0):
    """Critical speed of the undamped beam on a Pasternak foundation.

    ``v_cr = sqrt((2 sqrt(k EI) + k_sm) / m)``: the minimum phase speed
    ``(EI xi^2 + k_sm + k / xi^2) / m`` of free bending waves, reached at
    ``xi_cr = (k / EI)**0.25``. It is the speed at which ``D(xi)`` of the module
    docstring (undamped) first acquires real roots.

    Parameters
    ----------
    EI, m, k : float
        Flexural rigidity [N m^2], mass per length [kg/m], Winkler modulus [N/m^2].
    k_sm : float, optional
        Shear-layer (Pasternak) modulus [N].

    Returns
    -------
    float
        Critical speed [m/s].
    """
    return float(np.sqrt((2.0 * np.sqrt(k * EI) + k_sm) / m))


def _polynomial(EI, m, k, k_sm, alpha, lam, phi, speed):
    v = speed
    coeffs = [EI, -1j * lam * v, k_sm - m * v**2, -1j * alpha * v, k + 0j]
    if phi * v != 0.0:
        coeffs.insert(0, -1j * phi * EI * v)
    return np.asarray(coeffs, dtype=complex)


def characteristic_roots(*, EI, m, k, k_sm=0.0, alpha=0.0, lam=0.0, phi=0.0, speed=0.0):
    """Roots ``xi_k`` [1/m] of the moving-frame symbol ``D(xi)`` (module docstring).

    Degree 5 if ``phi * speed != 0`` else 4. Roots come from :func:`numpy.roots`
    and are polished by one Newton step. Parameters as in
    :func:`infinite_beam_steady_state`.

    Returns
    -------
    roots : ndarray of complex
        The roots of ``D``.
    coeffs : ndarray of complex
        Polynomial coefficients of ``D``, highest power first.
    """
    if EI <= 0.0 or k <= 0.0:
        raise ValueError("EI and k must be positive")
    coeffs = _polynomial(EI, m, k, k_sm, alpha, lam, phi, speed)
    roots = np.roots(coeffs)
    dcoeffs = np.polyder(coeffs)
    roots = roots - np.polyval(coeffs, roots) / np.polyval(dcoeffs, roots)
    return roots, coeffs


def infinite_beam_steady_state(
    r, *, EI, m, k, k_sm=0.0, alpha=0.0, lam=0.0, phi=0.0, speed=0.0,
    loads=(1.0,), offsets=(0.0,), derivative=0,
):
    """Exact steady state of the infinite beam under a moving group of point loads.

    Solves the moving-frame form of Eq. (2.12) (module docstring) by the residue
    theorem. For ``r >= 0`` the contour is closed in the upper half plane,
    ``y = -F i sum_{Im xi_k > 0} exp(i xi_k r) / D'(xi_k)``; for ``r < 0`` in the
    lower half plane, ``y = +F i sum_{Im xi_k < 0} exp(i xi_k r) / D'(xi_k)``.
    Both agree at ``r = 0`` (``y`` is continuous). Loads are superposed.

    Parameters
    ----------
    r : array_like
        Moving coordinate ``r = x - s(t)`` [m].
    EI : float
        Flexural rigidity [N m^2].
    m : float
        Mass per unit length [kg/m].
    k : float
        Winkler modulus [N/m^2].
    k_sm : float, optional
        Shear-layer modulus [N].
    alpha : float, optional
        Viscous (Winkler) damping [N s/m^2].
    lam : float, optional
        Shear-layer damping [N s].
    phi : float, optional
        Kelvin-Voigt (internal) rail damping [s].
    speed : float, optional
        Constant load speed ``v = s'`` [m/s]; may be negative.
    loads : sequence of float, optional
        Load magnitudes ``F_i`` [N], positive downward.
    offsets : sequence of float, optional
        Load positions ``r_i`` in the moving frame [m].
    derivative : int, optional
        Order ``n`` of ``d^n y / dr^n`` to return (0 = deflection). Exact for
        every ``n``; at ``r_i`` the one-sided (``r >= r_i``) value is returned.

    Returns
    -------
    ndarray or float
        ``d^n y / dr^n`` [m^(1-n)], upward positive, same shape as ``r``.

    Raises
    ------
    ValueError
        If a root of ``D`` lies on the real axis (undamped at or above
        :func:`critical_speed`: no unique steady state) or roots are repeated.
    """
    loads, offsets = _load_group(loads, offsets)
    undamped = alpha == 0.0 and lam == 0.0 and (phi == 0.0)
    v_cr = critical_speed(EI=EI, m=m, k=k, k_sm=k_sm) if m > 0 else np.inf
    if undamped and abs(speed) >= v_cr:
        raise ValueError(
            f"undamped beam at |speed| = {abs(speed):.6g} m/s >= critical speed "
            f"{v_cr:.6g} m/s: roots on the real axis, no unique steady state"
        )
    roots, coeffs = characteristic_roots(
        EI=EI, m=m, k=k, k_sm=k_sm, alpha=alpha, lam=lam, phi=phi, speed=speed
    )
    size = np.abs(roots)
    if np.any(np.abs(roots.imag) <= _REAL_AXIS_TOL * size):
        raise ValueError(
            "a root of D(xi) lies on the real axis (undamped at or above the "
            "critical speed): no unique steady state"
        )
    sep = np.abs(roots[:, None] - roots[None, :])
    np.fill_diagonal(sep, np.inf)
    if np.any(sep <= _SIMPLE_ROOT_TOL * np.maximum(size[:, None], size[None, :])):
        raise ValueError(
            "repeated roots of D(xi) (e.g. k_sm**2 == 4 k EI at zero speed): "
            "the simple-pole residue formula does not apply"
        )
    weights = (1j * roots) ** derivative / np.polyval(np.polyder(coeffs), roots)
    up = roots.imag > 0.0
    r_arr = np.asarray(r, dtype=float)
    flat = r_arr.reshape(-1)
    out = np.zeros(flat.shape, dtype=complex)
    for F, off in zip(loads, offsets):
        d = flat - off
        ahead = d >= 0.0
        for mask, sel, sign in ((ahead, up, -1j), (~ahead, ~up, 1j)):
            phase = np.exp(1j * np.multiply.outer(d[mask], roots[sel]))
            out[mask] += sign * F * (phase @ weights[sel])
    return _as_output(out.real.reshape(r_arr.shape), r)


def winkler_static(r, *, load, EI, k):
    """Hetényi's static point-load solution on a Winkler foundation.

    ``y = -P beta / (2 k) exp(-beta |r|) (cos(beta r) + sin(beta |r|))`` with
    ``beta = (k / (4 EI))**0.25``; solves ``EI y'''' + k y = -P delta(r)``
    (Eq. 2.12 with ``k_sm = 0`` and no motion).

    Parameters
    ----------
    r : array_like
        Distance from the load [m].
    load : float
        Point load ``P`` [N], positive downward.
    EI : float
        Flexural rigidity [N m^2].
    k : float
        Winkler modulus [N/m^2].

    Returns
    -------
    ndarray or float
        Deflection [m], positive upward (negative under a downward load).
    """
    a = np.abs(np.asarray(r, dtype=float))
    beta = (k / (4.0 * EI)) ** 0.25
    y = -load * beta / (2.0 * k) * np.exp(-beta * a) * (np.cos(beta * a) + np.sin(beta * a))
    return _as_output(y, r)


def pasternak_static(r, *, load, EI, k, k_sm):
    """Static point load on a beam on a Pasternak foundation (real closed form).

    Solves ``EI y'''' - k_sm y'' + k y = -P delta(r)`` (Eq. 2.12, static). The
    decaying exponents ``exp(mu |r|)`` satisfy ``EI mu^4 - k_sm mu^2 + k = 0``,
    i.e. ``mu = -a +- i b`` with ``w2 = sqrt(k / EI)``,
    ``a = sqrt(w2 / 2 + k_sm / (4 EI))``, ``b**2 = w2 / 2 - k_sm / (4 EI)``.
    Imposing ``y'(0) = 0`` and ``EI [y''']_0 = -P`` gives

    * ``k_sm**2 <= 4 k EI`` (oscillatory decay):
      ``y = -P / (4 sqrt(k EI)) exp(-a|r|) (cos(b r) / a + sin(b|r|) / b)``;
    * ``k_sm**2 > 4 k EI`` (overdamped, ``c = sqrt(-b**2)``):
      ``y = -P / (4 sqrt(k EI)) exp(-a|r|) (cosh(c r) / a + sinh(c|r|) / c)``.

    Both reduce to ``-P (1 + a|r|) exp(-a|r|) / (4 sqrt(k EI) a)`` at
    ``k_sm**2 = 4 k EI``, and to :func:`winkler_static` at ``k_sm = 0``.

    Parameters
    ----------
    r : array_like
        Distance from the load [m].
    load : float
        Point load ``P`` [N], positive downward.
    EI : float
        Flexural rigidity [N m^2].
    k : float
        Winkler modulus [N/m^2].
    k_sm : float
        Shear-layer modulus [N], ``>= 0``.

    Returns
    -------
    ndarray or float
        Deflection [m], positive upward.
    """
    x = np.abs(np.asarray(r, dtype=float))
    w2 = np.sqrt(k / EI)
    a = np.sqrt(0.5 * w2 + k_sm / (4.0 * EI))
    b2 = 0.5 * w2 - k_sm / (4.0 * EI)
    scale = -load / (4.0 * np.sqrt(k * EI))
    if b2 >= 0.0:
        b = np.sqrt(b2)
        shape = np.exp(-a * x) * (np.cos(b * x) / a + x * np.sinc(b * x / np.pi))
    else:
        c = np.sqrt(-b2)
        slow, fast = np.exp(-(a - c) * x), np.exp(-(a + c) * x)
        shape = 0.5 * (slow + fast) / a - slow * np.expm1(-2.0 * c * x) / (2.0 * c)
    return _as_output(scale * shape, r)


def modal_steady_state(
    x, *, s, length, n_modes, EI, m, k, k_sm=0.0, alpha=0.0, lam=0.0, phi=0.0,
    speed, acceleration=0.0, loads=(1.0,), offsets=(0.0,),
):
    """Modal (Galerkin) steady state of a simply supported beam, Eqs. (3.26)-(3.29).

    ``y = sum_i (A_i sin(i pi s / L) + B_i cos(i pi s / L)) sin(i pi x / L)``,
    with, per mode and writing ``w_i = i pi / L``, ``Om = w_i s'``,
    ``Om_dot = w_i s''`` and ``c_i``, ``d_i`` of Eq. (3.27),

        [[d_i - Om^2, -(Om_dot + c_i Om)],   [A_i,    [-2 F / (m L),
         [Om_dot + c_i Om, d_i - Om^2]]   @   B_i]  =   0].

    Derived by substituting the ansatz with constant ``A_i, B_i`` into Eq. (3.27)
    and matching the ``sin`` / ``cos`` terms; this reproduces the printed matrix
    of Eq. (3.29). Differences from the printed form: Eq. (3.28) is the total
    deflection ``y`` (the thesis labels it ``y_i``); the homogeneous transient is
    dropped; and for ``acceleration != 0`` the result is quasi-steady only, since
    ``A_i, B_i`` then vary with ``s'(t)`` and their time derivatives are
    neglected (exact for constant speed). Load ``j`` sits at ``s + offsets[j]``;
    loads are superposed.

    Parameters
    ----------
    x : array_like
        Fixed-frame coordinate, ``0 <= x <= L`` [m].
    s : float
        Travel distance of the moving-frame origin [m].
    length : float
        Span ``L`` [m].
    n_modes : int
        Number of sine modes retained.
    EI, m, k, k_sm, alpha, lam, phi : float
        As in :func:`infinite_beam_steady_state` [N m^2, kg/m, N/m^2, N,
        N s/m^2, N s, s].
    speed : float
        Load speed ``s'`` [m/s].
    acceleration : float, optional
        Load acceleration ``s''`` [m/s^2].
    loads : sequence of float, optional
        Load magnitudes [N], positive downward.
    offsets : sequence of float, optional
        Load positions relative to ``s`` [m].

    Returns
    -------
    ndarray or float
        Deflection [m], positive upward, same shape as ``x``.
    """
    loads, offsets = _load_group(loads, offsets)
    if m <= 0.0 or length <= 0.0 or n_modes < 1:
        raise ValueError("m and length must be positive and n_modes >= 1")
    w = np.arange(1, int(n_modes) + 1) * np.pi / length
    c = (alpha + phi * EI * w**4 + lam * w**2) / m
    d = (k + EI * w**4 + k_sm * w**2) / m
    p = d - (w * speed) ** 2
    q = w * acceleration + c * w * speed
    det = p**2 + q**2
    if np.any(det == 0.0):
        raise ValueError("modal system (3.29) is singular (undamped resonance)")
    theta = np.multiply.outer(s + offsets, w)
    force = -2.0 * loads / (m * length)
    # A_i = p f / det, B_i = -q f / det; generalized coordinate of each mode
    coord = (force[:, None] * (p * np.sin(theta) - q * np.cos(theta))).sum(0) / det
    x_arr = np.asarray(x, dtype=float)
    y = np.sin(np.multiply.outer(x_arr.reshape(-1), w)) @ coord
    return _as_output(y.reshape(x_arr.shape), x)
