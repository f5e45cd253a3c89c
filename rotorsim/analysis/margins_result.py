"""The result of :func:`rotorsim.analysis.margins.margins`: each loop's margins, Nyquist counts and
sensitivity peaks over speed, as arrays, JSON (``to_dict``), CSV (``csv_table``), a summary and a plot."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results_repr import short_repr

ZONE_LIMITS = ((3.0, "A"), (4.0, "B"), (5.0, "C"))     # ISO 14839-3 peak sensitivity; D above


def zone(peak: float) -> str:
    """ISO 14839-3 zone of a peak sensitivity (A < 3, B < 4, C < 5, else D)."""
    return next((z for limit, z in ZONE_LIMITS if peak < limit), "D")


@dataclass
class LoopMargins:
    """One loop's margins over speed (arrays in speed order; NaN-free: no crossing is inf)."""

    __repr__ = short_repr
    actuator: str
    gain_margin_db: np.ndarray
    phase_margin_deg: np.ndarray
    delay_margin_s: np.ndarray
    gain_crossover_hz: np.ndarray       # of the phase margin
    phase_crossover_hz: np.ndarray      # of the gain margin
    sensitivity_peak: np.ndarray
    sensitivity_peak_hz: np.ndarray
    upper_gain_margin_db: np.ndarray = None     # the smallest increase that destabilizes (> 0 dB)
    lower_gain_margin_db: np.ndarray = None     # the smallest decrease (< 0 dB)
    upper_phase_crossover_hz: np.ndarray = None
    lower_phase_crossover_hz: np.ndarray = None
    open_loop_unstable_poles: np.ndarray = None     # P of L_i (int; -1: not counted)
    encirclements: np.ndarray = None                # N: counterclockwise of -1 by L_i (int)

    @property
    def zone(self) -> list:
        return [zone(p) for p in self.sensitivity_peak]


def _finite(a) -> list:
    """JSON: an infinite margin (no crossing) is null."""
    return [float(v) if np.isfinite(v) else None for v in np.asarray(a, float)]


def _counts(a, known) -> list:
    """JSON: a Nyquist count, null where it was not counted."""
    return [int(v) if k else None for v, k in zip(a, known)]


@dataclass
class MarginsResult:
    __repr__ = short_repr
    speed_rpm: np.ndarray
    loops: list                         # LoopMargins per driven actuator
    sensitivity_peak_mimo: np.ndarray
    sensitivity_peak_mimo_hz: np.ndarray
    freq_hz: np.ndarray                 # the grid
    detail_speed_rpm: float             # where the frequency curves below are kept
    detail_loop_gain: np.ndarray        # (n_freq, n_loops) L_i on the grid
    detail_sigma_max: np.ndarray        # (n_freq,) largest singular value of S
    undriven: list = field(default_factory=list)
    delay_s: float = 0.0
    rig_name: str = ""
    closed_loop_unstable_poles: np.ndarray = None     # Z = P - N per speed (int)
    nyquist_counted: np.ndarray = None                # per speed: the counts are resolved
    detail_curves: list = None          # per loop (freq_hz, L) on the refined grid at the detail speed

    @property
    def zone_mimo(self) -> list:
        return [zone(p) for p in self.sensitivity_peak_mimo]

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm.tolist(),
                "loops": [{"actuator": lp.actuator, "gain_margin_db": _finite(lp.gain_margin_db),
                           "phase_margin_deg": _finite(lp.phase_margin_deg),
                           "delay_margin_s": _finite(lp.delay_margin_s),
                           "sensitivity_peak": lp.sensitivity_peak.tolist(), "zone": lp.zone,
                           "gain_crossover_hz": _finite(lp.gain_crossover_hz),
                           "phase_crossover_hz": _finite(lp.phase_crossover_hz),
                           "sensitivity_peak_hz": lp.sensitivity_peak_hz.tolist(),
                           "upper_gain_margin_db": _finite(lp.upper_gain_margin_db),
                           "lower_gain_margin_db": _finite(lp.lower_gain_margin_db),
                           "upper_phase_crossover_hz": _finite(lp.upper_phase_crossover_hz),
                           "lower_phase_crossover_hz": _finite(lp.lower_phase_crossover_hz),
                           "open_loop_unstable_poles": _counts(lp.open_loop_unstable_poles, self.nyquist_counted),
                           "encirclements": _counts(lp.encirclements, self.nyquist_counted)}
                          for lp in self.loops],
                "closed_loop_unstable_poles": _counts(self.closed_loop_unstable_poles, self.nyquist_counted),
                "sensitivity_peak_mimo": self.sensitivity_peak_mimo.tolist(), "zone_mimo": self.zone_mimo,
                "sensitivity_peak_mimo_hz": self.sensitivity_peak_mimo_hz.tolist(),
                "frequency_grid_hz": {"from": float(self.freq_hz[0]), "to": float(self.freq_hz[-1]),
                                      "points": int(self.freq_hz.size), "spacing": "log"},
                "undriven_actuators": list(self.undriven), "delay_s": self.delay_s}

    def csv_table(self):
        cols = ["speed_rpm"]
        data = [self.speed_rpm]
        for lp in self.loops:
            for q in ("gain_margin_db", "phase_margin_deg", "delay_margin_s", "gain_crossover_hz",
                      "phase_crossover_hz", "sensitivity_peak", "sensitivity_peak_hz", "upper_gain_margin_db",
                      "lower_gain_margin_db", "upper_phase_crossover_hz", "lower_phase_crossover_hz"):
                cols.append(f"{lp.actuator}_{q}")
                data.append(getattr(lp, q))
        cols += ["mimo_sensitivity_peak", "mimo_sensitivity_peak_hz"]
        data += [self.sensitivity_peak_mimo, self.sensitivity_peak_mimo_hz]
        cols += [f"{lp.actuator}_{q}" for lp in self.loops for q in ("open_loop_unstable_poles", "encirclements")]
        data += [np.where(self.nyquist_counted, getattr(lp, q), np.inf) for lp in self.loops
                 for q in ("open_loop_unstable_poles", "encirclements")]
        cols.append("closed_loop_unstable_poles")
        data.append(np.where(self.nyquist_counted, self.closed_loop_unstable_poles, np.inf))
        counts = [c.endswith(("_unstable_poles", "_encirclements")) for c in cols]
        rows = [["" if not np.isfinite(v) else int(v) if n else float(v) for v, n in zip(r, counts)]
                for r in zip(*data)]
        zones = [[lp.zone for lp in self.loops] + [self.zone_mimo]]
        cols += [f"{lp.actuator}_zone" for lp in self.loops] + ["mimo_zone"]
        for k, r in enumerate(rows):
            r.extend(z[k] for z in zones[0])
        return cols, rows

    def summary(self) -> str:
        s = self.speed_rpm
        at = f"at {s[0]:g} rpm" if s.size == 1 else f"{s[0]:g}..{s[-1]:g} rpm ({s.size} speeds)"
        lines = [f"{self.rig_name}: loop margins and sensitivity, {at}, "
                 f"loops broken at each actuator's command with the others closed"
                 + (f", {self.delay_s:g} s added delay" if self.delay_s else "")]
        for lp in self.loops:
            def worst(a, low=True):
                fin = np.isfinite(a)
                if not np.any(fin):
                    return None, None
                k = int(np.flatnonzero(fin)[np.argmin(np.abs(a[fin]) if low else -a[fin])])
                return a[k], s[k]
            up, us = worst(lp.upper_gain_margin_db)
            lo, ls = worst(lp.lower_gain_margin_db)
            pm, ps = worst(lp.phase_margin_deg)
            dm, ds = worst(lp.delay_margin_s)
            k = int(np.argmax(lp.sensitivity_peak))
            gain = ("gain margin none (no phase crossover)" if up is None and lo is None else
                    "gain margin " + ", ".join(t for t in (
                        None if up is None else f"+{up:.2f} dB at {us:g} rpm",
                        None if lo is None else f"{lo:.2f} dB (x{10 ** (lo / 20):.3g}, lowering the gain) at "
                                                f"{ls:g} rpm") if t))
            text = [f"  {lp.actuator}: {gain}",
                    "phase margin " + ("none (no gain crossover)" if pm is None else f"{pm:.1f} deg at {ps:g} rpm"),
                    "delay margin " + ("none" if dm is None else f"{dm:.3g} s at {ds:g} rpm"),
                    f"peak |S| {lp.sensitivity_peak[k]:.3f} (zone {lp.zone[k]}) at "
                    f"{lp.sensitivity_peak_hz[k]:.1f} Hz, {s[k]:g} rpm"]
            lines.append("; ".join(text))
        k = int(np.argmax(self.sensitivity_peak_mimo))
        lines.append(f"  MIMO: peak largest singular value of S {self.sensitivity_peak_mimo[k]:.3f} (zone "
                     f"{self.zone_mimo[k]}) at {self.sensitivity_peak_mimo_hz[k]:.1f} Hz, {s[k]:g} rpm "
                     "(ISO 14839-3: A < 3, B < 4, C < 5, D above)")
        if self.undriven:
            lines.append(f"  not driven by the controller (no loop): {', '.join(self.undriven)}")
        lines.append(self._nyquist_line())
        return "\n".join(lines)

    def _nyquist_line(self) -> str:
        """The Nyquist count in words: where the closed loop is stable, where not, where not counted."""
        z, ok, s = self.closed_loop_unstable_poles, self.nyquist_counted, self.speed_rpm
        p = [int(np.max(lp.open_loop_unstable_poles[ok])) if np.any(ok) else 0 for lp in self.loops]
        head = (f"  Nyquist (P growing poles of each broken loop, up to {max(p)}; closed loop Z = P - N): "
                if np.any(ok) else "  Nyquist: ")
        if not np.any(ok):
            return head + "not counted (L infinite at 0 Hz: a pole there; |L| not below 0.5 at the band's top; or a turn unresolved)"
        bad = ok & (z != 0)
        text = head + ("closed loop stable at every counted speed" if not np.any(bad) else
                       f"CLOSED LOOP UNSTABLE at {np.sum(bad)} speed(s) from {s[bad][0]:g} rpm (Z = "
                       f"{int(z[bad][0])}): the margins do not apply there")
        if not np.all(ok):
            text += f"; not counted at {np.sum(~ok)} speed(s)"
        return text

    def plot(self):
        from ..plots.margins import plot_margins
        return plot_margins(self)
