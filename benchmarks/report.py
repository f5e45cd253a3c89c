"""Results: machine description, targets, the printed table, JSON and the scaling plot."""
from __future__ import annotations

import json
import os
import platform

from .timing import fit_slope

SLOPE_RANGE = (100, 10000)


def machine() -> dict:
    import numba
    import numpy
    import scipy
    info = {"nproc": os.cpu_count(), "python": platform.python_version(), "numpy": numpy.__version__,
            "scipy": scipy.__version__, "numba": numba.__version__, "platform": platform.platform()}
    try:
        with open("/proc/cpuinfo") as f:
            models = [ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")]
        info["cpu"] = models[0] if models else "?"
    except OSError:
        info["cpu"] = "?"
    try:
        with open("/proc/meminfo") as f:
            kb = next(int(ln.split()[1]) for ln in f if ln.startswith("MemTotal"))
        info["memory_gib"] = round(kb / 2**20, 1)
    except (OSError, StopIteration):
        pass
    info["OPENBLAS_CORETYPE"] = os.environ.get("OPENBLAS_CORETYPE")
    info["OPENBLAS_L2_SIZE"] = os.environ.get("OPENBLAS_L2_SIZE")
    try:
        from threadpoolctl import threadpool_info
        info["blas"] = [{k: d.get(k) for k in ("internal_api", "version", "architecture", "num_threads")}
                        for d in threadpool_info()]
    except ImportError:
        info["blas"] = "threadpoolctl not installed"
    return info


def slopes(by_size: dict) -> dict:
    sizes = sorted(int(n) for n, s in by_size.items() if "median_s" in s)
    times = [by_size[str(n)]["median_s"] for n in sizes]
    out = {}
    for key, (lo, hi) in (("all", (None, None)), ("100_10000", SLOPE_RANGE)):
        slope, icpt, npts = fit_slope(sizes, times, lo, hi)
        out[key] = {"slope": slope, "log_intercept": icpt, "points": npts}
    return out


def _median(results, analysis, n, side="rotorsim"):
    if side == "rotorsim":
        e = results["rotorsim"].get(analysis, {}).get("by_size", {}).get(str(n), {})
    else:
        e = ((results.get("peer") or {}).get("by_analysis", {}).get(analysis, {}).get(str(n), {})
             .get("ross", {}))
    return e.get("median_s")


def _ratio(results, analysis, n):
    e = (results.get("peer") or {}).get("by_analysis", {}).get(analysis, {}).get(str(n), {})
    return e.get("ratio")


def targets(results) -> list:
    def row(name, value, goal, better="below"):
        met = None if value is None else (value < goal if better == "below" else value >= goal)
        return {"target": name, "measured": value, "goal": goal, "met": met}

    sw = results["rotorsim"].get("sweep", {}).get("slopes", {}).get("100_10000", {})
    sws = results["rotorsim"].get("sweep_stations", {}).get("slopes", {}).get("100_10000", {})
    cli = results.get("cli", {}).get("modes_50", {})
    return [
        row("assembly, 1000 elements, s", _median(results, "assembly", 1000), 5e-3),
        row("12 lowest modes, 1000 elements, s", _median(results, "modes", 1000), 1.0),
        row("1000-speed sweep, 1000 elements, s", _median(results, "sweep", 1000), 2.0),
        row("sweep slope 100..10000 elements (all node responses kept)", sw.get("slope")
            if sw.get("points", 0) >= 3 else None, 1.2),
        row("sweep slope 100..10000 elements (station DOFs only)", sws.get("slope")
            if sws.get("points", 0) >= 3 else None, 1.2),
        row("ratio ROSS/rotorsim, sweep 50 elements", _ratio(results, "sweep", 50), 100, "above"),
        row("ratio ROSS/rotorsim, modes 200 elements", _ratio(results, "modes", 200), 10, "above"),
        row("ratio ROSS/rotorsim, modes 1000 elements", _ratio(results, "modes", 1000), 100, "above"),
        row("`rotorsim modes` 50-element rig, cold process, warm cache, s", cli.get("median_s"), 2.0),
    ]


def _fmt_t(x):
    if x is None:
        return "-"
    if x < 1e-3:
        return f"{x * 1e6:.0f} us"
    if x < 1.0:
        return f"{x * 1e3:.3g} ms"
    return f"{x:.3g} s"


def table(results) -> str:
    """A Markdown table: one row per analysis and size."""
    peer = results.get("peer") is not None
    head = ["analysis", "elements", "rotorsim median", "min", "runs", "traced peak / process RSS"]
    if peer:
        head += ["ROSS median", "runs", "ROSS / rotorsim"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    mem = results.get("memory", {})
    for analysis, entry in results["rotorsim"].items():
        for n in results["sizes"]:
            s = entry["by_size"].get(str(n), {})
            if "median_s" in s:
                cells = [analysis, str(n), _fmt_t(s["median_s"]), _fmt_t(s["min_s"]), str(s["runs"])]
            else:
                cells = [analysis, str(n), s.get("skipped", "-"), "", ""]
            m = mem.get(analysis, {}).get(str(n))
            cells.append("-" if not m else m.get("error") or
                         f"{m['traced_peak_bytes'] / 2**20:.1f} / {m['peak_rss_bytes'] / 2**20:.0f} MiB")
            if peer:
                p = results["peer"]["by_analysis"].get(analysis, {}).get(str(n))
                if p is None:
                    cells += ["-", "", ""]
                elif "median_s" in p.get("ross", {}):
                    r = p.get("ratio")
                    cells += [_fmt_t(p["ross"]["median_s"]), str(p["ross"]["runs"]),
                              f"{r:.3g}x" if r is not None else p.get("ratio_note", "-")]
                else:
                    cells += [p.get("ross", {}).get("skipped", "-"), "", ""]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def slope_table(results) -> str:
    lines = ["| analysis | slope, all sizes | slope, 100..10000 elements |", "|---|---|---|"]
    for analysis, entry in results["rotorsim"].items():
        sl = entry.get("slopes", {})
        f = lambda k: ("-" if sl.get(k, {}).get("slope") is None  # noqa: E731
                       else f"{sl[k]['slope']:.2f} ({sl[k]['points']} points)")
        lines.append(f"| {analysis} | {f('all')} | {f('100_10000')} |")
    return "\n".join(lines)


def targets_table(results) -> str:
    lines = ["| target | goal | measured | met |", "|---|---|---|---|"]
    for t in results["targets"]:
        v = t["measured"]
        v = "-" if v is None else (f"{v:.4g}")
        met = {True: "yes", False: "NO", None: "not measured"}[t["met"]]
        lines.append(f"| {t['target']} | {t['goal']:g} | {v} | {met} |")
    return "\n".join(lines)


def write_json(results, path):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=1)
    os.replace(tmp, path)


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for k, (analysis, entry) in enumerate(results["rotorsim"].items()):
        pts = sorted((int(n), s["median_s"]) for n, s in entry["by_size"].items() if "median_s" in s)
        if not pts:
            continue
        color = f"C{k}"
        sl = entry.get("slopes", {}).get("all", {}).get("slope")
        label = analysis + (f" (slope {sl:.2f})" if sl is not None else "")
        ax.loglog(*zip(*pts), "o-", color=color, label=label)
        peer = (results.get("peer") or {}).get("by_analysis", {}).get(analysis, {})
        ppts = sorted((int(n), p["ross"]["median_s"]) for n, p in peer.items()
                      if "median_s" in p.get("ross", {}))
        if ppts:
            psl = fit_slope(*zip(*ppts))[0] if len(ppts) > 1 else None
            ax.loglog(*zip(*ppts), "s--", color=color, mfc="none",
                      label=f"ROSS {analysis}" + (f" (slope {psl:.2f})" if psl is not None else ""))
    ax.set_xlabel("shaft elements")
    ax.set_ylabel("median time (s)")
    ax.set_title("rotorsim benchmark: time vs rotor size (log-log, fitted slope per analysis)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=110)
    plt.close(fig)
    os.replace(path + ".tmp.png", path)


def markdown(results) -> str:
    """The results as Markdown: machine, tables, targets (for benchmarks/README.md)."""
    m = results["machine"]
    blas = m.get("blas")
    if isinstance(blas, list):
        blas = ", ".join(f"{b.get('internal_api')} {b.get('version')} ({b.get('architecture')}, "
                         f"{b.get('num_threads')} threads)" for b in blas)
    lines = [f"Run {results['generated_utc']} with `{results['command'].strip()}` "
             f"({results['wall_s']:.0f} s wall).", "",
             f"- machine: {m['nproc']} CPUs, {m.get('cpu')}, {m.get('memory_gib')} GiB; {m['platform']}",
             f"- Python {m['python']}, numpy {m['numpy']}, scipy {m['scipy']}, numba {m['numba']}; "
             f"BLAS: {blas}",
             f"- OPENBLAS_CORETYPE={m.get('OPENBLAS_CORETYPE')}, OPENBLAS_L2_SIZE={m.get('OPENBLAS_L2_SIZE')}",
             f"- load average (1, 5, 15 min) at start {results['load_average']['start']}, at end "
             f"{results['load_average']['end']}: the machine is shared, timings are noisy",
             f"- BLAS threads: {results['method']['blas_threads']}",
             f"- timing: {results['method']['timing']}; {results['method']['jit']} "
             f"({results['jit_warmup_s']:.2f} s)",
             f"- memory: {results['method']['memory']}", ""]
    peer = results.get("peer")
    if peer:
        lines += [f"Peer: ROSS {peer['version']} (numpy {peer['numpy']}) in its own venv; its model "
                  f"carries {peer['dofs_per_node']} DOFs per node (lateral, axial and torsional), "
                  "rotorsim 4 (lateral only): the lateral results are compared.", ""]
        lines += ["Check before timing (same rotor in both codes):", "",
                  "| elements | rotorsim first 4 frequencies at speed (Hz) | ROSS (Hz) | first critical rotorsim / ROSS (rpm) | largest rel. difference |",
                  "|---|---|---|---|---|"]
        for n, row in peer["check"].items():
            f = lambda v: ", ".join(f"{x:.5f}" for x in v)  # noqa: E731
            worst = max(row["max_rel_diff_frequencies"], row.get("critical_rel_diff", 0.0))
            lines.append(f"| {n} | {f(row['rotorsim']['at_speed'])} | {f(row['ross']['at_speed'])} | "
                         f"{row['rotorsim']['critical_rpm']:.2f} / {row['ross']['critical_rpm']:.2f} | "
                         f"{worst:.1e} |")
        if peer.get("refused"):
            lines += ["", "**" + peer["refused"] + "**"]
        lines.append("")
    lines += ["Analyses:", ""] + [f"- `{a}`: {e['label']}" for a, e in results["rotorsim"].items()]
    lines += ["", table(results), "", "Fitted log-log slopes (rotorsim medians):", "", slope_table(results),
              "", "Targets:", "", targets_table(results)]
    cli = results.get("cli") or {}
    for k, c in cli.items():
        if "median_s" in c:
            lines.append(f"\nCLI `{c['command']}` ({k}): median {c['median_s']:.3f} s, min "
                         f"{c['min_s']:.3f} s over {c['runs']} cold processes after one that warmed the cache.")
    return "\n".join(lines) + "\n"
