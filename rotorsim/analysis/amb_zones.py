"""ISO 14839-2 displacement zones of a rotor on magnetic bearings, from its orbits.

ISO 14839-2:2004 (Mechanical vibration -- Vibration of rotating machinery equipped with
active magnetic bearings -- Part 2: Evaluation of vibration) grades the rotor's
displacement at the AMB sensor locations against ``Cmin``, the minimum radial clearance of
the auxiliary (touchdown) bearings: zone A (newly commissioned machines) below 0.3 Cmin,
B (unrestricted long-term operation) below 0.4 Cmin, C (restricted operation) below
0.5 Cmin, D (damage may occur) above.  The displacement graded is the largest radial
excursion of the orbit from its centre, that is its major semi-axis (0-peak).

Here each AMB station with a ``clearance_m`` (actuators.magnetic_bearing) is graded by the
largest major semi-axis of the steady imbalance orbit at that shaft station over the
speeds of a sweep; the auxiliary bearing is taken at the AMB's station (the standard
measures at the AMB sensors, which sit next to it).  The x and y axes of one AMB are one
station: the smaller clearance of the two, when both give one, is its ``Cmin``.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..orbit import orbit_axes

ZONE_LIMITS = ((0.3, "A"), (0.4, "B"), (0.5, "C"))    # fractions of Cmin; D above
AMB_TYPE = "magnetic_bearing"


def zone(fraction: float) -> str:
    """ISO 14839-2 zone of a displacement given as a fraction of ``Cmin``.

    Examples
    --------
    >>> zone(0.29), zone(0.3), zone(0.45), zone(0.5)
    ('A', 'B', 'C', 'D')
    """
    return next((z for limit, z in ZONE_LIMITS if fraction < limit), "D")


@dataclass
class StationZone:
    """One AMB station's grade: its axes, position, ``Cmin``, the largest orbit major
    semi-axis (m, 0-peak) over the sweep and where, the fraction of ``Cmin`` and the zone."""

    actuators: tuple
    x_m: float
    clearance_m: float
    peak_major_semi_axis_m: float
    speed_rpm: float
    fraction_of_clearance: float
    zone: str

    def to_dict(self) -> dict:
        d = asdict(self)
        d["actuators"] = list(self.actuators)
        return d

    def summary(self) -> str:
        return (f"  ISO 14839-2 at {'/'.join(self.actuators)} (x = {self.x_m:g} m): orbit "
                f"{self.peak_major_semi_axis_m:.4e} m at {self.speed_rpm:.6g} rpm = "
                f"{self.fraction_of_clearance:.3g} of the {self.clearance_m:g} m clearance: zone {self.zone}"
                " (A < 0.3, B < 0.4, C < 0.5 Cmin)")


def amb_stations(plant) -> list[tuple[int, tuple, float]]:
    """``(node, actuator names, Cmin)`` of every shaft station with an AMB that gives a
    ``clearance_m``, in order along the shaft."""
    st, layout = plant.structure, plant.layout
    fx = st.free_index[layout.node_dof]
    fy = st.free_index[layout.node_dof + 1]
    found: dict[int, list] = {}
    for a in plant.actuators:
        c = getattr(a.model, "clearance", None)
        if getattr(a.model, "type_name", "") != AMB_TYPE or c is None:
            continue
        w = np.abs(a.motion)
        on = [j for j in range(fx.size) if (fx[j] >= 0 and w[fx[j]] > 0) or (fy[j] >= 0 and w[fy[j]] > 0)]
        if len(on) != 1:          # on a housing, not a shaft node: nothing to grade here
            continue
        found.setdefault(on[0], []).append((a.name, c))
    return [(j, tuple(n for n, _ in v), min(c for _, c in v)) for j, v in sorted(found.items())]


def displacement_zones(plant, speed_rpm, node_x, node_y) -> list[StationZone]:
    """The ISO 14839-2 grade of each AMB station with a clearance, from a sweep's node
    amplitudes ``node_x``, ``node_y`` (complex, (n_speeds, n_nodes)); [] when none has one."""
    out = []
    speeds = np.asarray(speed_rpm, float)
    for j, names, cmin in amb_stations(plant):
        major = orbit_axes(node_x[:, j:j + 1], node_y[:, j:j + 1])[0][:, 0]
        k = int(np.argmax(major))
        frac = float(major[k] / cmin)
        out.append(StationZone(names, float(plant.layout.mesh.node_x[j]), float(cmin), float(major[k]),
                               float(speeds[k]), frac, zone(frac)))
    return out
