"""Measured against fitted magnitude and phase, as in the seed paper's Figs. 14-15."""
from __future__ import annotations

import numpy as np


def bode_comparison(freq_hz, measured, fitted_freq_hz, fitted, title: str = "",
                    unit: str = "", db: bool = True):
    """Two stacked panels: magnitude and phase against frequency.

    Measured points are drawn as markers and the fit as a line over a finer
    grid, so a fit that only passes through the data points still shows its
    shape in between.

    Parameters
    ----------
    freq_hz, measured : array_like
        Measurement (frequency in Hz, complex response).
    fitted_freq_hz, fitted : array_like
        The fitted response on its own (usually finer) grid.
    title : str
        Figure title.
    unit : str
        Unit of the response, for the magnitude axis label.
    db : bool
        Magnitude in dB (default) or linear on a log axis.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> f = np.logspace(0, 3, 20); h = 1 / (1 + 1j * f / 100)
    >>> fig = bode_comparison(f, h, f, h, title="test")
    >>> len(fig.axes)
    2
    """
    from matplotlib.figure import Figure

    freq_hz = np.asarray(freq_hz, float)
    measured = np.asarray(measured, complex)
    fitted_freq_hz = np.asarray(fitted_freq_hz, float)
    fitted = np.asarray(fitted, complex)
    unit = "" if unit == "1" else unit  # a dimensionless ratio needs no "re 1 1"
    fig = Figure(figsize=(7.0, 6.0))
    ax_m, ax_p = fig.subplots(2, 1, sharex=True)
    log_x = freq_hz[freq_hz > 0].size and freq_hz.max() / freq_hz[freq_hz > 0].min() > 20
    # Keep measured and fitted phase on the same branch: unwrap the measurement,
    # then put each fitted point on the branch nearest the interpolated measurement.
    ph_meas = np.rad2deg(np.unwrap(np.angle(measured)))
    ref = np.interp(fitted_freq_hz, freq_hz, ph_meas)
    ph_fit = np.rad2deg(np.angle(fitted))
    ph_fit = ph_fit + 360.0 * np.round((ref - ph_fit) / 360.0)
    if db:
        ax_m.plot(freq_hz, 20 * np.log10(np.abs(measured)), "o", ms=3, mfc="none",
                  label="measured")
        ax_m.plot(fitted_freq_hz, 20 * np.log10(np.abs(fitted)), "-", lw=1.5, label="curve fit")
        ax_m.set_ylabel(f"magnitude, dB{' re 1 ' + unit if unit else ''}")
    else:
        ax_m.plot(freq_hz, np.abs(measured), "o", ms=3, mfc="none", label="measured")
        ax_m.plot(fitted_freq_hz, np.abs(fitted), "-", lw=1.5, label="curve fit")
        ax_m.set_yscale("log")
        ax_m.set_ylabel(f"magnitude{', ' + unit if unit else ''}")
    ax_p.plot(freq_hz, ph_meas, "o", ms=3, mfc="none", label="measured")
    ax_p.plot(fitted_freq_hz, ph_fit, "-", lw=1.5, label="curve fit")
    ax_p.set_ylabel("phase, deg")
    ax_p.set_xlabel("frequency, Hz")
    for ax in (ax_m, ax_p):
        if log_x:
            ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
    ax_m.legend(loc="best")
    if title:
        ax_m.set_title(title)
    fig.tight_layout()
    return fig
