"""Peer worker: the benchmark rotors built in ROSS, timed like rotorsim's.

Run only with the peer venv's python (``python -m benchmarks --peer ross`` does
that); ROSS is not a rotorsim dependency.  ROSS prints banners on stdout when it
imports, so results go to the JSON file named by ``--out``, never to stdout.

    ross_worker.py --phase check --sizes 10 50 --out check.json
    ross_worker.py --phase time --sizes 10 50 200 --analyses modes sweep --out time.json
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from benchmarks import rotors as R           # noqa: E402  (plain data, no rotorsim import)
from benchmarks.timing import time_runs      # noqa: E402

RPM = 2.0 * math.pi / 60.0
SWEEP_MEMORY_LIMIT = 8e9      # bytes: ROSS keeps 3 complex ndof x ndof x n_speeds arrays
STATE_MEMORY_LIMIT = 4e9      # bytes: ROSS builds the dense 2 ndof x 2 ndof state matrix
CASE_TIME_LIMIT = 600.0       # s: a case estimated to take longer is skipped


def build_rotor(rs, n):
    r = R.ROTOR
    steel = rs.Material(name="bench_steel", rho=r["rho"], E=r["E"], G_s=r["G"])
    le = r["length"] / n
    shaft = [rs.ShaftElement(L=le, idl=r["id"], odl=r["od"], material=steel, shear_effects=True,
                             rotary_inertia=True, gyroscopic=True, shear_method_calc="cowper")
             for _ in range(n)]
    d = r["disk"]
    disk = rs.DiskElement(n=n // 2, m=d["mass"], Id=d["Id"], Ip=d["Ip"])
    b = r["bearing"]
    brgs = [rs.BearingElement(n=k, kxx=b["k"], kyy=b["k"], cxx=b["c"], cyy=b["c"]) for k in (0, n)]
    return rs.Rotor(shaft, [disk], brgs)


def assemble(rs, n):
    rotor = build_rotor(rs, n)
    return rotor, rotor.M(0.0), rotor.K(0.0), rotor.C(0.0), rotor.G()


def lateral_frequencies_hz(rotor, speed_rpm, count):
    """Lowest damped frequencies (Hz) of ROSS's modal result (its ordering, by wd)."""
    modal = rotor.run_modal(speed_rpm * RPM, num_modes=2 * max(count, 12))
    return [float(w) / (2 * math.pi) for w in modal.wd[:count]]


def check(rs, sizes):
    out = {}
    for n in sizes:
        rotor = build_rotor(rs, n)
        entry = {"at_speed": lateral_frequencies_hz(rotor, R.MODES_SPEED_RPM, 4),
                 "at_rest": lateral_frequencies_hz(rotor, 0.0, 4)}
        crit = rotor.run_critical_speed(num_modes=24)
        wd = sorted(float(w) for w in crit.wd())
        entry["critical_rpm"] = wd[0] / RPM if wd else None
        out[str(n)] = entry
    return out


def skip_reason(analysis, n, ndof, timings):
    state = (2 * ndof) ** 2 * 8
    if analysis == "sweep":
        need = 3 * ndof * ndof * R.SWEEP_SPEEDS * 16
        if need > SWEEP_MEMORY_LIMIT:
            return (f"infeasible: run_unbalance_response keeps 3 complex {ndof}x{ndof}x"
                    f"{R.SWEEP_SPEEDS} arrays ({need / 1e9:.0f} GB > {SWEEP_MEMORY_LIMIT / 1e9:.0f} GB)")
    elif state > STATE_MEMORY_LIMIT:
        return f"infeasible: dense {2 * ndof}x{2 * ndof} state matrix ({state / 1e9:.0f} GB)"
    if analysis == "campbell":
        modes = timings.get("modes", {}).get(str(n), {})
        if "median_s" in modes:
            est = modes["median_s"] * R.CAMPBELL_SPEEDS
            if est > CASE_TIME_LIMIT:
                return (f"skipped: estimated {est:.0f} s ({R.CAMPBELL_SPEEDS} x the modes time) "
                        f"> {CASE_TIME_LIMIT:.0f} s limit")
    return None


def clear_caches(rotor):
    """ROSS memoizes run_modal and the frequency response per rotor (methodtools lru_cache):
    cleared before every call, or repeated calls would time a cache hit."""
    for name in ("run_modal", "_run_freq_response"):
        method = getattr(rotor, name, None)
        if hasattr(method, "cache_clear"):
            method.cache_clear()


def make_case(rs, analysis, n):
    if analysis == "assembly":
        return lambda: assemble(rs, n), None
    rotor = build_rotor(rs, n)
    if analysis == "modes":
        def run():
            clear_caches(rotor)
            modal = rotor.run_modal(R.MODES_SPEED_RPM * RPM, num_modes=2 * R.MODES_COUNT)
            return [float(w) / (2 * math.pi) for w in modal.wd[:4]]
        return run, rotor
    if analysis == "campbell":
        speeds = [R.CAMPBELL_MAX_RPM * RPM * k / (R.CAMPBELL_SPEEDS - 1) for k in range(R.CAMPBELL_SPEEDS)]
        import numpy as np

        def run():
            clear_caches(rotor)
            return rotor.run_campbell(np.array(speeds), frequencies=8)
        return run, rotor
    if analysis == "sweep":
        import numpy as np
        omegas = np.linspace(0.0, R.SWEEP_MAX_RPM * RPM, R.SWEEP_SPEEDS)

        def run():
            clear_caches(rotor)
            return rotor.run_unbalance_response(node=n // 2, unbalance_magnitude=R.ROTOR["imbalance"],
                                                unbalance_phase=0.0, frequency=omegas)
        return run, rotor
    raise LookupError(f"not compared with ROSS ({analysis})")


def warm_up(rs):
    """Every analysis once on a 4-element rotor: ROSS's first run_modal in a process costs
    seconds of one-time set-up, which is not what the sizes should be charged for."""
    import numpy as np
    rotor = build_rotor(rs, 4)
    rotor.run_modal(100.0, num_modes=12)
    rotor.run_campbell(np.array([0.0, 100.0]), frequencies=4)
    rotor.run_unbalance_response(node=2, unbalance_magnitude=1e-4, unbalance_phase=0.0,
                                 frequency=np.linspace(0.0, 100.0, 5))


def timed(rs, sizes, analyses, repeats, budget):
    import time
    t0 = time.perf_counter()
    warm_up(rs)
    print(f"ross warm-up (4 elements, every analysis): {time.perf_counter() - t0:.2f} s",
          file=sys.stderr, flush=True)
    timings = {}
    for analysis in analyses:
        timings[analysis] = {}
        for n in sizes:
            ndof = 6 * (n + 1)
            reason = skip_reason(analysis, n, ndof, timings)
            if reason:
                timings[analysis][str(n)] = {"skipped": reason}
                continue
            try:
                fn, _ = make_case(rs, analysis, n)
            except LookupError as err:
                timings[analysis][str(n)] = {"skipped": str(err)}
                continue
            stats, value = time_runs(fn, repeats=repeats, budget_s=budget, warmup_limit_s=5.0)
            if analysis == "modes":
                stats["frequencies_hz"] = value
            timings[analysis][str(n)] = stats
            print(f"ross {analysis} {n}: {stats['median_s']:.4g} s ({stats['note']})",
                  file=sys.stderr, flush=True)
    return timings


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--phase", choices=("check", "time"), required=True)
    p.add_argument("--sizes", type=int, nargs="+", required=True)
    p.add_argument("--analyses", nargs="*", default=["assembly", "modes", "campbell", "sweep"])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--budget", type=float, default=20.0)
    p.add_argument("--out", required=True)
    args = p.parse_args(argv)
    warnings.simplefilter("ignore")
    import numpy
    import ross as rs
    info = {"ross_version": getattr(rs, "__version__", "?"), "numpy_version": numpy.__version__,
            "dofs_per_node": int(build_rotor(rs, 2).number_dof)}
    if args.phase == "check":
        info["check"] = check(rs, args.sizes)
    else:
        info["timings"] = timed(rs, args.sizes, args.analyses, args.repeats, args.budget)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(info, f, indent=1)
    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
