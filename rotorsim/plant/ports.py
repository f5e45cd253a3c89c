"""Named signals of a plant: what an input or output name means.

Inputs: ``imbalance`` (the rig's imbalance force per unit spin speed squared,
kg m), an actuator's name (its command, V), a station ``x=0.5:y`` (a force there,
N; directions ``x``, ``y``, ``-x``, ``-y``), ``housing:B:x`` (a force on bearing
``B``'s housing).  Outputs: a sensor's name (its signal, V), ``A.command`` (V) and
``A.force`` (N) of actuator ``A``, a station ``x=0.5:y`` or ``housing:B:x``
(displacement, m) and ``B.force:x`` (the force bearing ``B`` transmits from the
shaft, N).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError, Problem

DIRECTIONS = ("x", "y", "-x", "-y")


@dataclass(frozen=True)
class Signal:
    """What an input or output name of a plant means (module docstring: the names);
    ``target`` names the actuator, sensor or bearing, ``x``/``housing`` the station."""

    kind: str          # imbalance | command | station | sensor | actuator_force | bearing_force
    name: str          # the full name as given
    target: str = ""   # actuator / sensor / bearing name
    x: float | None = None
    housing: str | None = None
    direction: str = "x"


def _station(text: str, full: str, key_path: str, source: str) -> Signal | None:
    where, _, direction = text.rpartition(":")
    if direction not in DIRECTIONS or not where:
        return None
    if where.startswith("housing:"):
        return Signal("station", full, housing=where[len("housing:"):], direction=direction)
    if where.startswith("x="):
        try:
            x = float(where[2:])
        except ValueError:
            return None
        if x != x or abs(x) == float("inf"):
            raise InputError([Problem(key_path, full, "a finite position in x=POSITION:DIRECTION", source)])
        return Signal("station", full, x=x, direction=direction)
    return None


def parse_input(plant, name: str, key_path: str = "input") -> Signal:
    if name == "imbalance":
        return Signal("imbalance", name)
    if name in plant.actuator_names:
        return Signal("command", name, target=name)
    station = _station(name, name, key_path, plant.source)
    if station is not None:
        return station
    raise InputError([Problem(key_path, name, "an input of the plant: " + ", ".join(plant.input_names()) +
                              " (or x=POSITION:DIRECTION, housing:BEARING:DIRECTION)", plant.source)])


def parse_output(plant, name: str, key_path: str = "output") -> Signal:
    if name in plant.sensor_names:
        return Signal("sensor", name, target=name)
    base, _, tail = name.rpartition(".")
    if tail == "command" and base in plant.actuator_names:
        return Signal("command", name, target=base)
    if tail == "force" and base in plant.actuator_names:
        return Signal("actuator_force", name, target=base)
    bearing, _, direction = name.rpartition(".force:")
    if bearing in plant.bearing_names and direction in ("x", "y"):
        return Signal("bearing_force", name, target=bearing, direction=direction)
    station = _station(name, name, key_path, plant.source)
    if station is not None:
        return station
    raise InputError([Problem(key_path, name, "an output of the plant: " + ", ".join(plant.output_names()) +
                              " (or x=POSITION:DIRECTION, housing:BEARING:DIRECTION)", plant.source)])


_OUTPUT_UNIT = {"sensor": "V", "command": "V", "actuator_force": "N", "bearing_force": "N", "station": "m"}
_INPUT_UNIT = {"command": "V", "station": "N"}


def response_unit(input_signal: Signal, output_signal: Signal) -> str:
    """The unit of ``output / input``: ``m/N``, ``V/V``, ...; the imbalance input is its force
    pattern per unit spin speed squared, so its responses are per (rad/s)^2."""
    out = _OUTPUT_UNIT[output_signal.kind]
    if input_signal.kind == "imbalance":
        return f"{out}/(rad/s)^2"
    return f"{out}/{_INPUT_UNIT[input_signal.kind]}"
