"""The blocks of a rig's ``controller: {type: diagram}``, made into :class:`SignalBlock` s.

Controller blocks (``pd``, ``pid``, ``transfer_function``, ``state_space``) output
``-K(s)`` times their input, as the ``controller`` types do; ``gain``, ``amplifier`` and the
filters (``notch``, ``lead_lag``, ``low_pass``: rotorsim/plant/filters.py) are positive.

- ``pd``: ``K = kp + kd s / (1 + s / (2 pi f_d))``, ideal derivative without ``f_d``.
- ``pid``: ``K = kp + ki / s + kd s / (1 + s / (2 pi f_d))``: the integral carries a static
  load (a levitated rotor's weight) with no offset.
- ``amplifier``: ``gain / (1 + s / (2 pi f_b))``, ``gain`` alone without ``bandwidth_hz``.
"""
from __future__ import annotations

import numpy as np

from ..lti import StateSpace, realize, tf
from .blocks import ControllerBlock, split_derivative
from .diagram import Connection, Diagram, SignalBlock, reduce
from .filters import filter_transfer


def controller_block_transfer(spec: dict):
    """``K(s)`` of a pd, pid or transfer_function block (ascending powers of s).

    Examples
    --------
    >>> k = controller_block_transfer({"type": "pid", "kp": 2.0, "ki": 10.0, "kd": 0.0})
    >>> complex(k(1j)).imag                         # ki / (j w) at w = 1
    -10.0
    """
    kind = spec["type"]
    if kind == "transfer_function":
        return tf(spec["num"], spec["den"])
    kp, kd, ki = spec["kp"], spec.get("kd", 0.0), spec.get("ki", 0.0)
    fd = spec.get("derivative_filter_hz")
    tau = 0.0 if fd is None else 1.0 / (2 * np.pi * fd)
    # kp + kd s / (1 + tau s) over (1 + tau s); the integral multiplies through by s
    num = np.polynomial.polynomial.polyadd([kp, kp * tau], [0.0, kd])
    den = np.array([1.0, tau])
    if kind == "pid" and ki:
        num = np.polynomial.polynomial.polyadd(np.concatenate([[0.0], num]), ki * den)
        den = np.concatenate([[0.0], den])
    return tf(num, den)


def signal_block(spec: dict) -> SignalBlock:
    """The :class:`SignalBlock` of one validated block entry."""
    name, kind = spec["name"], spec["type"]
    if kind == "state_space":
        A, B, C, D = (np.array(spec[k], float) for k in "ABCD")
        sys = StateSpace(A.reshape(len(A), -1), B.reshape(len(A), -1), C.reshape(len(spec["outputs"]), -1), D)
        return SignalBlock.from_state_space(name, sys, None, spec["inputs"], spec["outputs"]).scaled(-1.0)
    if kind in ("pd", "pid", "transfer_function"):
        e, proper = split_derivative(controller_block_transfer(spec))
        return SignalBlock.from_state_space(name, proper, e).scaled(-1.0)
    if kind == "gain":
        return SignalBlock.from_state_space(name, realize(tf([spec["gain"]], [1.0])))
    if kind == "amplifier":
        fb = spec.get("bandwidth_hz")
        den = [1.0] if fb is None else [1.0, 1.0 / (2 * np.pi * fb)]
        return SignalBlock.from_state_space(name, realize(tf([spec["gain"]], den)))
    return SignalBlock.from_state_space(name, realize(filter_transfer(spec)))


def diagram_controller(spec, sensors: tuple, actuators: tuple, command_limit=None) -> ControllerBlock:
    """The controller block of a diagram spec: its blocks and connections reduced to one map
    from the sensors to the actuators' commands (raises DiagramError when it cannot be)."""
    blocks = tuple(signal_block(b) for b in spec.blocks)
    links = tuple(Connection(src, dst, float(g)) for src, dst, g in spec.connections)
    A, B, C, D, E = reduce(Diagram(blocks, links, tuple(sensors), tuple(actuators)))
    # the block's convention is u = -(C x + D y + E y'); the diagram's signs are explicit
    return ControllerBlock(tuple(sensors), tuple(actuators), A, B, -C, -D, -E, command_limit)
