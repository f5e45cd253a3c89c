"""Validation of the rig's ``controller``: its type's own keys and its loops.

A ``state_space`` controller is either one SISO ``C(s)`` used in every loop
(``loops``), or a multi-input multi-output block that names its ports:
``inputs`` (sensors, the columns of B and D) and ``outputs`` (actuators, the rows
of C and D), commands ``u = -(C x + D y)``, ``x' = A x + B y``.

A ``diagram`` names its blocks and connects their ports (rotorsim/rig/validate_diagram.py).

Every type also takes ``sample_rate_hz`` (a digital controller: Tustin, zero-order
hold), ``delay_s`` (computation delay) and ``filters`` (a chain of notch, lead_lag and
low_pass filters in series on every command): rotorsim/plant/digital.py, filters.py.
"""
from __future__ import annotations

from dataclasses import replace

from ..errors import MISSING
from .types import ControllerSpec, Loop
from .validate import Checker, item, join
from .validate_blocks import MAX_FILTER_HZ
from .validate_diagram import check_diagram
from .validate_lti import FILTER_KEYS, FILTER_TYPES, _filter, _state_space, transfer_polynomials  # noqa: F401

CONTROLLER_TYPES = ("pd", "transfer_function", "state_space", "diagram")
TIMING_KEYS = ("sample_rate_hz", "delay_s", "filters")
CONTROLLER_KEYS = {
    "pd": ("type", "kp", "kd", "derivative_filter_hz", "command_limit", "loops", *TIMING_KEYS),
    "transfer_function": ("type", "num", "den", "command_limit", "loops", *TIMING_KEYS),
    "state_space": ("type", "A", "B", "C", "D", "command_limit", "loops", "inputs", "outputs", *TIMING_KEYS),
    "diagram": ("type", "blocks", "connections", "command_limit", *TIMING_KEYS),
}
# a delay longer than a second is no computation delay; it also keeps ln(z)/T and the
# Pade realization in range
MAX_DELAY_S = 1.0
# a digital controller above 10 MHz is none; the run-up's step divides the sample period
MAX_SAMPLE_RATE_HZ = 1e7
# below 1 Hz it controls no rotor vibration (modes of tens of Hz and up), and a hold of
# 1e300 s overflowed the exact discretization exp(A T) (issue 22: 1e-300 Hz crashed stability)
MIN_SAMPLE_RATE_HZ = 1.0
# a delay below 1 ns is no delay at rotor frequencies; its Pade poles (~ 6 / delay) overflowed
# at 1e-300 s, which was reported as the controller's type
MIN_DELAY_S = 1e-9
MAX_DELAY_SAMPLES = 1000
LOOP_KEYS = ("sensor", "actuator", "gain")


def check_controller(ck: Checker, data: dict, sensors: set, actuators: set):
    raw = data.get("controller")
    if raw is None:
        return None
    entry = ck.mapping(raw, "controller", "a controller {type, ..., loops}")
    if entry is None:
        return None
    kind = ck.text(entry, "type", "controller", choices=CONTROLLER_TYPES)
    params, ok = {}, kind is not None
    if kind is not None and "command_limit" in entry:
        params["command_limit"] = ck.number(entry, "command_limit", "controller", gt=0.0)
    filters = _timing(ck, entry, params) if kind is not None else ()
    if kind == "pd":
        ck.keys(entry, "controller", CONTROLLER_KEYS["pd"])
        params["kp"] = ck.number(entry, "kp", "controller")
        params["kd"] = ck.number(entry, "kd", "controller")
        if "derivative_filter_hz" in entry:
            params["derivative_filter_hz"] = ck.number(entry, "derivative_filter_hz", "controller",
                                                       gt=0.0, le=MAX_FILTER_HZ)
    elif kind == "transfer_function":
        ck.keys(entry, "controller", CONTROLLER_KEYS["transfer_function"])
        params["num"], params["den"] = transfer_polynomials(ck, entry, "controller")
    elif kind == "diagram":
        ck.keys(entry, "controller", CONTROLLER_KEYS["diagram"])
        diagram = check_diagram(ck, entry, sensors, actuators)
        if diagram is None or filters is None or None in params.values():
            return None
        return ControllerSpec(type="diagram", params=params, filters=filters, blocks=diagram[0],
                              connections=diagram[1])
    elif kind == "state_space":
        ck.keys(entry, "controller", CONTROLLER_KEYS["state_space"])
        if "inputs" in entry or "outputs" in entry:
            spec = _mimo(ck, entry, sensors, actuators, params)
            return None if spec is None or filters is None else replace(spec, filters=filters)
        params.update(_state_space(ck, entry))
    ok = ok and None not in params.values()
    loops = _loops(ck, entry, sensors, actuators)
    if not ok or loops is None or filters is None:
        return None
    return ControllerSpec(type=kind, params=params, loops=loops, filters=filters)


def _timing(ck: Checker, entry: dict, params: dict):
    """``sample_rate_hz`` and ``delay_s`` into ``params``; the validated ``filters`` (None
    after a problem)."""
    if "sample_rate_hz" in entry:
        params["sample_rate_hz"] = ck.number(entry, "sample_rate_hz", "controller", gt=0.0, le=MAX_SAMPLE_RATE_HZ)
        if params["sample_rate_hz"] is not None and params["sample_rate_hz"] < MIN_SAMPLE_RATE_HZ:
            ck.add("controller.sample_rate_hz", entry["sample_rate_hz"], f"a digital controller's rate of "
                   f"{MIN_SAMPLE_RATE_HZ:g} Hz to {MAX_SAMPLE_RATE_HZ:g} Hz (a slower one controls no rotor mode)")
            params["sample_rate_hz"] = None
    if "delay_s" in entry:
        params["delay_s"] = ck.number(entry, "delay_s", "controller", ge=0.0, le=MAX_DELAY_S)
        if params["delay_s"] is not None and 0.0 < params["delay_s"] < MIN_DELAY_S:
            ck.add("controller.delay_s", entry["delay_s"], f"a delay of 0 or {MIN_DELAY_S:g} s to {MAX_DELAY_S:g} s "
                   "(a shorter one is no delay at rotor frequencies: write 0)")
            params["delay_s"] = None
    rate, delay = params.get("sample_rate_hz"), params.get("delay_s")
    if rate and delay and delay * rate > MAX_DELAY_SAMPLES:
        # the sampled loop holds one state per actuator for every sample of delay
        ck.add("controller.delay_s", entry["delay_s"], f"a delay of at most {MAX_DELAY_SAMPLES} sample periods "
               f"({MAX_DELAY_SAMPLES / rate:g} s at sample_rate_hz {rate:g})")
        params["delay_s"] = None
    seq = ck.sequence(entry, "filters", "controller",
                      "a list of filters {type: notch|lead_lag|low_pass, ...}")
    if seq is None:
        return None
    out, ok = [], True
    for i, raw in enumerate(seq):
        f = _filter(ck, raw, item("controller.filters", i))
        ok = ok and f is not None
        out.append(f)
    return tuple(out) if ok else None


def _known(names: set, what: str) -> str:
    return ", ".join(sorted(names)) or f"no {what}s are defined"


def _name_in(ck: Checker, value, where: str, names: set, what: str):
    """``value`` if it names one of ``names`` (the rig's sensors or actuators), else a problem."""
    if isinstance(value, str) and value in names:
        return value
    article = "an" if what[0] in "aeiou" else "a"
    ck.add(where, value, f"the name of {article} {what} in the rig ({_known(names, what)})")
    return None


def _ports(ck: Checker, entry: dict, key: str, names: set, what: str):
    """A list of distinct names of ``what`` (sensors or actuators) under ``key``."""
    where = join("controller", key)
    seq = ck.sequence(entry, key, "controller", f"a list of {what} names ({_known(names, what)})",
                      required=True)
    if seq is None:
        return None
    out = []
    for i, name in enumerate(seq):
        if _name_in(ck, name, item(where, i), names, what) is None:
            return None
        if name in out:
            ck.add(item(where, i), name, f"each {what} once")
            return None
        out.append(name)
    return tuple(out)


def _mimo(ck: Checker, entry: dict, sensors: set, actuators: set, params: dict):
    """A state_space controller with ``inputs`` and ``outputs`` (no ``loops``);
    ``params`` holds what all controller types share (``command_limit``)."""
    if "loops" in entry:
        ck.add("controller.loops", entry["loops"],
               "no loops with inputs/outputs (a MIMO controller names its ports instead)")
    inputs = _ports(ck, entry, "inputs", sensors, "sensor")
    outputs = _ports(ck, entry, "outputs", actuators, "actuator")
    if inputs is None or outputs is None:
        return None
    params = dict(params, **_state_space(ck, entry, m=len(inputs), p=len(outputs)))
    if None in params.values() or "loops" in entry:
        return None
    return ControllerSpec(type="state_space", params=params, inputs=inputs, outputs=outputs)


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
        refs = {key: _name_in(ck, loop.get(key, MISSING), join(path, key), names, key)
                for key, names in (("sensor", sensors), ("actuator", actuators))}
        gain = ck.number(loop, "gain", path, default=1.0)
        if None in (refs["sensor"], refs["actuator"], gain):
            ok = False
        else:
            out.append(Loop(sensor=refs["sensor"], actuator=refs["actuator"], gain=gain))
    return tuple(out) if ok else None
