"""Wall time of ``rotorsim modes RIG`` in a cold process (numba's cache warm).

The rig is the 50-element benchmark rotor written as YAML.  The first run fills
(or confirms) numba's on-disk cache and is not counted; the following runs are
each a new process.  Timed with ``time.perf_counter`` around ``subprocess.run``.
"""
from __future__ import annotations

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
