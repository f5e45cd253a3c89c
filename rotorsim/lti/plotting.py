"""Bode plots (matplotlib is imported only when a plot is drawn)."""
from __future__ import annotations

import numpy as np


def bode_figure(f_hz, panels, title: str = ""):
    """Bode plots side by side: magnitude above, phase below, one column per panel.

    Parameters
    ----------
    f_hz : array
        Frequencies in Hz.
    panels : list of (panel title, magnitude label, curves)
        ``curves`` is a list of ``(label, complex response at f_hz, style dict or None)``.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from .response import bode

    cols = len(panels)
    fig, axes = plt.subplots(2, cols, sharex=True, figsize=(6.0 * cols, 6.0), squeeze=False)
    for j, (panel_title, ylabel, curves) in enumerate(panels):
        ax_m, ax_p = axes[0, j], axes[1, j]
        for label, h, style in curves:
            mag, ph = bode(np.asarray(h))
            ax_m.loglog(f_hz, mag, label=label, **(style or {}))
            ax_p.semilogx(f_hz, ph, label=label, **(style or {}))
        ax_m.set_title(panel_title)
        ax_m.set_ylabel(ylabel)
        ax_p.set_ylabel("phase (deg)")
        ax_p.set_xlabel("frequency (Hz)")
        for ax in (ax_m, ax_p):
            ax.grid(True, which="both", alpha=0.3)
        ax_m.legend(fontsize="small")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig
