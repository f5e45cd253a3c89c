"""Validation of a ``controller: {type: diagram, blocks, connections}``.

The explicit form of the signal path between sensors and actuators: named ``blocks``
(controllers, filters, amplifiers, gains) and ``connections`` ``{from, to, gain}`` between
ports.  ``from`` is a sensor or a block's output, ``to`` a block's input or an actuator's
command; a block with one input and one output is its own port name, a ``state_space``
block's ports are ``NAME.PORT`` with the port names it lists.  Controller blocks (``pd``,
``pid``, ``transfer_function``, ``state_space``) output ``-K(s)`` times their input, as the
``controller`` types do (the command opposes the measured motion); filters, ``gain`` and
``amplifier`` blocks are positive.  The builder reduces the diagram to one map from sensors
to commands (rotorsim/plant/diagram.py); an algebraic loop or a derivative of a block's
output is refused there.
"""
from __future__ import annotations

import re

from ..errors import MISSING
from .validate import Checker, item, join
from .validate_blocks import MAX_FILTER_HZ
from .validate_lti import FILTER_KEYS, _filter, _state_space, transfer_polynomials

BLOCK_TYPES = ("pd", "pid", "transfer_function", "state_space", "gain", "amplifier",
               "notch", "lead_lag", "low_pass")
CONTROLLER_BLOCKS = ("pd", "pid", "transfer_function", "state_space")
BLOCK_KEYS = {
    "pd": ("kp", "kd", "derivative_filter_hz"),
    "pid": ("kp", "ki", "kd", "derivative_filter_hz"),
    "transfer_function": ("num", "den"),
    "state_space": ("A", "B", "C", "D", "inputs", "outputs"),
    "gain": ("gain",),
    "amplifier": ("gain", "bandwidth_hz"),
}
CONNECTION_KEYS = ("from", "to", "gain")
NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def _name(ck: Checker, value, where: str, taken: set, what: str):
    if not isinstance(value, str) or not NAME.match(value):
        ck.add(where, value, f"a {what} name (letters, digits and _, not starting with a digit)")
        return None
    if value in taken:
        ck.add(where, value, f"a {what} name not used by another block, sensor or actuator")
        return None
    taken.add(value)
    return value


def _ports(ck: Checker, entry: dict, key: str, path: str):
    seq = ck.sequence(entry, key, path, "a list of port names", required=True)
    if seq is None:
        return None
    seen = set()
    out = [_name(ck, v, item(join(path, key), i), seen, "port") for i, v in enumerate(seq)]
    return None if None in out or not out else tuple(out)


def _block(ck: Checker, raw, path: str, taken: set):
    entry = ck.mapping(raw, path, "a block {name, type, ...}")
    if entry is None:
        return None
    name = _name(ck, entry.get("name", MISSING), join(path, "name"), taken, "block")
    kind = ck.text(entry, "type", path, choices=BLOCK_TYPES)
    if kind is None:
        return None
    if kind in FILTER_KEYS:
        spec = _filter(ck, entry, path, extra_keys=("name",))
        return None if spec is None or name is None else {**spec, "name": name}
    ck.keys(entry, path, ("name", "type", *BLOCK_KEYS[kind]))
    spec = {"name": name, "type": kind}
    if kind in ("pd", "pid"):
        spec["kp"] = ck.number(entry, "kp", path)
        spec["kd"] = ck.number(entry, "kd", path, default=0.0 if kind == "pid" else MISSING)
        if kind == "pid":
            spec["ki"] = ck.number(entry, "ki", path)
        if "derivative_filter_hz" in entry:
            spec["derivative_filter_hz"] = ck.number(entry, "derivative_filter_hz", path, gt=0.0, le=MAX_FILTER_HZ)
    elif kind == "transfer_function":
        spec["num"], spec["den"] = transfer_polynomials(ck, entry, path)
    elif kind == "state_space":
        spec["inputs"], spec["outputs"] = _ports(ck, entry, "inputs", path), _ports(ck, entry, "outputs", path)
        if spec["inputs"] is None or spec["outputs"] is None:
            return None
        spec.update(_state_space(ck, entry, m=len(spec["inputs"]), p=len(spec["outputs"]), path=path))
    elif kind == "gain":
        spec["gain"] = ck.number(entry, "gain", path)
    else:   # amplifier: gain (A/V or V/V), optional first-order bandwidth
        spec["gain"] = ck.number(entry, "gain", path, gt=0.0)
        if "bandwidth_hz" in entry:
            spec["bandwidth_hz"] = ck.number(entry, "bandwidth_hz", path, gt=0.0, le=MAX_FILTER_HZ)
    return None if None in spec.values() else spec


def block_ports(spec: dict) -> tuple[tuple, tuple]:
    """(input port names, output port names) of a validated block, as connections name them."""
    if spec["type"] == "state_space":
        return (tuple(f"{spec['name']}.{p}" for p in spec["inputs"]),
                tuple(f"{spec['name']}.{p}" for p in spec["outputs"]))
    return (spec["name"],), (spec["name"],)


def check_diagram(ck: Checker, entry: dict, sensors: set, actuators: set):
    """``(blocks, connections)`` of a diagram controller; None after a problem."""
    path = "controller"
    taken = set(sensors) | set(actuators)
    seq = ck.sequence(entry, "blocks", path, "a list of blocks {name, type: " + "|".join(BLOCK_TYPES) + ", ...}",
                      required=True)
    blocks = [] if seq is None else [_block(ck, raw, item("controller.blocks", i), taken)
                                     for i, raw in enumerate(seq)]
    if seq is None or None in blocks or not blocks:
        if seq is not None and not blocks:
            ck.add("controller.blocks", entry.get("blocks"), "at least one block")
        return None
    inputs = {p: b["name"] for b in blocks for p in block_ports(b)[0]}
    outputs = {p for b in blocks for p in block_ports(b)[1]}
    sources = sorted(sensors) + sorted(outputs)
    targets = sorted(inputs) + sorted(actuators)
    seq = ck.sequence(entry, "connections", path, "a list of connections {from, to, gain}", required=True)
    if seq is None:
        return None
    connections, fed, ok = [], set(), True
    for i, raw in enumerate(seq):
        where = item("controller.connections", i)
        c = ck.mapping(raw, where, "a connection {from, to, gain}")
        if c is None:
            ok = False
            continue
        ck.keys(c, where, CONNECTION_KEYS)
        src, dst = c.get("from", MISSING), c.get("to", MISSING)
        if src not in sources:
            ck.add(join(where, "from"), src, "a sensor or a block's output (" + ", ".join(sources) + ")")
            ok = False
        if dst not in targets:
            ck.add(join(where, "to"), dst, "a block's input or an actuator (" + ", ".join(targets) + ")")
            ok = False
        gain = ck.number(c, "gain", where, default=1.0)
        if ok and gain is not None:
            connections.append((src, dst, gain))
            fed.add(dst)
        ok = ok and gain is not None
    if not ok:
        return None
    for port, block in inputs.items():
        if port not in fed:
            ck.add("controller.connections", f"nothing into {port}",
                   f"a connection into every input of block {block!r} (connect it or remove the block)")
            ok = False
    return (tuple(blocks), tuple(connections)) if ok else None
