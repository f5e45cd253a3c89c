"""``python -m benchmarks.amb``: the AMB rotor's closed-loop sweep beside ROSS's, one run.

Case: ``rigs/amb_rotor_example.yaml`` (ROSS's AMB example rotor, 53 nodes, two AMBs as four
magnetic_bearing axes, per-axis PID blocks), the imbalance response at 601 speeds 0..30000
rpm (the first 1e-3 rad/s, as ROSS's synchronous damping divides by the speed):

- rotorsim: ``rotorsim.sweep`` with the loops closed, on the grid alone (``refine=False``,
  the solver's cost) and with the peaks refined (the default), on a plant built beforehand;
- ROSS: ``Rotor.run_unbalance_response`` on the same model (ROSS's own
  ``rotor_example_amb_general_controllers``, its AMBs' synchronous coefficients sampled at
  the 601 speeds: benchmarks/ross_amb_reference.py), on a rotor built beforehand, run in
  ROSS's own venv by a subprocess (ROSS is not a rotorsim dependency).

Each side: one warm-up run, then the median of ``--repeats`` runs.  The two responses at the
AMB nodes are compared (the largest difference, relative to the largest amplitude) so the
ratio is of one model.  The load average is recorded with the numbers (a shared machine).
Writes ``results/amb.json`` (or ``--out``).

    python -m benchmarks.amb --ross-python /tmp/rossvenv/bin/python

``--ross-python``: a python with a ROSS that has ``ross/bearings/magnetic/`` (the snapshot
/work/ross_src; how its venv was made: benchmarks/ross_amb_reference.py).
"""
from __future__ import annotations

import os

if "OPENBLAS_NUM_THREADS" not in os.environ:   # as the command line and the API run
    os.environ["OPENBLAS_NUM_THREADS"] = "1"

import argparse
import json
import math
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

from .timing import time_runs

HERE = os.path.dirname(os.path.abspath(__file__))
RIG = os.path.join(os.path.dirname(HERE), "rigs", "amb_rotor_example.yaml")
N_SPEEDS = 601
RPM = 2.0 * math.pi / 60.0


def speeds_rpm(n: int = N_SPEEDS) -> np.ndarray:
    """The grid ROSS solves (ross_amb_reference.speed_grid), in rpm."""
    s = np.linspace(0.0, 30000.0, n)
    s[0] = 1e-3 / RPM
    return s


def rotorsim_cases(repeats: int) -> tuple[dict, np.ndarray]:
    import rotorsim

    plant = rotorsim.build(rotorsim.load_rig(RIG))
    speeds = speeds_rpm()
    out, grid = {}, None
    for refine in (False, True):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")     # the marginal rigid-body poles, the coarse grid
            stats, res = time_runs(lambda r=refine: rotorsim.sweep(plant, speeds, avc=True, refine=r,
                                                                   check_stability=False),
                                   repeats=repeats, budget_s=60.0)
        key = "closed loop, peaks refined" if refine else "closed loop, grid alone"
        out[key] = {"free_dofs": plant.n_free, "refine": refine, "speeds_solved": int(res.speed_rpm.size), **stats}
        if not refine:
            grid = res
        print(f"  rotorsim 601-speed sweep, {key:>27}: median {stats['median_s'] * 1e3:.1f} ms "
              f"(min {stats['min_s'] * 1e3:.1f} ms, {stats['runs']} runs)", flush=True)
    return out, grid


def ross_case(py: str, repeats: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "ross.json")
        cmd = [py, os.path.join(HERE, "ross_amb_reference.py"), "--time", str(repeats),
               "--speeds", str(N_SPEEDS), "--out", out]
        # ROSS prints banners on stdout on import: discarded; the numbers are in the file
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                              cwd=tempfile.gettempdir(), timeout=3600)
        if proc.returncode != 0 or not os.path.exists(out):
            tail = "\n".join(proc.stderr.strip().splitlines()[-5:])
            raise RuntimeError(f"ROSS run failed (exit {proc.returncode}):\n{tail}")
        with open(out) as f:
            return json.load(f)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.amb", description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--ross-python", required=True,
                   help="a python with ROSS's ross/bearings/magnetic/ (benchmarks/ross_amb_reference.py)")
    p.add_argument("--out", default=os.path.join(HERE, "results"))
    args = p.parse_args(argv)
    load_before = os.getloadavg()
    ours, grid = rotorsim_cases(args.repeats)
    theirs = ross_case(args.ross_python, args.repeats)
    ross_median = float(np.median(theirs["times_s"]))
    print(f"  ROSS {theirs['ross_version']} run_unbalance_response, 601 speeds: median {ross_median:.3f} s "
          f"({len(theirs['times_s'])} runs; rotor build {theirs['build_s']:.2f} s, untimed)", flush=True)
    # the same model: the AMB nodes' x response, both sides
    q = np.array(theirs["x_re"]) + 1j * np.array(theirs["x_im"])
    mine = grid.node_x[:, theirs["amb_nodes"]]
    agree = float(np.max(np.abs(mine - q)) / np.max(np.abs(q)))
    np.testing.assert_allclose(grid.speed_rpm * RPM, theirs["speed_rad_s"], rtol=1e-12)
    base = ours["closed loop, grid alone"]["median_s"]
    result = {"rig": "rigs/amb_rotor_example.yaml", "speeds": N_SPEEDS, "rotorsim": ours,
              "ross": {"version": theirs["ross_version"], "analysis": "Rotor.run_unbalance_response",
                       "times_s": theirs["times_s"], "median_s": ross_median, "first_s": theirs["first_s"],
                       "rotor_build_s": theirs["build_s"]},
              "ross_over_rotorsim_grid": ross_median / base,
              "ross_over_rotorsim_refined": ross_median / ours["closed loop, peaks refined"]["median_s"],
              "largest_difference_at_ambs": agree,
              "load_average_before": list(load_before), "load_average_after": list(os.getloadavg()),
              "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime())}
    print(f"  ROSS / rotorsim (grid alone): {result['ross_over_rotorsim_grid']:.0f}x; (peaks refined): "
          f"{result['ross_over_rotorsim_refined']:.0f}x; responses at the AMBs agree to {agree:.1e}; "
          f"load average {load_before[0]:.2f} -> {result['load_average_after'][0]:.2f}")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "amb.json")
    with open(path + ".tmp", "w") as f:
        json.dump(result, f, indent=2)
    os.replace(path + ".tmp", path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
