"""The pages of ``rotorsim report``: figures for the PDF, and the same tables as text.

Tables are numbered as the verdicts cite them: Table 1 rig summary, Table 2 damped
modes, Table 3 criticals (AF / SM), Table 4 clearances (scaled response), Table 5
level I; figures 1-6 likewise.
"""
from __future__ import annotations

from .base import new_figure

PAGE = (8.27, 11.69)     # A4 portrait, inches
UM = 1e-6


def _shade(ax, op, vertical=True):
    """The operating range (min..max) shaded, the trip speed dashed."""
    span = ax.axvspan if vertical else ax.axhspan
    line = ax.axvline if vertical else ax.axhline
    span(op["min_rpm"], op["max_rpm"], color="tab:green", alpha=0.15, label="operating range")
    line(op["trip_rpm"], color="tab:green", ls="--", lw=0.9, label="trip speed")


def tables(result) -> list:
    """[(title, header, rows)] of every table, numbered as the verdicts cite them."""
    out = [("Table 1. Rig summary", ["item", "value"], [list(r) for r in result.summary_rows])]
    rows = []
    for m in result.modes:
        for i, (f, z, d, w) in enumerate(zip(m.frequency_hz, m.damping_ratio, m.log_dec, m.whirl)):
            rows.append([f"{m.speed_rpm:g}", str(i + 1), f"{f:.3f}", f"{f * 60:.1f}", f"{z:.5f}", f"{d:.4f}", w])
    out.append(("Table 2. Damped modes at the operating speeds",
                ["speed rpm", "mode", "freq Hz", "freq cpm", "zeta", "log dec", "whirl"], rows))
    rows = []
    for c, case in zip(result.criticals(), [k for k in result.cases if k.peak is not None]):
        af = f"{c['amplification_factor']:.3g}" if c["amplification_factor"] is not None else \
            "unbounded" if not case.peak.converged else "n/a (no half-power band)"
        rows.append([f"{c['speed_rpm']:.1f}", c["station"], f"{case.x:g}", f"{case.unbalance_kg_m * 1e6:.4g}",
                     f"{2 * case.peak.amplitude / UM:.4g}", af, f"{c['separation_margin_pct']:.1f}",
                     f"{c['required_margin_pct']:.1f}", "pass" if c["pass"] else "FAIL"])
    out.append(("Table 3. Criticals: API unbalance response, amplification factor, separation margin",
                ["Nc rpm", "station", "Ur at x m", "Ur g mm", "peak um pk-pk", "AF", "SM %", "needed %", ""], rows))
    rows = [[f"{c['x']:g}", f"{c['diametral_m'] * 1e6:.4g}", f"{c['allowed_m'] * 1e6:.4g}",
             f"{c['scaled_m'] * 1e6:.4g}", "pass" if c["pass"] else "FAIL"] for c in result.clearances] or \
        [["none given (analysis.clearances)", "", "", "", ""]]
    out.append((f"Table 4. Scaled response against 75 % of the diametral clearance\n(Scc = {result.scc:.3g}: "
                f"Avl {result.avl_m / UM:.4g} um pk-pk, A1 {result.a1_m / UM:.4g} um pk-pk)",
                ["x m", "clearance um", "75 % um", "scaled major axis um pk-pk", ""], rows))
    if result.level1 is not None:
        lv = result.level1
        q0 = "> 10 qA" if lv.q0_n_per_m is None else f"{lv.q0_n_per_m:.4g}"
        ratio = "> 10" if lv.ratio is None else f"{lv.ratio:.3g}"
        out.append(("Table 5. Level I stability (API 617)", ["quantity", "value"],
                    [["speed rpm", f"{lv.speed_rpm:g}"], ["qA N/m", f"{lv.qa_n_per_m:.4g}"], ["Q0 N/m", q0],
                     ["Q0 / qA", ratio], ["log dec at qA", f"{lv.log_dec_at_qa:.4g}"], ["verdict", lv.verdict]]))
    return out


def _text_table(header, rows) -> str:
    cells = [header] + [[str(c) for c in r] for r in rows]
    width = [max(len(r[j]) for r in cells) for j in range(len(header))]
    line = lambda r: "  ".join(c.ljust(w) for c, w in zip(r, width))   # noqa: E731
    return "\n".join([line(header), "  ".join("-" * w for w in width)] + [line(r) for r in rows])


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
    tabs = tables(result)
    op = result.operating
    verdicts = "\n".join(f"{'pass' if ok else 'FAIL'}  {what}  -> {where}" for what, ok, where in result.verdicts())
    figs = [_text_page(f"{result.rig_name}: API 617 / API 684 lateral analysis", [
        ("Operating range", f"minimum {op['min_rpm']:g} rpm, maximum continuous {op['max_rpm']:g} rpm, "
                            f"trip {op['trip_rpm']:g} rpm; criticals sought up to {1.25 * op['trip_rpm']:g} rpm"),
        ("Verdict: " + result.verdict.split(":")[0].upper(), _wrap(verdicts or "no checks")),
        (tabs[0][0], _text_table(*tabs[0][1:])),
        ("Notes", _wrap("\n".join(result.notes) or "none")),
        ("Conventions", _wrap("Amplitudes: peak-to-peak major axis of the orbit (2 a) where marked pk-pk; "
                              "the sweeps' own plots are 0-peak. Gravity along -y for the static loads. "
                              "Rules and clauses: docs/report.md."))])]
    fig, ax = new_figure(figsize=PAGE)
    cm = result.critical_map
    for m in range(cm.critical_speeds_rpm.shape[1]):
        ax.loglog(cm.stiffness_n_per_m, cm.critical_speeds_rpm[:, m], lw=1.5, label=f"critical {m + 1}")
    for j, kb in enumerate(cm.rig_bearing_stiffness_n_per_m):
        ax.axvline(kb, color="k", ls=":", lw=1.0, label="the rig's bearings" if j == 0 else None)
    _shade(ax, op, vertical=False)
    ax.set_xlabel("bearing stiffness (N/m), every bearing, isotropic")
    ax.set_ylabel("forward critical speed (rpm)")
    ax.set_title("Figure 1. Undamped critical speed map with the operating range", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    figs.append(fig)
    fig = result.campbell.plot()
    fig.set_size_inches(*PAGE)
    for ax in fig.axes:
        _shade(ax, op)
    fig.axes[0].set_title("Figure 2. Campbell diagram with the operating range", fontsize=10)
    fig.axes[0].legend(fontsize=8)
    fig.tight_layout()
    figs.append(fig)
    figs.append(_text_page("Damped modes", [(tabs[1][0], _text_table(*tabs[1][1:]))]))
    for k, m in enumerate(result.modes):
        fig = m.plot()
        fig.set_size_inches(*PAGE)
        fig.suptitle(f"Figure 3{'ab'[k]}. Mode shapes at {m.speed_rpm:g} rpm (normalized, largest "
                     "translation 1)", fontsize=10)
        fig.tight_layout()
        figs.append(fig)
    figs.append(_unbalance_page(result))
    figs.append(_text_page("Unbalance response, margins and clearances",
                           [(tabs[2][0], _text_table(*tabs[2][1:])), (tabs[3][0], _text_table(*tabs[3][1:]))]))
    if result.level1 is not None:
        fig, (ax, axt) = new_figure(2, 1, figsize=PAGE, gridspec_kw={"height_ratios": [2, 1]})
        _level1_axes(result.level1, ax)
        ax.set_title("Figure 5. Level I stability: least forward log decrement against Q", fontsize=10)
        axt.axis("off")
        axt.text(0, 1, tabs[4][0] + "\n\n" + _wrap(_text_table(*tabs[4][1:]), 110), family="monospace",
                 fontsize=7, va="top")
        fig.tight_layout()
        figs.append(fig)
    if result.stability is not None:
        fig = result.stability.plot()
        fig.set_size_inches(*PAGE)
        for ax in fig.axes:
            _shade(ax, op)
        fig.axes[0].set_title(f"Figure 6. Closed-loop stability ({result.stability.title})", fontsize=10)
        fig.tight_layout()
        figs.append(fig)
    return figs


def _level1_axes(lv, ax):
    from .level1 import plot_level1
    plot_level1(lv, ax=ax)


def _unbalance_page(result):
    n = max(1, len(result.cases))
    fig, axes = new_figure(n, 1, figsize=PAGE, squeeze=False)
    for ax, case in zip(axes[:, 0], result.cases):
        res = case.sweep
        for name in sorted({p.name.rsplit(" ", 1)[0] for p in res.probes if p.name.startswith("x=")}):
            from ..orbit import orbit_axes
            a = orbit_axes(res.station(f"{name} x"), res.station(f"{name} y"))[0]
            ax.semilogy(res.speed_rpm, 2 * a / UM, lw=1.1, label=f"{name} m")
        _shade(ax, result.operating)
        if case.peak is not None:
            ax.plot([case.peak.speed_rpm], [2 * case.peak.amplitude / UM], "kv", ms=5)
        ax.set_ylabel("major axis (um pk-pk)")
        which = "no critical in range" if case.critical_rpm is None else \
            f"antinode of the mode at {case.critical_rpm:.0f} rpm"
        ax.set_title(f"Ur = {case.unbalance_kg_m * 1e6:.4g} g mm at x = {case.x:g} m ({which})", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, ncol=3)
    axes[-1, 0].set_xlabel("speed (rpm)")
    fig.suptitle("Figure 4. API unbalance responses (refined sweeps; Table 3)", fontsize=10)
    fig.tight_layout()
    return fig


def markdown(result) -> str:
    """The report's Markdown twin: the same tables and verdicts as the PDF."""
    lines = [f"# {result.rig_name}: API 617 / API 684 lateral analysis", "",
             f"Operating range {result.operating['min_rpm']:g}..{result.operating['max_rpm']:g} rpm, trip "
             f"{result.operating['trip_rpm']:g} rpm.", "", f"**Verdict: {result.verdict}**", ""]
    for what, ok, where in result.verdicts():
        lines.append(f"- {'pass' if ok else 'FAIL'}: {what} ({where})")
    for title, header, rows in tables(result):
        lines += ["", f"## {title.replace(chr(10), ' ')}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(str(c).replace("|", "/") for c in r) + " |" for r in rows]
    if result.stability is not None:
        rng = ", ".join(f"{a:.1f}..{b:.1f}" for a, b in result.stability.unstable_ranges) or "none"
        lines += ["", "## Figure 6. Closed-loop stability", "", f"Unstable ranges (rpm): {rng}."]
    if result.notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in result.notes]
    return "\n".join(lines) + "\n"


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
