"""Closed-loop Campbell: pole frequency and damping over speed, rotor modes shaded by
how well the probes see them."""
from __future__ import annotations

from .base import new_figure

#: lines after the 20 colours of tab20 are used up: a style per round of colours, so no two
#: rotor tracks look alike (tab20's dark/light pairs match a mode's forward/backward pair,
#: which the tracker numbers consecutively)
_ROUND_STYLES = ("-", "-.", ":", (0, (5, 1, 1, 1, 1, 1)))
#: the other poles: one colour per kind, dashed and thin, behind the rotor modes
_OTHER_COLORS = {"controller": "0.25", "actuator": "tab:gray", "sensor": "tab:brown"}


def rotor_track_style(k: int) -> dict:
    """Colour and line style of the ``k``-th rotor track (0-based): distinct for k < 80."""
    import matplotlib
    colors = matplotlib.colormaps["tab20"].colors
    return {"color": colors[k % len(colors)],
            "ls": _ROUND_STYLES[(k // len(colors)) % len(_ROUND_STYLES)]}


def rotor_legend_label(track) -> str:
    """"rotor mode 3: 92->94 Hz": the number is the order of the starting frequency, the
    range lets the reader find the curve."""
    f = track.frequency_hz
    return f"{track.label}: {f[0]:.0f}->{f[-1]:.0f} Hz"


def plot_closed_loop_campbell(result):
    fig, (ax_f, ax_z) = new_figure(2, 1, figsize=(10, 7), sharex=True)
    named = set()
    sc = None
    n_rotor = 0
    for tr in result.tracks:
        if tr.part == "rotor":
            style = dict(lw=1.4, alpha=1.0, **rotor_track_style(n_rotor))
            label = rotor_legend_label(tr)
            n_rotor += 1
        else:
            kind = tr.part.split()[0]     # one legend entry per kind of other pole
            style = dict(lw=0.8, ls="--", alpha=0.6, color=_OTHER_COLORS.get(kind, "tab:olive"))
            label = kind if kind not in named else "_nolegend_"
            named.add(kind)
        ax_f.plot(tr.speed_rpm, tr.frequency_hz, **style, label=label)
        ax_z.plot(tr.speed_rpm, tr.damping_ratio, **style)
        if tr.part == "rotor":
            sc = ax_f.scatter(tr.speed_rpm, tr.frequency_hz, c=tr.observability, cmap="viridis", vmin=0, vmax=1,
                              s=10, zorder=3)
    if sc is not None:
        fig.colorbar(sc, ax=ax_f, label="observability (rotor modes)")
    if result.tracks:
        _mark_least_damped(ax_z, result)
    ax_f.set_ylabel("frequency (Hz)")
    ax_z.set_ylabel("damping ratio (symlog: linear within +-0.001)")
    ax_z.set_yscale("symlog", linthresh=1e-3)
    ax_z.axhline(0, color="tab:red", lw=0.8)
    ax_z.set_xlabel("speed (rpm)")
    for ax in (ax_f, ax_z):
        ax.grid(alpha=0.3)
    # outside the axes: 14 rotor modes' entries over the curves hid the highest ones
    ax_f.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.25, 1.02), framealpha=0.8)
    ax_f.set_title(f"{result.rig_name}: closed-loop Campbell ({result.timing})", fontsize=9)
    fig.tight_layout()
    return fig


def _mark_least_damped(ax, result):
    """Circle the least-damped pole and write its value: on a symlog axis 0.00066 sits
    between ticks and cannot be read off."""
    t, k = result.least_damped()
    x, z = t.speed_rpm[k], t.damping_ratio[k]
    ax.plot([x], [z], "o", ms=9, mfc="none", mec="tab:red", mew=1.5, zorder=4)
    ax.annotate(f"least damped: {t.label}\nzeta = {z:.2g} at {x:g} rpm, {t.frequency_hz[k]:.0f} Hz",
                (x, z), xytext=(0.5, 0.06), textcoords="axes fraction", ha="center", fontsize=8,
                color="tab:red", arrowprops=dict(arrowstyle="->", color="tab:red", lw=0.8),
                bbox=dict(boxstyle="round", fc="white", ec="tab:red", alpha=0.85))
