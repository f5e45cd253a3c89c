"""Wall time of command-line runs in a cold process (numba's cache warm).

- :func:`time_cli`: ``rotorsim modes RIG`` on the 50-element benchmark rotor written as YAML
  (part of ``python -m benchmarks``).
- :func:`fixed_costs`: every command on a shipped rig with the least work it accepts
  (2 points, 2 modes, a 0.01 s run-up), against a bare ``python -c "import numpy, yaml"``:
  what a user waits before any command starts working (issue 23 item 1; the goal is at most
  4x the bare start), the bare start timed beside each run.  ``python -m benchmarks.cli_timing
  [--runs N] [COMMAND ...]`` writes ``results/cli_timing.json`` (or ``--out``) with the
  machine's load average.

The first run of each fills (or confirms) numba's on-disk cache and is not counted; the
following runs are each a new process, timed with ``time.perf_counter`` around
``subprocess.run``.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

from . import rotors as R


def command():
    exe = shutil.which("rotorsim")
    return [exe] if exe else [sys.executable, "-m", "rotorsim"]


def time_cli(n_elements: int = 50, runs: int = 5, with_plot: bool = False) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        rig = os.path.join(tmp, f"uniform_{n_elements}.yaml")
        with open(rig, "w") as f:
            yaml.safe_dump(R.rig_dict(n_elements), f)
        cmd = command() + ["modes", rig, "--speed-rpm", str(R.MODES_SPEED_RPM), "--count",
                           str(R.MODES_COUNT)]
        if with_plot:
            cmd += ["--out", os.path.join(tmp, "out")]
        times = []
        for k in range(runs + 1):
            t0 = time.perf_counter()
            proc = subprocess.run(cmd, capture_output=True, text=True)
            dt = time.perf_counter() - t0
            if proc.returncode != 0:
                return {"error": f"exit {proc.returncode}: {proc.stderr.strip()[-300:]}"}
            if k:
                times.append(dt)
    return {"command": " ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd[:2]))
            + " RIG --speed-rpm ... --count ..." + (" --out DIR" if with_plot else ""),
            "n_elements": n_elements, "runs": len(times), "min_s": min(times),
            "median_s": statistics.median(times), "times_s": times}


FRISWELL, NASA = "rigs/friswell_5_9_1.yaml", "rigs/nasa_lewis_avc.yaml"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: each command with the least work it accepts, from the repository root
COMMANDS = {
    "check": ["check", FRISWELL],
    "actuators": ["actuators"],
    "actuator": ["actuator", NASA, "ax1", "--freq-hz", "100"],
    "modes": ["modes", FRISWELL, "--speed-rpm", "0", "--count", "2"],
    "campbell": ["campbell", FRISWELL, "--from-rpm", "0", "--to-rpm", "1000", "--points", "2"],
    "critical-map": ["critical-map", FRISWELL, "--points", "2"],
    "sweep": ["sweep", NASA, "--from-rpm", "1000", "--to-rpm", "2000", "--points", "2", "--no-refine"],
    "stability": ["stability", NASA, "--from-rpm", "0", "--to-rpm", "1000", "--points", "2"],
    "closed-loop-campbell": ["closed-loop-campbell", NASA, "--from-rpm", "0", "--to-rpm", "1000",
                             "--points", "2"],
    "frf": ["frf", NASA, "--speed-rpm", "0", "--input", "ax1", "--output", "px", "--points", "2"],
    "margins": ["margins", NASA, "--from-rpm", "0", "--to-rpm", "1000", "--points", "2"],
    "runup": ["runup", NASA, "--from-rpm", "0", "--to-rpm", "1000", "--duration-s", "0.01"],
    "identify": ["identify", "tests/data/identify/paper_g21.csv", "--num-order", "1", "--den-order", "2"],
}
BARE = [sys.executable, "-c", "import numpy, yaml"]


def _wall(cmd, env) -> float | str:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env)
    dt = time.perf_counter() - t0
    return dt if proc.returncode == 0 else f"exit {proc.returncode}: {proc.stderr.strip()[-300:]}"


def fixed_costs(runs: int = 5, commands=None) -> dict:
    """Median wall time of each command (least work) and of the bare numpy + yaml start.

    The bare start is timed next to every run of a command (bare, command, bare, command,
    ...), and each command's ratio is against the bare runs made beside it: on a shared
    machine the load changes within minutes, and a ratio of neighbours follows it."""
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=ROOT)
    load_before = os.getloadavg()
    out = {"commands": {}}
    all_bare = []
    for name in commands or COMMANDS:
        cmd = [sys.executable, "-m", "rotorsim", *COMMANDS[name]]
        first = _wall(cmd, env)               # fills or confirms numba's cache: not counted
        if isinstance(first, str):
            out["commands"][name] = {"argv": COMMANDS[name], "error": first}
            print(f"  {name:>22}: {first}", flush=True)
            continue
        bare, times = [], []
        for _ in range(runs):
            bare.append(_wall(BARE, env))
            times.append(_wall(cmd, env))
        all_bare += bare
        res = {"argv": COMMANDS[name], "median_s": statistics.median(times), "min_s": min(times),
               "times_s": times, "bare_median_s": statistics.median(bare),
               "ratio_to_bare": statistics.median(times) / statistics.median(bare)}
        out["commands"][name] = res
        print(f"  {name:>22}: {res['median_s']:.2f} s, {res['ratio_to_bare']:.1f}x the bare start beside it "
              f"({res['bare_median_s']:.2f} s)", flush=True)
    out["bare_numpy_yaml"] = {"median_s": statistics.median(all_bare), "min_s": min(all_bare)} if all_bare else {}
    out.update(runs=runs, load_average_before=load_before, load_average_after=os.getloadavg(),
               python=sys.version.split()[0],
               date_utc=time.strftime("%Y-%m-%d %H:%M", time.gmtime()))
    print(f"  bare python -c 'import numpy, yaml': median {out['bare_numpy_yaml'].get('median_s', float('nan')):.2f} s; "
          f"load {load_before[0]:.1f} -> {out['load_average_after'][0]:.1f}", flush=True)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.cli_timing", description=fixed_costs.__doc__)
    p.add_argument("--runs", type=int, default=5, help="timed runs per command (after one warm-up)")
    p.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results"), help="output folder")
    p.add_argument("commands", nargs="*", metavar="COMMAND", help=f"commands to time (default all: {', '.join(COMMANDS)})")
    args = p.parse_args(argv)
    unknown = sorted(set(args.commands) - set(COMMANDS))
    if unknown:
        p.error(f"unknown command(s) {', '.join(unknown)}; known: {', '.join(COMMANDS)}")
    res = fixed_costs(args.runs, args.commands or None)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "cli_timing.json"), "w") as f:
        json.dump(res, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
