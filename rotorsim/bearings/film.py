"""What a fluid-film bearing solve gives at one speed and load (shared by the short
and the finite-length models), and the geometry they share."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RPM = 2.0 * np.pi / 60.0


@dataclass(frozen=True)
class Geometry:
    """A plain journal bearing: diameter ``D``, length ``L``, radial clearance ``C`` (m),
    viscosity ``mu`` (Pa s)."""

    diameter: float
    length: float
    clearance: float
    viscosity: float

    @property
    def radius(self) -> float:
        return 0.5 * self.diameter

    def sommerfeld(self, speed_rpm: float, load_n: float) -> float:
        """``S = (mu N / P) (R / C)^2``, ``N`` in rev/s, ``P = W / (L D)`` (Raimondi & Boyd)."""
        p = load_n / (self.length * self.diameter)
        return self.viscosity * (speed_rpm / 60.0) / p * (self.radius / self.clearance) ** 2


@dataclass(frozen=True)
class FilmState:
    """The bearing at one speed: static equilibrium under its load and the linearized
    film (the force on the shaft is ``-(K d + C d')``).

    ``position``: the journal centre relative to the bearing's (m, x and y);
    ``attitude_angle_deg``: from the load line to the line of centres, in the
    direction of rotation; ``iterations`` and ``residual`` (the film force's error
    relative to the load) report the equilibrium solve.
    """

    speed_rpm: float
    load: np.ndarray                 # (2,) N, the force the journal puts on the bearing
    eccentricity_ratio: float
    attitude_angle_deg: float
    position: np.ndarray             # (2,) m
    sommerfeld: float
    min_film_m: float
    max_pressure_pa: float
    power_loss_w: float
    flow_m3_per_s: float
    K: np.ndarray                    # (2, 2) N/m
    C: np.ndarray                    # (2, 2) N s/m
    iterations: int = 0
    residual: float = 0.0


def rotation(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])
