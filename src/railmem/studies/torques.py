"""Optimal and critical braking torques, found by bisection on full braking runs (thesis sections 5.6, 6.6.3).

The optimal torque is the largest with no wheel sliding (there the braking distance is shortest); the
critical torque is the smallest with every wheel sliding. A wheel "slides" if it is locked while the train
still moves above REST_FRACTION of its initial speed. Both are found per car and for the whole train by
k-section on [lo, hi]: each round runs ``workers`` torques in parallel and keeps the bracket where the
answer changes, until it is narrower than ``resolution`` [N m]. The count of sliding wheels is assumed to
grow with the torque (the thesis's Table 5.3; the runs cached here let a test check it).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..results.metrics import REST_FRACTION
from ..scenario import Scenario
from ._runner import default_workers, run_many

__all__ = ["sliding_wheels", "optimal_and_critical_torques"]


def sliding_wheels(result, initial_speed: float) -> np.ndarray:
    """Boolean per wheel: locked at some instant while the train moved above REST_FRACTION v0."""
    ds = result.dataset
    om = ds.wheel_angular_speed.values
    car = ds.wheel_car.values
    moving = ds.speed.values[car] > REST_FRACTION * initial_speed
    return np.any((om <= 0.0) & moving, axis=1)


def optimal_and_critical_torques(scenario: Scenario, *, lo: float = 1.0e3, hi: float = 30.0e3,
                                 resolution: float = 100.0, workers: int | None = None) -> dict:
    """DESIGN.md's ``railmem torques`` answer: optimal and critical torque [N m] per car and for the train."""
    workers = default_workers() if workers is None else workers
    v0 = scenario.motion.initial_speed
    base = replace(scenario, output=replace(scenario.output, every=max(scenario.output.every, 20),
                                            snapshot_times=()))
    cache: dict[float, np.ndarray] = {}
    n_cars = len(scenario.train.cars)

    def evaluate(torques: list[float]) -> None:
        todo = [t for t in torques if t not in cache]
        cases = [replace(base, motion=replace(base.motion, braking_torque=float(t))) for t in todo]
        for t, res in zip(todo, run_many(cases, workers), strict=True):
            if res.summary["status"] not in ("halted",):
                raise RuntimeError(f"braking run at {t:g} N m ended as {res.summary['status']}: "
                                   f"{res.summary.get('stop_reason')}")
            cache[t] = sliding_wheels(res, v0)

    def search(pred) -> tuple[float | None, float | None]:
        """Bracket (largest torque where pred(sliding) is false, smallest where it holds) to ``resolution``."""
        a, b = lo, hi
        evaluate([a, b])
        if pred(cache[a]):
            return None, a
        if not pred(cache[b]):
            return b, None
        while b - a > resolution:
            k = max(1, workers)
            pts = [a + (b - a) * (i + 1) / (k + 1) for i in range(k)]
            pts = [round(p / 10.0) * 10.0 for p in pts]  # 10 N m grid keeps the cache reusable
            evaluate(pts)
            for p in pts:
                if pred(cache[p]):
                    b = p
                    break
                a = p
        return a, b

    def per(sel):
        optimal, _ = search(lambda sl: bool(sl[sel].any()))
        _, critical = search(lambda sl: bool(sl[sel].all()))
        return optimal, critical

    cars = []
    for c in range(n_cars):
        sel = np.zeros(4 * n_cars, dtype=bool)
        sel[4 * c : 4 * c + 4] = True
        o, k = per(sel)
        cars.append({"optimal_torque_Nm": o, "critical_torque_Nm": k})
    o, k = per(np.ones(4 * n_cars, dtype=bool))
    return {"optimal_torque_Nm": o, "critical_torque_Nm": k, "cars": cars, "resolution_Nm": resolution,
            "runs": len(cache)}
