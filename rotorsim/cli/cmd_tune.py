"""``rotorsim tune TUNE.yaml [--out DIR] [--set KEY=VALUE] [--workers N | --scheduler tcp://HOST:PORT]``,
or in one line: ``rotorsim tune RIG --vary controller.kp 0 10 --vary controller.kd 0 0.05
--minimize peak[:STATION] --subject-to "least_damping>=0.0006" --subject-to "sensitivity_peak<=3"``.

Exit status 0 with a feasible best, 3 when the search ran and no evaluated case met the
constraints (no ``best.yaml``; the summary gives each constraint's best value seen), 2 for
refused input."""
from __future__ import annotations

from .common import (add_budget_options, add_set_option, any_int, check_out_folder, points, positive_int, print_text,
                     refuse, set_overrides, speed_rpm)
from .progress import ProgressBar

#: the search ran and no evaluated case met the constraints (README, "Exit status")
EXIT_NOTHING_FEASIBLE = 3


def add_parser(sub) -> None:
    p = sub.add_parser("tune", help="search rig values (controller gains) for the least result column under "
                                    "constraints: differential evolution over study cases, on this machine "
                                    "or a Dask cluster")
    p.add_argument("tune", help="tune file (YAML; see docs/study.md, Tuning), or a rig file with --vary")
    p.add_argument("--vary", nargs=3, action="append", default=[], metavar=("KEY", "LOW", "HIGH"),
                   help="tune KEY (a rig key path) between LOW and HIGH; repeatable (the argument is then a rig)")
    p.add_argument("--minimize", default=None,
                   help="with --vary: a result column, or peak[:STATION] (the sweep's peak amplitude there; "
                        "default station: the rig's first sensor)")
    p.add_argument("--subject-to", action="append", default=[], metavar="RULE",
                   help='with --vary: COLUMN>=NUMBER or COLUMN<=NUMBER, e.g. "least_damping>=0.0006" '
                        "(the least damping ratio of stability over the rig's speed range), "
                        '"sensitivity_peak<=3" (the largest peak of the sensitivity over speed), '
                        '"gain_margin>=6" (dB), "phase_margin>=30" (deg), "delay_margin>=1e-4" (s): '
                        "the worst over the loops and speeds of rotorsim margins; repeatable")
    p.add_argument("--seed", type=any_int, default=0, help="with --vary: the search's seed")
    from ..study.tune_spec import SEARCH
    for flag, what in (("popsize", "differential evolution's population per tuned key"),
                       ("maxiter", "differential evolution's generations after the first"),
                       ("refine", "the most evaluations of the local refinement after it, 0 for none")):
        p.add_argument(f"--{flag}", type=any_int, default=None, metavar="N",
                       help=f"with --vary: {what} (default {SEARCH[flag][0]}, as a tune file's search:)")
    p.add_argument("--from-rpm", type=speed_rpm, default=None,
                   help="with --vary: the speed range of the sweep, stability and margins (default: the rig's "
                        "analysis.sweep)")
    p.add_argument("--to-rpm", type=speed_rpm, default=None, help="with --vary: see --from-rpm")
    p.add_argument("--points", type=points, default=None,
                   help="with --vary: sweep speeds (default: the rig's analysis.sweep; stability and "
                        "margins use at most 25)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="folder for tune.json, tune.csv (every evaluation), best.yaml (the rig snippet; none "
                        "when no case meets the constraints: exit status 3), tune.png")
    p.add_argument("--engine", choices=("local", "processes", "dask"), default=None,
                   help="where the cases run (default: the tune file's engine, else processes with "
                        "--workers above 1, dask with --scheduler, else local)")
    p.add_argument("--workers", type=positive_int, default=None, help="local worker processes (default: the cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a running Dask scheduler, tcp://HOST:PORT (needs rotorsim[dask])")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    add_set_option(p, implausible=False)   # a tune's rig is loaded by the study, which has no such option
    add_budget_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    import json

    from ..errors import InputError
    from ..study.tune import tune, write_tune
    from ..study.tune_spec import load_tune
    check_out_folder(args.out)
    overrides = set_overrides(args)
    spec = _flag_tune(args) if args.vary else load_tune(args.tune)
    engine = args.engine
    if engine is None and args.workers is not None and args.workers > 1:
        engine = "processes"
    bar = ProgressBar("tune")
    try:
        result = tune(spec, engine=engine, workers=args.workers, scheduler=args.scheduler, overrides=overrides,
                      progress=bar)
    except InputError as err:
        raise (_flag_names(err) if args.vary else err) from None
    finally:
        bar.close()
    if args.out is not None:
        write_tune(result, args.out)
    if args.json:
        print_text(json.dumps(result.to_dict(), indent=2))
    else:
        print_text(result.summary())
        if result.feasible:
            print_text(result.rig_snippet())
    return 0 if result.feasible else EXIT_NOTHING_FEASIBLE


SHORT = {"least_damping": "stability.least_damping_ratio",
         "least_damped_speed": "stability.least_damped_speed_rpm",
         "sensitivity_peak": "margins.sensitivity_peak",
         "gain_margin": "margins.gain_margin_db",
         "phase_margin": "margins.phase_margin_deg",
         "delay_margin": "margins.delay_margin_s"}
#: the most speeds of the stability and margins computes the flags spell (each speed of a
#: margins compute is a 401-frequency search: the sweep's points would be many times a sweep)
MOST_SPEEDS = 25


def _flag_names(err):
    """A refusal of the tune the flags spell names the flags (``--vary``, not ``vary[0].key``)."""
    import re
    from dataclasses import replace

    from ..errors import InputError
    flags = [(r"^vary\[[0-9]+\]\.key$", "--vary"), (r"^minimize$", "--minimize"),
             (r"^subject_to\[[0-9]+\]$", "--subject-to")]

    def named(p):
        flag = next((f for pattern, f in flags if re.match(pattern, p.key_path)), None)
        return p if flag is None else replace(p, key_path=flag)
    return InputError([named(p) for p in err.problems])


def _column(name: str, rig_path: str) -> str:
    """A result column from a short name: ``peak[:STATION]``, ``least_damping``, or itself."""
    if name == "peak" or name.startswith("peak:"):
        from .. import load_rig
        from ..columns import slug
        station = name[5:] if name.startswith("peak:") else None
        if station is None:
            sensors = load_rig(rig_path).sensors
            if not sensors:
                raise refuse("--minimize", name, "peak:STATION (this rig has no sensor to default to)")
            station = sensors[0].name
        return f"sweep.{slug(station)}.peak_amplitude_m"
    return SHORT.get(name, name)


def _flag_tune(args):
    """The tune the flags describe, checked like a tune file (its key paths are the flags')."""
    import os
    import re

    from ..errors import InputError
    from ..study.tune_spec import tune_from_dict
    if args.minimize is None:
        raise refuse("--minimize", None, "a result column or peak[:STATION] to minimize with --vary")
    minimize = _column(args.minimize, args.tune)
    rules = []
    for rule in args.subject_to:
        m = re.match(r"^\s*([^<>=\s]+)\s*(>=|<=)\s*(.+?)\s*$", rule)
        rules.append(f"{_column(m.group(1), args.tune)}{m.group(2)}{m.group(3)}" if m else rule)
    for key, column in [("--minimize", minimize), *(("--subject-to", r) for r in rules)]:
        if not column.startswith(("sweep.", "stability.", "margins.")):
            raise refuse(key, column, "a sweep.*, stability.* or margins.* result column, peak[:STATION], "
                         "least_damping, sensitivity_peak, gain_margin, phase_margin or delay_margin "
                         "(a tune file can compute run-ups and modes too)")
    used = " ".join([minimize, *rules])
    from .. import load_rig
    block = load_rig(args.tune).analysis.get("sweep", {})
    lo = args.from_rpm if args.from_rpm is not None else block.get("start_rpm")
    hi = args.to_rpm if args.to_rpm is not None else block.get("stop_rpm")
    n = args.points if args.points is not None else block.get("points", 201)
    if lo is None or hi is None:
        raise refuse("--from-rpm", lo, "a speed range (--from-rpm, --to-rpm, or the rig's analysis.sweep)")
    sizes = {"sweep": int(n), "stability": min(int(n), MOST_SPEEDS), "margins": min(int(n), MOST_SPEEDS)}
    compute = [{"analysis": a, "from_rpm": lo, "to_rpm": hi, "points": sizes[a]}
               for a in ("sweep", "stability", "margins") if f"{a}." in used]
    data = {"rig": os.path.abspath(args.tune), "seed": args.seed, "minimize": minimize, "subject_to": rules,
            "vary": [{"key": k, "from": lo, "to": hi} for k, lo, hi in args.vary], "compute": compute}
    search = {k: getattr(args, k) for k in ("popsize", "maxiter", "refine") if getattr(args, k) is not None}
    if search:     # checked as a tune file's search: (a bad value names search.KEY)
        data["search"] = search
    try:
        return tune_from_dict(data, source="command line")
    except InputError as err:      # a search setting came from its flag: name the flag
        from dataclasses import replace
        raise InputError([replace(p, key_path="--" + p.key_path[len("search."):])
                          if p.key_path.startswith("search.") else p for p in err.problems]) from None
