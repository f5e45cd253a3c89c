"""Validation of the linear systems a rig writes: polynomials, state-space matrices, filters.

Shared by the ``controller`` types (rotorsim/rig/validate_controller.py) and the blocks of a
diagram (rotorsim/rig/validate_diagram.py); every key path is the caller's ``path``.
"""
from __future__ import annotations

from ..errors import MISSING
from .validate import Checker, as_list, item, join
from .validate_blocks import MAX_FILTER_HZ

FILTER_TYPES = ("notch", "lead_lag", "low_pass")
FILTER_KEYS = {"notch": ("type", "freq_hz", "width_hz", "depth_db"),
               "lead_lag": ("type", "zero_hz", "pole_hz"),
               "low_pass": ("type", "freq_hz", "order", "damping")}


def _polynomial(ck: Checker, entry: dict, key: str, path: str):
    where = join(path, key)
    seq = entry.get(key, MISSING)
    expected = "a list of numbers, ascending powers of s (b0, b1, b2, ...)"
    seq = as_list(seq)
    if not seq:
        ck.add(where, entry.get(key, MISSING), expected)
        return None
    nums = [ck.value_number(v, item(where, j)) for j, v in enumerate(seq)]
    return None if None in nums else tuple(nums)


def _degree(coefs) -> int:
    nonzero = [j for j, c in enumerate(coefs) if c != 0.0]
    return nonzero[-1] if nonzero else -1


def transfer_polynomials(ck: Checker, entry: dict, path: str):
    """``num`` and ``den`` of a proper transfer function (ascending powers of s); None for
    each that was refused."""
    num = _polynomial(ck, entry, "num", path)
    den = _polynomial(ck, entry, "den", path)
    if den is not None and _degree(den) < 0:
        ck.add(join(path, "den"), entry["den"], "a denominator that is not all zeros")
        den = None
    elif num is not None and den is not None and _degree(num) > _degree(den):
        ck.add(join(path, "num"), entry["num"],
               f"a proper transfer function: degree of num ({_degree(num)}) <= degree "
               f"of den ({_degree(den)})")
        num = None
    return num, den


def _filter(ck: Checker, raw, path: str, extra_keys=()):
    entry = ck.mapping(raw, path, "a filter {type: notch|lead_lag|low_pass, ...}")
    if entry is None:
        return None
    kind = ck.text(entry, "type", path, choices=FILTER_TYPES)
    if kind is None:
        return None
    ck.keys(entry, path, FILTER_KEYS[kind] + tuple(extra_keys))
    hz = {"gt": 0.0, "le": MAX_FILTER_HZ}
    if kind == "notch":
        f = {"freq_hz": ck.number(entry, "freq_hz", path, **hz),
             "width_hz": ck.number(entry, "width_hz", path, **hz),
             "depth_db": ck.number(entry, "depth_db", path, gt=0.0, le=200.0)}
    elif kind == "lead_lag":
        f = {"zero_hz": ck.number(entry, "zero_hz", path, **hz), "pole_hz": ck.number(entry, "pole_hz", path, **hz)}
    else:
        f = {"freq_hz": ck.number(entry, "freq_hz", path, **hz),
             "order": ck.integer(entry, "order", path, default=1, ge=1, le=2),
             "damping": ck.number(entry, "damping", path, default=2 ** -0.5, gt=0.0, le=10.0)}
        if f["order"] == 1 and "damping" in entry:
            ck.add(join(path, "damping"), entry["damping"], "no damping for a first-order low_pass (order: 2 has one)")
            return None
    return None if None in f.values() else {"type": kind, **f}


def _matrix(ck: Checker, entry: dict, key: str, rows, cols, required=True, path: str = "controller"):
    """A numeric matrix (list of rows) of shape ``rows x cols`` (``None`` = any).

    A single row or column may also be written as a flat list, and a 1 x 1
    matrix as a number.  Returns a tuple of row tuples, or ``None`` after
    recording a problem.
    """
    where = join(path, key)
    value = entry.get(key, MISSING)
    if value is MISSING and not required:
        return ((0.0,) * cols,) * rows if rows and cols else None
    shape = f"{rows if rows is not None else 'n'} x {cols if cols is not None else 'n'}"
    expected = f"a {shape} matrix of numbers, as a list of rows"
    if isinstance(value, (list, tuple)) and value and not isinstance(value[0], (list, tuple)):
        value = [list(value)] if rows == 1 else [[v] for v in value]
    elif not isinstance(value, (list, tuple, dict)) and value is not MISSING and rows in (1, None) \
            and cols in (1, None):
        number = ck.value_number(value, where)
        return None if number is None else ((number,),)
    if (not isinstance(value, list) or not value
            or not all(isinstance(r, (list, tuple)) and r for r in value)
            or len({len(r) for r in value}) != 1
            or (rows is not None and len(value) != rows)
            or (cols is not None and len(value[0]) != cols)):
        ck.add(where, entry.get(key, MISSING), expected)
        return None
    out = [[ck.value_number(v, f"{where}[{i}][{j}]") for j, v in enumerate(r)]
           for i, r in enumerate(value)]
    return None if any(None in r for r in out) else tuple(tuple(r) for r in out)


def _state_space(ck: Checker, entry: dict, m: int = 1, p: int = 1, path: str = "controller") -> dict:
    """``A`` (n x n), ``B`` (n x m), ``C`` (p x n), ``D`` (p x m, default 0)."""
    a = _matrix(ck, entry, "A", None, None, path=path)
    if a is not None and len(a) != len(a[0]):
        ck.add(join(path, "A"), entry["A"], f"a square matrix (it is {len(a)} x {len(a[0])})")
        a = None
    n = len(a) if a is not None else None
    b = _matrix(ck, entry, "B", n, m, path=path) if n is not None else None
    c = _matrix(ck, entry, "C", p, n, path=path) if n is not None else None
    d = _matrix(ck, entry, "D", p, m, required=False, path=path)
    return {"A": a, "B": b, "C": c, "D": d}
