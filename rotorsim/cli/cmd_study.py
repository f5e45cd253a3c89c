"""``rotorsim study STUDY.yaml [--out DIR] [--workers N | --scheduler tcp://HOST:PORT] [--resume]``."""
from __future__ import annotations

from .common import add_budget_options, check_out_folder, finite_float, positive_int, print_text, refuse
from .progress import ProgressBar


def add_parser(sub) -> None:
    p = sub.add_parser("study", help="many cases of one rig (grid, Monte Carlo, Latin hypercube) on this "
                                     "machine or a Dask cluster; one table row per case")
    p.add_argument("study", help="study file (YAML; see docs/study.md)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="folder for cases.csv, cases.json and study.png (rows are journalled there as cases "
                        "finish, so --resume can continue an interrupted study)")
    p.add_argument("--engine", choices=("local", "processes", "dask"), default=None,
                   help="where the cases run (default: the study file's engine, else processes with "
                        "--workers above 1, dask with --scheduler, else local)")
    p.add_argument("--workers", type=positive_int, default=None, help="local worker processes (default: the cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a running Dask scheduler, tcp://HOST:PORT (needs rotorsim[dask])")
    p.add_argument("--scheduler-timeout-s", type=finite_float, default=None, metavar="S",
                   help="how long to wait for the scheduler to answer (default 10 s; something other than "
                        "a Dask scheduler at the address is refused after it)")
    p.add_argument("--resume", action="store_true",
                   help="keep the rows an interrupted run of this study journalled in --out")
    p.add_argument("--json", action="store_true", help="print the table as JSON on stdout")
    add_budget_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    import json

    from ..study import load_study, study
    check_out_folder(args.out)
    if args.resume and args.out is None:
        raise refuse("--resume", True, "an --out folder holding the interrupted study's rows")
    spec = load_study(args.study)
    engine = args.engine
    if engine is None and args.workers is not None and args.workers > 1:
        engine = "processes"
    bar = ProgressBar("study")
    try:
        result = study(spec, out=args.out, engine=engine, workers=args.workers, scheduler=args.scheduler,
                       resume=args.resume, progress=bar, scheduler_timeout_s=args.scheduler_timeout_s)
    finally:
        bar.close()
    if args.json:
        print_text(json.dumps(result.to_dict(), indent=2))
    else:
        print_text(result.summary())
    return 0
