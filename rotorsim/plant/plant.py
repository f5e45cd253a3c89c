"""The plant: the rotor structure and its blocks, with named inputs and outputs.

Built once from a rig by :func:`rotorsim.plant.build`; every analysis is a query on
it.  Open or closed loop is one switch (:meth:`Plant.with_loop`), decided once:
open, the actuators are attached and their commands are inputs; closed, the
controller drives them from the sensors.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import InputError, Problem
from .ports import Signal, parse_input, parse_output
from .stations import Probe, shaft_probe, station_probe
from .structure import Structure
from ..results_repr import NotebookDisplay


@dataclass(frozen=True, eq=False)
class Plant(NotebookDisplay):
    """The rotor structure and its blocks, with named inputs and outputs: what every query takes.

    Made by :func:`rotorsim.build` from a rig (the one reader of the rig): ``structure``
    (assembled free-DOF matrices, the elements and their DOF layout), ``imbalance`` (the
    complex force per unit spin speed squared on the free DOFs), the ``actuators`` and
    ``sensors`` blocks placed on the structure, one ``controller`` block (sensors -> commands,
    the reduction of the rig's diagram) and the ``bearings`` for their transmitted forces.
    ``loop`` (``open``: actuators attached, commands are inputs; ``closed``: the controller
    drives them) is switched by :meth:`with_loop`; ``derived`` holds what queries derive from the
    rotor alone (reduced rotors), shared by plants of equal ``rotor_parts``.

    Examples
    --------
    >>> import rotorsim
    >>> plant = rotorsim.build(rotorsim.load_rig("rigs/amb_jeffcott.yaml"))
    >>> plant.input_names()[:3], plant.output_names()[:2]
    (['imbalance', 'm1x', 'm1y'], ['p1x', 'p1y'])
    >>> plant.with_loop("open").closed, plant.closed
    (False, True)
    """

    name: str
    source: str
    structure: Structure
    imbalance: np.ndarray           # complex force per unit W^2 on the free DOFs
    imbalance_positions: tuple
    actuators: tuple = ()           # ActuatorBlock
    sensors: tuple = ()             # SensorBlock
    sensor_probes: tuple = ()       # Probe per sensor (layout numbering), for reading responses
    sensor_stations: tuple = ()     # where each sensor sits (rig.types.Station: plain data)
    controller: object = None       # ControllerBlock or None
    bearings: tuple = ()            # bearing elements, for their transmitted forces
    loop: str = "open"
    # what queries derive from the plant and may reuse (the reduced rotor): the same for
    # either loop, so with_loop shares it
    derived: dict = field(default_factory=dict, repr=False, compare=False)
    # what of the rig made the structure and `derived` (build.rotor_parts): a plant of a
    # rig with equal parts is the same rotor, whatever its controller and actuator models
    rotor_parts: tuple = field(default=(), repr=False, compare=False)
    # in a notebook a plant shows its drawing (results_repr.NotebookDisplay)
    _display_figure = "rotorsim.analysis.drawing:draw"

    # -- the switch ---------------------------------------------------------------------------
    @property
    def closed(self) -> bool:
        return self.loop == "closed"

    def with_loop(self, loop: str) -> "Plant":
        """The same plant with the loop ``open`` or ``closed`` (a controller needed)."""
        if loop not in ("open", "closed"):
            raise ValueError(f"loop must be 'open' or 'closed', not {loop!r}")
        if loop == "closed" and self.controller is None:
            raise InputError([Problem("avc", "on", "a rig with a controller (this one has none: use avc off)",
                                      self.source)])
        return self if loop == self.loop else replace(self, loop=loop)

    def with_avc(self, avc: bool | None) -> "Plant":
        """``avc`` True: closed; False: open (actuators attached, zero command); None: closed
        when the rig has a controller."""
        if avc is None:
            return self.with_loop("closed" if self.controller is not None else "open")
        return self.with_loop("closed" if avc else "open")

    @property
    def avc(self) -> bool:
        return self.closed

    # -- names --------------------------------------------------------------------------------
    @property
    def actuator_names(self) -> tuple:
        return tuple(a.name for a in self.actuators)

    @property
    def sensor_names(self) -> tuple:
        return tuple(s.name for s in self.sensors)

    @property
    def bearing_names(self) -> tuple:
        return tuple(b.name for b in self.bearings)

    @property
    def command_limit(self) -> float | None:
        return None if self.controller is None else self.controller.command_limit

    def input_names(self) -> list:
        return ["imbalance", *self.actuator_names]

    def output_names(self) -> list:
        return [*self.sensor_names, *(f"{a}.command" for a in self.actuator_names),
                *(f"{a}.force" for a in self.actuator_names),
                *(f"{b}.force:{d}" for b in self.bearing_names for d in "xy")]

    def input(self, name: str, key_path: str = "input") -> Signal:
        return parse_input(self, name, key_path)

    def output(self, name: str, key_path: str = "output") -> Signal:
        return parse_output(self, name, key_path)

    # -- where signals act on the structure ----------------------------------------------------
    def station_probe(self, signal: Signal, key_path: str = "station") -> Probe:
        from ..rig.types import Station
        layout = self.structure.layout
        if signal.housing is not None:
            if signal.housing not in layout.housing_dof:
                raise InputError([Problem(key_path, signal.name, "housing:BEARING with a bearing that has a "
                                          f"housing ({', '.join(layout.housing_dof) or 'none here'})", self.source)])
            return station_probe(layout, Station(housing=signal.housing), signal.direction, signal.name)
        return shaft_probe(layout, signal.x, signal.direction, signal.name, key_path)

    def station_vector(self, signal: Signal, key_path: str = "station") -> np.ndarray:
        """Free-DOF row of a station's displacement (and of a unit force's nodal loads there)."""
        p = self.station_probe(signal, key_path)
        return self.structure.free_vector(p.dofs, p.weights)

    def index_of(self, kind: str, name: str) -> int:
        names = {"actuator": self.actuator_names, "sensor": self.sensor_names,
                 "bearing": self.bearing_names}[kind]
        return names.index(name)

    # -- the structure's pieces, for queries that need them --------------------------------------
    @property
    def mats(self):
        return self.structure.mats

    @property
    def layout(self):
        return self.structure.layout

    @property
    def n_free(self) -> int:
        return self.structure.mats.n

    def summary(self) -> str:
        s = self.structure
        ctrl = "none" if self.controller is None else \
            f"{len(self.controller.inputs)} in, {len(self.controller.outputs)} out, {self.controller.n_states} states"
        return (f"{self.name}: plant, {s.n_nodes} nodes, {s.mats.n} free DOFs, {len(s.elements)} elements; "
                f"actuators {list(self.actuator_names)}, sensors {list(self.sensor_names)}, controller {ctrl}; "
                f"loop {self.loop}")

    def __repr__(self) -> str:
        return f"<Plant {self.summary()}>"
