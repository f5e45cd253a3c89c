"""Damped modes at one speed."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..results_repr import short_repr
from .eigen import classify_whirl, damped_modes
from .eigen_cluster import internal_damping_values
from ..plant import as_plant


@dataclass
class ModesResult:
    """Damped modes at one speed, ascending frequency, oscillatory modes only.

    ``shape_x``/``shape_y`` are complex node translations (n_nodes, n_modes),
    normalized so the largest translation of each mode is 1.
    """
    __repr__ = short_repr   # sizes, not arrays (print(result) stays short)


    speed_rpm: float
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    log_dec: np.ndarray
    whirl: list
    node_x: np.ndarray
    shape_x: np.ndarray
    shape_y: np.ndarray
    rig_name: str = ""

    def to_dict(self) -> dict:
        return {
            "speed_rpm": float(self.speed_rpm),
            "modes": [
                {"frequency_hz": float(f), "damping_ratio": float(z), "log_dec": float(d), "whirl": w,
                 # complex node translations (largest 1): q = Re(shape e^{lambda t})
                 "shape": {"x_real": self.shape_x[:, m].real.tolist(), "x_imag": self.shape_x[:, m].imag.tolist(),
                           "y_real": self.shape_y[:, m].real.tolist(), "y_imag": self.shape_y[:, m].imag.tolist()}}
                for m, (f, z, d, w) in enumerate(zip(self.frequency_hz, self.damping_ratio, self.log_dec, self.whirl))
            ],
            "node_x_m": np.asarray(self.node_x, float).tolist(),
        }

    def csv_table(self):
        header = ["mode", "frequency_hz", "damping_ratio", "log_dec", "whirl"]
        rows = [[i + 1, float(f), float(z), float(d), w] for i, (f, z, d, w) in
                enumerate(zip(self.frequency_hz, self.damping_ratio, self.log_dec, self.whirl))]
        return header, rows

    def summary(self) -> str:
        lines = [f"{self.rig_name}: damped modes at {self.speed_rpm:g} rpm",
                 f"{'mode':>4} {'freq (Hz)':>12} {'zeta':>10} {'log dec':>10}  whirl"]
        for i, (f, z, d, w) in enumerate(zip(self.frequency_hz, self.damping_ratio, self.log_dec, self.whirl)):
            lines.append(f"{i + 1:>4} {f:12.4f} {z:10.5f} {d:10.5f}  {w}")
        return "\n".join(lines)

    def plot(self):
        from ..plots.modes import plot_mode_shapes
        return plot_mode_shapes(self)


def modes(rig, speed_rpm: float, count: int = 12, method: str = "auto") -> ModesResult:
    """Damped natural frequencies, damping, whirl and shapes at ``speed_rpm``.

    Parameters
    ----------
    rig : Rig, Model or RotorSystem
    speed_rpm : float
        Spin speed.
    count : int
        How many of the lowest oscillatory modes.
    method : {"auto", "dense", "sparse"}
        ``auto`` uses a dense eigensolver for small models and shift-invert
        ARPACK for large ones.

    Examples
    --------
    >>> import rotorsim
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")   # doctest: +SKIP
    >>> rotorsim.modes(rig, 4000.0, count=6).frequency_hz      # doctest: +SKIP
    """
    plant = as_plant(rig)
    system = plant.structure
    px, py = system.pairs()
    ms = damped_modes(system.mats, speed_rpm, count, px, py, method=method, source=plant.source,
                      internal_damping=internal_damping_values(plant))
    full = system.expand(ms.shapes)
    xd, yd = system.layout.translational_dofs()
    return ModesResult(
        speed_rpm=float(speed_rpm), frequency_hz=ms.frequency_hz, damping_ratio=ms.damping_ratio,
        log_dec=ms.log_dec, whirl=classify_whirl(full, xd, yd), node_x=system.layout.mesh.node_x,
        shape_x=full[xd], shape_y=full[yd], rig_name=plant.name)
