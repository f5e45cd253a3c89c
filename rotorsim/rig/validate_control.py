"""Validation of the control part of a rig (sensors, actuators, controller) and of
the ``analysis`` defaults.
"""
from __future__ import annotations

from ..errors import MISSING, InputError
from .types import DIRECTIONS, ActuatorSpec, ControllerSpec, Loop, Sensor, Station
from .validate import Checker, as_list, item, join

SENSOR_KEYS = ("name", "x", "on", "direction", "gain", "bandwidth_hz")
ACTUATOR_KEYS = ("name", "type", "x", "on", "direction", "params")
CONTROLLER_TYPES = ("pd", "transfer_function", "state_space")
CONTROLLER_KEYS = {
    "pd": ("type", "kp", "kd", "derivative_filter_hz", "command_limit", "loops"),
    "transfer_function": ("type", "num", "den", "command_limit", "loops"),
    "state_space": ("type", "A", "B", "C", "D", "command_limit", "loops"),
}
LOOP_KEYS = ("sensor", "actuator", "gain")
SPAN_KEYS = ("start_rpm", "stop_rpm", "points")
ANALYSIS_KEYS = {
    "sweep": SPAN_KEYS,
    "campbell": SPAN_KEYS,
    "modes": ("speed_rpm", "count"),
    "runup": ("start_rpm", "stop_rpm", "duration_s"),
}
HOUSING_PREFIX = "housing:"


def _fix_on_key(entry: dict) -> dict:
    """Undo YAML 1.1 reading the key ``on`` as ``True``.

    The rig loader's YAML reader keeps ``on`` a string, but a caller who ran
    ``yaml.safe_load`` themselves hands :func:`rig_from_dict` a ``True`` key.
    """
    if True in entry and "on" not in entry:
        entry = {("on" if k is True else k): v for k, v in entry.items()}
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
        bandwidth = ck.number(entry, "bandwidth_hz", path, default=None, gt=0.0)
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
    """Names of the actuator types on offer, for the message about an unknown one."""
    try:
        from actuators import available_actuator_types
        return ", ".join(info.name for info in available_actuator_types()
                         if getattr(info, "error", None) is None)
    except Exception:  # the list only decorates a message; never fail over it
        return ""


def _build_model(ck: Checker, get_type, kind: str, params: dict, i: int):
    """The plug-in model, or ``None`` after recording the plug-in's problems."""
    path = item("actuators", i)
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
    try:
        return cls.from_params(params, key_path=join(path, "params"))
    except InputError as err:
        ck.merge(err.problems)
        return None


def check_actuators(ck: Checker, data: dict, length, housed: dict):
    """Actuators with their plug-in models, and the names of all actuators given."""
    entries = ck.sequence(data, "actuators", "", "a list of actuators")
    out, seen = [], set()
    get_type = _actuator_registry(ck) if entries else None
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
            model = _build_model(ck, get_type, kind, params, i)
        if None not in (name, kind, station, direction, params, model):
            out.append(ActuatorSpec(name=name, type=kind, station=station,
                                    direction=direction, params=params, model=model))
    return tuple(out), seen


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


def check_controller(ck: Checker, data: dict, sensors: set, actuators: set):
    raw = data.get("controller")
    if raw is None:
        return None
    entry = ck.mapping(raw, "controller", "a controller {type, ..., loops}")
    if entry is None:
        return None
    kind = ck.text(entry, "type", "controller", choices=CONTROLLER_TYPES)
    params, ok = {}, kind is not None
    if kind == "pd":
        ck.keys(entry, "controller", CONTROLLER_KEYS["pd"])
        params["kp"] = ck.number(entry, "kp", "controller")
        params["kd"] = ck.number(entry, "kd", "controller")
        if "derivative_filter_hz" in entry:
            params["derivative_filter_hz"] = ck.number(entry, "derivative_filter_hz", "controller",
                                                       gt=0.0)
    elif kind == "transfer_function":
        ck.keys(entry, "controller", CONTROLLER_KEYS["transfer_function"])
        num = _polynomial(ck, entry, "num", "controller")
        den = _polynomial(ck, entry, "den", "controller")
        if den is not None and _degree(den) < 0:
            ck.add("controller.den", entry["den"], "a denominator that is not all zeros")
            den = None
        elif num is not None and den is not None and _degree(num) > _degree(den):
            ck.add("controller.num", entry["num"],
                   f"a proper transfer function: degree of num ({_degree(num)}) <= degree "
                   f"of den ({_degree(den)})")
            num = None
        params["num"], params["den"] = num, den
    elif kind == "state_space":
        ck.keys(entry, "controller", CONTROLLER_KEYS["state_space"])
        params.update(_state_space(ck, entry))
    if kind is not None and "command_limit" in entry:
        params["command_limit"] = ck.number(entry, "command_limit", "controller", gt=0.0)
    ok = ok and None not in params.values()
    loops = _loops(ck, entry, sensors, actuators)
    if not ok or loops is None:
        return None
    return ControllerSpec(type=kind, params=params, loops=loops)


def _matrix(ck: Checker, entry: dict, key: str, rows, cols, required=True):
    """A numeric matrix (list of rows) of shape ``rows x cols`` (``None`` = any).

    A single row or column may also be written as a flat list, and a 1 x 1
    matrix as a number.  Returns a tuple of row tuples, or ``None`` after
    recording a problem.
    """
    where = join("controller", key)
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


def _state_space(ck: Checker, entry: dict) -> dict:
    """``A`` (n x n), ``B`` (n x 1), ``C`` (1 x n), ``D`` (1 x 1, default 0) of a SISO controller."""
    a = _matrix(ck, entry, "A", None, None)
    if a is not None and len(a) != len(a[0]):
        ck.add("controller.A", entry["A"], f"a square matrix (it is {len(a)} x {len(a[0])})")
        a = None
    n = len(a) if a is not None else None
    b = _matrix(ck, entry, "B", n, 1) if n is not None else None
    c = _matrix(ck, entry, "C", 1, n) if n is not None else None
    d = _matrix(ck, entry, "D", 1, 1, required=False)
    return {"A": a, "B": b, "C": c, "D": d}


def _loops(ck: Checker, entry: dict, sensors: set, actuators: set):
    seq = ck.sequence(entry, "loops", "controller",
                      "a list of at least one loop {sensor, actuator, gain}", required=True)
    if seq is None:
        return None
    out, ok = [], True
    for i, raw in enumerate(seq):
        path = item("controller.loops", i)
        loop = ck.mapping(raw, path, "a loop {sensor, actuator, gain}")
        if loop is None:
            ok = False
            continue
        ck.keys(loop, path, LOOP_KEYS)
        refs = {}
        for key, names in (("sensor", sensors), ("actuator", actuators)):
            known = ", ".join(sorted(names)) or f"no {key}s are defined"
            value = loop.get(key, MISSING)
            if not isinstance(value, str) or value not in names:
                article = "an" if key[0] in "aeiou" else "a"
                ck.add(join(path, key), value, f"the name of {article} {key} in the rig ({known})")
                refs[key] = None
            else:
                refs[key] = value
        gain = ck.number(loop, "gain", path, default=1.0)
        if None in (refs["sensor"], refs["actuator"], gain):
            ok = False
        else:
            out.append(Loop(sensor=refs["sensor"], actuator=refs["actuator"], gain=gain))
    return tuple(out) if ok else None


def check_analysis(ck: Checker, data: dict):
    raw = data.get("analysis")
    if raw is None:
        return {}
    entry = ck.mapping(raw, "analysis", "a mapping with any of sweep, campbell, modes, runup")
    if entry is None:
        return {}
    ck.keys(entry, "analysis", ANALYSIS_KEYS)
    out = {}
    for kind, keys in ANALYSIS_KEYS.items():
        if kind not in entry:
            continue
        path = join("analysis", kind)
        block = ck.mapping(entry[kind], path, "a mapping of " + ", ".join(keys))
        if block is None:
            continue
        ck.keys(block, path, keys)
        if kind in ("sweep", "campbell"):
            start = ck.number(block, "start_rpm", path, ge=0.0)
            stop = _stop(ck, block, path, start)
            values = {"start_rpm": start, "stop_rpm": stop,
                      "points": ck.integer(block, "points", path, ge=2)}
        elif kind == "modes":
            values = {"speed_rpm": ck.number(block, "speed_rpm", path, ge=0.0),
                      "count": ck.integer(block, "count", path, default=12, ge=1)}
        else:
            start = ck.number(block, "start_rpm", path, ge=0.0)
            stop = _stop(ck, block, path, start)
            values = {"start_rpm": start, "stop_rpm": stop,
                      "duration_s": ck.number(block, "duration_s", path, gt=0.0)}
        if None not in values.values():
            out[kind] = values
    return out


def _stop(ck: Checker, block: dict, path: str, start):
    """``stop_rpm``, above ``start_rpm`` when that one is valid (ranges run upward)."""
    if start is None:
        return ck.number(block, "stop_rpm", path, ge=0.0)
    return ck.number(block, "stop_rpm", path, gt=start)
