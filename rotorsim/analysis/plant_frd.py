"""The plant's exact frequency response in an export's ports: the FRD export and the reduced
model's error.

``rotorsim plant`` writes a state space; python-control and MATLAB turn a large one into
polynomials (``stability_margins``, ``tf``) that overflow, and evaluate its response one
dense solve per frequency.  The FRD (frequency-response data) export is the response
itself, from the band solve of the full model (:mod:`rotorsim.plant.frequency`, the one
``frf`` uses): every output per every input of the export at each frequency, in the array
layout of ``control.frd(response, omega)``.

The imbalance inputs of an export are two real force patterns (``imbalance.re`` = Re F,
``imbalance.im`` = -Im F, :mod:`rotorsim.analysis.linearize`).  The band solve takes the
complex pattern ``F``; a real system has ``H(-i w) = conj H(i w)``, so with
``a = H(i w) F`` and ``b = H(-i w) F``:

    H(i w) Re F = (a + conj b) / 2,     H(i w) Im F = (a - conj b) / (2 i).

The reduction error of a reduced export is ``max`` over every input/output channel of
``max_f |H_red - H| / max_f |H|`` (the error relative to the channel's largest response,
so that an antiresonance's near-zero does not divide), over a log grid from ``band/1000``
to the model's band with every lightly damped reduced pole seeded
(:func:`rotorsim.analysis.crossovers.seed_frequencies`).
"""
from __future__ import annotations

import io

import numpy as np

from ..plant.frequency import frequency_response
from .crossovers import seed_frequencies

ERROR_POINTS = 400


def exact_response(plant, speed_rpm: float, freq_hz, inputs, outputs) -> np.ndarray:
    """``(n_freq, n_outputs, n_inputs)`` of the full model (loop as ``plant`` says) in an export's ports."""
    f = np.atleast_1d(np.asarray(freq_hz, float))
    ports = [n for n in inputs if n not in ("imbalance.re", "imbalance.im")]
    out = np.zeros((f.size, len(outputs), len(inputs)), complex)
    if ports:
        H = frequency_response(plant, speed_rpm, f, ports, outputs)
        for k, n in enumerate(ports):
            out[:, :, list(inputs).index(n)] = H[:, :, k]
    if len(ports) < len(inputs):
        a = frequency_response(plant, speed_rpm, f, ["imbalance"], outputs)[:, :, 0]
        b = np.conj(frequency_response(plant, speed_rpm, -f, ["imbalance"], outputs)[:, :, 0])
        for k, n in enumerate(inputs):
            if n == "imbalance.re":
                out[:, :, k] = (a + b) / 2
            elif n == "imbalance.im":            # the pattern -Im F
                out[:, :, k] = -(a - b) / 2j
    return out


def reduction_error(lin, plant, band_hz: float) -> float:
    """The reduced export ``lin``'s error against the full model over the band (module docstring)."""
    f = np.union1d(np.geomspace(band_hz / 1000, band_hz, ERROR_POINTS),
                   seed_frequencies(lin.poles(), band_hz / 1000, band_hz))
    ref = exact_response(plant, lin.speed_rpm, f, lin.input_names, lin.output_names)
    got = lin.response(f)
    scale = np.max(np.abs(ref), axis=0)
    err = np.max(np.abs(got - ref), axis=0)
    nonzero = scale > 0
    worst = np.max(err[nonzero] / scale[nonzero]) if np.any(nonzero) else 0.0
    # a channel the full model has at exactly zero (a command in open loop) must be zero too
    return float(max(worst, np.max(err[~nonzero], initial=0.0) / max(np.max(scale), 1e-300)))


def frd_npz_bytes(lin, plant, freq_hz) -> bytes:
    """``plant_frd.npz``: ``omega`` (rad/s), ``freq_hz``, ``response`` (n_out, n_in, n_freq)
    complex as ``control.frd(response, omega)`` reads it, the port names (rotorsim's and
    python-control's), ``speed_rpm`` and ``loop``."""
    from .linearize import control_names
    f = np.asarray(freq_hz, float)
    H = np.moveaxis(exact_response(plant, lin.speed_rpm, f, lin.input_names, lin.output_names), 0, -1)
    buf = io.BytesIO()
    np.savez(buf, omega=2 * np.pi * f, freq_hz=f, response=H, inputs=np.array(lin.input_names, dtype=str),
             outputs=np.array(lin.output_names, dtype=str),
             control_inputs=np.array(control_names(lin.input_names), dtype=str),
             control_outputs=np.array(control_names(lin.output_names), dtype=str),
             speed_rpm=lin.speed_rpm, loop=lin.loop)
    return buf.getvalue()
