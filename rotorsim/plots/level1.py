"""API 617 level I stability: least log decrement of the poles the cross-coupling feeds,
against the applied cross-coupling, for one loop state."""
from __future__ import annotations

from .base import new_figure


def plot_level1(result, ax=None):
    fig = None
    if ax is None:
        fig, ax = new_figure(figsize=(7, 4.5))
    qa = result.qa_n_per_m
    ax.plot(result.q_n_per_m / qa, result.log_dec, "k.-", label="least log dec of the modes Q feeds")
    ax.axhline(0.1, color="tab:orange", lw=0.8, ls="--", label="log dec 0.1 (at qA)")
    ax.axhline(0.0, color="tab:red", lw=0.8)
    ax.axvline(1.0, color="tab:blue", lw=0.8, ls=":", label=f"qA = {qa:.4g} N/m")
    ax.axvline(2.0, color="tab:gray", lw=0.8, ls=":", label="Q/qA = 2")
    if result.q0_n_per_m is not None:
        ax.plot([result.q0_n_per_m / qa], [0.0], "rv", label=f"Q0 = {result.q0_n_per_m:.4g} N/m")
    ax.set_xlabel("applied cross-coupled stiffness Q / qA")
    ax.set_ylabel(f"log decrement (modes up to {result.max_frequency_hz:.4g} Hz)")
    loop = f", {result.loop}" if result.loop else ""
    ax.set_title(f"{result.rig_name}: level I stability at {result.speed_rpm:g} rpm{loop}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if fig is not None:
        fig.tight_layout()
    return fig if fig is not None else ax.figure
