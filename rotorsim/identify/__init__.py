"""Identify actuator transfer functions from measured frequency responses.

The step the seed paper takes for its hydraulic block (Eqs. 63-67, Figs.
14-15): read a measured frequency response, scale the voltage ratio by the
transducer sensitivities, fit a low-order stable transfer function, and write
it with ascending coefficients for a rig file.

Modules, one concept each:

- :mod:`.measurement` -- the measurement CSV (columns, checks, errors).
- :mod:`.sensitivity` -- scale factors from probe and gauge sensitivities.
- :mod:`.rational` -- ascending-coefficient transfer functions, frequency scaled.
- :mod:`.fit` -- Levy start, Sanathanan-Koerner iterations, pole reflection.
- :mod:`.report` -- fit error in dB and degrees.
- :mod:`.snippet` -- the rig-file YAML snippet.
- :mod:`.plot` -- measured against fitted magnitude and phase.
- :mod:`.result` -- :func:`identify` and :class:`IdentifyResult`.

Examples
--------
>>> import numpy as np
>>> from rotorsim.identify import fit_transfer_function
>>> f = np.logspace(1, 4, 100)
>>> h = 1 / (1 + 2j * np.pi * f / 5000)
>>> model, info = fit_transfer_function(f, h, 0, 1)
>>> round(1 / model.den[1])
5000
"""
from .fit import FitInfo, fit_transfer_function
from .measurement import Measurement, parse_measurement, read_measurement
from .rational import Rational, mode_table, reflect_unstable
from .report import fit_errors
from .result import IdentifyResult, identify
from .sensitivity import (Scaling, impedance_scale_factors, ratio_scale, read_sensitivities,
                          resolve_scaling, sidecar_path)
from .snippet import rig_snippet, yaml_float

__all__ = [
    "FitInfo", "IdentifyResult", "Measurement", "Rational", "Scaling", "fit_errors",
    "fit_transfer_function", "identify", "impedance_scale_factors", "mode_table",
    "parse_measurement", "ratio_scale", "read_measurement", "read_sensitivities",
    "reflect_unstable", "resolve_scaling", "rig_snippet", "sidecar_path", "yaml_float",
]
