"""Peak memory of one case, measured in a fresh subprocess per case.

The child imports rotorsim, warms numba up on the smallest rotor, prepares the
case, reads its resident set peak (``resource.getrusage(RUSAGE_SELF).ru_maxrss``),
runs the case once and reads the peak again.  Reported: the peak RSS of that
process, and the peak's increase during the case (what the analysis itself
needed beyond the interpreter, libraries and its inputs).

    python -m benchmarks.memory ANALYSIS N_ELEMENTS     (prints one JSON line)
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import sys


def _maxrss_bytes() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024   # Linux: kB


def child(analysis: str, n: int) -> dict:
    from . import cases
    cases.warm_up()
    fn = cases.make_case(analysis, n)
    before = _maxrss_bytes()
    fn()
    after = _maxrss_bytes()
    return {"peak_rss_bytes": after, "case_increase_bytes": after - before}


def measure(analysis: str, n: int, timeout: float = 900.0) -> dict:
    """Run :func:`child` in a subprocess; returns its dict or {"error": ...}."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ)
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    try:
        proc = subprocess.run([sys.executable, "-m", "benchmarks.memory", analysis, str(n)],
                              capture_output=True, text=True, timeout=timeout, cwd=root, env=env)
    except subprocess.TimeoutExpired:
        return {"error": f"timed out after {timeout:.0f} s"}
    if proc.returncode != 0:
        tail = (proc.stderr.strip().splitlines() or ["?"])[-1]
        return {"error": f"exit {proc.returncode}: {tail}"}
    return json.loads(proc.stdout.strip().splitlines()[-1])


if __name__ == "__main__":
    import warnings
    warnings.simplefilter("ignore")
    print(json.dumps(child(sys.argv[1], int(sys.argv[2]))))
