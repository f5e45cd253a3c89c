"""The tables of ``rotorsim report`` as data, text and Markdown.

Tables are numbered as the verdicts cite them: Table 1 rig summary, Table 2 damped
modes, Table 3 criticals (AF / SM), Table 4 clearances (scaled response), Table 5
level I; with two loop states (a rig with a controller) Tables 3-5 come as ``a`` (loop
closed) and ``b`` (controller failed).
"""
from __future__ import annotations

UM = 1e-6


def _suffix(result, la) -> str:
    return "" if len(result.loops) == 1 else "ab"[result.loops.index(la)]


def _mode_rows(result) -> tuple[str, list, list]:
    """Table 2 from the model the Campbell diagram shows."""
    first = result.loops[0]
    if first.poles is not None:
        rows = [[f"{s:g}", str(i + 1), f"{f:.3f}", f"{f * 60:.1f}", f"{z:.5f}", f"{d:.4f}", part,
                 whirl or "-"] for i, (s, f, z, d, part, whirl) in enumerate(first.poles.table)]
        return (f"Table 2. Damped modes at the operating speeds ({first.loop}; the poles of Figure 2)",
                ["speed rpm", "pole", "freq Hz", "freq cpm", "zeta", "log dec", "mostly", "whirl"], rows)
    rows = []
    for m in result.modes:
        for i, (f, z, d, w) in enumerate(zip(m.frequency_hz, m.damping_ratio, m.log_dec, m.whirl)):
            rows.append([f"{m.speed_rpm:g}", str(i + 1), f"{f:.3f}", f"{f * 60:.1f}", f"{z:.5f}", f"{d:.4f}", w])
    return ("Table 2. Damped modes at the operating speeds (the rotor on its bearings; the modes of Figure 2)",
            ["speed rpm", "mode", "freq Hz", "freq cpm", "zeta", "log dec", "whirl"], rows)


def tables(result) -> list:
    """[(title, header, rows)] of every table, numbered as the verdicts cite them."""
    out = [("Table 1. Rig summary", ["item", "value"], [list(r) for r in result.summary_rows])]
    out.append(_mode_rows(result))
    for la in result.loops:
        k = _suffix(result, la)
        rows = []
        for c, case in zip(la.criticals(), [c for c in la.cases if c.peak is not None]):
            af = f"{c['amplification_factor']:.3g}" if c["amplification_factor"] is not None else \
                "unbounded" if not case.peak.converged else "n/a (no half-power band)"
            rows.append([f"{c['speed_rpm']:.1f}", c["station"], f"{case.x:g}", f"{case.w_kg:.4g}"
                         + ("" if case.basis.startswith("the rotor") else " (overhung)"),
                         f"{case.unbalance_kg_m * 1e6:.4g}",
                         f"{2 * case.peak.amplitude / UM:.4g}", af, f"{c['separation_margin_pct']:.1f}",
                         f"{c['required_margin_pct']:.1f}", "pass" if c["pass"] else "FAIL"])
        if not rows:
            rows = [["no critical speed up to 1.25 trip", "", "", "", "", "", "", "", "", ""]]
        out.append((f"Table 3{k}. Criticals ({la.loop})\n2 Ur unbalance response, amplification factor, "
                    "separation margin", ["Nc rpm", "read at", "unbalance at x m", "W kg", "2 Ur g mm", "peak um pk-pk",
                                          "AF", "SM %", "needed %", ""], rows))
    for la in result.loops:
        k = _suffix(result, la)
        rows = [[f"{c['x']:g}", f"{c['diametral_m'] * 1e6:.4g}", f"{c['allowed_m'] * 1e6:.4g}",
                 f"{c['scaled_m'] * 1e6:.4g}", "pass" if c["pass"] else "FAIL"] for c in la.clearances] or \
            [["NOT ASSESSED: no clearances given (analysis.clearances)", "", "", "", ""]]
        out.append((f"Table 4{k}. Scaled response against 75 % of the diametral clearance ({la.loop})\n"
                    f"(Scc = {la.scc:.3g}: Avl {result.avl_m / UM:.4g} um pk-pk, A1 {la.a1_m / UM:.4g} um pk-pk)",
                    ["x m", "clearance um", "75 % um", "scaled major axis um pk-pk", ""], rows))
    for la in result.loops:
        lv = la.level1
        if lv is None:
            continue
        q0 = "> 10 qA" if lv.q0_n_per_m is None else f"{lv.q0_n_per_m:.4g}"
        ratio = "> 10" if lv.ratio is None else f"{lv.ratio:.3g}"
        pole = "" if not lv.q0_pole else (f"{lv.q0_pole['frequency_hz']:.4g} Hz" +
                                          ("" if lv.q0_pole.get("fed_by_cross_coupling", True)
                                           else " (not a mode the cross-coupling feeds)"))
        rows = [["loop", lv.loop], ["speed rpm", f"{lv.speed_rpm:g}"], ["qA N/m", f"{lv.qa_n_per_m:.4g}"],
                ["Q0 N/m (stability onset)", q0], ["pole growing at Q0", pole or "-"], ["Q0 / qA", ratio],
                ["log dec at qA", f"{lv.log_dec_at_qa:.4g}"],
                ["its pole", f"{lv.at_qa_pole['frequency_hz']:.4g} Hz" if lv.at_qa_pole else "-"],
                ["verdict", lv.verdict]]
        out.append((f"Table 5{_suffix(result, la)}. Level I stability (API 617), {la.loop}", ["quantity", "value"],
                    rows))
    return out


def verdict_lines(result) -> list:
    """The first page's verdict block: every check, then what was not assessed."""
    out = [f"{'pass' if ok else 'FAIL'}  {what}  -> {where}" for what, ok, where in result.verdicts()]
    out += [f"NOT ASSESSED  {what}: {why}" for what, why in result.not_assessed]
    return out


def model_lines(result) -> list:
    names = {"critical_speed_map": "Figure 1 (critical speed map)", "campbell": "Figure 2 (Campbell)",
             "damped_modes": "Table 2 (damped modes)", "mode_shapes": "Figure 3 (mode shapes)",
             "criticals_and_unbalance_responses": "Tables 3-4, Figure 4 (criticals, responses)"}
    return [f"{names[k]}: {v}" for k, v in result.models().items()]


def text_table(header, rows) -> str:
    cells = [header] + [[str(c) for c in r] for r in rows]
    width = [max(len(r[j]) for r in cells) for j in range(len(header))]
    line = lambda r: "  ".join(c.ljust(w) for c, w in zip(r, width))   # noqa: E731
    return "\n".join([line(header), "  ".join("-" * w for w in width)] + [line(r) for r in rows])


def markdown(result) -> str:
    """The report's Markdown twin: the same tables and verdicts as the PDF."""
    op = result.operating
    lines = [f"# {result.rig_name}: API 617 / API 684 lateral analysis", "",
             f"Operating range {op['min_rpm']:g}..{op['max_rpm']:g} rpm, trip {op['trip_rpm']:g} rpm.", "",
             f"**Verdict: {result.verdict.upper()}**", ""]
    for what, ok, where in result.verdicts():
        lines.append(f"- {'pass' if ok else 'FAIL'}: {what} ({where})")
    for what, why in result.not_assessed:
        lines.append(f"- NOT ASSESSED: {what}: {why}")
    lines += ["", "## Models", ""] + [f"- {m}" for m in model_lines(result)]
    for title, header, rows in tables(result):
        lines += ["", f"## {title.replace(chr(10), ' ')}", "", "| " + " | ".join(header) + " |",
                  "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(str(c).replace("|", "/") for c in r) + " |" for r in rows]
    for la in result.loops:
        rng = ", ".join(f"{a:.1f}..{b:.1f}" for a, b in la.stability.unstable_ranges) or "none"
        lines += ["", f"## Figure 6{_suffix(result, la)}. Stability over speed ({la.loop})", "",
                  f"Unstable ranges (rpm): {rng}."]
    if result.notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in result.notes]
    return "\n".join(lines) + "\n"
