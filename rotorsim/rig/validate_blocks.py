"""Validation of a rig's sensors and actuators (the blocks around the rotor; the
controller is in ``validate_controller``) and of the ``analysis`` defaults.
"""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np

from ..budget import MAX_SPEED_RPM
from ..errors import MISSING, InputError, brief_repr
from ..plugin_failure import PluginFailure, plugin_failure
from .actuator_sign import check_motion_sign, split_allow_unstable
from .types import DIRECTIONS, ActuatorSpec, Sensor, Station
from .validate import Checker, item, join

SENSOR_KEYS = ("name", "x", "on", "direction", "gain", "bandwidth_hz")
ACTUATOR_KEYS = ("name", "type", "x", "on", "direction", "params", "stroke_limit", "current_limit_a",
                 "capacitance_f")
SPAN_KEYS = ("start_rpm", "stop_rpm", "points")
ANALYSIS_KEYS = {
    "sweep": SPAN_KEYS,
    "campbell": SPAN_KEYS,
    "modes": ("speed_rpm", "count"),
    "runup": ("start_rpm", "stop_rpm", "duration_s"),
    # the API 617 report (docs/report.md): operating range, clearances, level I stages
    "operating": ("min_rpm", "max_rpm", "trip_rpm"),
    "clearances": ("x", "diametral_m"),
    "level1": ("stages",),
}
LEVEL1_STAGE_KEYS = ("x", "power_w", "diameter_m", "width_m", "density_ratio")
REPORT_KINDS = ("operating", "clearances", "level1")
HOUSING_PREFIX = "housing:"
# a filter corner above 1 THz is beyond any electronics; above ~1e150 Hz its
# realization overflows, which the wiring would otherwise blame on the loop gain
MAX_FILTER_HZ = 1e12


def _fix_on_key(entry: dict) -> dict:
    """Undo YAML 1.1 reading the key ``on`` as ``True``.

    The rig loader's YAML reader keeps ``on`` a string, but a caller who ran
    ``yaml.safe_load`` themselves hands :func:`rig_from_dict` a ``True`` key, and a
    file written back by ``yaml.safe_dump`` then says ``true:`` (which the loader
    reads as the string ``"true"``: keys are names).  Here, where ``on`` is a key and
    ``true`` is not, both mean ``on``.
    """
    if "on" not in entry and (True in entry or "true" in entry):
        entry = {("on" if k is True or k == "true" else k): v for k, v in entry.items()}
    return entry


def _station(ck: Checker, entry: dict, path: str, length, housed: dict):
    """Where a sensor or actuator sits: ``x`` on the shaft xor ``on: housing:<bearing>``."""
    has_x, has_on = "x" in entry, "on" in entry
    with_housing = sorted(n for n, h in housed.items() if h)
    target = ("housing:<bearing name>, for a bearing with a housing ("
              + (", ".join(with_housing) if with_housing else "no bearing has one") + ")")
    if has_x and has_on:
        ck.add(path, {"x": entry["x"], "on": entry["on"]}, "either x or on, not both")
        return None
    if not has_x and not has_on:
        ck.add(join(path, "x"), MISSING, f"a shaft position x, or on: {target}")
        return None
    if has_x:
        x = ck.position(entry, "x", path, length)
        return None if x is None else Station(x=x)
    on = entry["on"]
    where = join(path, "on")
    if not isinstance(on, str) or not on.startswith(HOUSING_PREFIX):
        ck.add(where, on, target)
        return None
    bearing = on[len(HOUSING_PREFIX):].strip()
    if bearing not in housed:
        ck.add(where, on, f"{target}; there is no bearing {bearing!r}")
        return None
    if not housed[bearing]:
        ck.add(where, on, f"{target}; bearing {bearing!r} has no housing")
        return None
    return Station(housing=bearing)


def check_sensors(ck: Checker, data: dict, length, housed: dict):
    """Sensors, and the names of all sensors given (valid or not)."""
    entries = ck.sequence(data, "sensors", "", "a list of sensors")
    out, seen = [], set()
    for i, raw in enumerate(entries or ()):
        path = item("sensors", i)
        entry = ck.mapping(raw, path, "a sensor {name, x or on, direction, gain, bandwidth_hz}")
        if entry is None:
            continue
        entry = _fix_on_key(entry)
        ck.keys(entry, path, SENSOR_KEYS)
        name = ck.text(entry, "name", path)
        ck.unique(name, seen, join(path, "name"), "sensor")
        station = _station(ck, entry, path, length, housed)
        direction = ck.text(entry, "direction", path, choices=DIRECTIONS)
        gain = ck.number(entry, "gain", path, default=1.0, nonzero=True)
        bandwidth = ck.number(entry, "bandwidth_hz", path, default=None, gt=0.0, le=MAX_FILTER_HZ)
        if None not in (name, station, direction, gain):
            out.append(Sensor(name=name, station=station, direction=direction, gain=gain,
                              bandwidth_hz=bandwidth))
    return tuple(out), seen


def _actuator_registry(ck: Checker):
    """``get_actuator_type`` from the actuators package, or ``None`` with a problem.

    Imported here, not at module level, so a rig without actuators loads even
    when the plug-in package is missing or broken.
    """
    try:
        from actuators import get_actuator_type
    except Exception as err:  # any import failure means: no plug-ins to offer
        ck.add("actuators", "(actuators package)",
               f"actuator types to be available, but they are not ({type(err).__name__}: {err})")
        return None
    return get_actuator_type


def _known_types() -> str:
    """Names of the actuator types on offer, for the message about an unknown one.

    Entry-point names only: importing every plug-in to list them would let one that
    hangs or exits on import spoil the refusal of a misspelt type.
    """
    try:
        import actuators
        if hasattr(actuators, "registered_type_names"):
            return ", ".join(actuators.registered_type_names())
        # a registry without the names-only listing (a stand-in): its full listing
        return ", ".join(info.name for info in actuators.available_actuator_types()
                         if getattr(info, "error", None) is None)
    except Exception:  # the list only decorates a message; never fail over it
        return ""


def _build_model(ck: Checker, get_type, kind: str, params: dict, i: int, failed: dict | None = None):
    """The plug-in model, or ``None`` after recording the plug-in's problems.

    ``failed`` maps a type whose code raised (a :class:`PluginFailure`) to that problem's
    index in ``ck``: the next actuator of that type joins the one message, naming every
    actuator, rather than running the failing code and repeating it once per actuator.
    """
    path = item("actuators", i)
    if failed is not None and kind in failed:
        k = failed[kind]
        ck.problems[k] = replace(ck.problems[k], key_path=f"{ck.problems[k].key_path}, {path}")
        return None
    before = len(ck.problems)
    try:
        cls = get_type(kind)
    except KeyError as err:
        # a plug-in of that name that fails to load says why in its message
        reason = str(err) if err.args and err.args[0] != kind else ""
        if reason:
            ck.add(join(path, "type"), kind, f"an actuator type that loads ({reason})")
        else:
            known = _known_types()
            ck.add(join(path, "type"), kind,
                   "a registered actuator type" + (f" ({known})" if known else ""))
        return None
    params, allowed = split_allow_unstable(ck, cls, params, join(path, "params"))
    if allowed is None:
        return None
    key = _model_key(cls, params, allowed)
    if key is not None and key in _MODELS:
        return _MODELS[key]
    model = _new_model(ck, cls, kind, params, allowed, path)
    if failed is not None:
        raised = [k for k in range(before, len(ck.problems)) if isinstance(ck.problems[k], PluginFailure)]
        if raised:
            failed[kind] = raised[0]
    if model is not None and key is not None:
        if len(_MODELS) >= MODEL_MEMO_SIZE:
            _MODELS.pop(next(iter(_MODELS)))
        _MODELS[key] = model
    return model


#: models made and checked in this process, by (class, parameters): a study's cases
#: rebuild their rig with the same actuators, which need not be made and checked again
_MODELS: dict = {}
MODEL_MEMO_SIZE = 64


def _model_key(cls, params: dict, allowed):
    try:
        return cls, json.dumps(params, sort_keys=True, allow_nan=True), repr(allowed)
    except (TypeError, ValueError):     # parameters JSON cannot spell: made every time
        return None


def _new_model(ck: Checker, cls, kind: str, params: dict, allowed, path: str):
    """A plug-in's model made from its parameters and checked, or ``None`` after recording why."""
    try:
        model = cls.from_params(params, key_path=join(path, "params"))
    except InputError as err:
        ck.merge(err.problems)
        return None
    except KeyboardInterrupt:
        raise
    except BaseException as err:  # SystemExit too: the plug-in's code failed, not the rig's numbers
        ck.problems.append(plugin_failure(cls, err, "from_params", path, ck.source))
        return None
    if not isinstance(model, cls):   # None would drop the actuator silently
        ck.add(join(path, "type"), kind, f"a plug-in whose from_params returns a {cls.__name__} "
               f"(the {kind!r} plug-in returned {brief_repr(model)})")
        return None
    if not callable(getattr(model, "state_space", None)):
        return model       # a stand-in without a realization (tests); the wiring would say so
    # the plug-in accepted its numbers; the analyses need its realization and its
    # frequency response finite (coefficients near 1e300 pass a "finite number"
    # check and still overflow)
    try:
        with np.errstate(all="ignore"):   # overflow is reported below, as the rig's problem
            model.state_space()           # a StateSpace refuses non-finite entries (ValueError)
            finite = all(np.all(np.isfinite(h)) for h in model.transfer(2j * np.pi * np.array([1.0, 1e3])))
        reason = "" if finite else "a non-finite frequency response"
    except KeyboardInterrupt:
        raise
    except InputError as err:
        own = [p for p in err.problems if isinstance(p, PluginFailure)]
        if own:    # the plug-in's code raised (actuators/base.py named it): told as such, here
            ck.problems.extend(replace(p, key_path=path, source=ck.source) for p in own)
            return None
        finite, reason = False, f"{type(err).__name__}: {err}"
    except BaseException as err:  # any failure of a plug-in's model is the rig's problem
        finite, reason = False, f"{type(err).__name__}: {err}"
    if not finite and "improper" in reason:
        ck.add(join(path, "type"), kind, f"a plug-in whose channels are proper ({reason}): a moving mass "
               "(-m s^2) or a velocity term (c s) in H_motion has no realization; the plug-in declares it "
               "in structure() as mass or damping (docs/actuators.md)")
        return None
    if not finite:
        ck.add(join(path, "params"), params, "parameters whose state-space realization and "
               f"frequency response are finite (evaluating them gave {reason})")
        return None
    try:
        declared = model.structure() if callable(getattr(model, "structure", None)) else {}
    except KeyboardInterrupt:
        raise
    except BaseException as err:   # the plug-in's code, not its numbers
        ck.problems.append(plugin_failure(cls, err, "structure", path, ck.source))
        return None
    attached = _structure_problem(declared)
    if attached:
        ck.add(join(path, "type"), kind, attached)
        return None
    if not check_motion_sign(ck, model, params, join(path, "params"), allowed):
        return None
    return model


def _structure_problem(declared) -> str:
    """Why what a model's ``structure()`` gave cannot join the rotor's matrices ("" if it can)."""
    what = ("a plug-in whose structure() gives {mass: kg >= 0, stiffness: N/m, damping: N s/m}, "
            "finite numbers")
    if not isinstance(declared, dict) or not set(declared) <= {"mass", "stiffness", "damping"}:
        return f"{what} (it gave {brief_repr(declared)})"
    for key, value in declared.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
                or not np.isfinite(value) or (key == "mass" and value < 0):
            return f"{what} (its {key} is {brief_repr(value)})"
    return ""


def check_actuators(ck: Checker, data: dict, length, housed: dict):
    """Actuators with their plug-in models, and the names of all actuators given."""
    entries = ck.sequence(data, "actuators", "", "a list of actuators")
    out, seen = [], set()
    get_type = _actuator_registry(ck) if entries else None
    failed: dict = {}    # type name -> index of its PluginFailure in ck.problems
    for i, raw in enumerate(entries or ()):
        path = item("actuators", i)
        entry = ck.mapping(raw, path, "an actuator {name, type, x or on, direction, params}")
        if entry is None:
            continue
        entry = _fix_on_key(entry)
        ck.keys(entry, path, ACTUATOR_KEYS)
        name = ck.text(entry, "name", path)
        ck.unique(name, seen, join(path, "name"), "actuator")
        kind = ck.text(entry, "type", path, what="the name of a registered actuator type")
        station = _station(ck, entry, path, length, housed)
        direction = ck.text(entry, "direction", path, choices=DIRECTIONS)
        params = entry.get("params", {})
        if params is None:
            params = {}
        params = ck.mapping(params, join(path, "params"), "a mapping of actuator parameters")
        model = None
        if kind is not None and params is not None and get_type is not None:
            model = _build_model(ck, get_type, kind, params, i, failed)
        limits = _limits(ck, entry, path)
        if None not in (name, kind, station, direction, params, model, limits):
            out.append(ActuatorSpec(name=name, type=kind, station=station,
                                    direction=direction, params=params, model=model, **limits))
    return tuple(out), seen


def _limits(ck: Checker, entry: dict, path: str):
    """``stroke_limit`` (m), ``current_limit_a`` (A) with ``capacitance_f`` (F): all optional,
    the current limit only with the capacitance it acts through (i = C dV/dt)."""
    out = {key: ck.number(entry, key, path, default=None, gt=0.0)
           for key in ("stroke_limit", "current_limit_a", "capacitance_f")}
    bad = [key for key in out if key in entry and out[key] is None]
    if "current_limit_a" in entry and "capacitance_f" not in entry:
        ck.add(join(path, "capacitance_f"), MISSING,
               "the stack capacitance in F, which a current_limit_a acts through (i = C dV/dt)")
        bad.append("capacitance_f")
    return None if bad else out


def check_analysis(ck: Checker, data: dict):
    raw = data.get("analysis")
    if raw is None:
        return {}
    entry = ck.mapping(raw, "analysis", "a mapping with any of sweep, campbell, modes, runup")
    if entry is None:
        return {}
    ck.keys(entry, "analysis", ANALYSIS_KEYS)
    out = {}
    out.update(_check_report_keys(ck, entry))
    for kind, keys in ANALYSIS_KEYS.items():
        if kind not in entry or kind in REPORT_KINDS:
            continue
        path = join("analysis", kind)
        block = ck.mapping(entry[kind], path, "a mapping of " + ", ".join(keys))
        if block is None:
            continue
        ck.keys(block, path, keys)
        if kind in ("sweep", "campbell"):
            start = ck.number(block, "start_rpm", path, ge=0.0, le=MAX_SPEED_RPM)
            stop = _stop(ck, block, path, start)
            values = {"start_rpm": start, "stop_rpm": stop,
                      "points": ck.integer(block, "points", path, ge=2)}
        elif kind == "modes":
            values = {"speed_rpm": ck.number(block, "speed_rpm", path, ge=0.0, le=MAX_SPEED_RPM),
                      "count": ck.integer(block, "count", path, default=12, ge=1)}
        else:
            start = ck.number(block, "start_rpm", path, ge=0.0, le=MAX_SPEED_RPM)
            stop = _stop(ck, block, path, start)
            values = {"start_rpm": start, "stop_rpm": stop,
                      "duration_s": ck.number(block, "duration_s", path, gt=0.0)}
        if None not in values.values():
            out[kind] = values
    return out


def _stop(ck: Checker, block: dict, path: str, start):
    """``stop_rpm``, above ``start_rpm`` when that one is valid (ranges run upward)."""
    if start is None:
        return ck.number(block, "stop_rpm", path, ge=0.0, le=MAX_SPEED_RPM)
    return ck.number(block, "stop_rpm", path, gt=start, le=MAX_SPEED_RPM)


def _check_report_keys(ck: Checker, entry: dict) -> dict:
    """``analysis.operating: {min_rpm, max_rpm, trip_rpm}``, ``analysis.clearances: [{x,
    diametral_m}]`` and ``analysis.level1: {stages: [{x, power_w, diameter_m, width_m,
    density_ratio}]}`` (positions are checked against the shaft when the plant is built)."""
    out = {}
    if "operating" in entry:
        path = "analysis.operating"
        block = ck.mapping(entry["operating"], path, "a mapping of min_rpm, max_rpm, trip_rpm")
        if block is not None:
            ck.keys(block, path, ANALYSIS_KEYS["operating"])
            lo = ck.number(block, "min_rpm", path, gt=0.0, le=MAX_SPEED_RPM)
            hi = ck.number(block, "max_rpm", path, ge=lo if lo is not None else 0.0, gt=0.0, le=MAX_SPEED_RPM)
            trip = ck.number(block, "trip_rpm", path, default=hi, ge=hi if hi is not None else 0.0,
                             le=MAX_SPEED_RPM)
            if None not in (lo, hi, trip):
                out["operating"] = {"min_rpm": lo, "max_rpm": hi, "trip_rpm": trip}
    if "clearances" in entry:
        rows = ck.sequence(entry, "clearances", "analysis", "a list of {x, diametral_m}")
        values = []
        for i, row in enumerate(rows or []):
            path = item("analysis.clearances", i)
            row = ck.mapping(row, path, "a mapping of x, diametral_m")
            if row is None:
                continue
            ck.keys(row, path, ANALYSIS_KEYS["clearances"])
            v = {"x": ck.number(row, "x", path, ge=0.0), "diametral_m": ck.number(row, "diametral_m", path, gt=0.0)}
            if None not in v.values():
                values.append(v)
        out["clearances"] = values
    if "level1" in entry:
        path = "analysis.level1"
        block = ck.mapping(entry["level1"], path, "a mapping with stages: [{" + ", ".join(LEVEL1_STAGE_KEYS) + "}]")
        if block is not None:
            ck.keys(block, path, ANALYSIS_KEYS["level1"])
            stages = []
            for i, row in enumerate(ck.sequence(block, "stages", path, "a list of stages", required=True) or []):
                where = item(join(path, "stages"), i)
                row = ck.mapping(row, where, "a mapping of " + ", ".join(LEVEL1_STAGE_KEYS))
                if row is None:
                    continue
                ck.keys(row, where, LEVEL1_STAGE_KEYS)
                v = {"x": ck.number(row, "x", where, ge=0.0)}
                v.update({k: ck.number(row, k, where, gt=0.0) for k in LEVEL1_STAGE_KEYS[1:]})
                if None not in v.values():
                    stages.append(v)
            if stages:
                out["level1"] = {"stages": stages}
    return out
