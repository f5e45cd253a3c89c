"""Steady-state imbalance response over a range of speeds.

At spin speed Omega the synchronous response Q (q = Re(Q e^{i Omega t})) solves

    [K(Omega) - Omega^2 M + i Omega (C(Omega) + Omega G)] Q = Omega^2 F_u

with band storage, solved for all speeds in one compiled loop
(:mod:`rotorsim.fe.sweep_kernels`).  Bearing coefficients
that depend on speed are evaluated at each speed.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .. import budget
from ..columns import column
from ..errors import MISSING, InputError, Problem
from ..fe.assembly import RPM
from ..orbit import orbit_axes  # noqa: F401  (also reached as analysis.sweep.orbit_axes)
from ..plant import as_plant
from ..plant.frequency import solve
from ..plant.stations import Probe, shaft_probe
from ..results_repr import short_repr
from . import amb_zones, drive_limits
from .bearing_forces import bearing_dofs, transmitted_forces
from .peaks import UNDAMPED, Curves, curve_peaks, damped_criticals, half_power, narrow_peaks, refine_peaks, seed_speeds


def sweep_response(plant, speeds_rpm, dofs=None, kernel: str = "numba") -> np.ndarray:
    """Complex imbalance response at every speed, (n_speeds, n_out), on the free DOFs ``dofs``
    (default all), loop as the plant says.  ``kernel`` is ``numba`` (one compiled loop over
    all speeds) or ``lapack`` (its plain twin, zgbsv per speed)."""
    plant = as_plant(plant)
    speeds = np.asarray(speeds_rpm, float)
    dofs = np.arange(plant.n_free, dtype=np.int64) if dofs is None else np.asarray(dofs, dtype=np.int64)
    w = speeds * RPM
    _, at, _, _ = solve(plant, speeds, w, plant.imbalance[:, None], (w * w)[:, None],
                        np.zeros((0, plant.n_free)), dofs, kernel)
    return at[:, :, 0]


@dataclass
class SweepResult:
    """Imbalance response over speed.

    ``node_x`` and ``node_y`` hold the complex x and y amplitude of every shaft
    node, (n_speeds, n_nodes); ``readings`` the probes' complex readings, (n_speeds, n_probes):
    every per-speed array of a result has the speed as its first axis.
    Phase is that of ``Q`` in q = Re(Q e^{i Omega t}), in degrees.
    """
    __repr__ = short_repr   # sizes, not arrays (print(result) stays short)

    speed_rpm: np.ndarray
    node_positions: np.ndarray
    node_x: np.ndarray
    node_y: np.ndarray
    probes: list
    readings: np.ndarray            # (n_speeds, n_probes) complex
    rig_name: str = ""
    added_speeds_rpm: np.ndarray = field(default_factory=lambda: np.zeros(0))   # refinement's speeds
    peaks: list = field(default_factory=list)     # peaks.Peak; curve i < n_probes: probe i, else largest orbit
    refined: bool = False
    bearing_names: tuple = ()
    bearing_forces: np.ndarray | None = None     # (n_speeds, n_bearings, 2) complex N, x and y

    def peaks_of(self, curve: int) -> list:
        """Peaks of one curve (a probe's index, or ``len(probes)`` for the largest orbit)."""
        return [p for p in self.peaks if p.curve == curve]

    @property
    def major_semi_axis(self) -> np.ndarray:
        """(n_speeds, n_nodes) orbit major semi-axis at every node."""
        return orbit_axes(self.node_x, self.node_y)[0]

    def station(self, name: str) -> np.ndarray:
        for p, r in zip(self.probes, self.readings.T):
            if p.name == name:
                return r
        raise KeyError(name)

    def to_dict(self) -> dict:
        return {
            "speed_rpm": self.speed_rpm.tolist(),
            "stations": [{"name": p.name, "x": p.x, "direction": p.direction,
                          "amplitude_m": np.abs(r).tolist(),
                          "phase_deg": np.rad2deg(np.angle(r)).tolist(),
                          "peaks": [pk.to_dict() for pk in self.peaks_of(i)]}
                         for i, (p, r) in enumerate(zip(self.probes, self.readings.T))],
            "max_major_semi_axis_m": {"node_x_m": self.node_positions.tolist(),
                                      "value": np.max(self.major_semi_axis, axis=0).tolist(),
                                      "peaks": [pk.to_dict() for pk in self.peaks_of(len(self.probes))]},
            "bearing_forces": [{"bearing": b, "x_amplitude_n": np.abs(self.bearing_forces[:, i, 0]).tolist(),
                                "y_amplitude_n": np.abs(self.bearing_forces[:, i, 1]).tolist()}
                               for i, b in enumerate(self.bearing_names)] if self.bearing_forces is not None else [],
            "refined": self.refined,
            "added_speeds_rpm": np.asarray(self.added_speeds_rpm, float).tolist(),
        }

    def csv_table(self):
        header = ["speed_rpm"]
        for p in self.probes:
            header += [column(p.name, "amplitude_m"), column(p.name, "phase_deg")]
        header += ["max_major_semi_axis_m"]
        forces = self.bearing_forces if self.bearing_forces is not None else np.zeros((self.speed_rpm.size, 0, 2))
        for b in self.bearing_names[:forces.shape[1]]:
            header += [column(b, "force_x_amplitude_n"), column(b, "force_y_amplitude_n")]
        major = np.max(self.major_semi_axis, axis=1) if self.node_x.size else np.zeros(self.speed_rpm.size)
        rows = []
        for k, s in enumerate(self.speed_rpm):
            row = [float(s)]
            for r in self.readings.T:
                row += [float(abs(r[k])), float(np.rad2deg(np.angle(r[k])))]
            rows.append(row + [float(major[k])] + [float(v) for v in np.abs(forces[k]).ravel()])
        return header, rows

    avc_label = ""     # how actuators took part: none here (ClosedLoopSweepResult says)

    def summary(self) -> str:
        avc = f", {self.avc_label}" if self.avc_label else ""
        lines = [f"{self.rig_name}: imbalance response {self.speed_rpm[0]:g}..{self.speed_rpm[-1]:g} rpm,"
                 f" {self.speed_rpm.size} speeds{avc}"
                 + (f" ({self.added_speeds_rpm.size} added round peaks)" if self.refined else " (grid as given)")]
        for p, r in zip(self.probes, self.readings.T):
            k = int(np.argmax(np.abs(r)))
            lines.append(f"  {p.name:>16}: peak {abs(r[k]):.4e} m (0-peak) at {self.speed_rpm[k]:.6g} rpm")
        major = self.major_semi_axis
        k, j = np.unravel_index(np.argmax(major), major.shape)
        lines.append(f"  largest orbit: major semi-axis {major[k, j]:.4e} m (0-peak) at x = "
                     f"{self.node_positions[j]:g} m, {self.speed_rpm[k]:.6g} rpm")
        for pk in self.peaks_of(len(self.probes)):
            af = "n/a" if pk.amplification_factor is None else f"{pk.amplification_factor:.3g}"
            if not pk.converged:
                lines.append(f"    peak at {pk.speed_rpm:.6g} rpm unbounded (undamped mode): "
                             f"{pk.amplitude:.4e} m at the closest speed solved")
            else:
                lines.append(f"    peak {pk.amplitude:.4e} m at {pk.speed_rpm:.6g} rpm, AF {af} (half-power)")
        return "\n".join(lines)

    def plot(self):
        from ..plots.sweep import plot_sweep
        return plot_sweep(self)


@dataclass
class ClosedLoopSweepResult(SweepResult):
    """A :class:`SweepResult` with the actuators attached; ``commands`` in V."""
    __repr__ = short_repr

    avc: bool = True
    actuator_names: tuple = ()
    commands: np.ndarray | None = None     # (n_speeds, n_actuators) complex
    drive: list = field(default_factory=list)   # drive_limits.steady_drive: command, stroke, current needs
    displacement_zones: list = field(default_factory=list)   # amb_zones.StationZone: ISO 14839-2

    @property
    def avc_label(self) -> str:
        return "AVC on (loops closed)" if self.avc else "AVC off (actuators attached, zero command)"

    def to_dict(self) -> dict:
        d = super().to_dict()
        d["avc"] = "on" if self.avc else "off"
        if self.commands is not None:
            d["commands"] = [{"actuator": a, "amplitude_v": np.abs(c).tolist()}
                             for a, c in zip(self.actuator_names, self.commands.T)]
        d["drive"] = self.drive
        if self.displacement_zones:
            d["iso14839_2_zones"] = [z.to_dict() for z in self.displacement_zones]
        return d

    def summary(self) -> str:
        return "\n".join([super().summary(), *drive_limits.steady_summary(self.drive),
                          *(z.summary() for z in self.displacement_zones)])


def response_probes(plant, at=()) -> list[Probe]:
    """One probe per sensor (named as the sensor), and x and y at each ``at`` position."""
    probes = list(plant.sensor_probes)
    for i, x in enumerate(at):
        for axis in ("x", "y"):
            probes.append(shaft_probe(plant.layout, float(x), axis, f"x={float(x):g} {axis}", f"at[{i}]"))
    return probes


def _warn_if_unstable(plant, speeds, checks: int = 13):
    """A steady state exists at an unstable speed too, but nothing would reach it: say so.

    The check looks at ``checks`` speeds of the range, on the reduced model (20 modes, as the
    run-up, and the static corrections, :mod:`rotorsim.analysis.reduction`): a warning, cheap
    next to the sweep; ``rotorsim.stability`` gives the ranges from the full model."""
    from .passivity import passive_rotor
    from .stability import plant_growing, reduced_rotor, unstable_subject

    if not plant.actuators and passive_rotor(plant, speeds):
        return
    grid = np.unique(np.linspace(speeds.min(), speeds.max(), min(checks, speeds.size)))
    red = reduced_rotor(plant, 20)
    bad = [s for s in grid if np.any(plant_growing(plant, s, red)[1])]
    if bad:
        # one checked speed alone (the top of the range) is a speed, not a range "3750..3750"
        where = f"{min(bad):.0f}" if len(bad) == 1 else f"{min(bad):.0f}..{max(bad):.0f}"
        warnings.warn(f"{unstable_subject(plant)} is unstable at {where} rpm of this "
                      "sweep (rotorsim stability gives the ranges): the steady state there is not reached",
                      RuntimeWarning, stacklevel=3)


def _solver(plant, probes):
    """A function: speeds -> (node_x, node_y, readings, commands, bearing DOFs' motion, actuator
    motions) of the imbalance response there."""
    layout, st = plant.layout, plant.structure
    xd, yd = layout.translational_dofs()
    # Output columns: node x, node y, then the probes' DOFs (layout numbering); DOFs held
    # by supports read zero.  No (n_dof x n_speeds) copy of the response is made.
    extra = np.concatenate([p.dofs for p in probes]) if probes else np.zeros(0, np.int64)
    free_idx = st.free_index[np.concatenate([xd, yd, extra]).astype(np.int64)]
    held = free_idx < 0
    nn = xd.size
    bdofs = bearing_dofs(plant)

    def at(speeds):
        w = speeds * RPM
        _, solved, sens, motion = solve(plant, speeds, w, plant.imbalance[:, None], (w * w)[:, None],
                                   np.zeros((0, plant.n_free)), np.concatenate([np.where(held, 0, free_idx), bdofs]))
        solved, at_b = solved[:, :free_idx.size, 0], solved[:, free_idx.size:, 0]
        if np.any(held):
            solved[:, held] = 0.0
        readings = np.zeros((speeds.size, len(probes)), dtype=complex)
        k = 2 * nn
        for i, p in enumerate(probes):
            readings[:, i] = solved[:, k:k + p.dofs.size] @ p.weights
            k += p.dofs.size
        cmd = np.zeros((speeds.size, len(plant.actuators)), complex)
        if plant.closed and plant.actuators:
            from ..plant.frequency import controller_on_actuators
            S = np.array([x.response(1j * w) for x in plant.sensors]).T
            K = controller_on_actuators(plant, plant.controller.response(1j * w))
            cmd = -(K @ (S[:, :, None] * sens))[:, :, 0]
        # the bearings' DOFs as solved: their forces are made once for every speed at the end
        return solved[:, :nn], solved[:, nn:2 * nn], readings, cmd, at_b, motion[:, :, 0]
    return at


def sweep(rig, speeds_rpm, at=(), avc: bool | None = None, refine: bool = True,
          check_stability: bool = True, loop: str | None = None) -> SweepResult:
    """Steady-state imbalance response at every node, sensor and ``at`` position.

    ``loop`` ``"closed"`` closes the loops (a controller needed), ``"open"`` leaves the
    actuators attached with zero command; ``avc`` True/False is the same switch under its older
    name (kept as an alias); neither: closed when the rig has a controller.  The
    steady state is exact: the actuators' and controller's frequency responses enter
    the dynamic stiffness at s = i W (:mod:`rotorsim.plant.frequency`).

    ``refine`` (default) adds speeds round every peak of the probes' amplitudes and of
    the largest orbit, and round every damped critical speed in range, until each
    peak's amplitude and speed are within 0.1 % (:mod:`rotorsim.analysis.peaks`); the
    result lists them (``added_speeds_rpm``).  ``refine=False`` keeps the grid and warns
    where a peak is narrower than its step.

    ``check_stability`` (default) warns when the plant is unstable at speeds of the range
    (an advisory check on the reduced rotor at 13 speeds); False leaves it to a caller
    that judges stability itself (a study that also computes ``stability``).

    Examples
    --------
    >>> import numpy as np, rotorsim
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")          # doctest: +SKIP
    >>> res = rotorsim.sweep(rig, np.linspace(0, 6000, 301), at=[0.5])  # doctest: +SKIP
    """
    plant = as_plant(rig, avc, loop)
    if not np.any(plant.imbalance):
        raise InputError([Problem("imbalance", MISSING, "at least one imbalance for a sweep (an `imbalance: "
                                  "[{x, amount}]` list in the rig, or --set / overrides={'imbalance': [...]})",
                                  plant.source)])
    speeds = np.asarray(speeds_rpm, float)
    budget.check_sweep(plant, speeds.size, n_at=len(at), source=plant.source)
    probes = response_probes(plant, at)
    layout = plant.layout
    solver = _solver(plant, probes)
    chunks = [(speeds, *solver(speeds))]

    def curves_at(s):
        chunks.append((s, *solver(s)))
        return _curve_values(*chunks[-1][1:4])

    curves = Curves(curves_at, speeds, _curve_values(*chunks[0][1:4]))
    if refine:
        refined_curves(plant, curves)
    else:
        warn_narrow(plant, curves, lambda s: _curve_values(*solver(s)[:3]))
    peaks = curve_peaks(curves, refined=refine)
    half_power(curves, peaks, bisect=refine)
    for pk in peaks:
        if not pk.converged:
            warnings.warn(f"the peak near {pk.speed_rpm:.1f} rpm keeps growing as the speeds close in on it "
                          "(an undamped mode: the response is unbounded at its critical speed); its "
                          "amplitude is that of the closest speed solved", RuntimeWarning, stacklevel=2)
            break
    s_all, nx, ny, readings, cmd, at_b, motion = (np.concatenate(parts) for parts in zip(*chunks))
    order = np.argsort(s_all, kind="stable")
    s_all, nx, ny, readings, cmd, at_b, motion = (a[order] for a in (s_all, nx, ny, readings, cmd, at_b, motion))
    fb = transmitted_forces(plant, s_all, at_b, bearing_dofs(plant))
    if check_stability:
        _warn_if_unstable(plant, speeds)
    common = dict(speed_rpm=s_all, node_positions=layout.mesh.node_x, node_x=nx, node_y=ny, probes=probes,
                  readings=readings, rig_name=plant.name, added_speeds_rpm=np.array(sorted(curves.added)),
                  peaks=peaks, refined=refine, bearing_names=plant.bearing_names, bearing_forces=fb)
    acts = plant.actuators
    if not acts:
        return SweepResult(**common)
    limit = plant.command_limit
    if plant.closed and limit is not None and np.nanmax(np.abs(cmd)) > limit:
        warnings.warn(f"commands reach {np.nanmax(np.abs(cmd)):.3g} V, above the command_limit "
                      f"{limit:g} V: the steady state is linear and does not saturate", RuntimeWarning)
    return ClosedLoopSweepResult(**common, avc=plant.closed, actuator_names=plant.actuator_names,
                                 commands=cmd, drive=drive_limits.steady_drive(plant, s_all, cmd, motion),
                                 displacement_zones=amb_zones.displacement_zones(plant, s_all, nx, ny))


def _curve_values(node_x, node_y, readings):
    """What refinement watches: each probe's amplitude, then the largest orbit major semi-axis."""
    major = orbit_axes(node_x, node_y)[0]
    big = np.max(major, axis=1) if major.size else np.zeros(readings.shape[0])
    return np.column_stack([np.abs(readings), big])


def _wide(speeds) -> float:
    """Half-power width above which the grid resolves a peak without help: a few steps."""
    return 4.0 * float(np.max(np.diff(speeds))) if speeds.size > 1 else 0.0


def refined_curves(plant, curves) -> None:
    """Refine every peak, seeded with the damped critical speeds in range."""
    crit = damped_criticals(plant, float(curves.speeds[0]), float(curves.speeds[-1]), _wide(curves.speeds))
    refine_peaks(curves, seeds=seed_speeds(crit))


def warn_narrow(plant, curves, values_at) -> None:
    """``refine=False``: say where the grid is coarser than a peak: a damped critical speed
    whose half-power band is narrower than the step and where the response (``values_at``,
    solved there but not kept) is above the grid's, or a grid peak with both neighbours
    below 0.707 of it."""
    crit = damped_criticals(plant, float(curves.speeds[0]), float(curves.speeds[-1]), _wide(curves.speeds))
    if crit:
        at = values_at(np.array([c[0] for c in crit]))
        top = np.max(curves.values, axis=0)
        high = np.max(at / np.maximum(top, 1e-300), axis=1)
        # of criticals closer than a grid step (a forward and backward pair), the higher one
        step = float(np.max(np.diff(curves.speeds)))
        crit = [c for k, c in enumerate(crit) if high[k] > 1 + 1e-3 and
                all(high[k] >= high[j] for j, d in enumerate(crit) if abs(d[0] - c[0]) < step)]
    for s, width, step in narrow_peaks(curves.speeds, crit, curves.values):
        what = "narrower than the grid" if width is None else \
            "undamped: unbounded there" if width < 2 * UNDAMPED * s else f"half-power width {width:.3g} rpm"
        warnings.warn(f"a peak near {s:.1f} rpm ({what}) is narrower than the grid step {step:.3g} rpm: "
                      "its amplitude is under-reported (refine, the default, resolves it)",
                      RuntimeWarning, stacklevel=3)
