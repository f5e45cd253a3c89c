"""The study's table: CSV cells and column order (the journal of rows as cases finish is
:mod:`rotorsim.study.journal`, for ``--resume``).

When every case is done the whole set (``cases.csv``, ``cases.json``, ``study.png``)
is written at once and the journal removed.  Floats are written with ``repr`` in both
files, so a table read back is the table computed, digit for digit.
"""
from __future__ import annotations

from .journal import JOURNAL, Journal, fingerprint  # noqa: F401  (their former home)


def cell(value) -> str:
    """A CSV cell: floats by repr (exact), booleans true/false, ranges a..b;c..d, nothing as empty."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list) and all(isinstance(p, list) and len(p) == 2 for p in value):
        return ";".join(f"{a!r}..{b!r}" for a, b in value)
    if isinstance(value, (list, dict)):     # a varied value that is a list (the rig refuses it per case)
        import json
        return json.dumps(value)
    return str(value)


def columns_of(rows: list[dict], varied: list[str]) -> list[str]:
    """``case``, the varied keys, every result column (first seen first), ``status``, ``warnings``."""
    head = ["case", *varied]
    tail = ["status", "warnings"]
    out = list(head)
    for row in rows:
        for k in row:
            if k not in out and k not in tail:
                out.append(k)
    return out + tail
