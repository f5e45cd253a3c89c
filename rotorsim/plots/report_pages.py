"""The pages of ``rotorsim report``: figures for the PDF (the tables as text come from
:mod:`rotorsim.plots.report_tables`, numbered as the verdicts cite them)."""
from __future__ import annotations

import numpy as np

from .base import new_figure
from .report_tables import markdown, model_lines, tables, text_table, verdict_lines  # noqa: F401

PAGE = (8.27, 11.69)     # A4 portrait, inches
UM = 1e-6


def _shade(ax, op, vertical=True):
    """The operating range (min..max) shaded, the trip speed dashed."""
    span = ax.axvspan if vertical else ax.axhspan
    line = ax.axvline if vertical else ax.axhline
    span(op["min_rpm"], op["max_rpm"], color="tab:green", alpha=0.15, label="operating range")
    line(op["trip_rpm"], color="tab:green", ls="--", lw=0.9, label="trip speed")


_text_table = text_table


def _wrap(text: str, width: int = 95) -> str:
    import textwrap
    return "\n".join(textwrap.fill(p, width) for p in text.split("\n"))


def _text_page(title: str, blocks) -> object:
    fig, ax = new_figure(figsize=PAGE)
    ax.axis("off")
    fig.text(0.06, 0.96, title, fontsize=13, weight="bold", va="top")
    y = 0.92
    for head, body in blocks:
        if head:
            fig.text(0.06, y, head, fontsize=9.5, weight="bold", va="top")
            y -= 0.022 + 0.016 * head.count("\n")
        fig.text(0.06, y, body, fontsize=7, family="monospace", va="top")
        y -= 0.0125 * (body.count("\n") + 1) + 0.025
    return fig


def pages(result) -> list:
    """Every page of the report as a figure, in order."""
    tabs = {t[0].split(".")[0]: t for t in tables(result)}
    op = result.operating
    figs = [_text_page(f"{result.rig_name}: API 617 / API 684 lateral analysis", [
        ("Operating range", f"minimum {op['min_rpm']:g} rpm, maximum continuous {op['max_rpm']:g} rpm, "
                            f"trip {op['trip_rpm']:g} rpm; criticals sought up to {1.25 * op['trip_rpm']:g} rpm"),
        (f"Verdict: {result.verdict.upper()}" + ("  (not everything was assessed: see below)"
                                                 if result.verdict == "incomplete" else ""),
         _wrap("\n".join(verdict_lines(result)) or "no checks")),
        ("Models", _wrap("\n".join(model_lines(result)))),
        (tabs["Table 1"][0], _text_table(*tabs["Table 1"][1:])),
        ("Notes", _wrap("\n".join(result.notes) or "none")),
        ("Conventions", _wrap(_conventions(result)))])]
    if getattr(result, "drawing", None) is not None:      # the model as built: look at it first
        figs.append(result.drawing.plot())
    if result.critical_map is not None:
        figs.append(_critical_map_page(result))
    figs.append(_campbell_page(result))
    figs.append(_text_page("Damped modes", [(tabs["Table 2"][0], _text_table(*tabs["Table 2"][1:]))]))
    for k, m in enumerate(result.modes):
        fig = m.plot()
        fig.set_size_inches(*PAGE)
        what = "" if result.loops[0].poles is None else ", the rotor structure with the actuators detached"
        fig.suptitle(f"Figure 3{'ab'[k]}. Mode shapes at {m.speed_rpm:g} rpm (normalized, largest "
                     f"translation 1{what})", fontsize=10)
        fig.tight_layout()
        figs.append(fig)
    figs.append(_unbalance_page(result))
    blocks = [(t[0], _text_table(*t[1:])) for key, t in tabs.items() if key[:7] in ("Table 3", "Table 4")]
    figs.append(_text_page("Unbalance response, margins and clearances", blocks))
    lvs = [la for la in result.loops if la.level1 is not None]
    if lvs:
        fig, (ax, axt) = new_figure(2, 1, figsize=PAGE, gridspec_kw={"height_ratios": [2, 1.4]})
        for la, style in zip(lvs, ("k.-", "r.--")):
            _level1_axes(la.level1, ax, style, first=la is lvs[0])
        ax.set_title("Figure 5. Level I stability: least log decrement of the modes Q feeds, against Q", fontsize=10)
        axt.axis("off")
        text = "\n\n".join(t[0] + "\n" + _wrap(_text_table(*t[1:]), 110) for key, t in tabs.items()
                            if key.startswith("Table 5"))
        axt.text(0, 1, text, family="monospace", fontsize=6.5, va="top")
        fig.tight_layout()
        figs.append(fig)
    for la in result.loops:
        fig = la.stability.plot()
        fig.set_size_inches(*PAGE)
        for ax in fig.axes:
            _shade(ax, op)
        k = "" if len(result.loops) == 1 else "ab"[result.loops.index(la)]
        fig.axes[0].set_title(f"Figure 6{k}. Stability over speed ({la.loop})", fontsize=10)
        fig.tight_layout()
        figs.append(fig)
    return figs


def _conventions(result) -> str:
    w = result.unbalance_w_kg
    return ("Unbalance: 2 Ur per API 617 (Ur = 6350 W / N g mm, W = the rotor's mass "
            f"{w:.4g} kg, for a mode whose largest deflection is outboard of the end bearings the overhung "
            f"mass: Table 3 'W'; N = {result.operating['max_rpm']:g} rpm), one at a time at the antinode of the mode "
            "of each critical speed (Table 3: 'unbalance at x'), the response read at the probes (the shaft "
            "sensors, else the journals, else every shaft node: 'read at'). Amplitudes: peak-to-peak major "
            "axis of the orbit (2 a) where marked pk-pk. Static loads signed, gravity along -y: positive holds the shaft up. "
            "Rules and clauses: docs/report.md.")


def _critical_map_page(result):
    fig, ax = new_figure(figsize=PAGE)
    cm, op = result.critical_map, result.operating
    for m in range(cm.critical_speeds_rpm.shape[1]):
        ax.loglog(cm.stiffness_n_per_m, cm.critical_speeds_rpm[:, m], lw=1.5, label=f"critical {m + 1}")
    for j, kb in enumerate(cm.rig_bearing_stiffness_n_per_m):
        ax.axvline(kb, color="k", ls=":", lw=1.0, label="the rig's bearings" if j == 0 else None)
    _shade(ax, op, vertical=False)
    ax.set_xlabel("bearing stiffness (N/m), every bearing, isotropic")
    ax.set_ylabel("forward critical speed (rpm)")
    ax.set_title("Figure 1. Undamped critical speed map with the operating range\n(" +
                 result.models()["critical_speed_map"] + ")", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _campbell_page(result):
    op = result.operating
    if result.campbell is not None:
        fig = result.campbell.plot()
        fig.set_size_inches(*PAGE)
        for ax in fig.axes:
            _shade(ax, op)
        fig.axes[0].set_title("Figure 2. Campbell diagram with the operating range (the rotor on its bearings)",
                              fontsize=10)
        fig.axes[0].legend(fontsize=8)
        fig.tight_layout()
        return fig
    po = result.loops[0].poles
    fig, (ax, az) = new_figure(2, 1, figsize=PAGE, sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
    s = np.concatenate([np.full(f.size, sp) for sp, f in zip(po.speed_rpm, po.frequency_hz)])
    f, z = np.concatenate(po.frequency_hz), np.concatenate(po.damping_ratio)
    ax.scatter(s, f, c="k", s=5, label="poles (untracked)")
    ax.plot(po.speed_rpm, po.speed_rpm / 60.0, "tab:red", lw=0.9, label="1X")
    for c in result.loops[0].criticals():
        ax.plot([c["speed_rpm"]], [c["speed_rpm"] / 60.0], "rv", ms=6)
    az.scatter(s, z, c="k", s=5)
    az.axhline(0.0, color="tab:red", lw=0.8)
    for a in (ax, az):
        _shade(a, op)
        a.grid(alpha=0.3)
    ax.set_ylim(0, po.max_frequency_hz)
    ax.set_ylabel("damped natural frequency (Hz)")
    az.set_ylabel("damping ratio")
    az.set_yscale("symlog", linthresh=1e-3)
    az.set_xlabel("speed (rpm)")
    ax.set_title(f"Figure 2. Campbell diagram: every pole of the plant up to {po.max_frequency_hz:.4g} Hz, "
                 f"{po.loop}\n(triangles: the critical speeds of Table 3{'a' if len(result.loops) > 1 else ''})",
                 fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _level1_axes(lv, ax, style="k.-", first=True):
    qa = lv.qa_n_per_m
    ax.plot(lv.q_n_per_m / qa, lv.log_dec, style, label=f"{lv.loop}")
    if lv.q0_n_per_m is not None:
        ax.plot([lv.q0_n_per_m / qa], [0.0], "v", color=style[0], ms=7,
                label=f"Q0 = {lv.q0_n_per_m:.4g} N/m ({lv.loop})")
    if first:
        ax.axhline(0.1, color="tab:orange", lw=0.8, ls="--", label="log dec 0.1 (at qA)")
        ax.axhline(0.0, color="tab:red", lw=0.8)
        ax.axvline(1.0, color="tab:blue", lw=0.8, ls=":", label=f"qA = {qa:.4g} N/m")
        ax.axvline(2.0, color="tab:gray", lw=0.8, ls=":", label="Q/qA = 2")
    ax.set_xlabel("applied cross-coupled stiffness Q / qA")
    ax.set_ylabel(f"log decrement (modes up to {lv.max_frequency_hz:.4g} Hz)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def _unbalance_page(result):
    from ..orbit import orbit_axes
    cases = [(la, c) for la in result.loops for c in la.cases]
    fig, axes = new_figure(max(1, len(cases)), 1, figsize=PAGE, squeeze=False)
    for ax, (la, case) in zip(axes[:, 0], cases):
        res = case.sweep
        for name in sorted({p.name.rsplit(" ", 1)[0] for p in res.probes if p.name.startswith("x=")}):
            a = orbit_axes(res.station(f"{name} x"), res.station(f"{name} y"))[0]
            ax.semilogy(res.speed_rpm, 2 * a / UM, lw=1.1, label=f"{name} m")
        _shade(ax, result.operating)
        if case.peak is not None:
            ax.plot([case.peak.speed_rpm], [2 * case.peak.amplitude / UM], "kv", ms=5)
        ax.set_ylabel("major axis (um pk-pk)", fontsize=8)
        which = "no critical in range" if case.critical_rpm is None else \
            f"antinode of the mode at {case.critical_rpm:.0f} rpm"
        ax.set_title(f"{la.loop}: 2 Ur = {case.unbalance_kg_m * 1e6:.4g} g mm at x = {case.x:g} m ({which})",
                     fontsize=8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6, ncol=3)
    axes[-1, 0].set_xlabel("speed (rpm)")
    fig.suptitle("Figure 4. API unbalance responses at the probes (refined sweeps; Table 3)", fontsize=10)
    fig.tight_layout()
    return fig


def sections(fig) -> list:
    """The numbered tables and figures a page shows (``Table 3. ...``, ``Figure 2. ...``)."""
    import re
    out = []
    for t in fig.findobj(lambda a: hasattr(a, "get_text")):
        for line in str(t.get_text()).split("\n"):
            if re.match(r"^(Table|Figure) \d+[ab]?\. ", line) and line not in out:
                out.append(line)
    return out


def pdf_bytes(figs) -> bytes:
    """The figures as one PDF (matplotlib's PdfPages)."""
    import io

    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_pdf import PdfPages

    buf = io.BytesIO()
    try:
        with PdfPages(buf, metadata={"Title": "rotorsim report", "Creator": "rotorsim"}) as pdf:
            for f in figs:
                pdf.savefig(f)
    finally:
        for f in figs:
            plt.close(f)
    return buf.getvalue()
