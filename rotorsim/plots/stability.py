"""Closed-loop stability over speed."""
from __future__ import annotations

from .base import new_figure


def plot_stability(result):
    fig, (ax_z, ax_f) = new_figure(2, 1, figsize=(7, 5.5), sharex=True)
    s = result.speed_rpm
    ax_z.plot(s, result.damping_ratio, "k-")
    ax_z.axhline(0, color="tab:red", lw=0.8)
    for a, b in result.unstable_ranges:
        ax_z.axvspan(a, b, color="tab:red", alpha=0.2)
    ax_z.set_ylabel("least damping ratio")
    ax_f.plot(s, result.frequency_hz, "k.")
    ax_f.set_ylabel("its frequency (Hz)")
    ax_f.set_xlabel("speed (rpm)")
    ax_z.grid(alpha=0.3)
    ax_f.grid(alpha=0.3)
    ax_z.set_title(result.title, fontsize=10)
    fig.tight_layout()
    return fig
