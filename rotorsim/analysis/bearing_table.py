"""A plain journal bearing's operating table: per speed its equilibrium, film and
coefficients, at the load the rotor's statics give it (``rotorsim bearing``)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, Problem
from ..results_repr import NotebookDisplay

#: the columns, in order (JSON keys and CSV header)
COLUMNS = ("speed_rpm", "eccentricity_ratio", "attitude_angle_deg", "sommerfeld", "min_film_m",
           "max_pressure_pa", "power_loss_w", "flow_m3_per_s", "load_x_n", "load_y_n",
           "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "iterations", "residual")
UNITS = {"kxx": "N/m", "cxx": "N s/m"}


@dataclass(frozen=True)
class BearingTableResult(NotebookDisplay):
    """The table of one plain journal bearing (``columns``: name -> array over speed).

    ``flow_m3_per_s`` is the side leakage, the axial flow ``-h^3 / (12 mu) dp/dz`` out
    of both ends (short model: ``e W R C L`` exactly); ``power_loss_w`` the journal's
    viscous torque times ``W`` (Couette shear over the whole clearance, the cavitated
    zone included, plus the pressure flow's); ``iterations`` and ``residual`` report
    the equilibrium solve (Newton steps; |film force + load| / |load|; 0 for the closed
    form).
    """

    rig_name: str
    bearing: str
    model: str
    columns: dict

    @property
    def speed_rpm(self) -> np.ndarray:
        return self.columns["speed_rpm"]

    def to_dict(self) -> dict:
        out = {"bearing": self.bearing, "model": self.model, "rig": self.rig_name,
               "speeds_rpm": self.columns["speed_rpm"].tolist()}
        out.update({k: self.columns[k].tolist() for k in COLUMNS[1:]})
        return out

    def csv_table(self):
        rows = np.column_stack([self.columns[k] for k in COLUMNS])
        return list(COLUMNS), [[int(v) if k == "iterations" else float(v) for k, v in zip(COLUMNS, r)] for r in rows]

    def summary(self) -> str:
        head = ["speed_rpm", "eccentricity_ratio", "attitude_angle_deg", "sommerfeld", "min_film_m",
                "max_pressure_pa", "power_loss_w", "flow_m3_per_s", "kxx", "kxy", "kyx", "kyy",
                "cxx", "cxy", "cyx", "cyy"]
        lines = [f"{self.rig_name}: plain journal bearing {self.bearing} ({self.model} model); "
                 "stiffness N/m, damping N s/m, x-y axes, y up",
                 "  ".join(f"{h:>12s}" if i else f"{h:>9s}" for i, h in enumerate(head))]
        for k in range(self.speed_rpm.size):
            lines.append("  ".join(f"{self.columns[h][k]:9.1f}" if i == 0 else f"{self.columns[h][k]:12.5g}"
                                   for i, h in enumerate(head)))
        return "\n".join(lines)

    def plot(self):
        from ..plots.bearing import plot_bearing_table
        return plot_bearing_table(self)


def bearing_table(plant, name: str) -> BearingTableResult:
    """The operating table of plain journal bearing ``name`` of ``plant`` (or a rig).

    Examples
    --------
    >>> import rotorsim
    >>> t = bearing_table(rotorsim.load_rig("rigs/jeffcott_plain_journal.yaml"), "b1")   # doctest: +SKIP
    """
    from ..plant import as_plant

    plant = as_plant(plant)
    for e in plant.structure.elements:
        if getattr(e, "name", None) == name and hasattr(e, "model"):
            states = getattr(e.model, "states", None)
            if states is None:
                raise InputError([Problem("bearing", name, "a bearing of type plain_journal (this one is "
                                          f"{e.model.type_name or type(e.model).__name__})", "command line")])
            break
    else:
        # a rig without bearings (AMBs or ideal supports) says so, not an empty list
        known = ", ".join(plant.bearing_names) or "none: it has no bearings"
        raise InputError([Problem("bearing", name, f"one of the rig's bearings (it has: {known})",
                                  "command line")])
    cols = {k: [] for k in COLUMNS}
    for s in states:
        row = {"speed_rpm": s.speed_rpm, "eccentricity_ratio": s.eccentricity_ratio,
               "attitude_angle_deg": s.attitude_angle_deg, "sommerfeld": s.sommerfeld, "min_film_m": s.min_film_m,
               "max_pressure_pa": s.max_pressure_pa, "power_loss_w": s.power_loss_w,
               "flow_m3_per_s": s.flow_m3_per_s, "load_x_n": s.load[0], "load_y_n": s.load[1],
               "iterations": s.iterations, "residual": s.residual}
        for i, a in enumerate("xy"):
            for j, b in enumerate("xy"):
                row[f"k{a}{b}"], row[f"c{a}{b}"] = s.K[i, j], s.C[i, j]
        for k in COLUMNS:
            cols[k].append(row[k])
    return BearingTableResult(plant.name, name, e.model.model, {k: np.asarray(v, float) for k, v in cols.items()})
