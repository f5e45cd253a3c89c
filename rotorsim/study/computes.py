"""What a study can compute, declared once per analysis: keys, run, result columns, work.

A :class:`StudyCompute` is everything the study layer knows of one analysis: the keys of its
``compute`` entry (with defaults, ``None`` = required), how it runs on a case's plant, the
columns it adds to the case's row, and the estimate of its work for the budget.  The spec
reader, the case runner and the study budget read :data:`COMPUTES`; the analysis itself is
declared in :mod:`rotorsim.registry` under the same name (``tests/test_registry.py``).

Columns (``analysis.STATION.quantity_unit``; a second compute of the same analysis is
``sweep_2.``...):

* sweep: ``sweep.S.peak_amplitude_m``, ``sweep.S.peak_speed_rpm``,
  ``sweep.S.amplification_factor`` (half-power, of the highest peak) per station S (the
  rig's sensors, then ``x_X_x``/``x_X_y`` per ``at`` position);
* stability: ``stability.least_damping_ratio``, ``stability.least_damped_speed_rpm``,
  ``stability.least_damped_frequency_hz``, ``stability.stable``,
  ``stability.unstable_ranges_rpm``;
* runup: ``runup.S.peak_envelope_m``, ``runup.S.peak_speed_rpm`` per station;
* modes: ``modes.N.frequency_hz``, ``modes.N.damping_ratio`` for N = 1..count;
* margins (the worst over every loop and speed, :func:`_margins_columns`):
  ``margins.sensitivity_peak`` (with ``_hz``, ``_speed_rpm``), ``margins.sensitivity_zone``,
  ``margins.loop_sensitivity_peak``, ``margins.gain_margin_db``, ``margins.phase_margin_deg``,
  ``margins.delay_margin_s`` (each with ``_speed_rpm``; empty when no loop crosses: infinite).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .. import budget
from ..columns import slug
from ..errors import MISSING
from ..registry import analysis
from ..rig.validate import join

MAX_CASES = 10_000_000   # before any budget: an expanded list of cases is held in memory


def speeds_of(p: dict) -> np.ndarray:
    """The speed grid of a compute's ``from_rpm``/``to_rpm``/``points``."""
    return np.linspace(float(p["from_rpm"]), float(p["to_rpm"]), int(p["points"]))


def band_of(p: dict) -> float:
    """The least-damped search band: given, or the command line's rule (10 x the top speed, >= 1 kHz)."""
    given = p.get("max_frequency_hz")
    return float(given) if given is not None else max(1000.0, 10 * float(p["to_rpm"]) / 60)


def _sweep_columns(prefix, result) -> dict:
    out = {}
    for i, (probe, r) in enumerate(zip(result.probes, result.readings.T)):
        amp = np.abs(r)
        k = int(np.argmax(amp))
        out[f"{prefix}.{slug(probe.name)}.peak_amplitude_m"] = float(amp[k])
        out[f"{prefix}.{slug(probe.name)}.peak_speed_rpm"] = float(result.speed_rpm[k])
        out[f"{prefix}.{slug(probe.name)}.amplification_factor"] = highest_peak_af(result.peaks_of(i))
    return out


def highest_peak_af(peaks) -> float | None:
    """The half-power amplification factor of a curve's highest peak (analysis/peaks.py);
    None (an empty cell, never NaN) when the curve has no peak inside the range or does not
    fall to 0.707 of it on both sides."""
    if not peaks:
        return None
    af = max(peaks, key=lambda p: p.amplitude).amplification_factor
    return None if af is None else float(af)


def _stability_columns(prefix, result) -> dict:
    k = int(np.argmin(result.damping_ratio))
    return {f"{prefix}.least_damping_ratio": float(result.damping_ratio[k]),
            f"{prefix}.least_damped_speed_rpm": float(result.speed_rpm[k]),
            f"{prefix}.least_damped_frequency_hz": float(result.frequency_hz[k]),
            f"{prefix}.stable": bool(result.stable),
            f"{prefix}.unstable_ranges_rpm": [[float(a), float(b)] for a, b in result.unstable_ranges]}


def _runup_columns(prefix, result) -> dict:
    out = {}
    for name, e in zip(result.names, result.envelope_m.T):
        k = int(np.argmax(e))
        out[f"{prefix}.{slug(name)}.peak_envelope_m"] = float(e[k])
        out[f"{prefix}.{slug(name)}.peak_speed_rpm"] = float(result.speed_rpm[k])
    return out


def _modes_columns(prefix, result, count) -> dict:
    out = {}
    for n in range(count):     # a rotor with fewer modes leaves the rest empty, never NaN
        have = n < result.frequency_hz.size
        out[f"{prefix}.{n + 1}.frequency_hz"] = float(result.frequency_hz[n]) if have else None
        out[f"{prefix}.{n + 1}.damping_ratio"] = float(result.damping_ratio[n]) if have else None
    return out


def _margins_columns(prefix, result) -> dict:
    """The worst margins over every loop and speed of a :class:`~rotorsim.analysis.margins.MarginsResult`.

    ``sensitivity_peak``: the largest peak over speed of the largest singular value of
    the input sensitivity S (the MIMO peak; for one loop, max |S|), where and at which
    speed, and its ISO 14839-3 zone; ``loop_sensitivity_peak``: the largest peak of any
    one loop's |S_i| (<= the MIMO peak: a diagonal entry is bounded by sigma_max).
    ``gain_margin_db``: the smallest |gain margin| (the gain change, up or down, that
    destabilises: a negative margin of ``rotorsim margins`` is a decrease);
    ``phase_margin_deg`` and ``delay_margin_s``: the smallest.  A margin no loop has at
    any speed (no crossover) is infinite: the column is empty (None), as in
    ``rotorsim margins --json``, and a constraint on it is met (spec.constraint_number).
    """
    from ..analysis.margins import zone
    s = result.speed_rpm
    k = int(np.argmax(result.sensitivity_peak_mimo))
    peak = float(result.sensitivity_peak_mimo[k])
    out = {f"{prefix}.sensitivity_peak": peak,
           f"{prefix}.sensitivity_peak_hz": float(result.sensitivity_peak_mimo_hz[k]),
           f"{prefix}.sensitivity_peak_speed_rpm": float(s[k]),
           f"{prefix}.sensitivity_zone": zone(peak),
           f"{prefix}.loop_sensitivity_peak": max((float(np.max(lp.sensitivity_peak)) for lp in result.loops),
                                                  default=None)}
    for column, values in (("gain_margin", [np.abs(lp.gain_margin_db) for lp in result.loops]),
                           ("phase_margin", [lp.phase_margin_deg for lp in result.loops]),
                           ("delay_margin", [lp.delay_margin_s for lp in result.loops])):
        unit = {"gain_margin": "db", "phase_margin": "deg", "delay_margin": "s"}[column]
        values = np.reshape(values, (-1, s.size))          # (loop, speed); no crossing is inf
        worst, at = None, None
        if np.any(np.isfinite(values)):
            _, j = np.unravel_index(np.argmin(values), values.shape)
            worst, at = float(np.min(values)), float(s[j])
        out[f"{prefix}.{column}_{unit}"], out[f"{prefix}.{column}_speed_rpm"] = worst, at
    return out


def _station_names(prefix, plant, at, quantities):
    from ..analysis.sweep import response_probes
    return [f"{prefix}.{slug(probe.name)}.{q}" for probe in response_probes(plant, at) for q in quantities]


_STABILITY = ("least_damping_ratio", "least_damped_speed_rpm", "least_damped_frequency_hz", "stable",
              "unstable_ranges_rpm")
_MARGINS = ("sensitivity_peak", "sensitivity_peak_hz", "sensitivity_peak_speed_rpm", "sensitivity_zone",
            "loop_sensitivity_peak", "gain_margin_db", "gain_margin_speed_rpm", "phase_margin_deg",
            "phase_margin_speed_rpm", "delay_margin_s", "delay_margin_speed_rpm")


def _sweep_names(plant, p, prefix):
    return _station_names(prefix, plant, p["at"], ("peak_amplitude_m", "peak_speed_rpm", "amplification_factor"))


def _runup_names(plant, p, prefix):
    at = () if plant.sensors else plant.imbalance_positions   # no sensor: the imbalance positions
    return _station_names(prefix, plant, at, ("peak_envelope_m", "peak_speed_rpm"))


def _modes_names(plant, p, prefix):
    return [f"{prefix}.{n + 1}.{q}" for n in range(p["count"]) for q in ("frequency_hz", "damping_ratio")]


def _sweep(plant, p, judged):
    run = analysis("sweep").load()
    return run(plant, speeds_of(p), at=p["at"], avc=p["avc"], check_stability=not judged)


def _stability(plant, p, judged):
    run = analysis("stability").load()
    return run(plant, speeds_of(p), avc=p["avc"], n_modes=p["modes"], max_frequency_hz=band_of(p))


def _runup(plant, p, judged):
    run = analysis("runup").load()
    return run(plant, float(p["from_rpm"]), float(p["to_rpm"]), float(p["duration_s"]), avc=p["avc"],
               n_modes=p["modes"])


def _modes(plant, p, judged):
    return analysis("modes").load()(plant, float(p["speed_rpm"]), count=p["count"])


def _margins(plant, p, judged):
    rpm = [float(p["speed_rpm"])] if p["speed_rpm"] is not None else speeds_of(p)
    run = analysis("margins").load()
    return run(plant, rpm, freq_hz=np.geomspace(p["from_hz"], p["to_hz"], p["freq_points"]),
               delay_s=float(p["delay_s"]))


def _margins_estimate(plant, p):
    from ..analysis.margins import margins_estimate    # the one rotorsim.margins checks itself
    n = 1 if p["speed_rpm"] is not None else p["points"]
    return margins_estimate(plant, n, p["freq_points"])


def _margins_entry(ck, entry: dict, path: str) -> dict | None:
    """``{analysis: margins, speed_rpm: S}`` or ``from_rpm/to_rpm/points``, and the frequency grid."""
    ck.keys(entry, path, ("analysis", *MARGINS_KEYS))
    before = len(ck.problems)
    ranged = [k for k in ("from_rpm", "to_rpm", "points") if k in entry]
    params = {"speed_rpm": None, "from_rpm": None, "to_rpm": None, "points": None}
    if "speed_rpm" in entry and ranged:
        ck.add(join(path, ranged[0]), entry[ranged[0]], "no speed range beside speed_rpm (one speed, or "
               "from_rpm/to_rpm/points without speed_rpm)")
    elif "speed_rpm" in entry:
        params["speed_rpm"] = ck.number(entry, "speed_rpm", path, ge=0.0)
    elif not ranged:
        ck.add(join(path, "speed_rpm"), MISSING, "a speed >= 0 rpm, or the range from_rpm/to_rpm/points")
    else:
        params["from_rpm"] = ck.number(entry, "from_rpm", path, ge=0.0)
        params["to_rpm"] = ck.number(entry, "to_rpm", path, ge=0.0)
        params["points"] = ck.integer(entry, "points", path, ge=2, le=MAX_CASES)
        if None not in (params["from_rpm"], params["to_rpm"]) and not params["to_rpm"] > params["from_rpm"]:
            ck.add(join(path, "to_rpm"), params["to_rpm"], f"a speed above from_rpm ({params['from_rpm']:g})")
    params["from_hz"] = ck.number(entry, "from_hz", path, default=1.0, gt=0.0, le=budget.MAX_FREQUENCY_HZ)
    params["to_hz"] = ck.number(entry, "to_hz", path, default=1.0e4, gt=0.0, le=budget.MAX_FREQUENCY_HZ)
    params["freq_points"] = ck.integer(entry, "freq_points", path, default=401, ge=3, le=MAX_CASES)
    params["delay_s"] = ck.number(entry, "delay_s", path, default=0.0, ge=0.0)
    if None not in (params["from_hz"], params["to_hz"]) and not params["to_hz"] > params["from_hz"]:
        ck.add(join(path, "to_hz"), params["to_hz"], f"a frequency above from_hz ({params['from_hz']:g})")
    return None if len(ck.problems) > before else params


@dataclass(frozen=True)
class StudyCompute:
    """One analysis as a study computes it.

    ``keys``: the compute entry's keys and defaults (``None``: required); ``run(plant, params,
    judged)`` the analysis's result; ``columns(prefix, result, params)`` the row's columns;
    ``estimate(plant, params)`` its :class:`rotorsim.budget.Estimate`; ``column_names(plant,
    params, prefix)`` the columns it will write (checked against real rows by
    tests/test_study_names.py), for refusing a ``best`` that names none; ``parse`` a reader of its
    own for entries the generic one cannot read (margins: one speed or a range), or None.
    """

    name: str
    keys: dict
    run: Callable
    columns: Callable
    estimate: Callable
    column_names: Callable
    parse: Callable | None = None


# the margins entry is read by spec._margins_compute (one speed or a range, then the grid)
MARGINS_KEYS = {"speed_rpm": "or the range", "from_rpm": "or speed_rpm", "to_rpm": "or speed_rpm",
                "points": "or speed_rpm", "from_hz": 1.0, "to_hz": 1.0e4, "freq_points": 401, "delay_s": 0.0}

COMPUTES = {c.name: c for c in (
    StudyCompute("sweep", {"from_rpm": None, "to_rpm": None, "points": None, "avc": "default", "at": ()},
                 _sweep, lambda prefix, r, p: _sweep_columns(prefix, r),
                 lambda plant, p: budget.sweep_estimate(plant, p["points"], len(p["at"])), _sweep_names),
    StudyCompute("stability", {"from_rpm": None, "to_rpm": None, "points": None, "avc": "default",
                               "modes": "default", "max_frequency_hz": "default"},
                 _stability, lambda prefix, r, p: _stability_columns(prefix, r),
                 lambda plant, p: budget.stability_estimate(plant, p["points"], p["modes"]),
                 lambda plant, p, prefix: [f"{prefix}.{q}" for q in _STABILITY]),
    StudyCompute("runup", {"from_rpm": None, "to_rpm": None, "duration_s": None, "avc": "default", "modes": 20},
                 _runup, lambda prefix, r, p: _runup_columns(prefix, r),
                 lambda plant, p: budget.runup_estimate(plant, p["from_rpm"], p["to_rpm"], p["duration_s"],
                                                        p["modes"]), _runup_names),
    StudyCompute("modes", {"speed_rpm": None, "count": 6},
                 _modes, lambda prefix, r, p: _modes_columns(prefix, r, p["count"]),
                 lambda plant, p: budget.campbell_estimate(plant, 1, p["count"]), _modes_names),
    StudyCompute("margins", MARGINS_KEYS, _margins, lambda prefix, r, p: _margins_columns(prefix, r),
                 _margins_estimate, lambda plant, p, prefix: [f"{prefix}.{q}" for q in _MARGINS],
                 parse=_margins_entry),
)}
