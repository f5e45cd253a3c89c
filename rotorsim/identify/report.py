"""Fit error in the units a reader checks a Bode plot in: dB and degrees."""
from __future__ import annotations

import numpy as np


def wrap_deg(angle_deg):
    """Wrap angles to (-180, 180] degrees.

    Examples
    --------
    >>> wrap_deg(np.array([190.0, -190.0, 180.0]))
    array([-170.,  170.,  180.])
    """
    a = np.mod(np.asarray(angle_deg, dtype=float) + 180.0, 360.0) - 180.0
    return np.where(a == -180.0, 180.0, a)


def fit_errors(measured, fitted, weights=None) -> dict:
    """Magnitude error (dB) and phase error (degrees) of a fit, max and RMS.

    The phase error is taken from the ratio ``fitted / measured``, so a
    measured phase written as -190 degrees and a fitted +170 degrees agree.

    Parameters
    ----------
    measured, fitted : array_like of complex
        Responses at the same frequencies.
    weights : array_like, optional
        Points with weight 0 (e.g. zero coherence) are left out.

    Returns
    -------
    dict
        ``max_db``, ``rms_db``, ``max_deg``, ``rms_deg`` and ``points``.

    Examples
    --------
    >>> e = fit_errors(np.array([1.0, 1.0j]), np.array([1.0, 1.0j]) * 10 ** (0.5 / 20))
    >>> round(e["max_db"], 6), round(e["max_deg"], 6)
    (0.5, 0.0)
    """
    measured = np.asarray(measured, dtype=complex)
    fitted = np.asarray(fitted, dtype=complex)
    keep = np.ones(measured.shape, bool) if weights is None else np.asarray(weights) > 0
    ratio = fitted[keep] / measured[keep]
    db = 20.0 * np.log10(np.abs(ratio))
    deg = np.rad2deg(np.angle(ratio))
    return {"max_db": float(np.max(np.abs(db))), "rms_db": float(np.sqrt(np.mean(db ** 2))),
            "max_deg": float(np.max(np.abs(deg))), "rms_deg": float(np.sqrt(np.mean(deg ** 2))),
            "points": int(keep.sum())}
