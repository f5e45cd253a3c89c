"""``python -m benchmarks``: rotorsim's solver speed, its scaling, and (``--peer ross``) ROSS's.

    python -m benchmarks                 # all sizes, rotorsim only
    python -m benchmarks --peer ross     # the same run, plus ROSS in its own venv, with ratios
    python -m benchmarks --quick         # small sizes, few runs: a smoke test (results/quick/)
    python -m benchmarks --out DIR       # where latest.json and scaling.png go

Timing: each case is prepared untimed (rig validation, model and matrices for the
analyses), called once as a warm-up (after numba's kernels were compiled or
loaded on a 10-element rotor), then timed up to --repeats times within --budget
seconds; min and median are reported.  Peak memory: one fresh subprocess per
case, tracemalloc peak and VmHWM (see benchmarks/memory.py).
"""
from __future__ import annotations

import os

# BLAS threads for rotorsim's process (and its memory/CLI subprocesses): one, unless
# the caller set OPENBLAS_NUM_THREADS.  rotorsim's band kernels do not use BLAS
# threads; ARPACK's small dense products do, and on this shared 2-core machine a
# second BLAS thread competing with other processes made 12 modes of a 50-element
# rotor take 0.3 s instead of 5 ms.  The peer worker gets the caller's environment
# (default threads: its dense LAPACK work uses both cores).  Must precede numpy.
CALLER_ENV = dict(os.environ)
BLAS_THREADS_SET_HERE = "OPENBLAS_NUM_THREADS" not in os.environ
if BLAS_THREADS_SET_HERE:
    os.environ["OPENBLAS_NUM_THREADS"] = "1"

import argparse
import datetime
import sys
import time
import warnings

from . import cases, report
from . import rotors as R
from .timing import time_runs

HERE = os.path.dirname(os.path.abspath(__file__))
PEER_ANALYSES = ("assembly", "modes", "campbell", "sweep")
PEER_MAX_SIZE = 1000          # ROSS's dense state matrix at 10000 elements would be 115 GB


def parse(argv):
    p = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="small sizes and few runs (smoke test)")
    p.add_argument("--peer", choices=("ross",), help="also time the same rotors in ROSS")
    p.add_argument("--out", default=None, help="output folder (default benchmarks/results/, "
                   "with --quick benchmarks/results/quick/, which git ignores)")
    p.add_argument("--sizes", type=int, nargs="+", help="element counts (even), overriding the defaults")
    p.add_argument("--analyses", nargs="+", choices=cases.ANALYSES, default=list(cases.ANALYSES))
    p.add_argument("--repeats", type=int, default=None, help="timed runs per case (default 7, quick 3)")
    p.add_argument("--budget", type=float, default=None, help="seconds of timed runs per case")
    p.add_argument("--no-memory", action="store_true", help="skip the per-case memory subprocesses")
    p.add_argument("--no-cli", action="store_true", help="skip the cold-process CLI timing")
    return p.parse_args(argv)


def output_folder(args) -> str:
    """Where the run writes, created.  A quick run's numbers are a smoke test, comparable to
    nothing in the README: unless ``--out`` says otherwise they go to ``results/quick/``,
    which carries its own ``.gitignore`` (so the committed results are never overwritten by
    one, and it is never committed by mistake)."""
    if args.out is not None:
        out = args.out
    elif args.quick:
        out = os.path.join(HERE, "results", "quick")
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, ".gitignore"), "w") as f:
            f.write("# written by python -m benchmarks --quick: smoke-test numbers, never committed\n*\n")
    else:
        out = os.path.join(HERE, "results")
    os.makedirs(out, exist_ok=True)
    return out


def run_rotorsim(sizes, analyses, repeats, budget):
    out = {}
    for analysis in analyses:
        entry = {"label": cases.LABELS[analysis], "by_size": {}}
        for n in sizes:
            try:
                fn = cases.make_case(analysis, n)
            except LookupError as err:
                entry["by_size"][str(n)] = {"skipped": str(err)}
                continue
            stats, _ = time_runs(fn, repeats=repeats, budget_s=budget, warmup_limit_s=30.0)
            entry["by_size"][str(n)] = stats
            print(f"  rotorsim {analysis:>14} {n:>6} el: median {stats['median_s']:.4g} s, "
                  f"min {stats['min_s']:.4g} s ({stats['note']})", flush=True)
        entry["slopes"] = report.slopes(entry["by_size"])
        out[analysis] = entry
    return out


def run_memory(sizes, analyses, quick):
    from .memory import measure
    out = {}
    for analysis in analyses:
        out[analysis] = {}
        if analysis == "runup" and cases.runup_status()[0] is None:
            continue
        for n in (sizes[-1:] if quick else sizes):
            if quick and analysis != "sweep":
                continue
            m = measure(analysis, n)
            out[analysis][str(n)] = m
            if "error" not in m:
                print(f"  memory   {analysis:>14} {n:>6} el: traced peak {m['traced_peak_bytes'] / 2**20:.1f} MiB,"
                      f" process peak RSS {m['peak_rss_bytes'] / 2**20:.0f} MiB", flush=True)
            else:
                print(f"  memory   {analysis:>14} {n:>6} el: {m['error']}", flush=True)
    return out


def run_peer(results, sizes, repeats, budget, quick):
    from . import peer
    py = peer.ensure_venv()
    check_sizes = [n for n in (10, 50) if n in sizes] or sizes[:1]
    print(f"peer check: first natural frequencies and first critical speed at {check_sizes} elements")
    theirs = peer.run_worker(py, "check", check_sizes, env=CALLER_ENV)
    ours = {}
    for n in check_sizes:
        ours[str(n)] = cases.first_frequencies_hz(n)
        ours[str(n)]["critical_rpm"] = cases.first_critical_rpm(n)
    cmp = peer.compare(ours, theirs["check"])
    for n, row in cmp.items():
        print(f"  {n} el: rotorsim {['%.5f' % f for f in row['rotorsim']['at_speed']]} Hz at "
              f"{R.MODES_SPEED_RPM:g} rpm; ROSS {['%.5f' % f for f in row['ross']['at_speed']]} Hz")
        print(f"         first critical: rotorsim {row['rotorsim']['critical_rpm']:.2f} rpm, "
              f"ROSS {row['ross']['critical_rpm']:.2f} rpm; largest relative difference "
              f"{max(row['max_rel_diff_frequencies'], row.get('critical_rel_diff', 0)):.2e} -> "
              f"{'agree' if row['agree'] else 'DISAGREE'}")
    info = {"name": "ross", "version": theirs["ross_version"], "numpy": theirs["numpy_version"],
            "dofs_per_node": theirs["dofs_per_node"], "check": cmp, "by_analysis": {}}
    if not all(r["agree"] for r in cmp.values()):
        info["refused"] = "first frequencies or critical speed disagree beyond 0.5 %: no ratios"
        print("peer: " + info["refused"])
        return info
    peer_sizes = [n for n in sizes if n <= PEER_MAX_SIZE]
    analyses = [a for a in PEER_ANALYSES if a in results["rotorsim"]]
    print(f"peer timing: ROSS {info['version']} at {peer_sizes} elements (this can take many minutes)")
    timings = peer.run_worker(py, "time", peer_sizes, analyses, repeats=repeats, budget=budget,
                              env=CALLER_ENV)["timings"]
    for analysis, by_size in timings.items():
        info["by_analysis"][analysis] = {}
        for n, t in by_size.items():
            row = {"ross": t}
            ours_t = results["rotorsim"][analysis]["by_size"].get(n, {}).get("median_s")
            agree = True
            if analysis == "modes" and "frequencies_hz" in t:
                mine = cases.first_frequencies_hz(int(n))["at_speed"]
                d = max(peer.rel_diff(a, b) for a, b in zip(t["frequencies_hz"], mine))
                row["frequency_rel_diff"] = d
                agree = d <= peer.TOLERANCE
            if "median_s" in t and ours_t and agree:
                row["ratio"] = t["median_s"] / ours_t
            elif not agree:
                row["ratio_note"] = "refused: frequencies disagree"
            info["by_analysis"][analysis][n] = row
    if quick:
        info["note"] = "quick run: few repeats"
    return info


def main(argv=None) -> int:
    args = parse(argv)
    warnings.simplefilter("ignore")
    sizes = sorted(args.sizes or (R.QUICK_SIZES if args.quick else R.SIZES))
    repeats = args.repeats or (3 if args.quick else 7)
    budget = args.budget or (2.0 if args.quick else 20.0)
    args.out = output_folder(args)
    t_start = time.perf_counter()
    load_start = os.getloadavg()
    results = {"generated_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
               "command": "python -m benchmarks " + " ".join(argv if argv is not None else sys.argv[1:]),
               "machine": report.machine(), "sizes": sizes, "rotor": R.ROTOR,
               "method": {
                   "timing": f"per case: untimed preparation, one warm-up call, then up to {repeats} "
                             f"timed calls within {budget:g} s (at least one); min and median of those; "
                             "a case whose warm-up call exceeds 30 s (rotorsim) or 5 s (ROSS) is "
                             "timed by that single call",
                   "blas_threads": (f"rotorsim process: OPENBLAS_NUM_THREADS="
                                    f"{os.environ.get('OPENBLAS_NUM_THREADS')}"
                                    + (" (set by the harness)" if BLAS_THREADS_SET_HERE else " (caller's)")
                                    + "; ROSS worker: the caller's environment, OPENBLAS_NUM_THREADS="
                                    + str(CALLER_ENV.get("OPENBLAS_NUM_THREADS"))),
                   "jit": "numba kernels compiled or loaded from cache on a 10-element rotor first",
                   "memory": "one fresh subprocess per case, after a warm-up of the same analysis on "
                             "10 elements: peak of Python/numpy allocations during the case "
                             "(tracemalloc; numba's and LAPACK's internal buffers not seen) and the "
                             "process's peak RSS (VmHWM, interpreter and libraries included)",
               }}
    m = results["machine"]
    print(f"machine: {m['nproc']} cpu, {m.get('cpu')}, {m.get('memory_gib')} GiB; Python {m['python']}, "
          f"numpy {m['numpy']}, numba {m['numba']}; OPENBLAS_CORETYPE={m['OPENBLAS_CORETYPE']}")
    t0 = time.perf_counter()
    cases.warm_up()
    results["jit_warmup_s"] = time.perf_counter() - t0
    print(f"JIT warm-up: {results['jit_warmup_s']:.2f} s; runup: {cases.runup_status()[1]}")
    results["runup"] = cases.runup_status()[1]
    results["rotorsim"] = run_rotorsim(sizes, args.analyses, repeats, budget)
    results["memory"] = {} if args.no_memory else run_memory(sizes, args.analyses, args.quick)
    if not args.no_cli:
        from .cli_timing import time_cli
        runs = 1 if args.quick else 5
        results["cli"] = {"modes_50": time_cli(50, runs=runs)}
        if not args.quick:
            results["cli"]["modes_50_with_plot"] = time_cli(50, runs=runs, with_plot=True)
        for k, c in results["cli"].items():
            print(f"  cli {k}: " + (c.get("error") or f"median {c['median_s']:.3f} s over {c['runs']} runs"))
    results["peer"] = run_peer(results, sizes, repeats, budget, args.quick) if args.peer else None
    results["targets"] = report.targets(results)
    results["wall_s"] = time.perf_counter() - t_start
    results["load_average"] = {"start": list(load_start), "end": list(os.getloadavg()),
                               "note": "1, 5, 15 min load averages: the machine is shared"}
    report.write_json(results, os.path.join(args.out, "latest.json"))
    report.plot(results, os.path.join(args.out, "scaling.png"))
    with open(os.path.join(args.out, "latest.md"), "w") as f:
        f.write(report.markdown(results))
    print()
    print(report.table(results))
    print()
    print(report.slope_table(results))
    print()
    print(report.targets_table(results))
    print(f"\nwrote {os.path.join(args.out, 'latest.json')}, latest.md and scaling.png ({results['wall_s']:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
