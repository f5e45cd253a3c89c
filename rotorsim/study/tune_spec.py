"""The tune file: a base rig, the tuned key paths with their bounds, an objective and constraints.

A tune file (docs/study.md, "Tuning")::

    rig: base.yaml                        # relative to the tune file
    vary:
      - {key: controller.kp, from: 0.0, to: 20.0}
      - {key: controller.kd, from: 0.0, to: 0.2}
    compute:                              # as a study's compute
      - {analysis: sweep, from_rpm: 6000, to_rpm: 14000, points: 41}
      - {analysis: stability, from_rpm: 0, to_rpm: 12000, points: 2}
    minimize: sweep.disk_x.peak_amplitude_m
    subject_to: ["stability.least_damping_ratio>=0.0006"]
    seed: 1
    search: {popsize: 8, maxiter: 30, tol: 0.001, refine: 40}    # differential evolution, then COBYQA
    engine: local                         # local | processes | dask, as a study's

``compute``, ``engine`` and the constraint grammar are the study file's
(:mod:`rotorsim.study.spec`), checked by the same code, so a tune reads like the
study whose ``best:`` it searches for without the grid.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import MISSING, InputError
from ..rig.overrides import PATH_RULE, parse_key_path
from ..rig.validate import Checker, item, join
from .spec import ANALYSIS_LIST, _compute, _engine, parse_constraint, read_spec_yaml

TUNE_KEYS = ("rig", "vary", "compute", "minimize", "subject_to", "seed", "search", "engine")
#: the search's settings: default, least, most (differential evolution's popsize, maxiter
#: and tol; refine: the most evaluations of the local refinement after it, 0 for none)
SEARCH = {"popsize": (8, 2, 200), "maxiter": (30, 1, 10_000), "tol": (1e-3, 0.0, 1.0), "refine": (40, 0, 100_000)}


@dataclass(frozen=True)
class Bound:
    """One tuned key path and the box it is searched in."""

    key: str
    low: float
    high: float


@dataclass(frozen=True)
class TuneSpec:
    rig: Path
    vary: tuple          # Bound
    compute: tuple       # spec.Compute
    minimize: str
    subject_to: tuple = ()     # (column, ">=" or "<=", bound)
    seed: int = 0
    search: dict = field(default_factory=lambda: {k: v[0] for k, v in SEARCH.items()})
    engine: dict = field(default_factory=lambda: {"type": "local"})
    source: str = "<tune>"


def load_tune(path: str | os.PathLike) -> TuneSpec:
    """Read and check a tune file; :class:`InputError` with every problem when refused."""
    return tune_from_dict(read_spec_yaml(path, "tune"), str(path), base=Path(path).parent)


def tune_from_dict(data, source: str = "<tune>", base: Path | None = None) -> TuneSpec:
    """Check a tune given as a mapping; ``rig`` is relative to ``base`` (default: the current folder)."""
    ck = Checker(source)
    if not isinstance(data, dict):
        ck.add("(top level)", MISSING if data is None else data, "a mapping of tune keys (" + ", ".join(TUNE_KEYS) + ")")
        raise InputError(ck.problems)
    ck.keys(data, "", TUNE_KEYS)
    rig = ck.text(data, "rig", "", what="the base rig file (a path relative to the tune file)")
    seed = ck.integer(data, "seed", "", default=0, ge=0, le=2 ** 32 - 1)
    entries = ck.sequence(data, "vary", "", "a list of tuned keys ({key: PATH, from: LOW, to: HIGH})",
                          required=True) or []
    vary = tuple(b for b in (_bound(ck, e, item("vary", i)) for i, e in enumerate(entries)) if b is not None)
    keys = [b.key for b in vary]
    for i, k in enumerate(keys):
        if k in keys[:i]:
            ck.add(join(item("vary", i), "key"), k, "a key path tuned once (it is tuned before)")
    compute = tuple(c for c in (_compute(ck, e, item("compute", i))
                                for i, e in enumerate(ck.sequence(data, "compute", "", "a list of analyses "
                                                                  f"({ANALYSIS_LIST})",
                                                                  required=True) or [])) if c is not None)
    minimize = ck.text(data, "minimize", "", what="a result column, e.g. sweep.disk_x.peak_amplitude_m")
    rules = data.get("subject_to", [])
    rules = [rules] if isinstance(rules, str) else rules
    constraints = []
    for i, rule in enumerate(rules if isinstance(rules, list) else [rules]):
        parsed = parse_constraint(rule)
        if parsed is None:
            ck.add(item("subject_to", i), rule, "a constraint COLUMN>=NUMBER or COLUMN<=NUMBER")
        else:
            constraints.append(parsed)
    search = _search(ck, data.get("search", {}))
    engine = _engine(ck, data.get("engine", {"type": "local"}))
    if ck.problems:
        raise InputError(ck.problems)
    base = Path.cwd() if base is None else Path(base)
    return TuneSpec(rig=base / rig, vary=vary, compute=compute, minimize=minimize, subject_to=tuple(constraints),
                    seed=int(seed), search=search, engine=engine, source=source)


def _bound(ck: Checker, entry, path: str) -> Bound | None:
    entry = ck.mapping(entry, path, "a tuned key: {key: PATH, from: LOW, to: HIGH}")
    if entry is None:
        return None
    ck.keys(entry, path, ("key", "from", "to"))
    key = ck.text(entry, "key", path, what=PATH_RULE)
    if key is not None and parse_key_path(key) is None:
        ck.add(join(path, "key"), key, PATH_RULE)
        key = None
    low, high = ck.number(entry, "from", path), ck.number(entry, "to", path)
    if low is not None and high is not None and not high > low:
        ck.add(join(path, "to"), high, f"an upper bound above from ({low:g})")
        return None
    return None if None in (key, low, high) else Bound(key, float(low), float(high))


def _search(ck: Checker, value) -> dict:
    value = ck.mapping(value, "search", "{popsize: N, maxiter: N, tol: X, refine: N} (differential evolution, "
                                        "then a local refinement)")
    if value is None:
        return {k: v[0] for k, v in SEARCH.items()}
    ck.keys(value, "search", tuple(SEARCH))
    out = {}
    for key, (default, low, high) in SEARCH.items():
        if key == "tol":
            out[key] = ck.number(value, key, "search", default=default, ge=low, le=high)
        else:
            out[key] = ck.integer(value, key, "search", default=default, ge=low, le=high)
    return out
