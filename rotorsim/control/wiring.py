"""Actuators, sensors and loops wired to the rotor's DOFs: the one place where the
closed loop is assembled, for the steady-state sweep, stability and run-up alike.

Rotor side: an actuator at free DOF ``a`` with line-of-action sign ``sigma`` sees
motion ``m = sigma q[a]`` and puts force ``sigma F`` on DOF ``a``.  A sensor reads
``sigma_j q[d_j]`` through its own transfer function.  The rotor never learns
which actuator it carries: it only offers input and output vectors.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, Problem
from ..lti import realize
from .blocks import LoopPath, controller_transfer, loop_path, sensor_transfer, state_space_response


@dataclass(frozen=True)
class ActuatorPort:
    name: str
    model: object        # an actuators.Actuator
    dof: int             # free-DOF index
    sign: float
    realization: object = None   # model.state_space(), computed once when wired


@dataclass(frozen=True)
class Loop:
    sensor: str
    actuator: int        # index into Wiring.actuators
    dof: int             # the sensor's free DOF
    sign: float
    path: LoopPath       # motion -> command contribution (before the minus sign)
    realization: object = None   # path.state_space(), computed once when wired


@dataclass(frozen=True)
class MimoController:
    """A multi-input multi-output controller: sensor readings y in, commands u = -(C x + D y) out.

    Input ``j`` is sensor ``j`` (its transfer function ``sensors[j]`` applied to
    ``signs[j] q[dofs[j]]``); output ``i`` drives ``Wiring.actuators[outputs[i]]``.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    dofs: tuple
    signs: tuple
    sensors: tuple             # TransferFunction per input
    sensor_realizations: tuple
    outputs: tuple

    def paths(self, s) -> np.ndarray:
        """``K_ij(s) S_j(s)``: command i per station motion j, (len(s), p, m), before the minus sign."""
        s = np.atleast_1d(np.asarray(s, complex))
        k = state_space_response(self.A, self.B, self.C, self.D, s)
        return k * np.array([sens(s) for sens in self.sensors]).T[:, None, :]


@dataclass(frozen=True)
class Wiring:
    actuators: tuple
    loops: tuple
    command_limit: float | None = None
    mimo: MimoController | None = None

    @property
    def empty(self) -> bool:
        return not self.actuators

    def entries(self, s, avc: bool):
        """(rows, cols, values) to add to the dynamic stiffness at Laplace ``s``.

        Passive: ``Z[a, a] -= H_m(s)``.  Active: ``Z[a_i, d_j] += s_i s_j H_c(s) L(s)``.
        ``s`` may be an array: ``values`` is then (len(s), n_entries).
        """
        s_arr = np.atleast_1d(np.asarray(s, complex))
        rows, cols, vals, hc = [], [], [], []
        for port in self.actuators:
            c, m = port.model.transfer(s_arr)
            hc.append(np.asarray(c, complex))
            rows.append(port.dof)
            cols.append(port.dof)
            vals.append(-np.asarray(m, complex))
        if avc:
            for lp in self.loops:
                port = self.actuators[lp.actuator]
                rows.append(port.dof)
                cols.append(lp.dof)
                vals.append(port.sign * lp.sign * hc[lp.actuator] * lp.path(s_arr))
            for j, a, path in self._mimo_paths(s_arr):
                port = self.actuators[a]
                rows.append(port.dof)
                cols.append(self.mimo.dofs[j])
                vals.append(port.sign * self.mimo.signs[j] * hc[a] * path)
        v = np.array(vals, complex).reshape(len(vals), s_arr.size).T
        return np.array(rows, dtype=np.int64), np.array(cols, dtype=np.int64), (v if np.ndim(s) else v[0])

    def command_per_motion(self, s):
        """[(actuator, sensor DOF, gain)]: command u_i = sum gain * q[dof] at Laplace ``s``."""
        out = [(lp.actuator, lp.dof, -lp.sign * lp.path(s)) for lp in self.loops]
        out += [(a, self.mimo.dofs[j], -self.mimo.signs[j] * path)
                for j, a, path in self._mimo_paths(np.atleast_1d(np.asarray(s, complex)))]
        return out

    def _mimo_paths(self, s):
        """(input j, actuator index, K_ij S_j at every s) of the MIMO controller, output i."""
        if self.mimo is None:
            return []
        P = self.mimo.paths(s)
        return [(j, a, P[:, i, j]) for i, a in enumerate(self.mimo.outputs)
                for j in range(P.shape[2])]


def wire(system) -> Wiring:
    """Resolve the rig's actuators, sensors and controller loops onto ``system``'s DOFs."""
    rig = system.model.rig
    problems = []

    def free_dof(station, direction, what):
        d, sign = system.model.station_dof(station, direction)
        r = int(system.reduced[d])
        if r < 0:
            problems.append(Problem(what, station.describe(), "a station whose motion is not held by a support",
                                    rig.source))
        return r, sign

    ports = []
    for i, a in enumerate(rig.actuators):
        if a.model is None:
            problems.append(Problem(f"actuators[{i}]", a.type, "a loaded actuator model", rig.source))
            continue
        dof, sign = free_dof(a.station, a.direction, f"actuators[{i}].x")
        ports.append(ActuatorPort(a.name, a.model, dof, sign, a.model.state_space()))
    loops = []
    mimo = None
    limit = rig.controller.params.get("command_limit") if rig.controller is not None else None
    sensors = {s.name: s for s in rig.sensors}
    index = {p.name: k for k, p in enumerate(ports)}
    if rig.controller is not None and rig.controller.is_mimo:
        where = [free_dof(sensors[n].station, sensors[n].direction, f"controller.inputs[{j}]")
                 for j, n in enumerate(rig.controller.inputs)]
        tfs = tuple(sensor_transfer(sensors[n]) for n in rig.controller.inputs)
        p = rig.controller.params
        mimo = MimoController(*(np.array(p[k], float) for k in "ABCD"),
                              dofs=tuple(d for d, _ in where), signs=tuple(sg for _, sg in where),
                              sensors=tfs, sensor_realizations=tuple(realize(t) for t in tfs),
                              outputs=tuple(index[n] for n in rig.controller.outputs))
    elif rig.controller is not None:
        ctrl = controller_transfer(rig.controller)
        for k, lp in enumerate(rig.controller.loops):
            s = sensors[lp.sensor]
            dof, sign = free_dof(s.station, s.direction, f"controller.loops[{k}].sensor")
            try:
                path = loop_path(lp.gain, ctrl, sensor_transfer(s))
            except ValueError as err:
                problems.append(Problem(f"controller.loops[{k}]", lp.sensor, str(err), rig.source))
                continue
            try:
                with np.errstate(all="ignore"):   # overflow is reported below, as the rig's problem
                    realization = path.state_space()
            except ValueError:   # a StateSpace refuses non-finite entries
                realization = None
            if realization is None or not np.isfinite(path.velocity_gain):
                problems.append(Problem(f"controller.loops[{k}].gain", lp.gain,
                                        "a gain whose loop (gain x controller x sensor) is finite in "
                                        "double precision", rig.source))
                continue
            loops.append(Loop(lp.sensor, index[lp.actuator], dof, sign, path, realization))
    if problems:
        raise InputError(problems)
    return Wiring(tuple(ports), tuple(loops), None if limit is None else float(limit), mimo)
