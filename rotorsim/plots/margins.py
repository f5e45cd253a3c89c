"""Loop margins over speed, and Nyquist and sensitivity curves at one speed."""
from __future__ import annotations

import numpy as np

from .base import new_figure

ZONE_COLOURS = (("A", 0.0, 3.0, "tab:green"), ("B", 3.0, 4.0, "gold"), ("C", 4.0, 5.0, "tab:orange"))


def _over_speed(ax, result, attr, label):
    s = result.speed_rpm
    for lp in result.loops:
        v = np.asarray(getattr(lp, attr), float)
        ax.plot(s, np.where(np.isfinite(v), v, np.nan), ".-", ms=3, lw=1.0, label=lp.actuator)
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)
    if not any(np.any(np.isfinite(getattr(lp, attr))) for lp in result.loops):
        ax.text(0.5, 0.5, "no crossover in the frequency grid", transform=ax.transAxes, ha="center",
                va="center", color="0.4")


def plot_margins(result):
    fig, axes = new_figure(3, 2, figsize=(11, 9.5))
    (ax_gm, ax_ny), (ax_pm, ax_s), (ax_peak, ax_dm) = axes
    _over_speed(ax_gm, result, "upper_gain_margin_db", "gain margin (dB; lower: dashed)")
    for line, lp in zip(list(ax_gm.lines), result.loops):
        v = np.asarray(lp.lower_gain_margin_db, float)
        if np.any(np.isfinite(v)):
            ax_gm.plot(result.speed_rpm, np.where(np.isfinite(v), v, np.nan), ".--", ms=3, lw=1.0,
                       color=line.get_color())
            ax_gm.axhline(0.0, color="0.5", lw=0.6)
    _over_speed(ax_pm, result, "phase_margin_deg", "phase margin (deg)")
    _over_speed(ax_dm, result, "delay_margin_s", "delay margin (s)")
    for ax in (ax_gm, ax_pm, ax_dm, ax_peak):
        ax.set_xlabel("speed (rpm)")
        if result.speed_rpm.size > 1:
            ax.set_xlim(result.speed_rpm[0], result.speed_rpm[-1])
    s = result.speed_rpm
    top = max(6.0, 1.1 * float(np.max(result.sensitivity_peak_mimo)))
    for name, lo, hi, colour in ZONE_COLOURS:
        ax_peak.axhspan(lo, hi, color=colour, alpha=0.12, lw=0)
        ax_peak.text(s[0], 0.5 * (lo + hi), f" {name}", va="center", fontsize=8, color="0.3")
    ax_peak.axhspan(5.0, top, color="tab:red", alpha=0.12, lw=0)
    ax_peak.text(s[0], min(5.5, top), " D", va="center", fontsize=8, color="0.3")
    for lp in result.loops:
        ax_peak.plot(s, lp.sensitivity_peak, ".-", ms=3, lw=1.0, label=f"|S| {lp.actuator}")
    ax_peak.plot(s, result.sensitivity_peak_mimo, "k-", lw=1.6, label="MIMO (largest singular value)")
    ax_peak.set_ylim(0.0, top)
    ax_peak.set_ylabel("peak sensitivity (ISO 14839-3 zones)")
    ax_peak.set_xlabel("speed (rpm)")
    ax_peak.grid(alpha=0.3)
    ax_peak.legend(fontsize=7, loc="upper right")
    ax_gm.legend(fontsize=7, loc="best")
    # Nyquist at the detail speed, the unit circle and the critical point
    t = np.linspace(0, 2 * np.pi, 200)
    ax_ny.plot(np.cos(t), np.sin(t), color="0.7", lw=0.8)
    ax_ny.plot([-1], [0], "r+", ms=10, mew=2)
    span = 1.5
    # the refined grid's points where the result has them (every resonance resolved), else the log grid
    curves = result.detail_curves or [(result.freq_hz, result.detail_loop_gain[:, l_])
                                      for l_ in range(len(result.loops))]
    for (_, L), lp in zip(curves, result.loops):
        ax_ny.plot(L.real, L.imag, lw=1.0, label=lp.actuator)
        ax_ny.plot(L.real, -L.imag, lw=0.6, ls=":", color=ax_ny.lines[-1].get_color())
        span = max(span, 1.1 * float(np.max(np.abs(L))))
    span = min(span, 10.0)
    ax_ny.set_xlim(-span, span)
    ax_ny.set_ylim(-span, span)
    ax_ny.set_aspect("equal", adjustable="box")
    ax_ny.set_xlabel("Re L")
    ax_ny.set_ylabel("Im L")
    ax_ny.grid(alpha=0.3)
    ax_ny.set_title(f"Nyquist of each broken loop at {result.detail_speed_rpm:g} rpm", fontsize=9)
    for (f_l, L), lp in zip(curves, result.loops):
        ax_s.semilogx(f_l, np.abs(1.0 / (1.0 + L)), lw=1.0, label=lp.actuator)
    ax_s.semilogx(result.freq_hz, result.detail_sigma_max, "k-", lw=1.4, label="MIMO")
    ax_s.set_ylim(0.0, max(5.5, 1.1 * float(np.max(result.detail_sigma_max))))
    for limit in (3.0, 4.0, 5.0):
        ax_s.axhline(limit, color="0.5", lw=0.6, ls="--")
    ax_s.set_xlabel("frequency (Hz)")
    ax_s.set_ylabel(f"|S| at {result.detail_speed_rpm:g} rpm")
    ax_s.grid(alpha=0.3, which="both")
    ax_s.legend(fontsize=7)
    fig.suptitle(f"{result.rig_name}: loop margins and sensitivity", fontsize=10)
    fig.tight_layout()
    return fig
