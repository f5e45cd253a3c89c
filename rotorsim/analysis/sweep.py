"""Steady-state imbalance response over a range of speeds.

At spin speed Omega the synchronous response Q (q = Re(Q e^{i Omega t})) solves

    [K(Omega) - Omega^2 M + i Omega (C(Omega) + Omega G)] Q = Omega^2 F_u

with band storage and one LAPACK band solve per speed.  Bearing coefficients
that depend on speed are evaluated at each speed.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fe.banded import solve_band
from .stations import Probe, response_probes
from .system import RPM, RotorSystem, prepare


def synchronous_dynamic_stiffness(system: RotorSystem, speed_rpm: float, k_vals=None, c_vals=None):
    """Band-stored dynamic stiffness at synchronous frequency (free DOFs)."""
    m = system.mats
    w = speed_rpm * RPM
    Z = m.K - w * w * m.M + 1j * w * (m.C + w * m.G)
    bw = m.bw
    for entries, vals, factor in ((m.k_speed, k_vals, 1.0), (m.c_speed, c_vals, 1j * w)):
        if entries.rows.size:
            v = entries.values([speed_rpm])[0] if vals is None else vals
            np.add.at(Z, (bw + entries.rows - entries.cols, entries.cols), factor * v)
    return Z


def sweep_response(system: RotorSystem, speeds_rpm) -> np.ndarray:
    """Complex response on the free DOFs at every speed, (n_speeds, n_free)."""
    speeds = np.asarray(speeds_rpm, float)
    F = system.imbalance_force()
    m = system.mats
    kv = m.k_speed.values(speeds) if m.k_speed.rows.size else [None] * speeds.size
    cv = m.c_speed.values(speeds) if m.c_speed.rows.size else [None] * speeds.size
    out = np.zeros((speeds.size, m.n), dtype=complex)
    for k, s in enumerate(speeds):
        w = s * RPM
        if w == 0.0 or not np.any(F):
            continue  # no imbalance force: no response
        Z = synchronous_dynamic_stiffness(system, s, kv[k], cv[k])
        out[k] = solve_band(Z, m.bw, w * w * F)
    return out


def orbit_axes(X: np.ndarray, Y: np.ndarray):
    """Major and minor semi-axes of the orbit x = Re(X e^{iwt}), y = Re(Y e^{iwt})."""
    rf = np.abs(X + 1j * Y) / 2
    rb = np.abs(X - 1j * Y) / 2
    return rf + rb, np.abs(rf - rb)


@dataclass
class SweepResult:
    """Imbalance response over speed.

    ``node_x`` and ``node_y`` hold the complex x and y amplitude of every shaft
    node, (n_speeds, n_nodes); ``stations`` the probes' complex readings.
    Phase is that of ``Q`` in q = Re(Q e^{i Omega t}), in degrees.
    """

    speed_rpm: np.ndarray
    node_positions: np.ndarray
    node_x: np.ndarray
    node_y: np.ndarray
    probes: list
    readings: np.ndarray            # (n_probes, n_speeds) complex
    rig_name: str = ""

    @property
    def major_semi_axis(self) -> np.ndarray:
        """(n_speeds, n_nodes) orbit major semi-axis at every node."""
        return orbit_axes(self.node_x, self.node_y)[0]

    def station(self, name: str) -> np.ndarray:
        for p, r in zip(self.probes, self.readings):
            if p.name == name:
                return r
        raise KeyError(name)

    def to_dict(self) -> dict:
        return {
            "speed_rpm": self.speed_rpm.tolist(),
            "stations": [{"name": p.name, "x": p.x, "direction": p.direction,
                          "amplitude_m": np.abs(r).tolist(),
                          "phase_deg": np.rad2deg(np.angle(r)).tolist()}
                         for p, r in zip(self.probes, self.readings)],
            "max_major_semi_axis_m": {"node_x_m": self.node_positions.tolist(),
                                      "value": np.max(self.major_semi_axis, axis=0).tolist()},
        }

    def csv_table(self):
        header = ["speed_rpm"]
        for p in self.probes:
            header += [f"{p.name} amplitude_m", f"{p.name} phase_deg"]
        header += ["max_major_semi_axis_m"]
        major = np.max(self.major_semi_axis, axis=1) if self.node_x.size else np.zeros(self.speed_rpm.size)
        rows = []
        for k, s in enumerate(self.speed_rpm):
            row = [float(s)]
            for r in self.readings:
                row += [float(abs(r[k])), float(np.rad2deg(np.angle(r[k])))]
            rows.append(row + [float(major[k])])
        return header, rows

    def summary(self) -> str:
        lines = [f"{self.rig_name}: imbalance response {self.speed_rpm[0]:g}..{self.speed_rpm[-1]:g} rpm,"
                 f" {self.speed_rpm.size} speeds"]
        for p, r in zip(self.probes, self.readings):
            k = int(np.argmax(np.abs(r)))
            lines.append(f"  {p.name:>16}: peak {abs(r[k]):.4e} m at {self.speed_rpm[k]:g} rpm")
        major = self.major_semi_axis
        k, j = np.unravel_index(np.argmax(major), major.shape)
        lines.append(f"  largest orbit: major semi-axis {major[k, j]:.4e} m at x = "
                     f"{self.node_positions[j]:g} m, {self.speed_rpm[k]:g} rpm")
        return "\n".join(lines)

    def plot(self):
        from ..plots.sweep import plot_sweep
        return plot_sweep(self)


def sweep(rig, speeds_rpm, at=()) -> SweepResult:
    """Steady-state imbalance response at every node, sensor and ``at`` position.

    Examples
    --------
    >>> import numpy as np, rotorsim
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")          # doctest: +SKIP
    >>> res = rotorsim.sweep(rig, np.linspace(0, 6000, 301), at=[0.5])  # doctest: +SKIP
    """
    system = prepare(rig)
    speeds = np.asarray(speeds_rpm, float)
    q = system.expand(sweep_response(system, speeds).T)   # (n_dof, n_speeds)
    xd, yd = system.model.translational_dofs()
    probes: list[Probe] = response_probes(system, at)
    readings = np.array([p.read(q) for p in probes]).reshape(len(probes), speeds.size)
    return SweepResult(speed_rpm=speeds, node_positions=system.model.mesh.node_x, node_x=q[xd].T,
                       node_y=q[yd].T, probes=probes, readings=readings, rig_name=system.model.rig.name)
