"""The model as built, as a drawing's data: shaft sections, disks, bearings, housings, supports,
actuators, sensors, imbalance and nodes, each where the built plant has it.

Everything is read from the :class:`~rotorsim.plant.Plant` (its mesh, its elements, the DOF
rows of its sensors and actuators, its imbalance vector), not from the rig file, so the
picture shows what every analysis computes with: a station that the mesh moved, a sensor on
the wrong DOF or an imbalance that cancels would show.  :func:`draw` returns a small result
(``plot()``, ``to_dict()``, ``summary()``); the figure is :mod:`rotorsim.plots.drawing`.

Disks are elements of mass ``m``, polar and diametral inertia ``Ip``, ``Id``: a disk is drawn
as the uniform annular disk of those three numbers whose bore is the shaft there
(``od^2 = 8 Ip / m - bore^2``, ``width^2 = 12 (Id - Ip / 2) / m``; the inverse of
``rig.validate_rotor.disk_from_geometry``), which is the rig's own geometry when the rig gave
``od, id, width`` with ``id`` the shaft's diameter, and the disk the model's inertia
amounts to when it gave ``mass, Ip, Id``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results_repr import short_repr


@dataclass
class Drawing:
    """The model of one rig as drawable pieces (lengths in m, positions along the shaft axis)."""

    __repr__ = short_repr
    rig_name: str
    length_m: float
    sections: list          # {x0_m, x1_m, od_m, id_m}: runs of elements with equal properties
    disks: list             # {name, x_m, mass_kg, od_m, bore_m, width_m} (od None: a lumped mass)
    bearings: list          # {name, x_m, type, housed}
    housings: list          # {bearing, x_m, mass_kg}
    supports: list          # {x_m, fix}
    actuators: list         # {name, type, x_m, direction, housing}
    sensors: list           # {name, x_m, direction, housing}
    imbalances: list        # {x_m, amount_kg_m, phase_deg}
    node_x_m: np.ndarray
    show_nodes: bool = False
    beam: str = "timoshenko"
    notes: list = field(default_factory=list)

    @property
    def max_diameter_m(self) -> float:
        ods = [s["od_m"] for s in self.sections] + [d["od_m"] for d in self.disks if d["od_m"]]
        return float(max(ods))

    @property
    def vertical_scale(self) -> float:
        """How many times the radial direction is stretched against the axial one (1: to scale)."""
        return vertical_scale(self.length_m, self.max_diameter_m)

    def to_dict(self) -> dict:
        return {"rig_name": self.rig_name, "length_m": self.length_m, "beam": self.beam,
                "vertical_scale": self.vertical_scale, "sections": self.sections, "disks": self.disks,
                "bearings": self.bearings, "housings": self.housings, "supports": self.supports,
                "actuators": self.actuators, "sensors": self.sensors, "imbalances": self.imbalances,
                "node_x_m": [float(x) for x in self.node_x_m], "notes": self.notes}

    def summary(self) -> str:
        scale = "to scale" if self.vertical_scale == 1 else f"radial scale x{self.vertical_scale:g}"
        lines = [f"{self.rig_name}: drawing ({scale}), shaft {self.length_m:g} m in "
                 f"{len(self.sections)} sections, {self.node_x_m.size} nodes"]
        for label, items, key in (("disks", self.disks, "name"), ("bearings", self.bearings, "name"),
                                  ("housings", self.housings, "bearing"), ("actuators", self.actuators, "name"),
                                  ("sensors", self.sensors, "name")):
            if items:
                lines.append(f"  {label}: " + ", ".join(f"{i[key]} at {_where(i)}" for i in items))
        if self.supports:
            lines.append("  supports: " + ", ".join(f"x={s['x_m']:g} m fixing {'/'.join(s['fix'])}"
                                                    for s in self.supports))
        if self.imbalances:
            lines.append("  imbalance: " + ", ".join(f"{u['amount_kg_m']:.3g} kg m at x={u['x_m']:g} m"
                                                     for u in self.imbalances))
        lines += [f"  note: {n}" for n in self.notes]
        return "\n".join(lines)

    def plot(self):
        from ..plots.drawing import plot_drawing
        return plot_drawing(self)


def _where(item) -> str:
    if item.get("housing"):
        return f"housing {item['housing']} (x={item['x_m']:g} m)"
    return f"x={item['x_m']:g} m"


def vertical_scale(length: float, max_diameter: float) -> float:
    """1 when the rotor is at most 6 times as long as its largest diameter, else the smallest of
    2, 5, 10, 20, 50, ... that makes it so (a 1 m x 50 mm shaft: 5)."""
    need = length / (6.0 * max_diameter)
    if need <= 1.0:
        return 1.0
    decade = 10.0 ** np.floor(np.log10(need))
    return float(next(m * decade for m in (1, 2, 5, 10) if m * decade >= need))


def draw(rig, nodes: bool = False) -> Drawing:
    """The drawing of ``rig`` (a rig or a built :class:`~rotorsim.plant.Plant`) as the builder made it.

    ``nodes``: also number the mesh's nodes (from 1, as Nelson and McVaugh number them) and
    mark the element boundaries.

    Examples
    --------
    >>> import rotorsim
    >>> d = rotorsim.draw(rotorsim.load_rig("rigs/friswell_5_9_1.yaml"))
    >>> [(s["x0_m"], s["x1_m"], s["od_m"]) for s in d.sections]
    [(0.0, 1.5, 0.05)]
    >>> [(k["name"], round(k["od_m"], 6), round(k["width_m"], 6)) for k in d.disks]
    [('d1', 0.28, 0.07), ('d2', 0.35, 0.07)]
    """
    from ..elements.bearing import Bearing
    from ..elements.disk import Disk
    from ..elements.housing import Housing
    from ..elements.support import Support
    from ..plant import Plant, build

    plant = rig if isinstance(rig, Plant) else build(rig, loop="open")
    s = plant.structure
    mesh = s.layout.mesh
    els = s.elements
    housings = [{"bearing": h.bearing, "x_m": float(h.x), "mass_kg": float(h.mass)}
                for h in els if isinstance(h, Housing)]
    housing_x = {h["bearing"]: h["x_m"] for h in housings}
    notes = []
    disks = [_disk(d, mesh, notes) for d in els if isinstance(d, Disk)]
    return Drawing(
        rig_name=plant.name, length_m=float(mesh.node_x[-1] - mesh.node_x[0]), sections=_sections(mesh),
        disks=disks,
        bearings=[{"name": b.name, "x_m": float(b.x), "type": b.model.type_name or type(b.model).__name__,
                   "housed": bool(b.housed)} for b in els if isinstance(b, Bearing)],
        housings=housings,
        supports=[{"x_m": float(p.x), "fix": list(p.fix)} for p in els if isinstance(p, Support)],
        actuators=[{"name": a.name, "type": getattr(a.model, "type_name", type(a.model).__name__),
                    **_station(s, a.motion, housing_x)} for a in plant.actuators],
        sensors=[{"name": p.name, **_station(s, p.reading, housing_x)} for p in plant.sensors],
        imbalances=_imbalances(s, plant.imbalance), node_x_m=np.array(mesh.node_x, float),
        show_nodes=bool(nodes), beam=mesh.beam, notes=notes)


def _sections(mesh) -> list:
    """Runs of consecutive elements of equal diameters and material: the shaft's sections."""
    key = np.column_stack([mesh.od, mesh.id, mesh.E, mesh.rho])
    starts = [0] + [e for e in range(1, mesh.n_elements) if not np.array_equal(key[e], key[e - 1])]
    stops = starts[1:] + [mesh.n_elements]
    x = mesh.node_x
    return [{"x0_m": float(x[a]), "x1_m": float(x[b]), "od_m": float(mesh.od[a]), "id_m": float(mesh.id[a])}
            for a, b in zip(starts, stops)]


def _disk(d, mesh, notes) -> dict:
    k = mesh.node_at(d.x)
    near = [e for e in (k - 1, k) if 0 <= e < mesh.n_elements]
    bore = float(max(mesh.od[e] for e in near))
    od2 = 8.0 * d.Ip / d.mass - bore ** 2 if d.mass > 0 else -1.0
    w2 = 12.0 * (d.Id - d.Ip / 2.0) / d.mass if d.mass > 0 else -1.0
    od = float(np.sqrt(od2)) if od2 > 0 else None
    if od is None or od <= bore:
        notes.append(f"disk {d.name}: its Ip is too small for a disk round the shaft; drawn as a lumped mass")
        od = None
    width = float(np.sqrt(w2)) if w2 > 0 else 0.0
    return {"name": d.name, "x_m": float(d.x), "mass_kg": float(d.mass), "od_m": od, "bore_m": bore,
            "width_m": width}


def _station(structure, row, housing_x) -> dict:
    """Where a free-DOF row acts: the layout DOF of its largest weight (stations sit on nodes or
    housings, so there is one), as a node's or a housing's x or y with the row's sign."""
    full = structure.expand(np.asarray(row, float))
    d = int(np.argmax(np.abs(full)))
    sign = "-" if full[d] < 0 else ""
    layout = structure.layout
    for bearing, h in layout.housing_dof.items():
        if h <= d < h + 2:
            return {"x_m": housing_x[bearing], "direction": sign + "xy"[d - h], "housing": bearing}
    node = int(np.searchsorted(layout.node_dof, d, side="right") - 1)
    axis = d - int(layout.node_dof[node])
    return {"x_m": float(layout.mesh.node_x[node]), "direction": sign + "xy"[min(axis, 1)], "housing": None}


def _imbalances(structure, force) -> list:
    """The imbalance the model carries: per node, the amount and phase of its x-DOF entry."""
    full = structure.expand(np.asarray(force, complex))
    layout = structure.layout
    out = []
    for k, d in enumerate(layout.node_dof):
        a = full[d]
        if abs(a) > 0:
            out.append({"x_m": float(layout.mesh.node_x[k]), "amount_kg_m": float(abs(a)),
                        "phase_deg": float(np.degrees(np.angle(a)))})
    return out
