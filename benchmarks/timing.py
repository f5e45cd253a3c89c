"""Timing and scaling helpers shared by rotorsim's cases and the peer worker.

Kept free of rotorsim and numpy-only so that the peer's venv can import it too.
"""
from __future__ import annotations

import math
import statistics
import time


def time_runs(fn, repeats: int = 5, budget_s: float = 20.0, warmup: bool = True,
              warmup_limit_s: float = 5.0):
    """Time ``fn()``: one warm-up call, then up to ``repeats`` timed calls within ``budget_s``.

    The warm-up call is skipped from the statistics; when it alone took longer than
    ``warmup_limit_s`` it is counted as the (only) measurement instead of being
    repeated, and the entry says so.  Returns (stats dict, value of the last call).
    """
    value = None
    t0 = time.perf_counter()
    if warmup:
        value = fn()
    first = time.perf_counter() - t0
    times = []
    if warmup and first > warmup_limit_s:
        times = [first]
        note = "single run (a run exceeds the warm-up limit: the first run is the measurement)"
    else:
        if not warmup:
            first = None
        while len(times) < repeats and (not times or sum(times) < budget_s):
            t0 = time.perf_counter()
            value = fn()
            times.append(time.perf_counter() - t0)
        note = f"{len(times)} runs after a warm-up run" if warmup else f"{len(times)} runs"
    return {"runs": len(times), "min_s": min(times), "median_s": statistics.median(times),
            "times_s": times, "first_s": first, "note": note}, value


def fit_slope(sizes, times, lo=None, hi=None):
    """Least-squares slope of log(time) against log(size), over sizes in [lo, hi].

    Returns (slope, log-intercept, number of points) or (None, None, n) with fewer
    than two usable points.  Non-positive or missing times are left out.
    """
    pts = [(math.log(s), math.log(t)) for s, t in zip(sizes, times)
           if t is not None and t > 0 and s > 0 and (lo is None or s >= lo) and (hi is None or s <= hi)]
    n = len(pts)
    if n < 2:
        return None, None, n
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None, None, n
    slope = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    return slope, my - slope * mx, n
