"""Frequency response and pole tables, for transfer functions and state space alike."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PoleInfo:
    """One pole (or conjugate pair) as natural frequency and damping ratio."""

    pole: complex
    frequency_hz: float
    damping_ratio: float


def pole_table(poles) -> list[PoleInfo]:
    """Poles as (natural frequency in Hz, damping ratio), one entry per conjugate pair.

    Examples
    --------
    >>> t = pole_table([-1.0 + 10.0j, -1.0 - 10.0j, -5.0])
    >>> [round(p.damping_ratio, 4) for p in t]
    [1.0, 0.0995]
    """
    out = []
    for p in np.asarray(poles, dtype=complex):
        if p.imag < 0:
            continue
        wn = abs(p)
        zeta = -p.real / wn if wn > 0 else 1.0
        out.append(PoleInfo(complex(p), float(wn / (2 * np.pi)), float(zeta)))
    return sorted(out, key=lambda q: (q.frequency_hz, q.damping_ratio))


def frequency_response(system, f_hz) -> np.ndarray:
    """Complex response at ``f_hz``: shape ``(len(f),)`` for a SISO transfer function,
    ``(len(f), outputs, inputs)`` for a state-space system."""
    return system.freqresp(np.asarray(f_hz, dtype=float))


def bode(h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Magnitude and unwrapped phase (degrees) of a complex response along its first axis."""
    h = np.asarray(h, dtype=complex)
    return np.abs(h), np.degrees(np.unwrap(np.angle(h), axis=0))


def relative_error(a, b) -> float:
    """Largest ``|a - b| / |b|`` (elementwise), for comparing responses."""
    a, b = np.asarray(a), np.asarray(b)
    scale = np.maximum(np.abs(b), 1e-300)
    return float(np.max(np.abs(a - b) / scale)) if a.size else 0.0
