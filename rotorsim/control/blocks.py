"""Sensors and controllers as transfer functions.

A loop's path from the station motion ``m`` (m) to its contribution to the
actuator command is ``L(s) = gain * C(s) * S(s)``; the command is
``u = -sum(L(s) m)`` over the loops that drive the actuator (rig-format.md).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..lti import TransferFunction, realize, tf
from ..rig.types import ControllerSpec, Sensor


def sensor_transfer(sensor: Sensor) -> TransferFunction:
    """Probe output per metre: ``gain`` or ``gain / (1 + s / (2 pi f_b))``.

    Examples
    --------
    >>> from rotorsim.rig.types import Sensor, Station
    >>> float(sensor_transfer(Sensor("p", Station(x=0.1), "x", 7874.0)).dcgain())
    7874.0
    """
    if sensor.bandwidth_hz is None:
        return tf([sensor.gain], [1.0])
    return tf([sensor.gain], [1.0, 1.0 / (2 * np.pi * sensor.bandwidth_hz)])


def controller_transfer(spec: ControllerSpec) -> TransferFunction:
    """C(s) of a ``pd`` or ``transfer_function`` controller.

    ``pd``: ``kp + kd s / (1 + s / (2 pi f_d))``; without ``derivative_filter_hz``
    the derivative is ideal (``kp + kd s``, improper by one degree, which the
    closed loop handles as velocity feedback).

    Examples
    --------
    >>> from rotorsim.rig.types import ControllerSpec
    >>> c = controller_transfer(ControllerSpec("pd", {"kp": 2.0, "kd": 0.01, "derivative_filter_hz": 1000.0}))
    >>> round(float(abs(c(1e9j))), 3)     # high frequency: kp + kd * 2 pi f_d
    64.832
    """
    p = spec.params
    if spec.type == "pd":
        kp, kd = float(p["kp"]), float(p["kd"])
        fd = p.get("derivative_filter_hz")
        if fd is None:
            return tf([kp, kd], [1.0])
        tau = 1.0 / (2 * np.pi * float(fd))
        return tf([kp, kp * tau + kd], [1.0, tau])
    if spec.type == "transfer_function":
        return tf(p["num"], p["den"])
    if spec.type == "state_space":
        return state_space_transfer(p["A"], p["B"], p["C"], p["D"])
    raise ValueError(f"unknown controller type {spec.type!r}")  # the loader refuses these first


def state_space_transfer(a, b, c, d) -> TransferFunction:
    """``C (sI - A)^-1 B + D`` of a single-input single-output system, as a transfer function.

    By the matrix determinant lemma, ``det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B)``,
    so the numerator is ``det(sI - A + BC) - det(sI - A) + D det(sI - A)``.  The
    characteristic polynomials are taken of ``A / w0`` (``w0`` the largest eigenvalue
    modulus) so that controllers with kHz poles do not expand into coefficients
    spanning 1e-20..1; the powers of ``w0`` go back in afterwards.

    Examples
    --------
    >>> h = state_space_transfer([[-100.0]], [[1.0]], [[100.0]], [[0.0]])   # 100 / (s + 100)
    >>> [round(float(abs(h(w * 1j))), 4) for w in (0.0, 100.0)]
    [1.0, 0.7071]
    """
    a = np.atleast_2d(np.asarray(a, float))
    b = np.asarray(b, float).reshape(-1, 1)
    c = np.asarray(c, float).reshape(1, -1)
    d = float(np.asarray(d, float).reshape(-1)[0])
    w0 = float(np.max(np.abs(np.linalg.eigvals(a)))) if a.size else 1.0
    w0 = w0 if w0 > 0.0 else 1.0
    den = np.poly(a / w0)                                   # descending, monic in s / w0
    num = np.poly((a - b @ c) / w0) - den + d * den
    scale = w0 ** -np.arange(den.size)                      # ascending: sigma^k = s^k / w0^k
    return tf(num[::-1] * scale, den[::-1] * scale)


def state_space_response(a, b, c, d, s) -> np.ndarray:
    """``C (sI - A)^-1 B + D`` at every ``s``: (len(s), p, m) complex."""
    a, b, c, d = (np.atleast_2d(np.asarray(x, float)) for x in (a, b, c, d))
    s = np.atleast_1d(np.asarray(s, complex))
    eye = np.eye(a.shape[0])
    out = np.empty((s.size, c.shape[0], b.shape[1]), complex)
    for k, sk in enumerate(s):
        out[k] = c @ np.linalg.solve(sk * eye - a, b) + d
    return out


@dataclass(frozen=True)
class LoopPath:
    """``L(s) = v s + P(s)``: an optional velocity gain and a proper remainder."""

    velocity_gain: float
    proper: TransferFunction

    def __call__(self, s):
        return self.velocity_gain * np.asarray(s, complex) + self.proper(s)

    def state_space(self):
        return realize(self.proper)


def loop_path(gain: float, controller: TransferFunction, sensor: TransferFunction) -> LoopPath:
    """Split ``gain * C * S`` into velocity gain and proper part (degree excess <= 1)."""
    num = gain * np.convolve(controller.num, sensor.num)
    den = np.convolve(controller.den, sensor.den)
    num = np.trim_zeros(num, "b") if np.any(num) else np.zeros(1)
    den = np.trim_zeros(den, "b")
    excess = (num.size - 1) - (den.size - 1)
    if excess > 1:
        raise ValueError("a loop whose controller and sensor are improper by more than one degree")
    if excess <= 0:
        return LoopPath(0.0, tf(num, den))
    # polynomial division num = (v s + r0) den + rem, ascending coefficients
    q, rem = np.polynomial.polynomial.polydiv(num, den)
    v = float(q[1]) if q.size > 1 else 0.0
    proper = tf(np.polynomial.polynomial.polyadd(rem, q[0] * den), den)
    return LoopPath(v, proper)
