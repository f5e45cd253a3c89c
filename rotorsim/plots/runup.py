"""Run-up envelope over speed."""
from __future__ import annotations

import numpy as np

from .base import new_figure


def plot_runup(result):
    fig, ax = new_figure(figsize=(7, 4.5))
    for n, e in zip(result.names, result.envelope_m):
        ax.plot(result.speed_rpm, np.asarray(e) * 1e6, label=n)
    ax.set_xlabel("speed (rpm)")
    ax.set_ylabel("amplitude envelope (um)")
    ax.set_title(f"{result.rig_name}: run-up, AVC {'on' if result.avc else 'off'}", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig
