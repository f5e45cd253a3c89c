"""Imbalance response: amplitude and phase over speed."""
from __future__ import annotations

import numpy as np

from .base import new_figure

#: below this fraction of a curve's largest amplitude the phase is not drawn: at 0 rpm the
#: imbalance force is zero and so is the response, whose angle is then arbitrary (a
#: y probe read 0 deg there and -90 deg one step later: a jump that is not the rotor's)
PHASE_FLOOR = 1e-9


def masked_phase_deg(reading) -> np.ndarray:
    """Unwrapped phase (deg) of one complex reading over speed, NaN where its amplitude is
    below :data:`PHASE_FLOOR` of its largest (there the phase is undefined)."""
    r = np.asarray(reading)
    a = np.abs(r)
    out = np.full(r.shape, np.nan)
    top = np.nanmax(a) if a.size else 0.0
    ok = np.isfinite(a) & (a > PHASE_FLOOR * top) if top > 0 else np.zeros(r.shape, bool)
    # unwrapped: a phase that turns through a resonance reads as one curve (the refined
    # speeds round each peak keep every step below 180 deg)
    out[ok] = np.rad2deg(np.unwrap(np.angle(r[ok])))
    return out


def _styles(probes):
    """A colour per station and a line style per direction, so that a probe pair in x and y
    on an isotropic rotor (the same curve twice) shows as two lines: x a wide pale solid
    line, y a thin dashed one drawn over it."""
    import matplotlib
    palette = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    stations = {}
    out = []
    for p in probes:
        # a station probe has no x: "px"/"py" (or "disk_x"/"disk_y") name one station
        key = p.x if p.x is not None else (p.name[:-1] if p.name[-1:].lower() in ("x", "y") else p.name)
        color = palette[stations.setdefault(key, len(stations)) % len(palette)]
        y = p.direction.endswith("y")
        out.append(dict(color=color, ls="--", lw=1.3) if y else dict(color=color, ls="-", lw=3.2, alpha=0.45))
    return out


def plot_sweep(result):
    fig, (ax_a, ax_p) = new_figure(2, 1, figsize=(7, 6), sharex=True)
    s = result.speed_rpm
    for p, r, st in zip(result.probes, result.readings.T, _styles(result.probes)):
        ax_a.semilogy(s, np.maximum(np.abs(r), 1e-30), label=p.name, **st)
        ax_p.plot(s, masked_phase_deg(r), label=p.name, **st)
    if result.node_x.size:
        major = np.max(result.major_semi_axis, axis=1)
        ax_a.semilogy(s, np.maximum(major, 1e-30), "k:", label="largest orbit major semi-axis (0-peak)")
    peak = max([np.nanmax(np.abs(r)) for r in result.readings.T] + [1e-30])
    if result.node_x.size:
        peak = max(peak, float(np.nanmax(result.major_semi_axis)))
    ax_a.set_ylim(peak * 1e-4, peak * 2)   # four decades: a zero-speed zero would squash the rest
    ax_a.set_ylabel("amplitude (m, 0-peak)")
    ax_p.set_ylabel("phase (deg, unwrapped)")
    ax_p.set_xlabel("speed (rpm)")
    ax_a.legend(fontsize=8)
    ax_a.grid(alpha=0.3, which="both")
    ax_p.grid(alpha=0.3)
    avc = getattr(result, "avc_label", "")
    ax_a.set_title(f"{result.rig_name}: imbalance response" + (f"\n{avc}" if avc else ""), fontsize=10)
    fig.tight_layout()
    return fig
