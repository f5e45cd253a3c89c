"""``--peer ross``: a separate venv with ROSS, and the worker run in it."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROSS_REQUIREMENTS = ["ross-rotordynamics==2.3.0", "plotly<7"]
VENV = os.path.join(HERE, ".venv-ross")
TOLERANCE = 0.005          # relative: larger frequency differences refuse the ratios


def venv_python(venv: str = VENV) -> str:
    return os.path.join(venv, "bin", "python")


def ensure_venv(venv: str = VENV, log=print) -> str:
    """Create the venv and install ROSS into it unless it already imports."""
    py = venv_python(venv)
    if os.path.exists(py):
        ok = subprocess.run([py, "-c", "import ross"], capture_output=True).returncode == 0
        if ok:
            return py
    log(f"creating {venv} and installing {' '.join(ROSS_REQUIREMENTS)} (takes a few minutes)")
    subprocess.run([sys.executable, "-m", "venv", venv], check=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *ROSS_REQUIREMENTS], check=True)
    return py


def run_worker(py: str, phase: str, sizes, analyses=(), repeats=5, budget=20.0,
               timeout=3600.0, env=None) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.json")
        cmd = [py, os.path.join(HERE, "ross_worker.py"), "--phase", phase, "--sizes",
               *map(str, sizes), "--repeats", str(repeats), "--budget", str(budget), "--out", out]
        if analyses:
            cmd += ["--analyses", *analyses]
        # the worker's stdout carries ROSS's import banners: discarded; progress is on stderr
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                              timeout=timeout, cwd=tempfile.gettempdir(), env=env)
        for line in proc.stderr.splitlines():
            if line.startswith("ross "):
                print("  " + line, flush=True)
        if proc.returncode != 0 or not os.path.exists(out):
            tail = "\n".join(proc.stderr.strip().splitlines()[-5:])
            raise RuntimeError(f"ROSS worker failed (exit {proc.returncode}):\n{tail}")
        with open(out) as f:
            return json.load(f)


def rel_diff(a, b) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def compare(ours: dict, theirs: dict) -> dict:
    """Largest relative difference of the first frequencies (and critical speed) per size."""
    rows = {}
    for n, t in theirs.items():
        o = ours.get(n)
        if o is None:
            continue
        diffs = [rel_diff(t_, o_) for key in ("at_speed", "at_rest")
                 for t_, o_ in zip(t.get(key, []), o.get(key, []))]
        row = {"rotorsim": o, "ross": t, "max_rel_diff_frequencies": max(diffs) if diffs else None}
        if t.get("critical_rpm") and o.get("critical_rpm"):
            row["critical_rel_diff"] = rel_diff(t["critical_rpm"], o["critical_rpm"])
        worst = max([d for d in (row["max_rel_diff_frequencies"], row.get("critical_rel_diff"))
                     if d is not None], default=None)
        row["agree"] = worst is not None and worst <= TOLERANCE
        rows[n] = row
    return rows
