"""``python -m benchmarks.bearings``: how long a plain journal bearing's coefficient table takes.

The case of issue 21: a 40-speed table (500..10000 rpm) of a finite bearing on the
default grid (D 50 mm, L 25 mm, C 50 um, 20 mPa s, 300 N downward), solved from scratch
(Newton from the short-bearing guess at the first speed, then each speed from the one
before); the short (closed-form) table for scale; and the cached path a study takes
when it does not vary the bearing.  Timed after the numba kernel was compiled or loaded,
median and minimum of ``--repeats`` runs; the machine's load average is recorded with
them (it is a shared machine: the same run under a load of 7 on 2 cores takes ~3 x
longer).  Writes ``benchmarks/results/bearings.json``.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import time

import numpy as np

from rotorsim.bearings import finite, short
from rotorsim.bearings.film import Geometry
from rotorsim.bearings.plain_journal import PlainJournalBearing

HERE = os.path.dirname(os.path.abspath(__file__))
GEOM = Geometry(diameter=0.05, length=0.025, clearance=5.0e-5, viscosity=0.02)
SPEEDS = np.linspace(500.0, 10000.0, 40)
LOADS = np.tile([0.0, -300.0], (40, 1))


def _time(func, repeats):
    """Wall-clock median and minimum, and the process's CPU time (what an idle machine's wall
    clock would show: on a shared machine the wall clock also counts waiting for a core)."""
    out, cpu = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        func()
        out.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return {"median_s": statistics.median(out), "min_s": min(out), "cpu_median_s": statistics.median(cpu),
            "runs": repeats}


def _ross(n_speeds: int) -> dict:
    import subprocess
    import sys
    import tempfile

    from .peer import ensure_venv

    py = ensure_venv()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "ross.json")
        subprocess.run([py, os.path.join(HERE, "ross_bearing_worker.py"), "--speeds", str(n_speeds), "--out", out],
                       check=True, stdout=subprocess.DEVNULL, stderr=sys.stderr)
        with open(out) as fh:
            return json.load(fh)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(HERE, "results", "bearings.json"))
    ap.add_argument("--peer", choices=["ross"], default=None,
                    help="also ROSS 2.3's PlainJournal on the same geometry and speeds (its own venv)")
    ap.add_argument("--peer-speeds", type=int, default=40, help="speeds ROSS is run at (its cost is per speed)")
    args = ap.parse_args(argv)
    finite.solve(GEOM, 3000.0, (0.0, -300.0))        # compile or load the kernel
    load_before = os.getloadavg()
    cases = {
        "finite_40_speeds_default_grid": _time(lambda: finite.table(GEOM, SPEEDS, LOADS), args.repeats),
        "short_40_speeds": _time(lambda: [short.solve(GEOM, s, w) for s, w in zip(SPEEDS, LOADS)], args.repeats),
    }
    model = PlainJournalBearing(GEOM, "finite", (0.0, -300.0), SPEEDS)
    model.at_load(LOADS)
    cases["finite_40_speeds_cached"] = _time(lambda: model.at_load(LOADS), args.repeats)
    tab = finite.table(GEOM, SPEEDS, LOADS)
    result = {"case": {"diameter_m": GEOM.diameter, "length_m": GEOM.length, "clearance_m": GEOM.clearance,
                       "viscosity_pa_s": GEOM.viscosity, "load_n": 300.0, "speeds_rpm": [500.0, 10000.0, 40],
                       "grid": list(finite.DEFAULT_GRID)},
              "times": cases, "load_average_before_after": [load_before[0], os.getloadavg()[0]],
              "newton_iterations": [s.iterations for s in tab],
              "eccentricity_ratio_first_last": [tab[0].eccentricity_ratio, tab[-1].eccentricity_ratio],
              "date": time.strftime("%Y-%m-%d %H:%M:%S")}
    if args.peer == "ross":
        result["ross"] = _ross(args.peer_speeds)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as fh:
        json.dump(result, fh, indent=2)
    for k, v in cases.items():
        print(f"{k:34s} median {v['median_s']:.3f} s  min {v['min_s']:.3f} s  cpu {v['cpu_median_s']:.3f} s"
              f"  ({v['runs']} runs)")
    if "ross" in result:
        r = result["ross"]
        print(f"ROSS PlainJournal, {len(r['speeds_rpm'])} speeds: wall {r['wall_s']:.1f} s, cpu {r['cpu_s']:.1f} s "
              f"({r['cpu_s'] / len(r['speeds_rpm']):.2f} s a speed)")
    print(f"load average {load_before[0]:.1f} -> {os.getloadavg()[0]:.1f}; wrote {args.out}")


if __name__ == "__main__":
    main()
