"""The validated rig: plain dataclasses in SI units, no numerics.

A :class:`Rig` is what the loader returns once a rig file has passed every check
of ``rig-format.md``; everything downstream (mesh, elements, analyses) reads only
these objects, never YAML.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# a bearing coefficient (constant or a speed table) is the bearing-model layer's own
# type; the rig holds it as plain data
from ..bearings.base import BEARING_COEFFICIENTS  # noqa: F401
from ..bearings.table import ZERO, Coefficient  # noqa: F401

BEAM_THEORIES = ("timoshenko", "rayleigh", "euler")
DIRECTIONS = ("x", "y", "-x", "-y")


@dataclass(frozen=True)
class Material:
    """A shaft or disk material: Young's modulus ``E`` and shear modulus ``G`` (Pa), density ``rho``
    (kg/m^3); the rig gives ``E`` and ``nu``, ``G = E / (2 (1 + nu))``."""

    name: str
    E: float
    G: float
    rho: float

    @property
    def nu(self) -> float:
        return self.E / (2.0 * self.G) - 1.0


@dataclass(frozen=True)
class Section:
    """A uniform length of shaft, split into ``elements`` equal elements."""

    length: float
    od: float
    id: float
    material: Material
    elements: int = 1
    shear_coefficient: float | None = None
    # stationary proportional damping of the shaft: C_e = alpha M_e + beta K_e
    damping_alpha: float = 0.0     # 1/s
    damping_beta: float = 0.0      # s
    # internal (rotating-frame) damping of the shaft material: C_rot = internal K_e
    damping_internal: float = 0.0  # s


@dataclass(frozen=True)
class Disk:
    """A rigid disk at ``x`` (m): ``mass`` (kg), polar and diametral inertia ``Ip``, ``Id``
    (kg m^2), from the rig's ``mass/Ip/Id`` or its ``od/id/width/material``."""

    name: str
    x: float
    mass: float
    Ip: float
    Id: float




@dataclass(frozen=True)
class Housing:
    """A bearing housing: a lumped mass with x and y DOFs, tied to ground."""

    mass: float
    coefficients: dict[str, Coefficient] = field(default_factory=dict)

    def coefficient(self, key: str) -> Coefficient:
        return self.coefficients.get(key, ZERO)


@dataclass(frozen=True)
class Bearing:
    """Support between a shaft station and ground (or its housing).

    ``type`` names its bearing model (:mod:`rotorsim.bearings`): ``coefficients`` (the
    twelve ``coefficients``, constant or speed tables), ``plain_journal`` or a plug-in;
    ``params`` are that model's validated parameters (plain data; the builder makes
    the model).
    """

    name: str
    x: float
    coefficients: dict[str, Coefficient] = field(default_factory=dict)
    housing: Housing | None = None
    type: str = "coefficients"
    params: dict[str, Any] = field(default_factory=dict, hash=False, compare=True)

    def coefficient(self, key: str) -> Coefficient:
        return self.coefficients.get(key, ZERO)

    @property
    def speed_dependent(self) -> bool:
        own = any(not c.is_constant for c in self.coefficients.values())
        hous = self.housing is not None and any(
            not c.is_constant for c in self.housing.coefficients.values())
        return own or hous


@dataclass(frozen=True)
class Support:
    """Project extension: an ideal constraint of lateral motion at a station."""

    x: float
    fix: tuple[str, ...]  # subset of ("x", "y", "rx", "ry")


@dataclass(frozen=True)
class Imbalance:
    """An imbalance at ``x`` (m): ``amount`` = mass x eccentricity (kg m) at ``phase_deg``; its
    force is ``amount W^2`` rotating forward with the shaft."""

    x: float
    amount: float  # kg m
    phase_deg: float = 0.0


@dataclass(frozen=True)
class Station:
    """Where a sensor or actuator sits: a shaft position or a bearing's housing."""

    x: float | None = None
    housing: str | None = None  # bearing name, for ``on: housing:<name>``

    def describe(self) -> str:
        return f"housing:{self.housing}" if self.housing is not None else f"x={self.x:g}"


@dataclass(frozen=True)
class Sensor:
    """A displacement probe at ``station`` reading the motion along ``direction`` (``x``, ``y``,
    ``-x``, ``-y``): ``gain`` V/m, first order with ``bandwidth_hz`` when given."""

    name: str
    station: Station
    direction: str
    gain: float = 1.0
    bandwidth_hz: float | None = None


@dataclass(frozen=True)
class ActuatorSpec:
    """An actuator as the rig file gives it; ``model`` is the plug-in instance."""

    name: str
    type: str
    station: Station
    direction: str
    params: dict[str, Any]
    model: Any = None
    # limits of the drive (rig keys on the actuator entry, not plug-in parameters)
    stroke_limit: float | None = None      # m, |motion| of the stack (the motion port)
    current_limit_a: float | None = None   # A, amplifier current: |C dV/dt| <= it
    capacitance_f: float | None = None     # F, the stack's capacitance C


@dataclass(frozen=True)
class Loop:
    """One SISO loop of the controller: ``u_actuator = -gain C(s) y_sensor``."""

    sensor: str
    actuator: str
    gain: float = 1.0


@dataclass(frozen=True)
class ControllerSpec:
    """The controller as the rig file gives it (type plus its own keys)."""

    type: str
    params: dict[str, Any]
    loops: tuple[Loop, ...] = ()
    # a multi-input multi-output state_space controller names its ports instead of loops
    inputs: tuple[str, ...] = ()      # sensor names: the columns of B and D
    outputs: tuple[str, ...] = ()     # actuator names: the rows of C and D
    # filters in series with the controller on every command: validated entries
    # {type: notch|lead_lag|low_pass, ...} (rotorsim.plant.filters)
    filters: tuple[dict, ...] = ()
    # a diagram: validated block entries {name, type, ...} and connections (from, to, gain)
    blocks: tuple[dict, ...] = ()
    connections: tuple[tuple, ...] = ()

    @property
    def is_mimo(self) -> bool:
        return bool(self.inputs)


@dataclass(frozen=True)
class Rig:
    """A validated rig: the rig file's content in SI units, plain data (no numerics, no matrices).

    Made by :func:`rotorsim.load_rig` (or ``rig_from_dict``), read only by the builder
    (:func:`rotorsim.build`), which turns it into a :class:`~rotorsim.plant.Plant`.  Every
    key of the file has its field here (docs/rig-format.md); ``source`` names the file for
    messages; ``analysis`` holds the rig's defaults for the queries.

    Examples
    --------
    >>> import rotorsim
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")
    >>> rig.name, round(rig.length, 3), [b.name for b in rig.bearings]
    ('Friswell et al. Example 5.9.1', 1.5, ['b1', 'b2'])
    """

    name: str
    materials: dict[str, Material]
    shaft: tuple[Section, ...]
    description: str = ""
    beam: str = "timoshenko"
    disks: tuple[Disk, ...] = ()
    bearings: tuple[Bearing, ...] = ()
    supports: tuple[Support, ...] = ()
    imbalance: tuple[Imbalance, ...] = ()
    sensors: tuple[Sensor, ...] = ()
    actuators: tuple[ActuatorSpec, ...] = ()
    controller: ControllerSpec | None = None
    analysis: dict[str, dict[str, Any]] = field(default_factory=dict)
    source: str = ""

    @property
    def length(self) -> float:
        return float(sum(s.length for s in self.shaft))

    def bearing(self, name: str) -> Bearing:
        for b in self.bearings:
            if b.name == name:
                return b
        raise KeyError(name)
