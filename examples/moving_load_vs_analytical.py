"""Moving load against the analytical solution
=============================================

A 1 kN load at a constant 70 m/s on the Table 3.1 track (thesis Fig. 3.2a): the moving element method's
steady profile against the exact steady state of the infinite beam. Prints the largest difference relative
to the peak deflection.
"""

import numpy as np

import railmem
from railmem.solver.analytical import infinite_beam_steady_state

s = railmem.load_scenario("scenarios/ch3_fig3_2b.toml", ['motion.kind="constant"', "output.snapshot_times=[0.5]",
                                                       "solver.end=0.5"])
res = railmem.run(s)
c = s.track.constants()
r = res.dataset.r.values
exact = infinite_beam_steady_state(r, EI=c.EI, m=c.m, k=c.k, k_sm=c.k_sm, alpha=c.alpha, lam=c.lam, phi=c.phi,
                                   speed=70.0, loads=(1.0e3,))
mem = res.dataset.rail_deflection.isel(snapshot=0).values
err = np.max(np.abs(mem - exact)) / np.max(np.abs(exact))
print(f"peak {np.max(np.abs(exact)) * 1e3:.4f} mm, MEM - exact: {err:.2e} of the peak")
