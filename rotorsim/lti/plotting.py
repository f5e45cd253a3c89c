"""Bode plots (matplotlib is imported only when a plot is drawn)."""
from __future__ import annotations

import numpy as np


def bode_figure(f_hz, curves, title: str = "", ylabels=("magnitude", "phase (deg)")):
    """A two-panel Bode figure.

    Parameters
    ----------
    f_hz : array
        Frequencies in Hz.
    curves : list of (label, complex array, style dict)
        One response per curve, evaluated at ``f_hz``.
    """
    import matplotlib.pyplot as plt

    from .response import bode

    fig, (ax_m, ax_p) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 6.0))
    for label, h, style in curves:
        mag, ph = bode(np.asarray(h))
        ax_m.loglog(f_hz, mag, label=label, **(style or {}))
        ax_p.semilogx(f_hz, ph, label=label, **(style or {}))
    ax_m.set_ylabel(ylabels[0])
    ax_p.set_ylabel(ylabels[1])
    ax_p.set_xlabel("frequency (Hz)")
    for ax in (ax_m, ax_p):
        ax.grid(True, which="both", alpha=0.3)
    ax_m.legend(fontsize="small")
    if title:
        ax_m.set_title(title)
    fig.tight_layout()
    return fig
