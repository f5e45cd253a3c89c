"""Validation of bearing entries that name a bearing model (``type:``).

``type: coefficients`` (or no ``type``) is the twelve coefficients, checked in
:mod:`rotorsim.rig.validate_rotor`; ``type: plain_journal`` has its own keys (geometry,
oil, model, load, speeds, grid, tolerance); any other type is a plug-in of the
``rotorsim.bearings`` entry point group, given ``params`` that its ``from_params``
checks.  The validated parameters are plain data on the rig's
:class:`~rotorsim.rig.types.Bearing`; the builder makes the model.
"""
from __future__ import annotations

from ..bearings.finite import DEFAULT_GRID, DEFAULT_TOLERANCE
from ..bearings.registry import BearingLoadError, get_bearing_type, registered_bearing_types
from ..budget import MAX_SPEED_RPM
from ..errors import MISSING, InputError
from .validate import Checker, join

PLAIN_JOURNAL_KEYS = ("name", "x", "type", "diameter", "length", "radial_clearance", "viscosity", "model",
                      "load", "speeds_rpm", "grid", "tolerance", "housing")
PLUGIN_KEYS = ("name", "x", "type", "params", "housing")
FILM_MODELS = ("finite", "short")
MAX_SPEED_POINTS = 2000
SPEEDS = "a mapping {from: rpm > 0, to: rpm >= from, points: 1..%d}" % MAX_SPEED_POINTS


def bearing_type(ck: Checker, entry: dict, path: str):
    """The entry's ``type`` (``coefficients`` when absent), or None after a problem."""
    if "type" not in entry:
        return "coefficients"
    names = registered_bearing_types()
    return ck.text(entry, "type", path, choices=[n for n in names if n != "constant"])


def _speeds(ck: Checker, raw, path: str):
    where = join(path, "speeds_rpm")
    table = ck.mapping(raw, where, SPEEDS) if raw is not MISSING else None
    if raw is MISSING:
        ck.add(where, MISSING, SPEEDS)
    if table is None:
        return None
    ck.keys(table, where, ("from", "to", "points"))
    lo = ck.number(table, "from", where, gt=0.0, le=MAX_SPEED_RPM)
    hi = ck.number(table, "to", where, gt=0.0, le=MAX_SPEED_RPM)
    n = ck.integer(table, "points", where, ge=1, le=MAX_SPEED_POINTS)
    if None in (lo, hi, n):
        return None
    if hi < lo or (n > 1 and hi == lo):
        ck.add(join(where, "to"), table["to"], f"a speed > from ({lo:g} rpm) when points > 1")
        return None
    if n == 1:
        return (lo,)
    step = (hi - lo) / (n - 1)
    return tuple(lo + k * step for k in range(n - 1)) + (hi,)


def _load(ck: Checker, raw, path: str):
    where = join(path, "load")
    what = "static (the rotor's statics: its weight along -y) or a load {x: N, y: N}"
    if raw == "static":
        return "static"
    table = ck.mapping(raw, where, what) if not isinstance(raw, str) else None
    if table is None:
        if isinstance(raw, str):
            ck.add(where, raw, what)
        return None
    ck.keys(table, where, ("x", "y"))
    x = ck.number(table, "x", where, default=0.0)
    y = ck.number(table, "y", where, default=0.0)
    if None in (x, y):
        return None
    if x == 0.0 and y == 0.0:
        ck.add(where, raw, "a load that is not zero (a plain journal bearing with no load sits centred and "
                           "is unstable at every speed: oil whip)")
        return None
    return (x, y)


def check_plain_journal(ck: Checker, entry: dict, path: str):
    """The validated parameters of a ``type: plain_journal`` entry, or None."""
    ck.keys(entry, path, PLAIN_JOURNAL_KEYS)
    p = {k: ck.number(entry, k, path, gt=0.0) for k in ("diameter", "length", "radial_clearance", "viscosity")}
    if p["diameter"] is not None and p["radial_clearance"] is not None and \
            not p["radial_clearance"] < 0.05 * p["diameter"]:
        ck.add(join(path, "radial_clearance"), entry["radial_clearance"],
               f"a clearance much smaller than the radius (< {0.05 * p['diameter']:g} m, D / 20; "
               "the thin-film Reynolds equation assumes C << R)")
        p["radial_clearance"] = None
    p["model"] = ck.text(entry, "model", path, default="finite", choices=FILM_MODELS)
    p["load"] = _load(ck, entry.get("load", "static"), path)
    p["speeds_rpm"] = _speeds(ck, entry.get("speeds_rpm", MISSING), path)
    grid = entry.get("grid", None)
    if grid is None:
        p["grid"] = DEFAULT_GRID
    else:
        gpath = join(path, "grid")
        table = ck.mapping(grid, gpath, "a grid {circumferential: 24..2000, axial: 2..400}")
        if table is None:
            p["grid"] = None
        else:
            ck.keys(table, gpath, ("circumferential", "axial"))
            m = ck.integer(table, "circumferential", gpath, default=DEFAULT_GRID[0], ge=24, le=2000)
            n = ck.integer(table, "axial", gpath, default=DEFAULT_GRID[1], ge=2, le=400)
            p["grid"] = None if None in (m, n) else (m, n)
    p["tolerance"] = ck.number(entry, "tolerance", path, default=DEFAULT_TOLERANCE, gt=0.0, le=1e-3)
    return None if any(v is None for v in p.values()) else p


def check_plugin(ck: Checker, entry: dict, path: str, kind: str):
    """The ``params`` of a plug-in bearing model, checked by the model's ``from_params``."""
    ck.keys(entry, path, PLUGIN_KEYS)
    params = entry.get("params", {})
    ppath = join(path, "params")
    if ck.mapping(params, ppath, "a mapping of the bearing model's parameters") is None:
        return None
    try:
        cls = get_bearing_type(kind)
        cls.from_params(dict(params), ppath)
    except BearingLoadError as err:
        ck.add(join(path, "type"), kind, f"a bearing model that loads ({err})")
        return None
    except InputError as err:
        ck.merge(err.problems)
        return None
    except (ValueError, TypeError, KeyError) as err:
        ck.add(ppath, params, f"parameters the {kind!r} bearing model accepts ({type(err).__name__}: {err})")
        return None
    return dict(params)
