"""``python -m benchmarks.study``: cases per second of a kp x kd study on 1 and 2 processes and on Dask.

The study (issue 12): ``rigs/nasa_lewis_avc.yaml``, controller.kp x controller.kd on a
grid of ``--cases`` cases (default 1000: 40 x 25), each a 601-speed closed-loop sweep
0..12000 rpm and a stability scan (25 speeds), the stability on the full model and on
the 30-mode reduced rotor (``--models full,30``).  Engines: ``processes`` with 1 and 2
workers (spawned: the start-up of each worker, about a second of imports, is in the
time), and a 2-worker ``dask.distributed.LocalCluster`` (separate processes, on
127.0.0.1 only; its start-up is not in the time: a cluster is usually running before
a study is sent to it).  Each engine's study is run ``--repeats`` times; the median
wall time gives cases per second.  The machine's load average is recorded with the
numbers: the machine is shared.  Writes ``results/study.json`` (or ``--out``).
"""
from __future__ import annotations

import os

if "OPENBLAS_NUM_THREADS" not in os.environ:   # as the command line and the API run
    os.environ["OPENBLAS_NUM_THREADS"] = "1"

import argparse
import json
import math
import statistics
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def study_spec(n_cases: int, stability_modes: int | None = None):
    """The kp x kd grid of about ``n_cases`` cases (kp 0..20 by kd 0..0.2, 8 kp values per 5 kd);
    the stability compute on the full model, or on the reduced rotor of ``stability_modes`` modes."""
    import rotorsim
    from rotorsim.study import study_from_dict
    n_kd = max(1, round(math.sqrt(n_cases * 5 / 8)))
    n_kp = max(1, round(n_cases / n_kd))
    rig = rotorsim.shipped_rig("nasa_lewis_avc")
    return study_from_dict({
        "rig": os.path.basename(str(rig)),
        "vary": [{"key": "controller.kp", "range": {"from": 0.0, "to": 20.0, "points": max(2, n_kp)}},
                 {"key": "controller.kd", "range": {"from": 0.0, "to": 0.2, "points": max(2, n_kd)}}],
        "compute": [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 12000, "points": 601},
                    {"analysis": "stability", "from_rpm": 0, "to_rpm": 12000, "points": 25,
                     **({} if stability_modes is None else {"modes": stability_modes})}]},
        "benchmark study", base=os.path.dirname(str(rig)))


def _timed(run, repeats: int) -> dict:
    walls, rows = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = run()
        walls.append(time.perf_counter() - t0)
        rows = result.rows if rows is None else rows
        if result.rows != rows:                       # every engine and run: one table
            raise RuntimeError("a study gave a different table on a second run")
    return {"wall_s": walls, "median_s": statistics.median(walls), "rows": rows}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.study", description=__doc__.splitlines()[0])
    p.add_argument("--cases", type=int, default=1000)
    p.add_argument("--repeats", type=int, default=1)
    p.add_argument("--models", default="full,30",
                   help="stability models to time: 'full' and/or a number of reduced-rotor modes")
    p.add_argument("--no-dask", action="store_true")
    p.add_argument("--out", default=os.path.join(HERE, "results"))
    args = p.parse_args(argv)
    import rotorsim
    load_before = os.getloadavg()
    runs, same = {}, True
    for model in args.models.split(","):
        modes = None if model == "full" else int(model)
        spec = study_spec(args.cases, modes)
        label = "stability full model" if modes is None else f"stability reduced rotor ({modes} modes)"
        mine = {}
        for workers in (1, 2):
            mine[f"{label}, processes, {workers} worker(s)"] = _timed(
                lambda w=workers: rotorsim.study(spec, engine="processes", workers=w), args.repeats)
        if not args.no_dask:
            from dask.distributed import Client, LocalCluster
            with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                              dashboard_address=None) as cluster, Client(cluster) as client:
                mine[f"{label}, dask LocalCluster, 2 workers"] = _timed(
                    lambda: rotorsim.study(spec, client=client), args.repeats)
        tables = [r.pop("rows") for r in mine.values()]
        same = same and all(t == tables[0] for t in tables)
        runs.update(mine)
    n = len(tables[0])
    out = {"rig": "rigs/nasa_lewis_avc.yaml", "cases": n, "compute": "601-speed closed-loop sweep + 25-speed "
           "stability", "same_table_on_every_engine": same,
           "engines": {k: {**v, "cases_per_s": n / v["median_s"]} for k, v in runs.items()},
           "cores": len(os.sched_getaffinity(0)), "load_average_before": load_before,
           "load_average_after": os.getloadavg(), "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime())}
    for k, v in out["engines"].items():
        print(f"  {n} cases, {k:>62}: median {v['median_s']:.2f} s, {v['cases_per_s']:.2f} cases/s "
              f"({len(v['wall_s'])} runs)", flush=True)
    print(f"  same table on every engine: {out['same_table_on_every_engine']}; load average "
          f"{load_before[0]:.2f} -> {out['load_average_after'][0]:.2f}")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "study.json"), "w") as f:
        json.dump(out, f, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
