"""Rig -> Plant: the one place below the loader that reads the rig.

It meshes the shaft, makes the structure's elements and their DOF layout,
assembles the matrices, and turns actuators, sensors and the controller into
blocks placed on the structure's free DOFs.  Positions and names are checked here,
so the Python API and the command line refuse the same things in the same words.
"""
from __future__ import annotations

import numpy as np

from ..elements import elements_from_rig
from ..elements import rig_parts as element_parts
from ..elements.bearing import Bearing
from ..errors import InputError, Problem
from ..fe.statics import resolve_bearing_loads
from ..model.mesh import build_mesh, component_positions
from ..model.model import layout_dofs
from .blocks import (ActuatorBlock, controller_transfer, loops_controller, sensor_block, split_derivative,
                     state_space_controller, timed_controller)
from .diagram import DiagramError
from .plant import Plant
from .signal_blocks import diagram_controller
from .stations import station_probe
from .conditioning import refuse_imbalance
from .structure import assemble_structure


def _imbalance(rig, layout, structure) -> np.ndarray:
    """Complex force per unit W^2: ``amount`` at phase phi gives f_x = amount W^2 cos(W t + phi),
    f_y = amount W^2 sin(W t + phi) (forward)."""
    f = np.zeros(layout.n_dof, dtype=complex)
    for u in rig.imbalance:
        d = layout.node_dof_at(u.x)
        a = u.amount * np.exp(1j * np.deg2rad(u.phase_deg))
        f[d] += a
        f[d + 1] += -1j * a
    return f[structure.free]


def _controller(rig, sensors, problems):
    block = _controller_core(rig, sensors, problems)
    spec = rig.controller
    if block is None or not (spec.filters or spec.params.get("sample_rate_hz") or spec.params.get("delay_s")):
        return block
    with np.errstate(all="ignore"):
        block = timed_controller(block, spec.filters, spec.params.get("sample_rate_hz"), spec.params.get("delay_s"))
    mats = block.core + (block.A, block.B, block.C, block.D) + (block.discrete or ())
    if not all(np.all(np.isfinite(m)) for m in mats):
        given = {k: spec.params.get(k) for k in ("sample_rate_hz", "delay_s") if spec.params.get(k)}
        if spec.filters:
            given["filters"] = f"{len(spec.filters)} filters"
        keys = ", ".join(f"controller.{k}" for k in given) or "controller"
        problems.append(Problem(keys, ", ".join(f"{k} {v}" for k, v in given.items()) or spec.type,
                                "filters, sample rate and delay whose realization (with the controller's own "
                                "states) is finite in double precision", rig.source))
        return None
    return block


def _controller_core(rig, sensors, problems):
    spec = rig.controller
    if spec is None:
        return None
    limit = spec.params.get("command_limit")
    limit = None if limit is None else float(limit)
    names = tuple(s.name for s in sensors)
    actuators = tuple(a.name for a in rig.actuators)
    p = spec.params
    if spec.type == "diagram":
        try:
            return diagram_controller(spec, names, actuators, limit)
        except DiagramError as err:
            problems.append(Problem("controller.connections", err.value, err.expected, rig.source))
            return None
    if spec.is_mimo:
        return state_space_controller(*(np.array(p[k], float) for k in "ABCD"), spec.inputs, spec.outputs, limit)
    if spec.type == "state_space":   # SISO, used as given in every loop
        from ..lti import ss
        siso = (0.0, ss(np.array(p["A"], float), np.array(p["B"], float).reshape(-1, 1),
                        np.array(p["C"], float).reshape(1, -1), np.array(p["D"], float).reshape(1, 1)))
    else:
        try:
            siso = split_derivative(controller_transfer(spec))
        except ValueError as err:
            problems.append(Problem("controller", spec.type, str(err), rig.source))
            return None
    loops = [(lp.sensor, lp.actuator, float(lp.gain)) for lp in spec.loops]
    with np.errstate(all="ignore"):
        block = loops_controller(siso, loops, names, actuators, limit)
    gains = {s.name: abs(float(s.transfer.dcgain())) for s in sensors}
    for k, lp in enumerate(spec.loops):
        with np.errstate(all="ignore"):
            path = [m * gains[lp.sensor] for m in (block.C, block.D, block.E)]
        if not all(np.all(np.isfinite(m)) for m in path):
            problems.append(Problem(f"controller.loops[{k}].gain", lp.gain,
                                    "a gain whose loop (gain x controller x sensor) is finite in double precision",
                                    rig.source))
            return None
    return block


def build_structure(rig):
    """The rig's structure alone: mesh, elements, DOF layout, assembled matrices."""
    mesh = build_mesh(rig)
    elements = elements_from_rig(rig, mesh)
    layout = layout_dofs(mesh, elements)
    # load-dependent bearing models (fluid films) at the loads of the rotor's statics
    elements = resolve_bearing_loads(layout, elements, source=rig.source)
    return assemble_structure(layout, elements, rig.name, rig.source)


def rotor_parts(rig) -> tuple:
    """Everything of ``rig`` the structure, the imbalance and the reduced rotors are made
    from: what each element kind declares it is made of (``elements.rig_parts``), where the
    mesh puts nodes, the imbalance and where sensors and actuators sit (the reduction's static
    loads).  Not the controller, the sensors' gains or the actuators' channels: rigs that
    differ only there are the same rotor."""
    return (element_parts(rig), tuple(component_positions(rig)), rig.imbalance,
            tuple(s.station for s in rig.sensors), tuple((a.station, a.direction) for a in rig.actuators))


def build(rig, loop: str | None = None, reuse: Plant | None = None) -> Plant:
    """The :class:`Plant` of a validated rig (``loop``: ``open``, ``closed`` or None for
    closed when the rig has a controller).

    ``reuse``: a plant built before; when its rig had the same :func:`rotor_parts`, its
    structure and what queries derived from it (the reduced rotors) are taken as they
    are instead of being made again (a study's cases that vary only a controller or an
    actuator are one rotor).

    Examples
    --------
    >>> import rotorsim
    >>> plant = rotorsim.build(rotorsim.load_rig("rigs/nasa_lewis_avc.yaml"))
    >>> plant.loop, plant.actuator_names
    ('closed', ('ax1', 'ax2', 'ay1', 'ay2'))
    >>> rotorsim.build(plant, loop="open").loop     # a plant is built already: the switch only
    'open'
    """
    if isinstance(rig, Plant):
        return rig if loop is None else rig.with_loop(loop)
    parts = rotor_parts(rig)
    if reuse is not None and reuse.rotor_parts == parts:
        structure, derived = reuse.structure, reuse.derived
    else:
        structure, derived = build_structure(rig), {}
        refuse_imbalance(structure.mats, structure.layout, structure.free, rig.imbalance, rig.source)
    layout = structure.layout
    problems = []

    def row(station, direction, name, key_path):
        probe = station_probe(layout, station, direction, name, key_path)
        v = structure.free_vector(probe.dofs, probe.weights)
        if not np.any(v):
            problems.append(Problem(key_path, station.describe(), "a station whose motion is not held by a support",
                                    rig.source))
        return probe, v

    sensors, probes = [], []
    for i, s in enumerate(rig.sensors):
        probe, v = row(s.station, s.direction, s.name, f"sensors[{i}].x")
        probes.append(probe)
        sensors.append(sensor_block(s.name, v, float(s.gain), s.bandwidth_hz))
    actuators = []
    for i, a in enumerate(rig.actuators):
        if a.model is None:
            problems.append(Problem(f"actuators[{i}]", a.type, "a loaded actuator model", rig.source))
            continue
        _, v = row(a.station, a.direction, a.name, f"actuators[{i}].x")
        actuators.append(ActuatorBlock(a.name, a.model, v, a.model.state_space(), a.stroke_limit,
                                       a.current_limit_a, a.capacitance_f))
    controller = _controller(rig, sensors, problems)
    if problems:
        raise InputError(problems)
    bearings = tuple(e for e in structure.elements if isinstance(e, Bearing))
    plant = Plant(name=rig.name, source=rig.source, structure=structure,
                  imbalance=_imbalance(rig, layout, structure),
                  imbalance_positions=tuple(sorted({u.x for u in rig.imbalance})),
                  actuators=tuple(actuators), sensors=tuple(sensors), sensor_probes=tuple(probes),
                  sensor_stations=tuple(s.station for s in rig.sensors),
                  controller=controller, bearings=bearings, derived=derived, rotor_parts=parts)
    return plant.with_loop(loop) if loop is not None else plant.with_avc(None)
