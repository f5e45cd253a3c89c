"""``rotorsim.study``: run a study's cases on an engine, journal the rows, return the table."""
from __future__ import annotations

import time
from pathlib import Path

from .. import budget
from ..errors import InputError, Problem
from .case import CaseContext
from .computes import COMPUTES
from .engines import batches, dask_workers, default_workers, run_dask, run_local, run_processes
from .result import StudyResult
from .sampling import case_count, cases
from .spec import MAX_CASES, ENGINES, StudySpec, constraint_number, load_study
from .journal import Journal, fingerprint
from .lock import FolderLock


def case_estimate(plant, compute) -> budget.Estimate:
    """The work of one case: the sum of its computes' estimates (rotorsim/budget.py)."""
    parts = [COMPUTES[c.analysis].estimate(plant, c.params) for c in compute]
    return budget.Estimate(max((e.memory_bytes for e in parts), default=0.0), sum(e.seconds for e in parts),
                           " + ".join(e.work for e in parts))


def check_study_budget(spec: StudySpec, plant, n_cases: int, workers: int) -> budget.Estimate:
    """Refuse a study whose estimated work (cases x one case's, over the workers) exceeds the budget."""
    one = case_estimate(plant, spec.compute)
    n_columns = 8 + len(spec.vary) + 4 * len(spec.compute) * (1 + len(plant.sensors))
    total = budget.Estimate(one.memory_bytes * min(workers, n_cases) + n_cases * n_columns * budget.VALUE_BYTES,
                            n_cases * one.seconds / workers,
                            f"a study of {n_cases} cases on {workers} worker(s), each {one.work}")
    key = "samples" if any(v.distribution for v in spec.vary) else "vary"
    return budget.require(total, key, n_cases, spec.source)


def _best(rows, best):
    """Index of the ok row meeting every constraint with the least objective (None if none)."""
    if best is None:
        return None
    pick = None
    for i, r in enumerate(rows):
        value = r.get(best.minimize)
        if r.get("status") != "ok" or not isinstance(value, (int, float)):
            continue
        fine = all((v := constraint_number(r, c)) is not None and (v >= b if op == ">=" else v <= b)
                   for c, op, b in best.subject_to)
        if fine and (pick is None or value < rows[pick][best.minimize]):
            pick = i
    return pick


def study(spec, out=None, engine: str | None = None, workers: int | None = None, scheduler: str | None = None,
          client=None, resume: bool = False, progress=None, batch_size: int | None = None,
          scheduler_timeout_s: float | None = None) -> StudyResult:
    """Run a study: every case's rig built once, every compute run on it, one row per case.

    Parameters
    ----------
    spec : str, path-like or StudySpec
        The study file (:mod:`rotorsim.study.spec`) or a checked spec.
    out : folder, optional
        Rows are journalled there as batches finish (``cases.partial.jsonl``) and the
        table written whole at the end (``cases.csv``, ``cases.json``, ``study.png``).
    engine : {"local", "processes", "dask"}, optional
        Default: the study file's ``engine``, else ``dask`` when a ``client`` or
        ``scheduler`` is given, else ``local``.
    workers : int, optional
        Processes of the ``processes`` engine (default: the cores).
    scheduler, client
        The Dask scheduler's address, or a ``dask.distributed.Client``.
    scheduler_timeout_s : float, optional
        How long to wait for the scheduler to answer (default 10 s, rotorsim/study/scheduler.py).
    resume : bool
        Keep the rows journalled in ``out`` by an interrupted run of the same study: each
        row is validated (rotorsim/study/journal.py) and the ones that do not are
        computed again (a warning says how many and why).
    progress : callable, optional
        ``progress(fraction)`` after each batch.

    Returns
    -------
    StudyResult

    Raises
    ------
    InputError
        Also when another live run holds ``out`` (rotorsim/study/lock.py).
    """
    if out is None:
        return _study(spec, None, engine, workers, scheduler, client, resume, progress, batch_size,
                      scheduler_timeout_s)
    with FolderLock(out, "--out"):
        return _study(spec, out, engine, workers, scheduler, client, resume, progress, batch_size,
                      scheduler_timeout_s)


def _study(spec, out, engine, workers, scheduler, client, resume, progress, batch_size,
           scheduler_timeout_s) -> StudyResult:
    import warnings

    from ..plant import build
    from ..rig import load_rig
    from ..rig.loader import read_rig_data
    if not isinstance(spec, StudySpec):
        spec = load_study(spec)
    conf = spec.engine
    engine = engine or (conf["type"] if conf["type"] != "local" else None) or \
        ("dask" if client is not None or scheduler or conf.get("scheduler") else "local")
    if engine not in ENGINES:
        raise InputError([Problem("engine", engine, "one of " + ", ".join(ENGINES), "study")])
    scheduler_key = "engine.scheduler" if not scheduler and conf.get("scheduler") else "--scheduler"
    scheduler = scheduler or conf.get("scheduler")
    base, _ = read_rig_data(spec.rig)
    base_rig = load_rig(spec.rig)      # the base must stand on its own
    n = case_count(spec)
    if n > MAX_CASES:
        raise InputError([Problem("vary", n, f"at most {MAX_CASES} cases", spec.source)])
    if engine == "dask" and client is None:
        from .engines import dask_client
        client = dask_client(scheduler, scheduler_timeout_s, scheduler_key)
        own_client = True
    else:
        own_client = False
    try:
        n_workers = {"local": 1, "processes": workers or conf.get("workers") or default_workers(),
                     "dask": dask_workers(client) if client is not None else 1}[engine]
        plant = build(base_rig)
        if spec.best is not None:      # a best: naming no column would end as "no case meets" (names.py)
            from .names import check_named_columns
            check_named_columns([("best.minimize", spec.best.minimize)] +
                                [(f"best.subject_to[{i}]", c) for i, (c, _, _) in enumerate(spec.best.subject_to)],
                                plant, spec.compute, [v.key for v in spec.vary], spec.source)
        check_study_budget(spec, plant, n, n_workers)
        todo = list(enumerate(cases(spec)))
        context = CaseContext(base=base, source=str(spec.rig), compute=spec.compute)
        journal = None if out is None else Journal(out, fingerprint(base, [v for _, v in todo], spec.compute),
                                                   resume, cases=dict(todo))
        done = dict(journal.done) if journal else {}
        if journal and journal.rejected:
            warnings.warn(f"--resume: {journal.rejected_text()} journal rows did not validate and are not "
                          f"used; kept {len(done)} rows of {n} cases, computing the other {n - len(done)}",
                          stacklevel=2)
        work = batches([c for c in todo if c[0] not in done], n_workers, batch_size or conf.get("batch"))
        runner = {"local": lambda: run_local(context, work),
                  "processes": lambda: run_processes(context, work, n_workers),
                  "dask": lambda: run_dask(context, work, client=client)}[engine]
        start = time.perf_counter()
        try:
            for rows in runner():
                for r in rows:
                    done[r["case"]] = r
                if journal:
                    journal.add(rows)
                if progress is not None:
                    progress(len(done) / max(n, 1))
        finally:
            if journal:     # kept until the results are written whole (unlinked below)
                journal.close(finished=False)
        seconds = time.perf_counter() - start
    finally:
        if own_client:
            client.close()
    rows = [done[i] for i in sorted(done)]
    result = StudyResult(rows=rows, varied=[v.key for v in spec.vary], best=_best(rows, spec.best),
                         objective=spec.best.minimize if spec.best else None,
                         constraints=spec.best.subject_to if spec.best else (), source=spec.source,
                         engine=engine, seconds=seconds)
    if out is not None:
        write_study(result, out)
        (Path(out) / "cases.partial.jsonl").unlink(missing_ok=True)
    return result


def write_study(result: StudyResult, out) -> list:
    """``cases.csv``, ``cases.json`` (and ``cases.parquet`` with pyarrow), ``study.png``, as one set."""

    from ..io import csv_bytes, json_bytes, plot_png, write_file_set
    files = {"cases.json": json_bytes(result.to_dict()), "cases.csv": csv_bytes(*result.csv_table())}
    parquet = _parquet_bytes(result)
    if parquet is not None:
        files["cases.parquet"] = parquet
    files["study.png"] = plot_png(result)
    return write_file_set(out, "cases", files)


def _parquet_bytes(result: StudyResult):
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    import io
    from .table import cell
    table = pa.table({k: [v if isinstance(v, (int, float, bool)) or v is None else cell(v)
                          for v in result.column(k)] for k in result.columns})
    buf = io.BytesIO()
    pq.write_table(table, buf)
    return buf.getvalue()

