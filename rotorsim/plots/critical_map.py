"""Critical speed map: forward critical speeds against bearing stiffness, log-log."""
from __future__ import annotations

from .base import new_figure


def plot_critical_map(result):
    fig, ax = new_figure(figsize=(7, 5))
    k = result.stiffness_n_per_m
    for m in range(result.critical_speeds_rpm.shape[1]):
        ax.loglog(k, result.critical_speeds_rpm[:, m], lw=1.5, label=f"critical {m + 1}")
    for j, kb in enumerate(result.rig_bearing_stiffness_n_per_m):
        ax.axvline(kb, color="k", ls=":", lw=1.0, label="the rig's bearings" if j == 0 else None)
    ax.set_xlabel("bearing stiffness (N/m), every bearing, isotropic")
    ax.set_ylabel("forward critical speed (rpm)")
    ax.set_title(f"{result.rig_name}: critical speed map (undamped)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
