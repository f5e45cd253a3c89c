"""Peak memory of one case, measured in a fresh subprocess per case.

The child imports rotorsim, runs the same analysis once on the 10-element rotor
(numba's kernels compiled or loaded), prepares the case, then runs it once with
``tracemalloc`` tracing.  Reported:

- ``traced_peak_bytes``: the peak of memory allocated through Python during the
  case (numpy arrays included: numpy reports its buffers to tracemalloc); not
  seen: numba's own allocations inside kernels and LAPACK/ARPACK work space;
- ``peak_rss_bytes``: the process's peak resident set (VmHWM), which
  includes the interpreter, the libraries and the warm-up;
- ``case_increase_bytes``: how much the case raised that peak (0 when it stayed
  below the peak reached before it).

    python -m benchmarks.memory ANALYSIS N_ELEMENTS     (prints one JSON line)
"""
import json
import os
import resource
import subprocess
import sys


def _maxrss_bytes() -> int:
    """Peak RSS of this process image: /proc/self/status VmHWM (Linux).

    Not ``ru_maxrss``: Linux keeps that across fork and exec, so a child of the
    (large) harness process would report the parent's peak.
    """
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def child(analysis: str, n: int) -> dict:
    import tracemalloc

    from . import cases
    from . import rotors as R
    cases.make_case(analysis, R.QUICK_SIZES[0])()
    fn = cases.make_case(analysis, n)
    before = _maxrss_bytes()
    tracemalloc.start()
    fn()
    traced = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    after = _maxrss_bytes()
    return {"traced_peak_bytes": traced, "peak_rss_bytes": after, "case_increase_bytes": after - before}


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
