"""Blocks with named ports: actuators, sensors and the controller.

Each block is a linear system with a realization (for the time domain) and a
frequency response (for the steady state); the interconnection
(:mod:`rotorsim.plant.frequency`, :mod:`rotorsim.plant.state_space`) joins them by port name to the structure.

- :class:`ActuatorBlock`: inputs ``command`` (V) and ``motion`` (m, the station's
  motion along the line of action), output ``force`` (N) on the structure along the
  line of action: ``F = Hc(s) u + Hm(s) m`` (docs/actuators.md).
- :class:`SensorBlock`: input the station's motion (m), output the signal (V):
  ``y = S(s) m``, ``S = gain`` or ``gain / (1 + s / (2 pi f_b))``.
- :class:`ControllerBlock`: inputs sensor signals, outputs actuator commands,
  ``u = -(C x + D y + E y')``, ``x' = A x + B y``.  ``E`` carries an ideal
  derivative (a ``pd`` controller without a filter).  However the rig writes it (SISO
  ``loops``, a MIMO ``state_space``, an explicit ``diagram`` of blocks), the controller is
  the reduction of a diagram (rotorsim.plant.diagram) to this one map.  ``filters`` (rotorsim.plant.filters) sit
  in series on every command; a sampled controller and a computation delay
  (rotorsim.plant.digital) are part of its :meth:`ControllerBlock.response`, so every
  frequency-domain query includes them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..lti import StateSpace, TransferFunction, realize, resolvent_at, ss, tf
from .diagram import Connection, Diagram, SignalBlock, reduce


@dataclass(frozen=True, eq=False)
class ActuatorBlock:
    """An actuator on the structure: inputs ``command`` (V) and ``motion`` (m, along its line of
    action), output ``force`` (N): ``F = Hc(s) u + Hm(s) m`` (docs/actuators.md).

    ``motion`` is the free-DOF row of the line of action (signed by the rig's ``direction``);
    ``realization`` the plug-in's state space, inputs (command, motion); the limits are the
    rig's, for run-ups and reports.
    """

    name: str
    model: object               # an actuators.Actuator
    motion: np.ndarray          # free-DOF row: m = motion @ q (line of action, signed)
    realization: StateSpace     # inputs (command, motion) -> force
    stroke_limit: float | None = None      # m, |motion|: reported, not enforced
    current_limit_a: float | None = None   # A: the applied command slews at most I/C
    capacitance_f: float | None = None     # F

    def response(self, s) -> tuple[np.ndarray, np.ndarray]:
        """(Hc(s), Hm(s)) at every ``s``."""
        c, m = self.model.transfer(np.atleast_1d(np.asarray(s, complex)))
        return np.asarray(c, complex), np.asarray(m, complex)


@dataclass(frozen=True, eq=False)
class SensorBlock:
    """A probe: input the motion ``reading @ q`` (m) of its station, output its signal (V),
    ``y = S(s) m`` with ``transfer`` = ``S`` (V/m)."""

    name: str
    reading: np.ndarray         # free-DOF row: the motion the sensor sees, reading @ q
    transfer: TransferFunction  # signal per metre
    realization: StateSpace

    def response(self, s) -> np.ndarray:
        return np.asarray(self.transfer(np.atleast_1d(np.asarray(s, complex))), complex)


def sensor_block(name: str, reading: np.ndarray, gain: float, bandwidth_hz: float | None) -> SensorBlock:
    """A probe: ``gain`` V/m, optionally first order with ``bandwidth_hz``.

    Examples
    --------
    >>> b = sensor_block("p", np.ones(1), 7874.0, None)
    >>> float(b.response(0.0)[0].real)
    7874.0
    """
    h = tf([gain], [1.0]) if bandwidth_hz is None else tf([gain], [1.0, 1.0 / (2 * np.pi * bandwidth_hz)])
    return SensorBlock(name, reading, h, realize(h))


@dataclass(frozen=True, eq=False)
class ControllerBlock:
    """``x' = A x + B y``, ``u = -(C x + D y + E y')``: sensors in, actuator commands out."""

    inputs: tuple               # sensor names, the columns of B, D, E
    outputs: tuple              # actuator names, the rows of C, D, E
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray
    command_limit: float | None = None
    # A..E above are the continuous time-domain realization (filters included; a delay of a
    # continuous controller as its Pade approximant); ``core`` the same without the delay
    core: tuple | None = None
    sample_period: float | None = None     # s; None: continuous
    delay: float = 0.0                     # s, computation delay
    discrete: tuple | None = None          # (Ad, Bd, Cd, Dd) when sampled
    filters: tuple = ()                    # the rig's filter entries, for the record

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def sampled(self) -> bool:
        return self.sample_period is not None

    def continuous_response(self, s) -> np.ndarray:
        """``C (sI - A)^-1 B + D + E s`` of the core (filters, no delay, no sampling)."""
        A, B, C, D, E = self.core if self.core is not None else (self.A, self.B, self.C, self.D, self.E)
        s = np.atleast_1d(np.asarray(s, complex))
        out = D[None] + s[:, None, None] * E[None]
        if A.shape[0]:   # one batched solve for every s (an integrator's s = 0: its limit)
            out = out + C[None] @ resolvent_at(s, A, B)
        return out

    def response(self, s) -> np.ndarray:
        """``K(s)`` at every ``s``: (len(s), n_out, n_in), u = -K y.

        Continuous: ``C (sI - A)^-1 B + D + E s`` (filters included); sampled:
        ``K_d(e^{sT}) (1 - e^{-sT})/(sT)``; either times ``e^{-s delay}`` (exact).
        """
        from .digital import discrete_response, zoh_factor
        s = np.atleast_1d(np.asarray(s, complex))
        if self.sampled:
            T = self.sample_period
            out = discrete_response(*self.discrete, np.exp(s * T)) * zoh_factor(s, T)[:, None, None]
        else:
            out = self.continuous_response(s)
        if self.delay:
            out = out * np.exp(-s * self.delay)[:, None, None]
        return out

    def describe_timing(self) -> str:
        """One phrase: continuous or sampled, delay, filters."""
        parts = ["continuous" if not self.sampled else f"sampled at {1 / self.sample_period:g} Hz (Tustin, ZOH)"]
        if self.delay:
            parts.append(f"delay {self.delay:g} s" + ("" if self.sampled else
                                                      " (time domain: Pade order %d)" % _pade_order()))
        if self.filters:
            parts.append("filters " + ", ".join(f["type"] for f in self.filters))
        return ", ".join(parts)


def _pade_order() -> int:
    from .filters import PADE_ORDER
    return PADE_ORDER


def _series_outputs(A, B, C, D, E, F: StateSpace):
    """The controller ``(A..E)`` followed by a copy of the SISO filter ``F`` on each output:
    a diagram of the two, reduced (rotorsim/plant/diagram.py removes the derivative's rate
    from the filters' states exactly)."""
    no, ni = D.shape
    ins, outs = tuple(f"y{j}" for j in range(ni)), tuple(f"u{a}" for a in range(no))
    core = SignalBlock("k", A, B, C, D, E, ins, outs)
    filters = tuple(SignalBlock.from_state_space(f"f{a}", F) for a in range(no))
    links = ([Connection(y, f"k.{y}") for y in ins]
             + [c for a, u in enumerate(outs) for c in (Connection(f"k.{u}", f"f{a}"), Connection(f"f{a}", u))])
    return reduce(Diagram((core, *filters), tuple(links), ins, outs))


def timed_controller(block: ControllerBlock, filters=(), sample_rate_hz=None, delay_s=None) -> ControllerBlock:
    """``block`` with ``filters`` in series, sampled at ``sample_rate_hz`` and delayed ``delay_s``."""
    from dataclasses import replace

    from .digital import tustin
    from .filters import chain_transfer, pade_delay
    mats = (block.A, block.B, block.C, block.D, block.E)
    if filters:
        mats = _series_outputs(*mats, realize(chain_transfer(filters)))
    delay = float(delay_s or 0.0)
    T = None if sample_rate_hz is None else 1.0 / float(sample_rate_hz)
    timed = mats
    if delay and T is None:
        timed = _series_outputs(*mats, realize(pade_delay(delay)))
    discrete = None if T is None else tustin(*mats, T)
    return replace(block, A=timed[0], B=timed[1], C=timed[2], D=timed[3], E=timed[4], core=mats,
                   sample_period=T, delay=delay, discrete=discrete, filters=tuple(filters))


def controller_transfer(spec) -> TransferFunction:
    """C(s) of a ``pd`` or ``transfer_function`` controller spec of the rig.

    ``pd``: ``kp + kd s / (1 + s / (2 pi f_d))``; without ``derivative_filter_hz``
    the derivative is ideal (``kp + kd s``, improper by one degree: the block's ``E``).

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
    raise ValueError(f"no transfer function for controller type {spec.type!r}")


def split_derivative(h: TransferFunction) -> tuple[float, StateSpace]:
    """``h(s) = e s + P(s)`` with ``P`` proper, realized; refuses more than one degree of excess.

    Examples
    --------
    >>> e, p = split_derivative(tf([2.0, 0.01], [1.0]))      # kp + kd s
    >>> e, p.D.tolist()
    (0.01, [[2.0]])
    """
    num = np.trim_zeros(np.asarray(h.num, float), "b") if np.any(h.num) else np.zeros(1)
    den = np.trim_zeros(np.asarray(h.den, float), "b")
    excess = (num.size - 1) - (den.size - 1)
    if excess > 1:
        raise ValueError("a controller improper by more than one degree (only one ideal derivative is allowed)")
    if excess <= 0:
        return 0.0, realize(tf(num, den))
    q, rem = np.polynomial.polynomial.polydiv(num, den)
    e = float(q[1]) if q.size > 1 else 0.0
    proper = tf(np.polynomial.polynomial.polyadd(rem, q[0] * den), den)
    return e, realize(proper)


def loops_controller(siso: tuple[float, StateSpace], loops, sensors: tuple, actuators: tuple,
                     command_limit=None) -> ControllerBlock:
    """The MIMO block of SISO ``loops`` [(sensor, actuator, gain)], each a copy of one
    controller ``siso = (e, P)``: ``u_a = -sum_l gain_l (P + e s) y_{s_l}``; the loops
    spelled as a diagram (a copy of the controller per loop, sensor -> copy -> actuator)."""
    e, P = siso
    copies = tuple(SignalBlock.from_state_space(f"loop{k}", P, e) for k in range(len(loops)))
    links = tuple(c for k, (sensor, actuator, g) in enumerate(loops)
                  for c in (Connection(sensor, f"loop{k}"), Connection(f"loop{k}", actuator, g)))
    A, B, C, D, E = reduce(Diagram(copies, links, tuple(sensors), tuple(actuators)))
    return ControllerBlock(tuple(sensors), tuple(actuators), A, B, C, D, E, command_limit)


def state_space_controller(A, B, C, D, sensors, actuators, command_limit=None) -> ControllerBlock:
    """A controller given as a state space, used as given (no re-realization)."""
    sys = ss(A, B, C, D) if np.size(A) else ss(np.zeros((0, 0)), np.zeros((0, np.shape(D)[1])),
                                               np.zeros((np.shape(D)[0], 0)), D)
    return ControllerBlock(tuple(sensors), tuple(actuators), sys.A, sys.B, sys.C, sys.D,
                           np.zeros_like(sys.D), command_limit)
