"""First braking run
=================

The thesis's single railcar (Table 5.1) braked from 70 m/s with 11 kN m on every wheel, dry rail, a 1.5 mm,
4 m irregularity (thesis section 5.6.1, Fig. 5.4). Prints the summary and saves the train speed and the wheels'
angular speeds (the 2nd and 4th wheels lock and slide) to ``first_braking_run.png``.

Units: SI throughout (m, s, N, N m, rad/s).
"""

import sys
from pathlib import Path

import railmem

end = sys.argv[1] if len(sys.argv) > 1 else "halt"  # the tests pass a short duration
scenario = railmem.load_scenario(None, [] if end == "halt" else [f"solver.end={end}"])
result = railmem.run(scenario)
s = result.summary
print(f"braking time {s['braking_time_s']} s, distance {s['braking_distance_m']} m")
for w in s["wheels"]:
    print(f"wheel {w['position']}: DAF {w['daf']:.3f}, sliding from {w['sliding_onset_s']} s")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
result.plot.wheel_angular_speed(ax=a)
result.plot.speed(ax=b)
fig.tight_layout()
fig.savefig(Path(__file__).with_suffix(".png"), dpi=100)
