"""Plot of a plain journal bearing's table: coefficients over speed and the journal's
eccentricity locus."""
from __future__ import annotations

import numpy as np

from .base import new_figure


def plot_bearing_table(result):
    c = result.columns
    s = c["speed_rpm"]
    fig, ((ax_k, ax_c), (ax_e, ax_l)) = new_figure(2, 2, figsize=(10, 7.5))
    for key, style in (("xx", "-"), ("xy", "--"), ("yx", "-."), ("yy", "-")):
        ax_k.plot(s, c[f"k{key}"], style, lw=1.3, label=f"k{key}")
        ax_c.plot(s, c[f"c{key}"], style, lw=1.3, label=f"c{key}")
    for ax, what in ((ax_k, "stiffness, N/m"), (ax_c, "damping, N s/m")):
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_yscale("symlog", linthresh=max(np.abs(ax.get_ylim()).max() * 1e-3, 1e-12))
        ax.set_xlabel("speed, rpm")
        ax.set_ylabel(what)
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    ax_e.plot(s, c["eccentricity_ratio"], "k-", lw=1.4)
    ax_e.set_xlabel("speed, rpm")
    ax_e.set_ylabel("eccentricity ratio e/C", color="k")
    ax_e.set_ylim(0.0, 1.0)
    ax_e.grid(True, alpha=0.3)
    ax_a = ax_e.twinx()
    ax_a.plot(s, c["attitude_angle_deg"], "C3--", lw=1.2)
    ax_a.set_ylabel("attitude angle, deg", color="C3")
    # the journal centre: at the attitude angle from the load line, toward the rotation
    psi = np.arctan2(c["load_y_n"], c["load_x_n"]) + np.radians(c["attitude_angle_deg"])
    x, y = c["eccentricity_ratio"] * np.cos(psi), c["eccentricity_ratio"] * np.sin(psi)
    t = np.linspace(0, 2 * np.pi, 361)
    ax_l.plot(np.cos(t), np.sin(t), color="0.5", lw=0.8)
    ax_l.plot(x, y, "o-", ms=3, lw=1.2)
    ax_l.annotate(f"{s[0]:g} rpm", (x[0], y[0]), fontsize=8, xytext=(5, -10), textcoords="offset points")
    ax_l.annotate(f"{s[-1]:g} rpm", (x[-1], y[-1]), fontsize=8, xytext=(5, 5), textcoords="offset points")
    ax_l.set_aspect("equal")
    ax_l.set_xlim(-1.05, 1.05)
    ax_l.set_ylim(-1.05, 1.05)
    ax_l.set_xlabel("x / C")
    ax_l.set_ylabel("y / C")
    ax_l.set_title("journal centre (clearance circle; spin counterclockwise)", fontsize=9)
    ax_l.grid(True, alpha=0.3)
    fig.suptitle(f"{result.rig_name}: plain journal bearing {result.bearing} ({result.model} model)", fontsize=10)
    fig.tight_layout()
    return fig
