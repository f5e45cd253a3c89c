"""Fig. 16: imbalance response across a critical speed with and without AVC.

Runs the surrogate NASA Lewis rig (rigs/nasa_lewis_avc.yaml, installed as
``rotorsim.shipped_rig("nasa_lewis_avc")``; every assumed number is documented
there): steady-state sweeps with the loops closed and open (actuators attached,
zero command), run-ups through the same range, and the closed-loop stability over
the range.
"""
from __future__ import annotations

import time

import numpy as np

from rotorsim.threads import one_blas_thread

NAME = "fig16"
#: the command line gives this figure ``--set KEY.PATH=VALUE`` (as ``args.overrides``)
TAKES_RIG = True
DEFAULT_RIG = "nasa_lewis_avc"  # a shipped rig, found through rotorsim.shipped_rig
MIL = 25.4e-6
HALF_POWER = 2 ** -0.5


def largest(speeds, y) -> dict:
    """Where a curve is largest and whether that is a resolved peak.

    A maximum is a peak (a resonance seen whole) when the curve falls to the half-power
    level, 1/sqrt(2) of it, on both sides inside the range: the criterion of the
    half-power bandwidth (e.g. Friswell et al., Dynamics of Rotating Machines, 2010,
    sec. 5.6).  Otherwise it is the largest value of a curve still near its top at a
    range end, and calling it "the peak" would claim the response falls past it.

    Examples
    --------
    >>> largest([0, 1, 2, 3], [0.0, 1.0, 0.2, 0.1])["resolved_peak"]
    True
    >>> d = largest([0, 1, 2, 3], [0.0, 0.5, 0.9, 1.0])
    >>> d["resolved_peak"], d["at_range_end"], d["at_rpm"]
    (False, True, 3.0)
    """
    s, y = np.asarray(speeds, float), np.asarray(y, float)
    k = int(np.argmax(y))
    level = HALF_POWER * y[k]
    falls_before, falls_after = bool(np.any(y[:k] <= level)), bool(np.any(y[k + 1:] <= level))
    end = 0 if falls_after and not falls_before else -1     # the end the curve stays high at
    return {"amplitude_m": float(y[k]), "at_rpm": float(s[k]), "resolved_peak": falls_before and falls_after,
            "at_range_end": k in (0, y.size - 1), "range_end_rpm": float(s[end]),
            "range_end_m": float(y[end])}


def largest_sentence(label: str, m: dict) -> str:
    """One summary line for :func:`largest`'s ``m``: "peak" only for a resolved peak."""
    amp = f"{m['amplitude_m'] * 1e6:.2f} um ({m['amplitude_m'] / MIL:.3f} mil) at {m['at_rpm']:.0f} rpm"
    if m["resolved_peak"]:
        return f"{label}: peak {amp}"
    where = ("at the range end" if m["at_range_end"] else
             f"{100 * (1 - m['range_end_m'] / m['amplitude_m']):.2g} % above the range end "
             f"({m['range_end_m'] * 1e6:.2f} um at {m['range_end_rpm']:.0f} rpm)")
    return f"{label}: largest {amp}, {where}: no peak in the range (no half-power fall past it)"


def add_arguments(parser) -> None:
    parser.add_argument("--rig", default=None,
                        help=f"rig file (default: the shipped surrogate NASA Lewis rig, {DEFAULT_RIG})")
    parser.add_argument("--station", default=None, help="sensor to plot (default disk_x, else the first sensor)")
    parser.add_argument("--no-runup", action="store_true", help="steady state only")


class Fig16:
    """All the numbers behind the figure; ``to_dict``, ``csv_table``, ``plot``, ``summary``."""

    @one_blas_thread  # the figure's own reduction check is not one of the wrapped analyses
    def __init__(self, rig, station: str | None = None, runup: bool = True, progress=None):
        import rotorsim
        from rotorsim.analysis.reduction import compare_reduced

        t0 = time.perf_counter()
        # progress(fraction) after each step, weighted by its rough cost (a run-up ~ 5 sweeps)
        weights = [1, 1, 1, 1] + ([5, 5] if runup else []) + [1]
        done, total = [0.0], float(sum(weights))

        def step(weight, fraction=1.0):
            if progress is not None:
                progress((done[0] + weight * fraction) / total)
            if fraction == 1.0:
                done[0] += weight

        names = [s.name for s in rig.sensors]
        self.station = station or ("disk_x" if "disk_x" in names else names[0])
        sw = rig.analysis.get("sweep", {"start_rpm": 0.0, "stop_rpm": 12000.0, "points": 601})
        self.speeds = np.linspace(sw["start_rpm"], sw["stop_rpm"], int(sw["points"]))
        self.rig_name = rig.name
        on = rotorsim.sweep(rig, self.speeds, avc=True, refine=False)
        step(1)
        off = rotorsim.sweep(rig, self.speeds, avc=False, refine=False)
        step(1)
        self.steady_on = np.abs(on.station(self.station))
        self.steady_off = np.abs(off.station(self.station))
        self.commands_on = np.max(np.abs(on.commands), axis=1) if on.commands is not None else None
        stab_speeds = np.linspace(self.speeds[0], self.speeds[-1], 25)
        self.stability = rotorsim.stability(rig, stab_speeds, avc=True, max_frequency_hz=2000.0)
        step(1)
        self.stability_off = rotorsim.stability(rig, stab_speeds, avc=False, max_frequency_hz=2000.0)
        step(1)
        self.runups = {}
        if runup:
            ru = rig.analysis.get("runup", {"start_rpm": self.speeds[0], "stop_rpm": self.speeds[-1],
                                            "duration_s": 10.0})
            for avc in (True, False):
                r = rotorsim.runup(rig, ru["start_rpm"], ru["stop_rpm"], ru["duration_s"], avc=avc,
                                   progress=lambda f: step(5, min(f, 0.999)))
                step(5)
                self.ramp = (ru["start_rpm"], ru["stop_rpm"], ru["duration_s"])
                k = r.names.index(self.station)
                self.runups[avc] = (r.speed_rpm, r.envelope_m[:, k], r)
        bare = _without_actuators(rig)
        self.reduction = compare_reduced(bare, self.speeds[self.speeds > 0], n_modes=20) if bare.imbalance else None
        step(1)
        self.seconds = time.perf_counter() - t0

    @property
    def critical_speed_rpm(self) -> float:
        return float(self.speeds[np.argmax(self.steady_off)])

    def to_dict(self) -> dict:
        d = {
            "peak_without_avc_m": float(self.steady_off.max()),
            "peak_with_avc_m": float(self.steady_on.max()),
            "critical_speed_rpm": self.critical_speed_rpm,
            "closed_loop_stable": bool(self.stability.stable),
            "min_damping_ratio": float(np.min(self.stability.damping_ratio)),
            "station": self.station,
            "peak_ratio": float(self.steady_on.max() / self.steady_off.max()),
            # "peak_*" above are the largest values; these say whether each is a resolved peak
            "largest_without_avc": largest(self.speeds, self.steady_off),
            "largest_with_avc": largest(self.speeds, self.steady_on),
            "open_loop_stable": bool(self.stability_off.stable),
            "unstable_ranges_rpm": [list(r) for r in self.stability.unstable_ranges],
            "max_command_v": None if self.commands_on is None else float(np.nanmax(self.commands_on)),
            "compute_seconds": float(self.seconds),
        }
        for avc, (s, env, r) in self.runups.items():
            key = "runup_with_avc" if avc else "runup_without_avc"
            d[key] = {"peak_m": float(env.max()), "at_rpm": float(s[np.argmax(env)]),
                      "largest": largest(s, env),
                      "time_step_s": r.time_step_s, "reduced_coordinates": r.reduced_size}
        if self.reduction is not None:
            d["reduction_vs_full"] = {"max_critical_speed_error": self.reduction.max_critical_speed_error,
                                      "max_amplitude_error": self.reduction.max_amplitude_error}
        return d

    def csv_table(self):
        from rotorsim.columns import column

        # <station>_<quantity>_<unit> (rotorsim/columns.py): the station is the plotted sensor
        header = ["speed_rpm", column(self.station, "steady_without_avc_amplitude_m"),
                  column(self.station, "steady_with_avc_amplitude_m")]
        cols = [self.speeds, self.steady_off, self.steady_on]
        for avc, label in ((False, column(self.station, "runup_without_avc_envelope_m")),
                           (True, column(self.station, "runup_with_avc_envelope_m"))):
            if avc in self.runups:
                s, env, _ = self.runups[avc]
                header.append(label)
                cols.append(np.interp(self.speeds, s, env, left=np.nan, right=np.nan))
        return header, [[float(c[k]) for c in cols] for k in range(self.speeds.size)]

    def plot(self):
        from rotorsim.plots.base import new_figure

        fig, ax = new_figure(figsize=(7.5, 5))
        ax.plot(self.speeds, self.steady_off / MIL, "k-", lw=1.6, label="without AVC (steady state)")
        ax.plot(self.speeds, self.steady_on / MIL, "k--", lw=1.6, label="with AVC (steady state)")
        styles = {False: ("tab:red", "without AVC (run-up)"), True: ("tab:blue", "with AVC (run-up)")}
        for avc, (s, env, r) in self.runups.items():
            color, label = styles[avc]
            a, b, T = self.ramp
            ax.plot(s, env / MIL, color=color, lw=0.9, alpha=0.85,
                    label=f"{label}: {a:.0f} to {b:.0f} rpm in {T:g} s")
        for y, name, xytext in ((self.steady_off, "without AVC", (-14, -4)), (self.steady_on, "with AVC", (-40, 30))):
            m = largest(self.speeds, y)
            what = f"{name}: " + ("peak" if m["resolved_peak"] else "largest, at the range end (no peak in range)")
            ax.plot([m["at_rpm"]], [m["amplitude_m"] / MIL], "o", ms=6, mfc="none", mec="tab:purple", zorder=4)
            ax.annotate(f"{what}: {m['amplitude_m'] / MIL:.3f} mil at {m['at_rpm']:.0f} rpm",
                        (m["at_rpm"], m["amplitude_m"] / MIL), xytext=xytext, textcoords="offset points",
                        ha="right", va="center", fontsize=8, color="tab:purple",
                        arrowprops=dict(arrowstyle="-", color="tab:purple", lw=0.6, relpos=(1.0, 0.5)))
        ax.set_xlabel("rotor speed (rpm)")
        ax.set_ylabel(f"amplitude at {self.station} (mil, 0-peak)")
        ax.set_title("Fig. 16 (surrogate rig): imbalance response with and without AVC\n"
                     f"PD control, 4 piezohydraulic actuators; critical speed {self.critical_speed_rpm:.0f} rpm",
                     fontsize=10)
        sec = ax.secondary_yaxis("right", functions=(lambda m: m * MIL * 1e6, lambda u: u / (MIL * 1e6)))
        sec.set_ylabel("amplitude (um)")
        ax.set_xlim(self.speeds[0], self.speeds[-1])
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        fig.tight_layout()
        return fig

    def summary(self) -> str:
        d = self.to_dict()
        lines = [
            f"Fig. 16 reproduction: {self.rig_name}",
            f"  station {self.station}; steady state over {self.speeds[0]:.0f}..{self.speeds[-1]:.0f} rpm",
            f"  critical speed (peak without AVC): {d['critical_speed_rpm']:.0f} rpm",
            "  " + largest_sentence("without AVC", d["largest_without_avc"]),
            "  " + largest_sentence("with AVC", d["largest_with_avc"]),
            f"  largest with AVC / largest without: {d['peak_ratio']:.3f}",
            f"  closed loop stable over the range: {d['closed_loop_stable']}; least damping ratio "
            f"(poles up to 2 kHz) {d['min_damping_ratio']:.5f}",
            f"  open loop (actuators passive) stable: {d['open_loop_stable']}",
        ]
        if d["max_command_v"] is not None:
            lines.append(f"  largest actuator command (steady state): {d['max_command_v']:.1f} V")
        for key, label in (("runup_without_avc", "run-up without AVC"), ("runup_with_avc", "run-up with AVC")):
            if key in d:
                lines.append(f"  {largest_sentence(label, d[key]['largest'])} "
                             f"(step {d[key]['time_step_s']:.2e} s, {d[key]['reduced_coordinates']} rotor coordinates)")
        if "reduction_vs_full" in d:
            r = d["reduction_vs_full"]
            lines.append(f"  reduced rotor vs full: critical speeds within {100 * r['max_critical_speed_error']:.3f} %, "
                         f"amplitudes within {100 * r['max_amplitude_error']:.3f} % of peak")
        lines.append(f"  computed in {self.seconds:.1f} s")
        return "\n".join(lines)


def _without_actuators(rig):
    from dataclasses import replace

    return replace(rig, actuators=(), controller=None)


def compute(args, progress=None) -> Fig16:
    """The figure for parsed arguments (``--rig``, ``--station``, ``--no-runup``)."""
    import rotorsim

    if args.rig is None:
        # resolved here, not as the argparse default, so that building the command line
        # never depends on the install; stored so that refusals name the file
        args.rig = str(rotorsim.shipped_rig(DEFAULT_RIG))
    rig = rotorsim.load_rig(args.rig, overrides=getattr(args, "overrides", None),
                            allow_implausible=getattr(args, "allow_implausible", False))
    if args.station is not None and args.station not in [s.name for s in rig.sensors]:
        from rotorsim.errors import InputError, Problem
        raise InputError([Problem("--station", args.station, "the name of one of the rig's sensors",
                                  "command line")])
    return Fig16(rig, station=args.station, runup=not args.no_runup, progress=progress)
