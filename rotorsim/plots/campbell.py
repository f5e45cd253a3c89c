"""Campbell diagram."""
from __future__ import annotations

import numpy as np

from .base import new_figure

_STYLE = {"forward": ("tab:red", "-"), "backward": ("tab:blue", "--"), "mixed": ("tab:gray", ":")}


def plot_campbell(result):
    """Frequencies over speed (with the harmonics and critical speeds), and below them
    each mode's damping ratio, where a mode going unstable shows as a crossing of zero."""
    fig, (ax, az) = new_figure(2, 1, figsize=(7, 7), sharex=True,
                               gridspec_kw={"height_ratios": [3, 1.3]})
    s = result.speed_rpm
    top = np.nanmax(result.frequency_hz) * 1.05 if result.frequency_hz.size else 1.0
    drawn = set()
    for m in range(result.frequency_hz.shape[1]):
        f = result.frequency_hz[:, m]
        z = result.damping_ratio[:, m]
        labels = result.whirl[m]
        # colour each segment by the whirl at its start
        for k in range(len(s) - 1):
            kind = labels[k] if labels[k] in _STYLE else "mixed"
            drawn.add(kind)
            color, ls = _STYLE[kind]
            ax.plot(s[k:k + 2], f[k:k + 2], ls, color=color, lw=1.4)
            az.plot(s[k:k + 2], z[k:k + 2], ls, color=color, lw=1.2)
    for h in result.harmonics:
        ax.plot(s, h * s / 60.0, color="k", lw=0.8)
        xy, va, dy = _harmonic_label_at(h, s, top)
        ax.annotate(f"{h}X", xy, fontsize=8, ha="right", va=va, xytext=(-3, dy),
                    textcoords="offset points")
    excited_by_imbalance = result.excited_by_imbalance
    for c in result.critical_speeds:
        # backward 1X crossings open: imbalance does not excite them on isotropic bearings
        ax.plot(c["speed_rpm"], c["harmonic"] * c["speed_rpm"] / 60.0, "o", ms=4, color="k",
                mfc="k" if excited_by_imbalance(c) else "none")
    if any(not excited_by_imbalance(c) for c in result.critical_speeds):
        ax.plot([], [], "o", ms=4, color="k", mfc="none", label="backward 1X: not excited by imbalance")
    for name, (color, ls) in _STYLE.items():
        if name in drawn:      # a legend entry with no curve sends the reader looking for one
            ax.plot([], [], ls, color=color, label=name)
    ax.set_ylim(0, top)
    ax.set_xlim(s[0], s[-1])
    ax.set_ylabel("damped natural frequency (Hz)")
    ax.set_title(f"{result.rig_name}: Campbell diagram", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    az.axhline(0.0, color="k", lw=0.8)
    az.set_ylabel("damping ratio")
    az.set_xlabel("speed (rpm)")
    az.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def _harmonic_label_at(h, s, top):
    """Where the line of harmonic ``h`` leaves the axes (the right edge, or the top if it
    gets there first), the text's vertical alignment and offset (points): the label is
    written inside the axes from that point, so it is not clipped."""
    end = h * s[-1] / 60.0
    if end <= 0.93 * top or h <= 0:
        return (s[-1], end), "bottom", 2
    at = min(end, top)
    return (60.0 * at / h, at), "top", -3
