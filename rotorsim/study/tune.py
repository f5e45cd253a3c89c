"""``rotorsim.tune``: a global search (differential evolution) over rig values for a study's best case.

Each candidate is a case of a study (:func:`rotorsim.study.case.run_case`): the base
rig with the candidate's values set, built, every compute run on it, one row.  The
search is scipy's ``differential_evolution`` with ``vectorized=True`` and
``updating="deferred"``: every generation's population arrives in one call, so it
goes out as one set of batches to the engine (this process, a pool of processes or a
Dask cluster: :class:`Evaluator`), and the objective and constraints of a member are
columns of its row.  Constraints are scipy's (Deb's feasibility rules: a feasible
member beats an infeasible one, two infeasible ones compare by violation); a case
that fails (a refused value, a singular solve) is infeasible by a constraint of its
own, so it never becomes the best.  Then a local refinement (COBYQA, bounded and
constrained, :mod:`rotorsim.study.tune_refine`) starts from the best feasible case
found and runs at most ``search.refine`` more cases through the same engine; the
answer is the best feasible case of all.  The generator is seeded, the refinement is
deterministic and the rows do not depend on the engine, so one seed gives one answer
on every engine.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from .. import budget
from ..errors import InputError, Problem
from ..results_repr import short_repr
from .case import CaseContext
from .engines import batches, default_workers
from .names import check_named_columns, check_tuned_keys
from .result import StudyResult
from .run import case_estimate
from .spec import constraint_number
from .tune_engine import Evaluator
from .tune_refine import refine
from .tune_report import closest, constraint_reach, infeasible_lines
from .tune_spec import TuneSpec, load_tune

#: a failed case's constraint value: far outside any bound
_FAILED = -1.0e300


@dataclass
class TuneResult:
    """The best rig values found, the objective and constraints there, and every evaluation.

    ``best`` maps each tuned key path to its value; ``row`` is that case's row;
    ``evaluations`` is how many cases were run (each distinct candidate once), of which
    ``refined`` by the local refinement after ``generations`` of differential evolution;
    ``table`` is a :class:`StudyResult` of all of them in the order they ran.
    """
    __repr__ = short_repr

    best: dict
    objective: str
    value: float | None
    constraints: tuple
    row: dict
    evaluations: int
    generations: int
    converged: bool
    table: StudyResult
    engine: str = "local"
    seconds: float = 0.0
    source: str = ""
    refined: int = 0
    reach: list = field(default_factory=list)     # tune_report.constraint_reach: each constraint's best seen

    @property
    def feasible(self) -> bool:
        return self.value is not None

    def to_dict(self) -> dict:
        return {"tune": self.source, "best": self.best, "objective": self.objective, "value": self.value,
                "feasible": self.feasible,
                "subject_to": [{"column": c, "op": op, "bound": b, "value": self.row.get(c)}
                               for c, op, b in self.constraints],
                "evaluations": self.evaluations, "generations": self.generations, "converged": self.converged,
                "refinement_evaluations": self.refined,
                "constraints_reached": self.reach,
                "closest_constraint": None if self.feasible else closest(self.reach),
                "engine": self.engine, "seconds": self.seconds}

    def csv_table(self):
        return self.table.csv_table()

    def rig_snippet(self) -> str:
        """The best values as rig-file YAML (a key path with ``[i]`` as the ``--set`` it takes).

        A search with no feasible case has no best values: the snippet's first line says
        INFEASIBLE and the least-violation values follow as comments only (nothing to paste)."""
        if not self.feasible:
            return (f"# INFEASIBLE: rotorsim tune {self.source}: no evaluated case of {self.evaluations} meets the "
                    "constraints; the search's least violation, not a result:\n" +
                    "".join(f"# --set {k}={v!r}\n" for k, v in self.best.items()))
        lines = [f"# rotorsim tune {self.source}: {self.objective} = {self.value!r}"
                 f" after {self.evaluations} evaluations"]
        nested: dict = {}
        for key, value in self.best.items():
            if "[" in key:
                lines.append(f"# --set {key}={value!r}")
                continue
            node = nested
            *head, last = key.split(".")
            for part in head:
                node = node.setdefault(part, {})
            node[last] = value

        def emit(node, depth):
            for k, v in node.items():
                if isinstance(v, dict):
                    lines.append("  " * depth + f"{k}:")
                    emit(v, depth + 1)
                else:
                    lines.append("  " * depth + f"{k}: {v!r}")
        emit(nested, 0)
        return "\n".join(lines) + "\n"

    def summary(self) -> str:
        where = ", ".join(f"{k} = {v:.6g}" for k, v in self.best.items())
        head = (f"{self.source}: {self.evaluations} evaluations ({self.generations} generations of differential"
                f" evolution{', converged' if self.converged else ''}, then {self.refined} refining;"
                f" {self.engine} engine, {self.seconds:.3g} s)")
        if not self.feasible:
            return "\n".join([head, *infeasible_lines(self.reach), f"  the search's least violation: {where}"])
        lines = [head, f"  best: {where}", f"  {self.objective} = {self.value:.6g}"]
        lines += [f"  {c} = {self.row.get(c)!r} ({op} {b:g})" for c, op, b in self.constraints]
        return "\n".join(lines)

    def plot(self):
        """The evaluations against the tuned keys; an infeasible search says so in the title."""
        fig = self.table.plot()
        if not self.feasible:
            fig.suptitle(f"{self.source}: {len(self.table.rows)} cases, INFEASIBLE: none meets\n"
                         + ", ".join(f"{c} {op} {b:g}" for c, op, b in self.constraints), fontsize=10, color="C3")
            fig.subplots_adjust(top=0.87)       # room for the second title line
        return fig


def _number(row, column):
    v = row.get(column) if row.get("status") == "ok" else None
    return float(v) if isinstance(v, (int, float)) and np.isfinite(v) else None


def _best_feasible(rows, spec):
    """The ok row with the least objective meeting every constraint as written, or None."""
    pick, least = None, np.inf
    for r in rows:
        v = _number(r, spec.minimize)
        if v is None or not v < least:
            continue
        if all((c := constraint_number(r, col)) is not None and (c >= b if op == ">=" else c <= b)
               for col, op, b in spec.subject_to):
            pick, least = r, v
    return pick


def most_evaluations(spec: TuneSpec) -> int:
    """The most cases a search runs: the population in the first generation and every other, then
    the refinement's.  scipy's population is popsize x keys, at least 5, and a Sobol' start
    (``init="sobol"``) rounds it up to a power of 2."""
    members = 2 ** math.ceil(math.log2(max(5, spec.search["popsize"] * len(spec.vary))))
    return members * (spec.search["maxiter"] + 1) + spec.search["refine"]


def check_tune_budget(spec: TuneSpec, plant, workers: int) -> budget.Estimate:
    """Refuse a search whose most evaluations, each a case's estimated work, exceed the work budget."""
    one = case_estimate(plant, spec.compute)
    n = most_evaluations(spec)
    total = budget.Estimate(one.memory_bytes * workers, n * one.seconds / workers,
                            f"a search of at most {n} cases on {workers} worker(s), each {one.work}")
    return budget.require(total, "search.maxiter", spec.search["maxiter"], spec.source)


def tune(spec, engine: str | None = None, workers: int | None = None, scheduler: str | None = None, client=None,
         overrides: dict | None = None, progress=None) -> TuneResult:
    """Search the tune file's box for the least objective meeting its constraints.

    Parameters
    ----------
    spec : str, path-like or TuneSpec
        The tune file (:mod:`rotorsim.study.tune_spec`) or a checked spec.
    engine : {"local", "processes", "dask"}, optional
        As :func:`rotorsim.study`: default the file's ``engine``, else ``dask`` with a
        ``client`` or ``scheduler``, else ``local``.
    workers, scheduler, client
        As :func:`rotorsim.study`.
    overrides : dict, optional
        Key path -> value set on the base rig first (the command line's ``--set``);
        a tuned key may not be among them.
    progress : callable, optional
        ``progress(fraction)`` after each generation (of ``search.maxiter``).

    Returns
    -------
    TuneResult
    """
    from ..plant import build
    from ..rig import load_rig
    from scipy.optimize import NonlinearConstraint, differential_evolution

    from ..rig.loader import read_rig_data
    from ..rig.overrides import apply_overrides
    from .spec import ENGINES
    if not isinstance(spec, TuneSpec):
        spec = load_tune(spec)
    overrides = dict(overrides or {})
    clash = [b.key for b in spec.vary if b.key in overrides]
    if clash:
        raise InputError([Problem("--set", k, "a key path that is not tuned (the tune file varies it)", spec.source)
                          for k in clash])
    conf = spec.engine
    engine = engine or (conf["type"] if conf["type"] != "local" else None) or \
        ("dask" if client is not None or scheduler or conf.get("scheduler") else "local")
    if engine not in ENGINES:
        raise InputError([Problem("engine", engine, "one of " + ", ".join(ENGINES), "tune")])
    base, _ = read_rig_data(spec.rig)
    base_rig = load_rig(spec.rig, overrides=overrides)     # the base (with --set) must stand on its own
    base, _ = apply_overrides(base, overrides, str(spec.rig))
    context = CaseContext(base=base, source=str(spec.rig), compute=spec.compute)
    keys = [b.key for b in spec.vary]
    rows: list = []
    seen: dict = {}
    base_plant = build(base_rig)
    check_tuned_keys(base, spec.vary, spec.source, str(spec.rig))
    check_named_columns([("minimize", spec.minimize)] + [(f"subject_to[{i}]", c) for i, (c, _, _) in
                                                         enumerate(spec.subject_to)],
                        base_plant, spec.compute, keys, spec.source)
    check_tune_budget(spec, base_plant, workers or conf.get("workers") or default_workers()
                      if engine == "processes" else 1)
    evaluator = Evaluator(engine, context, workers=workers or conf.get("workers") or default_workers(),
                          scheduler=scheduler or conf.get("scheduler"), client=client)

    def ensure(x):       # (N, S) from scipy, or (N,) for one member
        pop = np.atleast_2d(np.asarray(x, dtype=float).T)
        fresh = [tuple(map(float, p)) for p in pop]
        fresh = list(dict.fromkeys(p for p in fresh if p not in seen))
        if fresh:
            cases = [(len(rows) + i, dict(zip(keys, p))) for i, p in enumerate(fresh)]
            got = evaluator.rows(batches(cases, evaluator.workers))
            for p, r in zip(fresh, got):
                seen[p] = r
                rows.append(r)
            if not any(_number(r, spec.minimize) is not None for r in rows) and \
                    all(r.get("status") == "ok" for r in got):
                have = sorted(k for k in got[0] if k not in ("case", "status", "warnings", *keys))
                raise InputError([Problem("minimize", spec.minimize, "a numeric result column of the computes (one "
                                          "of " + ", ".join(have) + ")", spec.source)])
        return [seen[tuple(map(float, p))] for p in pop]

    def objective(x):
        return np.array([_number(r, spec.minimize) if _number(r, spec.minimize) is not None else np.inf
                         for r in ensure(x)])

    def constraint_values(x):
        out = []
        for r in ensure(x):
            ok = r.get("status") == "ok" and _number(r, spec.minimize) is not None
            vals = [1.0 if ok else _FAILED]
            for c, op, b in spec.subject_to:
                v = constraint_number(r, c)
                vals.append(_FAILED if v is None else (v if op == ">=" else -v))
            out.append(vals)
        return np.array(out).T      # (M, S)

    lower = [1.0] + [b if op == ">=" else -b for _, op, b in spec.subject_to]
    generation = [0]

    def callback(intermediate_result):
        generation[0] += 1
        if progress is not None:
            progress(min(1.0, generation[0] / spec.search["maxiter"]))

    start = time.perf_counter()
    try:
        found = differential_evolution(
            objective, [(b.low, b.high) for b in spec.vary], popsize=spec.search["popsize"],
            maxiter=spec.search["maxiter"], tol=spec.search["tol"], rng=spec.seed, polish=False, init="sobol",
            vectorized=True, updating="deferred", callback=callback,
            constraints=NonlinearConstraint(constraint_values, lower, np.inf))
        generations = int(found.nit)
        searched = len(rows)
        best = _best_feasible(rows, spec)
        if best is not None:
            refine(lambda pts: ensure(np.asarray(pts).T), _number, constraint_number, spec, [best[k] for k in keys],
                   spec.search["refine"])
    finally:
        evaluator.close()
    seconds = time.perf_counter() - start
    row = _best_feasible(rows, spec)
    feasible = row is not None
    if row is None:        # nothing met the constraints: differential evolution's least violation
        x = tuple(map(float, found.x))
        row = seen[x] if x in seen else ensure(np.array(x))[0]
    x = tuple(row[k] for k in keys)
    value = _number(row, spec.minimize) if feasible else None
    table = StudyResult(rows=rows, varied=keys, objective=spec.minimize, constraints=spec.subject_to,
                        best=rows.index(row) if feasible else None, source=spec.source, engine=engine,
                        seconds=seconds)
    return TuneResult(best=dict(zip(keys, x)), objective=spec.minimize, value=value, constraints=spec.subject_to,
                      row=row, evaluations=len(rows), generations=generations, converged=bool(found.success),
                      table=table, engine=engine, seconds=seconds, source=spec.source, refined=len(rows) - searched,
                      reach=constraint_reach(rows, spec.subject_to, keys))


def write_tune(result: TuneResult, out) -> list:
    """``tune.json``, ``tune.csv`` (every evaluation), ``best.yaml`` (the rig snippet), ``tune.png``, as one set.

    A search with no feasible case writes no ``best.yaml`` (and removes one an earlier run
    left in ``out``: it is not this search's answer); ``tune.json`` says ``"feasible": false``
    with each constraint's best value seen."""
    from pathlib import Path

    from ..io import csv_bytes, json_bytes, plot_png, write_file_set
    files = {"tune.json": json_bytes(result.to_dict()), "tune.csv": csv_bytes(*result.csv_table())}
    if result.feasible:
        files["best.yaml"] = result.rig_snippet().encode("utf-8")
    files["tune.png"] = plot_png(result)
    written = write_file_set(out, "tune", files)
    if not result.feasible:
        (Path(out) / "best.yaml").unlink(missing_ok=True)
    return written
