"""Braking distance against the braking torque
=============================================

Runs the single railcar at a few torques in parallel (every core) and prints braking time, distance and the
wheels that slide: below the optimal torque (about 10 kN m) no wheel slides and the distance falls with the
torque; beyond it sliding wheels lengthen it (thesis Fig. 5.7).
"""

import sys

import railmem
from railmem.studies._runner import run_many

torques = [float(t) for t in sys.argv[1:]] or [6e3, 9e3, 10e3, 11e3, 14e3]
base = railmem.load_scenario(None, ["output.snapshot_times=[]", "output.every=100"])
cases = [railmem.replace_path(base, "motion.braking_torque", t) for t in torques]
for t, r in zip(torques, run_many(cases), strict=True):
    s = r.summary
    sliding = [w["position"] for w in s["wheels"] if w["sliding_onset_s"] is not None]
    print(f"{t / 1e3:5.1f} kN m: {s['braking_time_s']:6.2f} s, {s['braking_distance_m']:7.1f} m, sliding {sliding}")
