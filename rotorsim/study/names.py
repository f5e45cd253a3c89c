"""What a study or tune may name: the result columns its computes make, the rig's numbers.

A ``best.minimize`` (or a tune's ``minimize``, a constraint) naming a column no
compute makes would otherwise run every case and end as "no case meets the
constraints"; a tuned key path that is no key of the rig (``nowhere.x``) would run
every case refused.  Both are the spec's mistake, refused before anything runs, with
what there is to choose from.

The columns are those the computes declare (:mod:`rotorsim.study.computes`),
named from the base plant's stations; tests/test_study_names.py checks them against
the rows of real cases.
"""
from __future__ import annotations

import re

from ..errors import InputError, Problem
from .case import prefixes
from .computes import COMPUTES

#: columns of each analysis that hold no number (not to minimize or constrain)
_NOT_NUMBERS = ("stable", "unstable_ranges_rpm", "sensitivity_zone")
#: the most names a refusal lists
SHOWN = 40


def result_columns(plant, compute) -> list[str]:
    """Every result column the computes make on ``plant``, in the order a row has them (each
    compute's declaration names its own: rotorsim/study/computes.py)."""
    return [name for c, prefix in zip(compute, prefixes(compute))
            for name in COMPUTES[c.analysis].column_names(plant, c.params, prefix)]


def numeric_columns(columns) -> list[str]:
    return [c for c in columns if c.rsplit(".", 1)[-1] not in _NOT_NUMBERS]


def renames_stations(keys) -> bool:
    """A varied key that can change a station's name (a sensor's name, an imbalance position a
    run-up without sensors watches): the base rig's columns are then not every case's."""
    return any(re.match(r"^(sensors|imbalance)(\[[0-9]+\])?(\.(name|x))?$", k) for k in keys)


def _listed(names) -> str:
    names = list(names)
    more = f" ... and {len(names) - SHOWN} more" if len(names) > SHOWN else ""
    return ", ".join(names[:SHOWN]) + more


def check_named_columns(named: list, plant, compute, keys, source: str) -> None:
    """Refuse each ``(key_path, column)`` of ``named`` whose column no compute makes as a number.

    ``keys``: the varied key paths (when one of them can rename stations, station columns are
    not judged by the base rig's)."""
    columns = numeric_columns(result_columns(plant, compute))
    lenient = renames_stations(keys)
    bad = [(where, col) for where, col in named if col not in columns and
           not (lenient and col.count(".") >= 2)]
    if bad:
        raise InputError([Problem(where, col, "a numeric result column of the computes (one of "
                                  f"{_listed(columns)})", source) for where, col in bad])


def _numbers(node, path=""):
    """Key paths of every number in a parsed rig mapping, in file order."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _numbers(v, f"{path}.{k}" if path else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _numbers(v, f"{path}[{i}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path


def _at(node, steps):
    for s in steps:
        if isinstance(s, int) and isinstance(node, list) and s < len(node):
            node = node[s]
        elif isinstance(s, str) and isinstance(node, dict) and s in node:
            node = node[s]
        else:
            return _ABSENT
    return node


_ABSENT = object()
#: what the rig validator and apply_overrides say about a key path that is no key of the rig
_STRUCTURAL = ("no such key", "a mapping to set", "a list to take item", "an index below")


def check_tuned_keys(base: dict, bounds, source: str, rig_source: str, label=lambda i: f"vary[{i}].key") -> None:
    """Refuse each tuned key path that is no number of the rig: naming ``label(i)``, listing the
    rig's numbers (those under the deepest part of the path that exists first).

    A key the rig file leaves out but the format allows (``bearings[0].kxy``) passes: set to
    the middle of its box, the rig's validator judges it; only its "no such key" (and a path
    through a non-container or past a list's end) are refused here, a refused value is a case's.
    """
    from ..rig.loader import rig_from_dict
    from ..rig.overrides import parse_key_path
    numbers = list(_numbers(base))
    problems = []
    for i, b in enumerate(bounds):
        steps = parse_key_path(b.key) or []
        value = _at(base, steps)
        if value is not _ABSENT:
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                continue
            held = "a mapping" if isinstance(value, dict) else "a list" if isinstance(value, list) else repr(value)
            why = f"a key path of a number of the rig (it holds {held} there)"
        else:
            try:
                rig_from_dict(base, rig_source, overrides={b.key: 0.5 * (b.low + b.high)})
                continue
            except InputError as err:
                hits = [p for p in err.problems if any(s in p.expected for s in _STRUCTURAL) and
                        (b.key == p.key_path or b.key.startswith((p.key_path + ".", p.key_path + "[")))]
            if not hits:
                continue
            why = f"a key path of the rig ({hits[0].key_path}: {hits[0].expected})"
        k = len(steps)
        while k and _at(base, steps[:k]) is _ABSENT:
            k -= 1
        head = _join(steps[:k])
        near = [n for n in numbers if head and (n == head or n.startswith((head + ".", head + "[")))] or numbers
        problems.append(Problem(label(i), b.key, f"{why}; numbers of this rig: {_listed(near)}", source))
    if problems:
        raise InputError(problems)


def _join(steps) -> str:
    out = ""
    for s in steps:
        out += f"[{s}]" if isinstance(s, int) else (f".{s}" if out else s)
    return out
