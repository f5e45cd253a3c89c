"""The signal side of the plant as a block diagram: blocks with named ports, connections.

Between the sensors' signals and the actuators' commands sit linear blocks (controllers,
filters, amplifiers, gains), each a state space with named input and output ports

    x' = A x + B u,     y = C x + D u + E u',

``E`` an ideal derivative (a ``pd`` controller without filter).  A :class:`Diagram` joins
ports by name: ``Connection(source, target, gain)`` adds ``gain`` times the signal
``source`` (a sensor or a block's output port) to the input ``target`` (a block's input
port or an actuator's command); several connections into one input add up.  However the
blocks are connected, :func:`reduce` gives the one map from the sensors to the commands,
``u = C_r x + D_r y + E_r y'`` with ``x' = A_r x + B_r y``, which the interconnection
(``plant/frequency.py``, ``plant/state_space.py``) joins to the structure; so several
controllers, a filter in a sensor path or an amplifier before an actuator are a rig's
diagram, not new code in the queries.

The reduction (all blocks' states stacked, inputs ``u = P y_b + Q w`` from the
connections, ``w`` the sensors):

    (I - D P) y_b = C x + D Q w + E Q w'          (an algebraic loop: I - D P singular)
    x' = A x + B (P y_b + Q w)

A derivative block must take its input from sensors only (its ``E`` then acts on ``w'``,
which the state ``z = x - B P L E Q w`` removes from the state equation exactly, ``L =
(I - D P)^-1``); a derivative of a block's output would need that block's output rate,
and is refused.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..lti import StateSpace


@dataclass(frozen=True, eq=False)
class SignalBlock:
    """One block of the diagram: ``x' = A x + B u``, ``y = C x + D u + E u'``.

    ``inputs`` and ``outputs`` name its ports (the columns of ``B``, ``D``, ``E`` and the
    rows of ``C``, ``D``, ``E``); a port is reached as ``NAME.PORT``, and a block with one
    input and one output as ``NAME`` alone.

    Examples
    --------
    >>> b = SignalBlock.from_state_space("k", StateSpace(np.zeros((0, 0)), np.zeros((0, 1)),
    ...                                                  np.zeros((1, 0)), np.array([[2.0]])))
    >>> b.input_ports, b.output_ports
    (('k.in',), ('k.out',))
    """

    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray
    inputs: tuple = ("in",)
    outputs: tuple = ("out",)

    @staticmethod
    def from_state_space(name: str, sys: StateSpace, e=None, inputs=("in",), outputs=("out",)) -> "SignalBlock":
        D = np.atleast_2d(np.asarray(sys.D, float))
        E = np.zeros_like(D) if e is None else np.broadcast_to(np.asarray(e, float), D.shape).copy()
        return SignalBlock(name, np.asarray(sys.A, float), np.asarray(sys.B, float), np.asarray(sys.C, float),
                           D, E, tuple(inputs), tuple(outputs))

    def scaled(self, factor: float) -> "SignalBlock":
        """The same block with its outputs times ``factor``."""
        return SignalBlock(self.name, self.A, self.B, factor * self.C, factor * self.D, factor * self.E,
                           self.inputs, self.outputs)

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def siso(self) -> bool:
        return len(self.inputs) == 1 and len(self.outputs) == 1

    @property
    def input_ports(self) -> tuple:
        return tuple(f"{self.name}.{p}" for p in self.inputs)

    @property
    def output_ports(self) -> tuple:
        return tuple(f"{self.name}.{p}" for p in self.outputs)


@dataclass(frozen=True)
class Connection:
    """``gain`` times the signal ``source`` added to the input ``target``."""

    source: str
    target: str
    gain: float = 1.0


class DiagramError(ValueError):
    """A diagram that cannot be reduced: ``where`` names the port or block, ``expected`` what
    it needs (the builder turns it into the rig's problem)."""

    def __init__(self, where: str, value, expected: str):
        super().__init__(f"{where}: {value!r}: expected {expected}")
        self.where, self.value, self.expected = where, value, expected


@dataclass(frozen=True)
class Diagram:
    """Blocks and connections between the sensors (``inputs``) and the actuators' commands
    (``outputs``)."""

    blocks: tuple
    connections: tuple
    inputs: tuple       # sensor names: the external signals
    outputs: tuple      # actuator names: the commands

    def _port_names(self):
        """Each port's index among all blocks' outputs (``sources``) and inputs (``targets``);
        a one-in one-out block is also reached by its name alone."""
        sources, targets = {}, {}
        row = col = 0
        for b in self.blocks:
            sources.update({p: row + k for k, p in enumerate(b.output_ports)})
            targets.update({p: col + k for k, p in enumerate(b.input_ports)})
            if b.siso:
                sources[b.name], targets[b.name] = row, col
            row += len(b.outputs)
            col += len(b.inputs)
        return sources, targets, row, col

    def connection_matrices(self):
        """``P`` (block inputs x block outputs), ``Q`` (block inputs x sensors), ``R`` (commands
        x block outputs), ``S`` (commands x sensors): the connections as gain patterns."""
        sources, targets, n_out, n_in = self._port_names()
        nw, nu = len(self.inputs), len(self.outputs)
        P, Q = np.zeros((n_in, n_out)), np.zeros((n_in, nw))
        R, S = np.zeros((nu, n_out)), np.zeros((nu, nw))
        for c in self.connections:
            if c.source in self.inputs:
                j, from_sensor = self.inputs.index(c.source), True
            elif c.source in sources:
                j, from_sensor = sources[c.source], False
            else:
                raise DiagramError("connection source", c.source, "a sensor or a block's output port ("
                                   + ", ".join([*self.inputs, *sources]) + ")")
            if c.target in self.outputs:
                (S if from_sensor else R)[self.outputs.index(c.target), j] += c.gain
            elif c.target in targets:
                (Q if from_sensor else P)[targets[c.target], j] += c.gain
            else:
                raise DiagramError("connection target", c.target, "an actuator or a block's input port ("
                                   + ", ".join([*self.outputs, *targets]) + ")")
        fed = np.any(P != 0, axis=1) | np.any(Q != 0, axis=1)
        ports = [p for b in self.blocks for p in b.input_ports]
        for k in np.flatnonzero(~fed):
            raise DiagramError("connection target", ports[k], "a connection into every block input "
                               "(an input left open reads zero: connect it or remove the block)")
        return P, Q, R, S


def _stack(blocks, attr, rows, cols):
    out = np.zeros((sum(rows), sum(cols)))
    r = c = 0
    for b, nr, nc in zip(blocks, rows, cols):
        out[r:r + nr, c:c + nc] = getattr(b, attr)
        r, c = r + nr, c + nc
    return out


def reduce(diagram: Diagram):
    """``(A, B, C, D, E)`` of the map from the sensors to the commands:
    ``x' = A x + B y``, ``u = C x + D y + E y'`` (positive: every sign is the diagram's).

    Examples
    --------
    Two gains in series, 2 then 3, from sensor ``p`` to actuator ``a``:

    >>> from rotorsim.lti import gain
    >>> g = lambda n, k: SignalBlock.from_state_space(n, gain([[k]]))
    >>> d = Diagram((g("g1", 2.0), g("g2", 3.0)),
    ...             (Connection("p", "g1"), Connection("g1", "g2"), Connection("g2", "a")), ("p",), ("a",))
    >>> float(reduce(d)[3][0, 0])
    6.0
    """
    blocks = diagram.blocks
    P, Q, R, S = diagram.connection_matrices()
    ns = [b.n_states for b in blocks]
    ni = [len(b.inputs) for b in blocks]
    no = [len(b.outputs) for b in blocks]
    A, B, C = _stack(blocks, "A", ns, ns), _stack(blocks, "B", ns, ni), _stack(blocks, "C", no, ns)
    D, E = _stack(blocks, "D", no, ni), _stack(blocks, "E", no, ni)
    # a derivative acts on its inputs' rates: only sensors' rates are known
    if np.any(E):
        derived = np.any(E != 0, axis=0)   # block inputs some derivative acts on
        fed_by_blocks = np.any(P != 0, axis=1)
        bad = np.flatnonzero(derived & fed_by_blocks)
        if bad.size:
            port = [p for b in blocks for p in b.input_ports][bad[0]]
            raise DiagramError("connection target", port, "an ideal derivative (a pd without derivative_filter_hz) "
                               "fed by sensors only: give it a derivative_filter_hz, or move it first in the path")
    n_out = D.shape[0]
    lhs = np.eye(n_out) - D @ P
    if n_out and np.linalg.cond(lhs) > 1e12:
        raise DiagramError("connections", "an algebraic loop", "a loop through the blocks with a state in it "
                           "(feedthrough around the loop makes I - D P singular)")
    L = np.linalg.solve(lhs, np.eye(n_out)) if n_out else np.zeros((0, 0))
    Ay, By, Ey = L @ C, L @ D @ Q, L @ E @ Q            # y_b = Ay x + By w + Ey w'
    A_cl = A + B @ P @ Ay
    B_w = B @ (P @ By + Q)
    G = B @ P @ Ey                                        # x = z + G w removes w' from x'
    A_r = A_cl
    B_r = B_w + A_cl @ G
    C_r = R @ Ay
    D_r = R @ By + S + C_r @ G
    E_r = R @ Ey
    return A_r, B_r, C_r, D_r, E_r
