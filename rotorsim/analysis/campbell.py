"""Campbell diagram: damped frequencies over speed, mode tracking, critical speeds."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results_repr import short_repr
from .eigen import classify_whirl, damped_modes
from .eigen_cluster import internal_damping_values
from .. import budget
from ..plant import as_plant


def _mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion between the columns of complex ``a`` and ``b``."""
    num = np.abs(a.conj().T @ b) ** 2
    den = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    return num / np.maximum(den, 1e-300)


#: why a backward-whirl 1X crossing is not a critical speed in the usual sense
NOT_EXCITED = "backward whirl: imbalance does not excite it on isotropic bearings"


def excited_by_imbalance(critical: dict) -> bool:
    """False for a backward-whirl crossing of 1X: imbalance is a forward-rotating force,
    so it excites backward whirl only through anisotropic bearings (and weakly)."""
    return not (critical["harmonic"] == 1 and critical["whirl"] == "backward")


@dataclass
class CampbellResult:
    __repr__ = short_repr   # sizes, not arrays (print(result) stays short)
    speed_rpm: np.ndarray          # (n_speeds,)
    frequency_hz: np.ndarray       # (n_speeds, n_modes), tracked
    damping_ratio: np.ndarray      # (n_speeds, n_modes)
    whirl: list                    # [n_modes][n_speeds]
    critical_speeds: list = field(default_factory=list)  # dicts: speed_rpm, mode, whirl, harmonic
    harmonics: tuple = (1,)
    rig_name: str = ""
    # the rule, reachable from the result: plots read it here and import no analysis
    excited_by_imbalance = staticmethod(excited_by_imbalance)

    @property
    def critical_speeds_rpm(self) -> list:
        return [c["speed_rpm"] for c in self.critical_speeds if c["harmonic"] == 1]

    def to_dict(self) -> dict:
        return {
            "speed_rpm": self.speed_rpm.tolist(),
            "modes": [{"frequency_hz": self.frequency_hz[:, m].tolist(),
                       "damping_ratio": self.damping_ratio[:, m].tolist(),
                       "whirl": list(self.whirl[m])} for m in range(self.frequency_hz.shape[1])],
            "critical_speeds_rpm": self.critical_speeds_rpm,
            # modes numbered from 1 as in the summary and the CSV (mode1_hz ...)
            "critical_speeds": [dict(c, mode=c["mode"] + 1,
                                     excited_by_imbalance=excited_by_imbalance(c))
                                for c in self.critical_speeds],
        }

    def csv_table(self):
        n = self.frequency_hz.shape[1]
        header = (["speed_rpm"] + [f"mode{m + 1}_hz" for m in range(n)]
                  + [f"mode{m + 1}_damping_ratio" for m in range(n)] + [f"mode{m + 1}_whirl" for m in range(n)])
        rows = [[float(s)] + [float(f) for f in self.frequency_hz[k]] + [float(z) for z in self.damping_ratio[k]]
                + [self.whirl[m][k] for m in range(n)] for k, s in enumerate(self.speed_rpm)]
        return header, rows

    def summary(self) -> str:
        lines = [f"{self.rig_name}: Campbell diagram {self.speed_rpm[0]:g}..{self.speed_rpm[-1]:g} rpm,"
                 f" {self.frequency_hz.shape[1]} modes", "critical speeds (1X):"]
        for c in self.critical_speeds:
            if c["harmonic"] == 1:
                note = "" if excited_by_imbalance(c) else f"  ({NOT_EXCITED})"
                lines.append(f"  {c['speed_rpm']:12.1f} rpm  mode {c['mode'] + 1}  {c['whirl']}{note}")
        if len(lines) == 2:
            lines.append("  none in range")
        return "\n".join(lines)

    def plot(self):
        from ..plots.campbell import plot_campbell
        return plot_campbell(self)


def campbell(rig, speeds_rpm, count: int = 8, harmonics=(1,), refine: bool = True) -> CampbellResult:
    """Damped frequencies of the ``count`` lowest modes over ``speeds_rpm``.

    Modes are tracked from speed to speed by the MAC of their shapes, so a curve
    follows one mode through crossings.  Critical speeds are where a tracked
    frequency crosses ``h`` times the running speed; with ``refine`` each crossing
    is solved to full precision by root finding on fresh eigen solutions, so its
    accuracy does not depend on the speed grid.
    """
    plant = as_plant(rig)
    system = plant.structure
    px, py = system.pairs()
    speeds = np.asarray(speeds_rpm, float)
    budget.check_campbell(plant, speeds.size, count, source=plant.source)
    extra = count + 4  # solve a few more so tracks don't fall off the window
    etas = internal_damping_values(plant)
    sets = [damped_modes(system.mats, s, extra, px, py, source=plant.source, internal_damping=etas) for s in speeds]
    trans = np.concatenate([px, py])
    n = min(min(len(s.eigenvalues) for s in sets), extra)
    freq = np.zeros((speeds.size, n))
    zeta = np.zeros((speeds.size, n))
    # scipy.optimize costs 0.5 s to import: only Campbell diagrams pay for it, not
    # every command that imports rotorsim.analysis
    from scipy.optimize import linear_sum_assignment

    shapes = []
    prev = sets[0].shapes[trans][:, :n]
    for k, s in enumerate(sets):
        cur = s.shapes[trans]
        if k == 0:
            perm = np.arange(n)
        else:
            cost = 1.0 - _mac(prev, cur)
            rows, cols = linear_sum_assignment(cost)
            perm = cols[np.argsort(rows)]
        freq[k] = s.frequency_hz[perm]
        zeta[k] = s.damping_ratio[perm]
        shapes.append(s.shapes[:, perm])
        prev = cur[:, perm]
    # keep the tracks that start lowest
    keep = np.argsort(freq[0])[:count]
    freq, zeta = freq[:, keep], zeta[:, keep]
    shapes = [sh[:, keep] for sh in shapes]
    full_x, full_y = system.layout.translational_dofs()
    whirl = [[None] * speeds.size for _ in keep]
    for k, sh in enumerate(shapes):
        w = classify_whirl(system.expand(sh), full_x, full_y)
        for m in range(len(keep)):
            whirl[m][k] = w[m]
    crit = []
    for h in harmonics:
        for m in range(len(keep)):
            g = freq[:, m] - h * speeds / 60.0
            for k in np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0):
                s = _refine(system, px, py, trans, speeds[k], speeds[k + 1], shapes[k][:, m], h, extra, etas) \
                    if refine else speeds[k] - g[k] * (speeds[k + 1] - speeds[k]) / (g[k + 1] - g[k])
                crit.append({"speed_rpm": float(s), "mode": int(m), "harmonic": int(h),
                             "whirl": whirl[m][k + (abs(g[k + 1]) < abs(g[k]))]})
    crit.sort(key=lambda c: (c["harmonic"], c["speed_rpm"]))
    return CampbellResult(speed_rpm=speeds, frequency_hz=freq, damping_ratio=zeta, whirl=whirl,
                          critical_speeds=crit, harmonics=tuple(harmonics), rig_name=plant.name)


def _refine(system, px, py, trans, s0, s1, shape, h, count, etas=()):
    from scipy.optimize import brentq

    ref = shape[trans][:, None]

    def g(s):
        ms = damped_modes(system.mats, s, count, px, py, internal_damping=etas)
        j = int(np.argmax(_mac(ref, ms.shapes[trans])[0]))
        return ms.frequency_hz[j] - h * s / 60.0

    try:
        return brentq(g, s0, s1, xtol=1e-9 * max(s1, 1.0), rtol=1e-12)
    except ValueError:  # tracking flipped inside the bracket: fall back to the grid
        g0, g1 = g(s0), g(s1)
        return s0 - g0 * (s1 - s0) / (g1 - g0)
