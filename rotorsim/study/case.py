"""One case of a study: the base rig with the case's values set, built once, every compute run on it.

Runs in a worker (a process of the pool, a Dask worker), so everything it needs
arrives in a :class:`CaseContext` (plain data, pickled once per batch) and it
returns plain rows.  A case that fails is a row too: its ``status`` says why (the
rig's refusal of a value, a singular solve) and its results are empty.

Columns (``analysis.STATION.quantity_unit``; a second compute of the same analysis
is ``sweep_2.``...):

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

import traceback
import threading
import warnings
from dataclasses import dataclass

import numpy as np

from ..columns import slug
from ..errors import InputError


@dataclass(frozen=True)
class CaseContext:
    """What every case of a study shares: the base rig's parsed mapping and the computes."""

    base: dict
    source: str
    compute: tuple     # spec.Compute


_WARNINGS_LOCK = threading.Lock()
# the plant of this process's last case: the next case with the same rotor (a controller
# or actuator varied) takes its structure and reduced rotors (plant.build's ``reuse``)
_LAST_PLANT: dict = {}

def prefixes(compute) -> list[str]:
    """Column prefix of each compute: its analysis, numbered from the second of a kind."""
    seen, out = {}, []
    for c in compute:
        seen[c.analysis] = seen.get(c.analysis, 0) + 1
        out.append(c.analysis if seen[c.analysis] == 1 else f"{c.analysis}_{seen[c.analysis]}")
    return out


def speeds(c) -> np.ndarray:
    return np.linspace(float(c.params["from_rpm"]), float(c.params["to_rpm"]), int(c.params["points"]))


def stability_band_hz(c) -> float:
    """The least-damped search band: given, or the command line's rule (10 x the top speed, >= 1 kHz)."""
    given = c.params.get("max_frequency_hz")
    return float(given) if given is not None else max(1000.0, 10 * float(c.params["to_rpm"]) / 60)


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


def judged_elsewhere(c, compute) -> bool:
    """A sweep whose speeds a stability compute of the same loop covers: that compute is
    the verdict, and the sweep's own advisory check (13 reduced-model eigen solutions)
    would repeat it."""
    lo, hi = float(c.params["from_rpm"]), float(c.params["to_rpm"])
    return any(o.analysis == "stability" and o.params["avc"] == c.params["avc"] and
               float(o.params["from_rpm"]) <= lo and float(o.params["to_rpm"]) >= hi for o in compute)


def compute_on(plant, c, prefix: str, judged: bool = False) -> dict:
    """One compute's result columns for a built plant (the single-run analysis, unchanged;
    ``judged``: a sweep's stability is judged by another compute of the case)."""
    import rotorsim
    p = c.params
    if c.analysis == "sweep":
        return _sweep_columns(prefix, rotorsim.sweep(plant, speeds(c), at=p["at"], avc=p["avc"],
                                                     check_stability=not judged))
    if c.analysis == "stability":
        return _stability_columns(prefix, rotorsim.stability(plant, speeds(c), avc=p["avc"], n_modes=p["modes"],
                                                             max_frequency_hz=stability_band_hz(c)))
    if c.analysis == "runup":
        return _runup_columns(prefix, rotorsim.runup(plant, float(p["from_rpm"]), float(p["to_rpm"]),
                                                     float(p["duration_s"]), avc=p["avc"], n_modes=p["modes"]))
    if c.analysis == "modes":
        return _modes_columns(prefix, rotorsim.modes(plant, float(p["speed_rpm"]), count=p["count"]), p["count"])
    if c.analysis == "margins":
        rpm = [float(p["speed_rpm"])] if p["speed_rpm"] is not None else speeds(c)
        return _margins_columns(prefix, rotorsim.margins(plant, rpm, freq_hz=np.geomspace(p["from_hz"], p["to_hz"],
                                                                                         p["freq_points"]),
                                                         delay_s=float(p["delay_s"])))
    raise ValueError(c.analysis)


def run_case(context: CaseContext, index: int, values: dict) -> dict:
    """The row of one case: ``case``, its values, its results, ``status`` and ``warnings``."""
    import rotorsim
    from ..rig import rig_from_dict
    row = {"case": index, **values}
    caught = []
    try:
        # warnings' filters and records are process-wide: cases on threads of one process
        # (an in-process Dask cluster) take turns, so each row gets its own warnings
        with _WARNINGS_LOCK, warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            plant = rotorsim.build(rig_from_dict(context.base, context.source, overrides=values),
                                   reuse=_LAST_PLANT.get("plant"))
            _LAST_PLANT["plant"] = plant
            for c, prefix in zip(context.compute, prefixes(context.compute)):
                judged = c.analysis == "sweep" and judged_elsewhere(c, context.compute)
                row.update(compute_on(plant, c, prefix, judged))
        row["status"] = "ok"
    except InputError as err:
        row["status"] = "refused: " + "; ".join(p.message() for p in err.problems)
    except (MemoryError, KeyboardInterrupt):
        raise
    except Exception as err:   # a singular solve, an eigen failure: this case's, not the study's
        last = traceback.extract_tb(err.__traceback__)[-1]
        row["status"] = f"failed: {type(err).__name__}: {err} (at {last.name})"
    row["warnings"] = "; ".join(dict.fromkeys(str(w.message) for w in caught))
    return row


def run_batch(context: CaseContext, batch: list) -> list[dict]:
    """Rows of a batch of ``(index, values)`` cases, in order (the unit of work sent to a worker)."""
    from ..threads import blas_limited
    with blas_limited():
        return [run_case(context, i, v) for i, v in batch]
