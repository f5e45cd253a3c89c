"""The study file: a base rig, the varied key paths, how cases combine, what each computes.

A minimal study (docs/study.md has every key)::

    rig: base.yaml                       # relative to the study file
    vary:
      - {key: bearings[0].kxx, values: [1.0e6, 2.0e6]}
      - {key: controller.kp, range: {from: 0.0, to: 10.0, points: 5}}
      - {key: bearings[1].kyy, distribution: normal, mean: 1.0e6, std: 1.0e5}
    combine: grid                        # grid | paired
    samples: 100                         # draws for distributions
    sampling: latin_hypercube            # monte_carlo | latin_hypercube
    seed: 1
    compute:
      - {analysis: sweep, from_rpm: 0, to_rpm: 12000, points: 601}
      - {analysis: stability, from_rpm: 0, to_rpm: 12000, points: 25}

Everything is checked here, with every problem named by its key path in the study
file; the values a case sets on the rig are checked by the rig's own rules when the
case runs (a refused value is that case's ``status``, not the study's end).
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import MISSING, InputError, Problem
from ..rig.overrides import PATH_RULE, parse_key_path
from ..rig.validate import REQUIRED, Checker, item, join
from .computes import COMPUTES, MAX_CASES

STUDY_KEYS = ("rig", "vary", "combine", "samples", "sampling", "seed", "compute", "engine", "best")
COMBINE = ("grid", "paired")
SAMPLING = ("monte_carlo", "latin_hypercube")
ENGINES = ("local", "processes", "dask")
#: each distribution's keys (all required except a truncated normal's one-sided bound)
DISTRIBUTIONS = {"normal": ("mean", "std"), "uniform": ("low", "high"), "lognormal": ("mean", "std"),
                 "truncated_normal": ("mean", "std", "low", "high")}
#: each analysis's keys, with None for "required" (declared in rotorsim/study/computes.py)
ANALYSES = {name: c.keys for name, c in COMPUTES.items()}
ANALYSIS_LIST = "{analysis: " + "|".join(ANALYSES) + ", ...}"
MAX_STUDY_BYTES = 1 * 2 ** 20


@dataclass(frozen=True)
class Vary:
    """One varied key path: fixed ``values`` (from ``values`` or ``range``) or a distribution."""

    key: str
    values: tuple | None = None
    distribution: str | None = None
    params: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Compute:
    """One analysis per case, with its settings (``analysis`` and the keys of :data:`ANALYSES`)."""

    analysis: str
    params: dict


@dataclass(frozen=True)
class Best:
    """Which case is best: the least ``minimize`` among the ok cases meeting every constraint."""

    minimize: str
    subject_to: tuple = ()      # (column, ">=" or "<=", bound)


@dataclass(frozen=True)
class StudySpec:
    rig: Path
    vary: tuple
    compute: tuple
    combine: str = "grid"
    samples: int = 1
    sampling: str = "latin_hypercube"
    seed: int = 0
    engine: dict = field(default_factory=lambda: {"type": "local"})
    best: Best | None = None
    source: str = "<study>"


def read_spec_yaml(path: str | os.PathLike, what: str = "study"):
    """The parsed mapping of a study or tune file (``what``), size-bounded; :class:`InputError`
    when it cannot be read or parsed."""
    from ..rig.loader import parse_yaml
    source = str(path)
    try:
        if os.stat(path).st_size > MAX_STUDY_BYTES:
            raise InputError([Problem("(file)", source, f"a {what} file of at most {MAX_STUDY_BYTES} bytes", source)])
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        reason = getattr(err, "strerror", None) or str(err)
        raise InputError([Problem("(file)", source, f"a readable UTF-8 {what} file ({reason})", source)]) from None
    data, problems = parse_yaml(quote_flow_key_paths(text), source)
    if problems:
        raise InputError(problems)
    return data


def load_study(path: str | os.PathLike) -> StudySpec:
    """Read and check a study file; :class:`InputError` with every problem when refused."""
    return study_from_dict(read_spec_yaml(path, "study"), str(path), base=Path(path).parent)


# `{key: bearings[0].kxx, values: [...]}`: inside a YAML flow mapping `[` opens a list, so
# the key path would be a syntax error unless quoted; the study file's one-line form
# (the minimal file) writes it bare, so such a key path is quoted before parsing
_FLOW_KEY = re.compile(r"(\{\s*key\s*:\s*)([A-Za-z0-9_][A-Za-z0-9_.-]*\[[][A-Za-z0-9_.\[-]*)(\s*[,}])")


def quote_flow_key_paths(text: str) -> str:
    """Quote a bare key path with ``[i]`` given as ``key:`` first in a flow mapping.

    Examples
    --------
    >>> quote_flow_key_paths("- {key: bearings[0].kxx, values: [1, 2]}")
    '- {key: "bearings[0].kxx", values: [1, 2]}'
    """
    return _FLOW_KEY.sub(lambda m: f'{m.group(1)}"{m.group(2)}"{m.group(3)}', text)


def study_from_dict(data, source: str = "<study>", base: Path | None = None) -> StudySpec:
    """Check a study given as a mapping; ``rig`` is relative to ``base`` (default: the current folder)."""
    ck = Checker(source)
    if not isinstance(data, dict):
        ck.add("(top level)", MISSING if data is None else data, "a mapping of study keys (" + ", ".join(STUDY_KEYS) + ")")
        raise InputError(ck.problems)
    ck.keys(data, "", STUDY_KEYS)
    rig = ck.text(data, "rig", "", what="the base rig file (a path relative to the study file)")
    combine = ck.text(data, "combine", "", default="grid", choices=COMBINE)
    sampling = ck.text(data, "sampling", "", default="latin_hypercube", choices=SAMPLING)
    samples = ck.integer(data, "samples", "", default=None, ge=1, le=MAX_CASES)
    seed = ck.integer(data, "seed", "", default=0, ge=0, le=2 ** 63 - 1)
    vary = tuple(v for v in (_vary(ck, entry, item("vary", i))
                             for i, entry in enumerate(ck.sequence(data, "vary", "", "a list of varied keys "
                                                                   "({key: ..., values|range|distribution})",
                                                                   required=True) or [])) if v is not None)
    keys = [v.key for v in vary]
    for i, k in enumerate(keys):
        if k in keys[:i]:
            ck.add(join(item("vary", i), "key"), k, "a key path varied once (it is varied before)")
    compute = tuple(c for c in (_compute(ck, entry, item("compute", i))
                                for i, entry in enumerate(ck.sequence(data, "compute", "", "a list of analyses "
                                                                      f"({ANALYSIS_LIST})",
                                                                      required=True) or [])) if c is not None)
    has_dist = any(v.distribution for v in vary)
    if has_dist and samples is None and "samples" not in data:     # a bad value is refused above, once
        ck.add("samples", MISSING, "the number of draws for the distributions (a whole number >= 1)")
    engine = _engine(ck, data.get("engine", {"type": "local"}))
    best = _best(ck, data["best"]) if "best" in data else None
    if not ck.problems and combine == "paired":
        lengths = {v.key: (len(v.values) if v.values is not None else samples) for v in vary}
        if len(set(lengths.values())) > 1:
            ck.add("combine", "paired", "varied keys of one length each when paired (here: " +
                   ", ".join(f"{k}: {n}" for k, n in lengths.items()) + ")")
    if ck.problems:
        raise InputError(ck.problems)
    base = Path.cwd() if base is None else Path(base)
    return StudySpec(rig=(base / rig), vary=vary, compute=compute, combine=combine,
                     samples=int(samples or 1), sampling=sampling, seed=int(seed), engine=engine, best=best,
                     source=source)


def _vary(ck: Checker, entry, path: str) -> Vary | None:
    entry = ck.mapping(entry, path, "a varied key: {key: PATH, values: [...]} or range: or distribution:")
    if entry is None:
        return None
    kinds = [k for k in ("values", "range", "distribution") if k in entry]
    key = ck.text(entry, "key", path, what=PATH_RULE)
    if key is not None and parse_key_path(key) is None:
        ck.add(join(path, "key"), key, PATH_RULE)
        key = None
    if len(kinds) != 1:
        ck.add(path, entry if kinds else MISSING, "exactly one of values, range or distribution")
        return None
    kind = kinds[0]
    if kind == "values":
        ck.keys(entry, path, ("key", "values"))
        values = entry["values"]
        if not isinstance(values, list) or not values:
            ck.add(join(path, "values"), values, "a non-empty list of the values to set")
            return None
        return None if key is None else Vary(key, values=tuple(values))
    if kind == "range":
        ck.keys(entry, path, ("key", "range"))
        r = ck.mapping(entry["range"], join(path, "range"), "{from: A, to: B, points: N}")
        if r is None:
            return None
        where = join(path, "range")
        ck.keys(r, where, ("from", "to", "points"))
        a, b = ck.number(r, "from", where), ck.number(r, "to", where)
        n = ck.integer(r, "points", where, ge=2, le=MAX_CASES)
        if None in (key, a, b, n):
            return None
        import numpy as np
        return Vary(key, values=tuple(float(v) for v in np.linspace(a, b, n)))
    name = ck.text(entry, "distribution", path, choices=tuple(DISTRIBUTIONS))
    if name is None:
        return None
    needed = DISTRIBUTIONS[name]
    ck.keys(entry, path, ("key", "distribution", *needed))
    params = {}
    for p in needed:
        optional = name == "truncated_normal" and p in ("low", "high")
        value = ck.number(entry, p, path, default=None if optional else REQUIRED, **(
            {"gt": 0.0} if p == "std" else {}))
        if value is not None:
            params[p] = value
    if name == "truncated_normal" and not ({"low", "high"} & set(params)) and "mean" in params:
        ck.add(path, entry, "a truncated normal with low, high or both")
    for lo, hi in (("low", "high"),):
        if lo in params and hi in params and not params[hi] > params[lo]:
            ck.add(join(path, hi), params[hi], f"a bound above low ({params[lo]:g})")
    if name == "lognormal" and "mean" in params and not params["mean"] > 0:
        ck.add(join(path, "mean"), params["mean"], "a mean > 0 (a lognormal value is positive)")
    if key is None or len(params) < sum(1 for p in needed if not (name == "truncated_normal" and p in ("low", "high"))):
        return None
    return Vary(key, distribution=name, params=params)


def _compute(ck: Checker, entry, path: str) -> Compute | None:
    entry = ck.mapping(entry, path, "an analysis: " + ANALYSIS_LIST)
    if entry is None:
        return None
    name = ck.text(entry, "analysis", path, choices=tuple(ANALYSES))
    if name is None:
        return None
    if COMPUTES[name].parse is not None:
        params = COMPUTES[name].parse(ck, entry, path)
        return None if params is None else Compute(name, params)
    spec = ANALYSES[name]
    ck.keys(entry, path, ("analysis", *spec))
    before = len(ck.problems)
    params = {}
    for key, default in spec.items():
        required = default is None
        if key == "avc":
            value = entry.get("avc", None)
            if value not in (None, True, False, "on", "off"):
                ck.add(join(path, "avc"), value, "on or off (default: on with a controller)")
            params["avc"] = None if value is None else value in (True, "on")
        elif key == "at":
            at = entry.get("at", [])
            if not isinstance(at, list):
                ck.add(join(path, "at"), at, "a list of shaft positions (m)")
                at = []
            params["at"] = tuple(v for v in (ck.value_number(x, item(join(path, "at"), i)) for i, x in enumerate(at))
                                 if v is not None)
        elif key in ("points", "count", "modes"):
            value = ck.integer(entry, key, path, default=REQUIRED if required else None,
                               ge=2 if key == "points" else 1, le=MAX_CASES)
            params[key] = value if value is not None or key not in ("count",) else default
            if key == "modes" and name == "runup" and value is None:
                params[key] = default
        else:
            bounds = {"gt": 0.0} if key in ("duration_s", "max_frequency_hz") else {"ge": 0.0}
            params[key] = ck.number(entry, key, path, default=REQUIRED if required else None, **bounds)
    if name != "modes" and len(ck.problems) == before and not params["to_rpm"] > params["from_rpm"] \
            and name != "runup":
        ck.add(join(path, "to_rpm"), params["to_rpm"], f"a speed above from_rpm ({params['from_rpm']:g})")
    return None if len(ck.problems) > before else Compute(name, params)


def _engine(ck: Checker, value) -> dict:
    if isinstance(value, str):
        value = {"type": value}
    value = ck.mapping(value, "engine", "local, processes, dask, or {type: ..., workers: N, scheduler: ADDRESS}")
    if value is None:
        return {"type": "local"}
    ck.keys(value, "engine", ("type", "workers", "scheduler", "batch"))
    kind = ck.text(value, "type", "engine", default="local", choices=ENGINES)
    workers = ck.integer(value, "workers", "engine", default=None, ge=1, le=4096)
    batch = ck.integer(value, "batch", "engine", default=None, ge=1, le=MAX_CASES)
    scheduler = ck.text(value, "scheduler", "engine", default=None, what="a Dask scheduler address (tcp://HOST:PORT)")
    if scheduler is not None:         # the address's form here; who answers there when the study runs
        from .scheduler import parse_address
        try:
            parse_address(scheduler, "engine.scheduler")
        except InputError as err:
            ck.add("engine.scheduler", scheduler, err.problems[0].expected)
            scheduler = None
    return {"type": kind, "workers": workers, "scheduler": scheduler, "batch": batch}


def _best(ck: Checker, value) -> Best | None:
    value = ck.mapping(value, "best", "{minimize: COLUMN, subject_to: ['COLUMN>=BOUND', ...]}")
    if value is None:
        return None
    ck.keys(value, "best", ("minimize", "subject_to"))
    minimize = ck.text(value, "minimize", "best", what="a result column, e.g. sweep.disk_x.peak_amplitude_m")
    rules = value.get("subject_to", [])
    if isinstance(rules, str):
        rules = [rules]
    out = []
    for i, rule in enumerate(rules if isinstance(rules, list) else [rules]):
        parsed = parse_constraint(rule)
        if parsed is None:
            ck.add(item("best.subject_to", i), rule, "a constraint COLUMN>=NUMBER or COLUMN<=NUMBER")
        else:
            out.append(parsed)
    return None if minimize is None else Best(minimize, tuple(out))


# a margin column is empty when no loop crosses at any speed: an infinite margin
_MARGIN_COLUMN = re.compile(r"^margins(_[0-9]+)?\.(gain_margin_db|phase_margin_deg|delay_margin_s)$")


def constraint_number(row: dict, column: str) -> float | None:
    """The value a constraint compares: the column's number in an ok row, +inf for an empty
    margin column (no crossover: an infinite margin), else None (the case failed, or no number).

    Examples
    --------
    >>> constraint_number({"status": "ok", "margins.phase_margin_deg": None}, "margins.phase_margin_deg")
    inf
    >>> constraint_number({"status": "failed: ...", "margins.phase_margin_deg": None}, "margins.phase_margin_deg")
    """
    if row.get("status") != "ok":
        return None
    value = row.get(column)
    if value is None and column in row and _MARGIN_COLUMN.match(column):
        return float("inf")
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value:
        return None
    return float(value)


def parse_constraint(rule):
    """``"stability.least_damping_ratio>=0.02"`` -> (column, ">=", 0.02), or None."""
    from ..number_grammar import parse_number
    if not isinstance(rule, str):
        return None
    for op in (">=", "<="):
        if op in rule:
            column, _, bound = rule.partition(op)
            value = parse_number(bound)
            if column.strip() and value is not None:
                return column.strip(), op, value
    return None
