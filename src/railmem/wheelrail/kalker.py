"""Kalker's creepage coefficient c11 of linear rolling-contact theory (thesis Eq. 5.21).

The table is Kalker's (1967 thesis; J.J. Kalker, *Three-dimensional elastic bodies in rolling contact*,
1990, Table E.3), as given to the project in shared/data/kalker_c11_c22.csv (a test checks the copy below
against that file). ``g`` is the ratio of the contact ellipse's semi-axes, a in the rolling direction:
case "a/b" (a <= b) tabulates g = a/b, case "b/a" (a >= b) tabulates g = b/a. Values at a Poisson ratio
between the tabulated 0, 0.25, 0.5 are interpolated linearly in nu, and in g.
"""

from __future__ import annotations

import numpy as np

__all__ = ["c11", "KALKER_NU", "KALKER_G", "KALKER_C11_AB", "KALKER_C11_BA"]

KALKER_NU = np.array([0.0, 0.25, 0.5])
KALKER_G = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
#: C11 for a <= b, rows g = a/b, columns nu = 0, 0.25, 0.5
KALKER_C11_AB = np.array([
    [2.51, 3.31, 4.85], [2.59, 3.37, 4.81], [2.68, 3.44, 4.80], [2.78, 3.53, 4.82], [2.88, 3.62, 4.83],
    [2.98, 3.72, 4.91], [3.09, 3.81, 4.97], [3.19, 3.91, 5.05], [3.29, 4.01, 5.12], [3.40, 4.12, 5.20],
])
#: C11 for a >= b, rows g = b/a
KALKER_C11_BA = np.array([
    [10.7, 11.7, 12.9], [6.96, 7.78, 8.82], [5.57, 6.34, 7.34], [4.84, 5.57, 6.57], [4.37, 5.10, 6.11],
    [4.06, 4.78, 5.80], [3.82, 4.54, 5.58], [3.65, 4.36, 5.42], [3.51, 4.22, 5.30], [3.40, 4.12, 5.20],
])


def c11(a: float, b: float, nu: float) -> float:
    """c11 [-] for an ellipse with semi-axes a (rolling direction) and b [m], Poisson ratio nu in [0, 0.5]."""
    if not (a > 0 and b > 0 and 0.0 <= nu <= 0.5):
        raise ValueError(f"c11: needs a, b > 0 and 0 <= nu <= 0.5 (got a={a}, b={b}, nu={nu})")
    table, g = (KALKER_C11_AB, a / b) if a <= b else (KALKER_C11_BA, b / a)
    if g < KALKER_G[0]:
        raise ValueError(f"c11: semi-axis ratio {g:.3g} is below Kalker's table (0.1)")
    by_nu = np.array([np.interp(nu, KALKER_NU, row) for row in table])
    return float(np.interp(g, KALKER_G, by_nu))
