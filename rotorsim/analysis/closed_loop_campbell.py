"""Closed-loop Campbell diagram: every pole of rotor + actuators + sensors + controller over speed.

Each pole is labelled by the part of the state it mostly lives in and tracked from
speed to speed; each rotor mode carries its observability from the sensors and its
controllability from the actuators (:mod:`rotorsim.analysis.loop_poles` defines both).
Tracking: poles of consecutive speeds are paired by an assignment whose cost is the
relative distance in the s plane, plus ``1 - MAC`` (mass-weighted, on the rotor part)
between two rotor poles and 1 between poles of different parts; a pole paired at a
cost above 1.5 starts a new track.  Rotor tracks are numbered "rotor mode 1, 2, ..."
by their frequency where they start.  A sampled controller is analysed on its exact
ZOH discretization (poles ``ln(z)/T``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import budget
from ..fe.banded import band_to_sparse
from ..plant import as_plant
from ..results_repr import short_repr
from .eigen import system_at
from .loop_poles import loop_poles, mass_mac
from .reduction import reduce_rotor
from .stability import FULL_LIMIT

BARELY = 0.05     # below this fraction of the mode's largest displacement: "barely"


@dataclass
class Track:
    label: str                  # "rotor mode 3", "actuator ax1", "controller", ...
    part: str                   # "rotor", "actuator ax1", ...
    speed_rpm: list = field(default_factory=list)
    frequency_hz: list = field(default_factory=list)
    damping_ratio: list = field(default_factory=list)
    share: list = field(default_factory=list)
    observability: list = field(default_factory=list)     # best loop sensor, per speed
    controllability: list = field(default_factory=list)   # best loop actuator, per speed
    best_sensor: list = field(default_factory=list)
    best_actuator: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in ("label", "part", "speed_rpm", "frequency_hz", "damping_ratio",
                                             "share", "observability", "controllability", "best_sensor",
                                             "best_actuator")}


@dataclass
class ClosedLoopCampbellResult:
    __repr__ = short_repr
    speed_rpm: np.ndarray
    tracks: list
    rig_name: str = ""
    loop: str = "closed"
    timing: str = "continuous"
    max_frequency_hz: float | None = None
    model: str = "full"

    def least_damped(self):
        """(track, index) of the least-damped rotor pole (any pole when none is a rotor's)."""
        pool = [t for t in self.tracks if t.part == "rotor"] or self.tracks
        return min(((t, k) for t in pool for k in range(len(t.speed_rpm))),
                   key=lambda tk: tk[0].damping_ratio[tk[1]])

    def reach_sentence(self, track, k) -> str:
        """What the loop can do to a rotor mode at one speed, in words with the numbers."""
        f, o, c = track.frequency_hz[k], track.observability[k], track.controllability[k]
        seen = "barely observable" if o < BARELY else "observable"
        moved = "barely controllable" if c < BARELY else "controllable"
        text = (f"{track.label} ({f:.0f} Hz) is {seen} from the probes (observability {o:.3f}, "
                f"{track.best_sensor[k]}) and {moved} from the actuators (controllability {c:.3f}, "
                f"{track.best_actuator[k]})")
        if min(o, c) < BARELY:
            text += ": gains cannot damp it"
        return text

    def to_dict(self) -> dict:
        t, k = self.least_damped()
        return {"speed_rpm": self.speed_rpm.tolist(), "loop": self.loop, "timing": self.timing,
                "max_frequency_hz": self.max_frequency_hz, "model": self.model,
                "tracks": [tr.to_dict() for tr in self.tracks],
                "least_damped": {"label": t.label, "speed_rpm": t.speed_rpm[k], "frequency_hz": t.frequency_hz[k],
                                 "damping_ratio": t.damping_ratio[k], "observability": t.observability[k],
                                 "controllability": t.controllability[k]}}

    def csv_table(self):
        header = ["track", "label", "part", "speed_rpm", "frequency_hz", "damping_ratio", "share",
                  "observability", "controllability", "best_sensor", "best_actuator"]
        rows = [[i + 1, t.label, t.part, t.speed_rpm[k], t.frequency_hz[k], t.damping_ratio[k], t.share[k],
                 t.observability[k], t.controllability[k], t.best_sensor[k], t.best_actuator[k]]
                for i, t in enumerate(self.tracks) for k in range(len(t.speed_rpm))]
        return header, rows

    def summary(self) -> str:
        t, k = self.least_damped()
        band = "" if self.max_frequency_hz is None else f", poles up to {self.max_frequency_hz:g} Hz"
        lines = [f"{self.rig_name}: closed-loop Campbell (loop {self.loop}, {self.timing}), {self.model} model, "
                 f"{self.speed_rpm[0]:g}..{self.speed_rpm[-1]:g} rpm{band}",
                 f"  least damped: {t.label}, zeta {t.damping_ratio[k]:.5f} at {t.frequency_hz[k]:.1f} Hz, "
                 f"{t.speed_rpm[k]:g} rpm",
                 "  " + self.reach_sentence(t, k)]
        for tr in self.tracks:
            if tr.part != "rotor":
                continue
            j = int(np.argmin(tr.damping_ratio))
            lines.append(f"  {tr.label:>14}: {min(tr.frequency_hz):.1f}..{max(tr.frequency_hz):.1f} Hz, "
                         f"least zeta {tr.damping_ratio[j]:.5f}, observability {min(tr.observability):.3f}"
                         f"..{max(tr.observability):.3f}, controllability {min(tr.controllability):.3f}"
                         f"..{max(tr.controllability):.3f}")
        others = sorted({tr.label for tr in self.tracks if tr.part != "rotor"})
        if others:
            lines.append("  other poles: " + ", ".join(others))
        return "\n".join(lines)

    def plot(self):
        from ..plots.closed_loop_campbell import plot_closed_loop_campbell
        return plot_closed_loop_campbell(self)


def _cost(prev, cur, M) -> np.ndarray:
    c = np.zeros((len(prev), len(cur)))
    for i, p in enumerate(prev):
        for j, q in enumerate(cur):
            d = abs(p.s - q.s) / max(abs(p.s), abs(q.s), 1.0)
            if p.label != q.label:
                d += 1.0
            elif p.label == "rotor":
                d += 1.0 - mass_mac(p.phi, q.phi, M)
            c[i, j] = d
    return c


def _append(track, speed, pole, sensors, actuators):
    obs = {n: pole.observability[n] for n in sensors}
    ctrl = {n: pole.controllability[n] for n in actuators}
    bs = max(obs, key=obs.get) if obs else ""
    ba = max(ctrl, key=ctrl.get) if ctrl else ""
    track.speed_rpm.append(float(speed))
    track.frequency_hz.append(pole.frequency_hz)
    track.damping_ratio.append(pole.damping_ratio)
    track.share.append(float(pole.share))
    track.observability.append(float(obs.get(bs, 0.0)))
    track.controllability.append(float(ctrl.get(ba, 0.0)))
    track.best_sensor.append(bs)
    track.best_actuator.append(ba)


def loop_ports(plant) -> tuple[tuple, tuple]:
    """(sensors the controller reads, actuators it drives): a loop pattern's zero columns and
    rows do not count; with the loop open, every sensor and actuator."""
    if not plant.closed:
        return plant.sensor_names, plant.actuator_names
    c = plant.controller
    A, B, C, D, E = c.core if c.core is not None else (c.A, c.B, c.C, c.D, c.E)
    reads = np.any(B != 0, axis=0) | np.any(D != 0, axis=0) | np.any(E != 0, axis=0)
    drives = np.any(C != 0, axis=1) | np.any(D != 0, axis=1) | np.any(E != 0, axis=1)
    return (tuple(n for n, k in zip(c.inputs, reads) if k), tuple(n for n, k in zip(c.outputs, drives) if k))


def closed_loop_campbell(rig, speeds_rpm, avc: bool | None = None, max_frequency_hz: float | None = None,
                         n_modes: int | None = None, loop: str | None = None) -> ClosedLoopCampbellResult:
    """Every pole of the loop over speed (up to ``max_frequency_hz``), labelled and tracked.

    Observability counts the sensors the controller reads, controllability the
    actuators it drives (all of them with the loop open).  The full model up to
    ``FULL_LIMIT`` free DOFs, else (or with ``n_modes``) the reduced rotor.
    ``loop`` ``"closed"`` closes the loops (a controller needed), ``"open"`` leaves the
    actuators attached with zero command; ``avc`` True/False is the same switch under its older
    name (kept as an alias); neither: closed when the rig has a controller.
    """
    plant = as_plant(rig, avc, loop)
    budget.check_stability(plant, np.size(speeds_rpm), n_modes, source=plant.source)
    speeds = np.atleast_1d(np.asarray(speeds_rpm, float))
    reduced = reduce_rotor(plant, n_modes=n_modes or 30) if (n_modes is not None or plant.n_free > FULL_LIMIT) \
        else None
    ctrl = plant.controller if plant.closed else None
    sensors, actuators = loop_ports(plant)
    # scipy.optimize costs a second of imports on this machine: every command that imports
    # rotorsim.analysis paid it (issue 23 item 1); only this diagram's tracking needs it
    from scipy.optimize import linear_sum_assignment

    tracks, live, prev = [], [], []
    for speed in speeds:
        if reduced is None:
            M, D, K = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, speed))
            basis = None
        else:
            (M, D, K), basis = reduced.matrices_at(speed), reduced.T
        cur = loop_poles(plant, M, D, K, basis, max_frequency_hz)
        owner = [None] * len(cur)
        if prev and cur:
            rows, cols = linear_sum_assignment(_cost(prev, cur, M))
            c = _cost(prev, cur, M)
            for i, j in zip(rows, cols):
                if c[i, j] <= 1.5:
                    owner[j] = live[i]
        for j, pole in enumerate(cur):
            if owner[j] is None:
                owner[j] = Track(label=pole.label, part=pole.label)
                tracks.append(owner[j])
            _append(owner[j], speed, pole, sensors, actuators)
        live, prev = owner, cur
    rotor = sorted((t for t in tracks if t.part == "rotor"), key=lambda t: (t.speed_rpm[0], t.frequency_hz[0]))
    for n, t in enumerate(rotor, 1):
        t.label = f"rotor mode {n}"
    tracks.sort(key=lambda t: (t.part != "rotor", t.frequency_hz[0]))
    return ClosedLoopCampbellResult(
        speed_rpm=speeds, tracks=tracks, rig_name=plant.name, loop=plant.loop,
        timing=plant.controller.describe_timing() if ctrl is not None else "no controller in the loop",
        max_frequency_hz=max_frequency_hz,
        model="full" if reduced is None else f"reduced ({reduced.size} coordinates)")
