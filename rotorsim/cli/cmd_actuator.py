"""``rotorsim actuator RIG NAME``: order, poles, static gains and frequency response."""
from __future__ import annotations

import argparse

import numpy as np

from ..errors import InputError, Problem
from .common import add_output_options, add_set_option, emit_result, finite_float, load_cli_rig

DEFAULT_F = np.logspace(0.0, np.log10(5.0e4), 301)  # 1 Hz .. 50 kHz
SCALE_F = np.logspace(-1.0, 5.0, 3000)               # where a channel's scale is read
# A value this small against its channel's scale (the largest |H| from 0.1 Hz to 100 kHz)
# is round-off, shown as 0: a static gain read from a realization whose channels share
# poles (balance(minreal(...))) carries errors of a few eps times the channel's size (seen:
# 4.7e-10 N/m against 2.4e6 N/m, 2e-16 relative); 1e-9 leaves room for ill-conditioning and
# is far below any gain that matters next to the channel's own.
ZERO_RTOL = 1e-9


def add_parser(sub) -> None:
    p = sub.add_parser("actuator", help="one actuator of a rig: poles, static gains, Bode plot")
    p.add_argument("rig", help="rig file (YAML)")
    add_set_option(p)
    p.add_argument("name", help="actuator name in the rig")
    p.add_argument("--freq-hz", type=finite_float, nargs="+", default=None, metavar="F",
                   help="frequencies in Hz (default 301 points from 1 Hz to 50 kHz)")
    add_output_options(p)
    p.set_defaults(func=run)


class ActuatorReport:
    """What ``rotorsim actuator`` shows about one actuator."""

    def __init__(self, name: str, type_name: str, model, f_hz: np.ndarray, listed: bool = False):
        self.name, self.type_name, self.model = name, type_name, model
        self.f_hz = np.asarray(f_hz, dtype=float)
        self.listed = listed      # frequencies the user asked for: their responses are printed
        sys = model.state_space()
        self.order = sys.n_states
        from rotorsim.lti import pole_table
        self.poles = pole_table(sys.poles())
        g = sys.dcgain() if sys.n_states == 0 or np.all(sys.poles() != 0) else None
        self.static = (float(g[0, 0]), float(g[0, 1])) if g is not None else (None, None)
        self.hc, self.hm = model.frequency_response(self.f_hz)
        grid = np.logspace(-1.0, 5.0, 3000)
        self.active = model.active_bands(grid) if hasattr(model, "active_bands") else []
        self.scale = tuple(float(np.max(np.abs(h))) for h in model.frequency_response(SCALE_F))

    def to_dict(self) -> dict:
        from rotorsim.lti import bode
        channels = []
        for label, h in (("command", self.hc), ("motion", self.hm)):
            mag, ph = bode(h)
            channels.append({"input": label, "output": "force", "magnitude": mag.tolist(),
                             "phase_deg": ph.tolist()})
        out = {"name": self.name, "type": self.type_name, "order": self.order,
               "poles": [{"frequency_hz": p.frequency_hz, "damping_ratio": p.damping_ratio}
                         for p in self.poles],
               "frequency_hz": self.f_hz.tolist(), "channels": channels}
        if self.type_name == "magnetic_bearing":
            out["magnetic_bearing"] = magnetic_bearing_data(self.model)
        return out

    def csv_table(self):
        from rotorsim.lti import bode
        mc, pc = bode(self.hc)
        mm, pm = bode(self.hm)
        header = ["frequency_hz", "command_magnitude_n_per_v", "command_phase_deg",
                  "motion_magnitude_n_per_m", "motion_phase_deg"]
        return header, [[float(v) for v in row] for row in zip(self.f_hz, mc, pc, mm, pm)]

    def summary(self) -> str:
        lines = [f"actuator {self.name} (type {self.type_name}), order {self.order}"]
        hc0, hm0 = self.static
        if hc0 is not None:
            hc0, hm0 = (shown(v, scale) for v, scale in zip(self.static, self.scale))
            lines.append(f"static gains: force/command {hc0:.6g} N/V, force/motion {hm0:.6g} N/m")
        lines.append("poles:" if self.poles else "poles: none (static device)")
        for p in self.poles:
            lines.append(f"  {p.frequency_hz:12.6g} Hz   damping ratio {p.damping_ratio:.5g}")
        if self.type_name == "magnetic_bearing":
            lines += magnetic_bearing_lines(magnetic_bearing_data(self.model))
        for lo, hi in self.active:
            lines.append(f"note: with zero command it feeds power into the station between"
                         f" {lo:.4g} and {hi:.4g} Hz (not passive there)")
        if self.listed:
            lines += self._response_lines()
        return "\n".join(lines)

    def _response_lines(self) -> list[str]:
        from rotorsim.lti import bode
        (mc, pc), (mm, pm) = bode(self.hc), bode(self.hm)
        lines = ["response:  frequency Hz   |force/command| N/V  phase deg   |force/motion| N/m  phase deg"]
        for f, *row in zip(self.f_hz, mc, pc, mm, pm):
            cells = []
            for mag, ph, scale in ((row[0], row[1], self.scale[0]), (row[2], row[3], self.scale[1])):
                mag = shown(mag, scale)
                cells += [f"{mag:19.6g}", f"{ph:10.2f}" if mag else f"{'-':>10}"]   # a zero has no phase
            lines.append(f"           {f:12.6g}  {cells[0]}  {cells[1]}  {cells[2]}  {cells[3]}")
        return lines

    def plot(self):
        from rotorsim.lti.plotting import bode_figure
        return bode_figure(self.f_hz, [
            ("force / command", "N/V", [(self.name, self.hc, None)]),
            ("force / motion", "N/m", [(self.name, self.hm, None)]),
        ], title=f"actuator {self.name} ({self.type_name})")


def shown(value: float, scale: float) -> float:
    """``value`` as printed: 0 if it is round-off against its channel's ``scale`` (ZERO_RTOL)."""
    return 0.0 if abs(value) <= ZERO_RTOL * scale else value


def magnetic_bearing_data(model) -> dict:
    """What an AMB axis adds to the report: its bias constants, amplifier and limits (SI)."""
    return {"ki_n_per_a": model.ki, "ks_n_per_m": model.ks,
            "amplifier_gain_a_per_v": model.amplifier_gain,
            "amplifier_bandwidth_hz": model.bandwidth_hz, "bias_current_a": model.bias_current,
            "current_limit_a": model.current_limit, "geometry": model.geometry,
            "load_capacity": model.load_capacity(), "coil": model.coil_limits()}


def magnetic_bearing_lines(d: dict) -> list[str]:
    amp = ("ideal" if d["amplifier_bandwidth_hz"] is None else
           f"first order, bandwidth {d['amplifier_bandwidth_hz']:.6g} Hz")
    lines = [f"magnetic bearing: ki {d['ki_n_per_a']:.6g} N/A (force per control current), "
             f"ks {d['ks_n_per_m']:.6g} N/m (negative stiffness: force along the displacement)",
             f"  amplifier {d['amplifier_gain_a_per_v']:.6g} A/V, {amp}; force/command = ki gain"
             " / (1 + s/w_b), force/motion = +ks"]
    if d["bias_current_a"] is not None:
        lines.append(f"  bias current {d['bias_current_a']:.6g} A")
    cap = d["load_capacity"]
    if cap is None:
        lines.append("  load capacity: not given (no current_limit_a)")
    else:
        lines.append(f"  load capacity at the centre: {cap['linear_n']:.6g} N linear (control current"
                     f" {cap['control_current_a']:.6g} A = min(i_max - i0, i0)), {cap['saturated_n']:.6g} N"
                     f" with one coil at i_max = {d['current_limit_a']:.6g} A and the other off")
    coil = d["coil"]
    if coil is not None:
        bw = coil["power_bandwidth_hz"]
        lines.append(f"  coil: force slew limit {coil['force_slew_n_per_s']:.6g} N/s; capacity current"
                     + (f" available up to {bw:.6g} Hz (power bandwidth)" if bw is not None else
                        (" not reachable even at DC from this supply" if cap is not None else
                         " (power bandwidth needs current_limit_a)")))
    return lines


def run(args: argparse.Namespace) -> int:
    f = DEFAULT_F if args.freq_hz is None else np.asarray(args.freq_hz, dtype=float)
    if np.any(f <= 0):
        raise InputError([Problem("--freq-hz", [float(v) for v in f[f <= 0]],
                                  "frequencies > 0 Hz", "command line")])
    rig = load_cli_rig(args)
    by_name = {a.name: a for a in rig.actuators}
    if args.name not in by_name:
        known = ", ".join(by_name) or "none"
        raise InputError([Problem("NAME", args.name, f"an actuator of the rig (it has: {known})",
                                  "command line")])
    spec = by_name[args.name]
    report = ActuatorReport(spec.name, spec.type, spec.model, f, listed=args.freq_hz is not None)
    return emit_result(report, args, f"actuator_{spec.name}")
