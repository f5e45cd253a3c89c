"""The rotor model drawn to scale in a side view: the figure of :class:`rotorsim.analysis.drawing.Drawing`.

Axial position along x, radius along y, both in m.  Shaft sections and disks are rectangles of
their true diameters and lengths; when the rotor is long and thin the radial direction is
stretched by ``drawing.vertical_scale`` (the axes' aspect, so the tick labels stay true metres)
and the title says so.  Bearings (spring and dashpot to ground, through their housing's mass
when they have one) and supports hang below the shaft; actuators (triangles) and sensors
(diamonds) stack above their station, each labelled with its name, type and direction.  Every
piece carries a ``gid`` (``section:0``, ``bearing:b1``, ``sensor:px``, ...), so tests and SVG
readers find it.
"""
from __future__ import annotations

import numpy as np

from .base import new_figure

SHAFT, BORE, DISK = "#9aa4ad", "white", "#4f6d8a"
BEARING_COLOURS = {"coefficients": "#1b7f3b", "constant": "#1b7f3b", "plain_journal": "#b35900"}
PLUGIN_BEARING = "#7b3fa0"
SENSOR, IMBALANCE, SUPPORT, HOUSING = "#1f5fbf", "#e67e22", "black", "#7f8c8d"


def plot_drawing(d):
    """The figure (matplotlib) of drawing ``d``."""
    from matplotlib.patches import Polygon, Rectangle

    f = d.vertical_scale
    r = d.max_diameter_m / 2.0
    x0, x1 = float(d.node_x_m[0]), float(d.node_x_m[-1])
    span = x1 - x0
    sym = 0.22 * r * f                      # a symbol's half-width along x (display-square with 0.22 r)
    fig, ax = new_figure(figsize=(11, 5))
    ax.set_aspect(f, adjustable="box")

    def radius_at(x):
        k = [s for s in d.sections if s["x0_m"] - 1e-12 <= x <= s["x1_m"] + 1e-12]
        return max(s["od_m"] for s in k) / 2.0

    for i, s in enumerate(d.sections):
        w, ro, ri = s["x1_m"] - s["x0_m"], s["od_m"] / 2, s["id_m"] / 2
        ax.add_patch(Rectangle((s["x0_m"], -ro), w, 2 * ro, facecolor=SHAFT, edgecolor="black", lw=0.8,
                               alpha=0.9, gid=f"section:{i}", zorder=2))
        if ri > 0:
            ax.add_patch(Rectangle((s["x0_m"], -ri), w, 2 * ri, facecolor=BORE, edgecolor="black", lw=0.5,
                                   ls=":", gid=f"bore:{i}", zorder=2.1))
    ax.plot([x0 - 0.02 * span, x1 + 0.02 * span], [0, 0], color="black", lw=0.6, ls="-.", zorder=5)
    for k in d.disks:
        if k["od_m"] is None:
            ax.plot([k["x_m"]], [0], "s", ms=12, color=DISK, gid=f"disk:{k['name']}", zorder=3)
        else:
            w = max(k["width_m"], 0.004 * span)
            ax.add_patch(Rectangle((k["x_m"] - w / 2, -k["od_m"] / 2), w, k["od_m"], facecolor=DISK,
                                   edgecolor="black", lw=0.8, alpha=0.9, gid=f"disk:{k['name']}", zorder=1.5))
        ax.text(k["x_m"], (k["od_m"] or 2 * r) / 2 + 0.05 * r, k["name"], ha="center", va="bottom",
                fontsize=8, color=DISK, zorder=6)

    housed = {h["bearing"]: h for h in d.housings}
    ground = -r * (2.6 if housed else 1.7)
    for b in d.bearings:
        x, top = b["x_m"], -radius_at(b["x_m"])
        colour = BEARING_COLOURS.get(b["type"], PLUGIN_BEARING)
        h = housed.get(b["name"])
        if h is None:
            _spring_damper(ax, x, top, ground, sym, colour, f"bearing:{b['name']}")
        else:
            box_top = top - 0.45 * (top - ground)
            box_bottom = box_top - 0.35 * r
            _spring_damper(ax, x, top, box_top, sym, colour, f"bearing:{b['name']}")
            ax.add_patch(Rectangle((x - 1.6 * sym, box_bottom), 3.2 * sym, box_top - box_bottom,
                                   facecolor=HOUSING, edgecolor="black", lw=0.8, gid=f"housing:{b['name']}",
                                   zorder=3))
            ax.text(x + 1.8 * sym, (box_top + box_bottom) / 2, f"housing {h['mass_kg']:.3g} kg",
                    fontsize=7, va="center", color="#444444")
            _spring_damper(ax, x, box_bottom, ground, sym, HOUSING, f"housing-mount:{b['name']}")
        _ground(ax, x, ground, sym)
        ax.text(x, ground - 0.28 * r, f"{b['name']}\n{b['type']}", ha="center", va="top", fontsize=7.5,
                color=colour)
    for i, p in enumerate(d.supports):
        x, top = p["x_m"], -radius_at(p["x_m"])
        tri = [(x, top), (x - 1.2 * sym, top - 0.7 * r), (x + 1.2 * sym, top - 0.7 * r)]
        ax.add_patch(Polygon(tri, closed=True, facecolor="white", edgecolor=SUPPORT, lw=1.2,
                             gid=f"support:{i}", zorder=3))
        _ground(ax, x, top - 0.7 * r, sym)
        ax.text(x, top - 0.98 * r, "support\nfixes " + ",".join(p["fix"]), ha="center", va="top",
                fontsize=7.5)

    top_of = _stations(ax, d, radius_at, r)
    for i, u in enumerate(d.imbalances):
        ax.plot([u["x_m"]], [0], "*", ms=13, color=IMBALANCE, mec="black", mew=0.6, gid=f"imbalance:{i}",
                zorder=7)
    if d.show_nodes:
        _nodes(ax, d, radius_at, max(top_of, r) + 0.25 * r, span)

    ax.set_xlabel("axial position x (m)")
    ax.set_ylabel("radius (m)" + ("" if f == 1 else f", stretched x{f:g}"))
    scale = "drawn to scale" if f == 1 else \
        f"radial direction stretched x{f:g} (tick labels in true m)"
    # the scale on its own line: a long rig name is cut in the middle of its line (plots.base)
    ax.set_title(f"{d.rig_name}: the model as built (rotorsim draw)\n{scale}", fontsize=10)
    ax.legend(handles=_legend(d), loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax.relim()
    ax.autoscale_view()
    lo, hi = ax.get_ylim()
    # room for the labels under the grounds and beside the top of the stacks
    ax.set_ylim(lo - 0.7 * r, hi + 0.3 * r)
    pad = max(0.06 * span, 2.2 * sym)
    ax.set_xlim(x0 - pad, x1 + pad)
    # an axes box of the drawing's own proportions (the aspect is fixed), 8 in wide
    (a, b), (c, e) = ax.get_xlim(), ax.get_ylim()
    fig.set_size_inches(11.5, float(np.clip(8.0 * (e - c) * f / (b - a) + 1.4, 3.2, 9.0)))
    ax.grid(alpha=0.25)
    fig.tight_layout()
    return fig


def _spring_damper(ax, x, top, bottom, sym, colour, gid):
    """A spring (left) and a dashpot (right) in parallel between heights ``top`` and ``bottom``."""
    h = top - bottom
    ys = np.linspace(top - 0.2 * h, bottom + 0.2 * h, 9)
    xs = x - sym + np.array([0, -1, 1, -1, 1, -1, 1, -1, 0]) * 0.45 * sym
    # the bearing's own marker: its centre line at its x (the stations' x is tested on it)
    ax.plot([x, x], [top, top], color=colour, gid=gid, marker="o", ms=3, zorder=4)
    ax.plot([x - sym, x + sym], [top, top], color=colour, lw=1.3)
    ax.plot([x - sym, x + sym], [bottom, bottom], color=colour, lw=1.3)
    ax.plot(np.r_[x - sym, xs, x - sym], np.r_[top, ys, bottom], color=colour, lw=1.1)
    cup_top, cup_bottom = top - 0.45 * h, bottom + 0.2 * h
    ax.plot([x + sym, x + sym], [bottom, cup_bottom], color=colour, lw=1.1)
    ax.plot([x + 0.55 * sym, x + 0.55 * sym, x + 1.45 * sym, x + 1.45 * sym],
            [cup_top, cup_bottom, cup_bottom, cup_top], color=colour, lw=1.1)
    ax.plot([x + sym, x + sym], [top, top - 0.55 * h], color=colour, lw=1.1)
    ax.plot([x + 0.7 * sym, x + 1.3 * sym], [top - 0.55 * h] * 2, color=colour, lw=2.0)


def _ground(ax, x, y, sym):
    ax.plot([x - 1.8 * sym, x + 1.8 * sym], [y, y], color="black", lw=1.2)
    for t in np.linspace(-1.6, 1.8, 7):
        ax.plot([x + t * sym, x + (t - 0.4) * sym], [y, y - 0.25 * sym / _aspect(ax)], color="black", lw=0.6)


def _aspect(ax) -> float:
    a = ax.get_aspect()
    return 1.0 if a == "auto" else float(a)


def _stations(ax, d, radius_at, r) -> float:
    """Actuators and sensors, stacked above the station they act on (those on a housing under a
    header naming it); returns the stack's top."""
    step, top = 0.4 * r, r
    x0, span = float(d.node_x_m[0]), float(d.node_x_m[-1] - d.node_x_m[0])
    groups: dict = {}
    for kind, it in [("actuator", a) for a in d.actuators] + [("sensor", s) for s in d.sensors]:
        groups.setdefault((round(it["x_m"], 12), it["housing"] or ""), []).append((kind, it))
    level: dict = {}
    for (x, housing), items in sorted(groups.items()):
        n = level.get(x, 0)
        base = max(radius_at(x), _disk_top(d, x)) + 0.35 * r
        left = x > x0 + 0.8 * span          # near the right end the labels go to the left
        dx = (-1 if left else 1) * 0.012 * span
        for kind, it in items:
            y = base + n * step
            n += 1
            sign = it["direction"] if it["direction"].startswith("-") else "+" + it["direction"]
            if kind == "actuator":
                ax.plot([x], [y], "v", ms=8, color=_actuator_colour(it["type"]), mec="black", mew=0.5,
                        gid=f"actuator:{it['name']}", zorder=6)
            else:
                ax.plot([x], [y], "D", ms=6, mfc="white", mec=SENSOR, mew=1.5, gid=f"sensor:{it['name']}",
                        zorder=6)
            ax.text(x + dx, y, f"{it['name']} {sign}", fontsize=7, va="center", ha="right" if left else "left",
                    color=_actuator_colour(it["type"]) if kind == "actuator" else SENSOR, zorder=6)
        if housing:
            # the stack acts on the housing, not on the shaft above it: say so over the stack
            ax.text(x, base + (n - 0.55) * step, f"on housing {housing}:", fontsize=7, ha="center",
                    va="bottom", color="#444444", style="italic", zorder=6)
            n += 0.6
        ax.plot([x, x], [0, base + (n - 1) * step], color="#bbbbbb", lw=0.6, ls=":", zorder=1)
        level[x] = n
        top = max(top, base + (n - 1) * step)
    return top


ACTUATOR_COLOURS = ("#c0392b", "#8e44ad", "#d35400", "#16a085", "#2c3e50")


def _actuator_colour(kind: str) -> str:
    return ACTUATOR_COLOURS[sum(map(ord, kind)) % len(ACTUATOR_COLOURS)]


def _disk_top(d, x) -> float:
    tops = [k["od_m"] / 2 for k in d.disks if k["od_m"] and abs(k["x_m"] - x) <= k["width_m"] / 2 + 1e-12]
    return max(tops, default=0.0)


def _nodes(ax, d, radius_at, y, span):
    """Element boundaries (thin lines through the shaft) and node numbers from 1 above them,
    in two rows when neighbours are closer than 2.5 % of the shaft."""
    xs = d.node_x_m
    close = np.min(np.diff(xs)) < 0.025 * span if xs.size > 1 else False
    for k, x in enumerate(xs):
        rad = radius_at(x)
        ax.plot([x, x], [-rad, rad], color="black", lw=0.5, gid=f"node:{k + 1}", zorder=4)
        yy = y + (0.22 * (d.max_diameter_m / 2) if close and k % 2 else 0.0)
        ax.text(x, yy, str(k + 1), ha="center", va="bottom", fontsize=6.5, color="#333333")
    # texts do not widen the data limits: an invisible point over the numbers does
    ax.plot([xs[0]], [y + 0.6 * d.max_diameter_m / 2], alpha=0.0)


def _legend(d) -> list:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    out = [Patch(facecolor=SHAFT, edgecolor="black", label="shaft section (od; bore dotted)")]
    if any(k["od_m"] for k in d.disks):
        out.append(Patch(facecolor=DISK, edgecolor="black", label="disk (uniform disk of its m, Ip, Id)"))
    if any(k["od_m"] is None for k in d.disks):
        out.append(Line2D([], [], ls="", marker="s", ms=9, color=DISK, label="lumped mass (Ip too small for a disk)"))
    for t in sorted({b["type"] for b in d.bearings}):
        kind = "" if t in BEARING_COLOURS else " (plug-in)"
        out.append(Line2D([], [], color=BEARING_COLOURS.get(t, PLUGIN_BEARING), label=f"bearing: {t}{kind}"))
    if d.housings:
        out.append(Patch(facecolor=HOUSING, edgecolor="black", label="bearing housing (mass)"))
    if d.supports:
        out.append(Patch(facecolor="white", edgecolor="black", label="ideal support"))
    for t in sorted({a["type"] for a in d.actuators}):
        out.append(Line2D([], [], ls="", marker="v", color=_actuator_colour(t), mec="black", label=f"actuator: {t}"))
    if d.sensors:
        out.append(Line2D([], [], ls="", marker="D", mfc="white", mec=SENSOR, label="sensor"))
    if d.imbalances:
        text = ", ".join(f"{u['amount_kg_m']:.3g}" for u in d.imbalances)
        out.append(Line2D([], [], ls="", marker="*", ms=11, color=IMBALANCE, mec="black",
                          label=f"imbalance ({text} kg m)"))
    if d.show_nodes:
        out.append(Line2D([], [], color="black", lw=0.5, label=f"node (1..{d.node_x_m.size}) / element end"))
    return out
