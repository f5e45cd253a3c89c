"""The study's figure: a 2-D map for two gridded parameters, else each result against a parameter.

* Two varied keys on a grid (a kp x kd gain map): one panel per headline result (the
  first sweep peak amplitude and the least damping ratio), the value as colour, the
  cases with an unstable closed loop marked x, the best case a star.
* Otherwise: each headline result against each varied key, titled with the Spearman
  rank correlation (how monotonically the result follows the parameter).
"""
from __future__ import annotations

import numpy as np

from ..plots.base import new_figure


def headline_columns(result) -> list[str]:
    """The results shown: the study's objective (where the best case is judged), the first
    peak amplitude, the least damping, else the first results."""
    cols = [c for c in result.columns if c not in ("case", "status", "warnings", *result.varied)]
    numeric = [c for c in cols if any(isinstance(r.get(c), float) for r in result.rows)]
    objective = result.objective if result.objective in numeric else None
    picks = [objective or next((c for c in numeric if c.endswith(".peak_amplitude_m")), None),
             next((c for c in numeric if c.endswith(".least_damping_ratio")), None)]
    picks = [c for c in picks if c is not None]
    return picks or numeric[:2]


def _values(result, name):
    return np.array([r.get(name) if isinstance(r.get(name), (int, float)) and r.get("status") == "ok"
                     else np.nan for r in result.rows], float)


def _is_grid(result) -> bool:
    if len(result.varied) != 2:
        return False
    # a map needs numbers on both axes: a varied value that is text ("0x10", refused per case),
    # a list or a boolean is plotted as the scatter's gap instead of failing to sort
    if not all(isinstance(r[k], (int, float)) and not isinstance(r[k], bool)
               for r in result.rows for k in result.varied):
        return False
    a, b = (np.array([r[k] for r in result.rows], dtype=object) for k in result.varied)
    return len({(x, y) for x, y in zip(a, b)}) == len(result.rows) == len(set(a)) * len(set(b))


def plot_study(result):
    heads = headline_columns(result)
    if not heads:
        fig, ax = new_figure(figsize=(6, 3))
        ax.text(0.5, 0.5, "no case gave a numeric result", ha="center", va="center")
        ax.set_axis_off()
        return fig
    if _is_grid(result):
        return _gain_map(result, heads)
    return _scatter(result, heads)


def _gain_map(result, heads):
    kx, ky = result.varied
    xs = sorted({r[kx] for r in result.rows})
    ys = sorted({r[ky] for r in result.rows})
    fig, axes = new_figure(1, len(heads), figsize=(5.2 * len(heads), 4.2), squeeze=False)
    unstable = [r for r in result.rows if any(k.endswith(".stable") and v is False for k, v in r.items())]
    for ax, name in zip(axes[0], heads):
        grid = np.full((len(ys), len(xs)), np.nan)
        for r, v in zip(result.rows, _values(result, name)):
            grid[ys.index(r[ky]), xs.index(r[kx])] = v
        mesh = ax.pcolormesh(xs, ys, np.ma.masked_invalid(grid), shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=name)
        if unstable:
            ax.plot([r[kx] for r in unstable], [r[ky] for r in unstable], "x", color="tab:red",
                    label="unstable")
        if result.best is not None:
            b = result.rows[result.best]
            ax.plot([b[kx]], [b[ky]], "*", color="white", mec="k", ms=14, label=f"best (case {b['case']})")
        if unstable or result.best is not None:
            ax.legend(fontsize=8, loc="upper right")
        ax.set_xlabel(kx)
        ax.set_ylabel(ky)
        ax.set_title(name, fontsize=9)
    fig.suptitle(study_title(result), fontsize=10)
    fig.tight_layout()
    return fig


def study_title(result, width: int = 86) -> str:
    """"SOURCE: N cases", then what was sought: "least OBJECTIVE subject to C >= B, ..."
    (a tuning's figure without its constraints could not be told from another's), the
    constraints broken into lines that fit the figure."""
    head = f"{result.source}: {len(result.rows)} cases"
    if result.objective:
        head += f"; least {result.objective}"
    rules = [f"{c} {op} {b:g}" if isinstance(b, (int, float)) else f"{c} {op} {b}"
             for c, op, b in result.constraints]
    if not rules:
        return head
    lines, line = [head], "subject to"
    for k, rule in enumerate(rules):
        piece = f" {rule}" + ("," if k < len(rules) - 1 else "")
        if len(line) + len(piece) > width and line != "subject to":
            lines.append(line)
            line = " "
        line += piece
    return "\n".join(lines + [line])


def _scatter(result, heads):
    from scipy.stats import spearmanr
    keys = result.varied[:4]
    fig, axes = new_figure(len(heads), len(keys), figsize=(3.6 * len(keys), 3.0 * len(heads)), squeeze=False)
    for i, name in enumerate(heads):
        y = _values(result, name)
        for j, key in enumerate(keys):
            ax = axes[i][j]
            x = np.array([r[key] if isinstance(r[key], (int, float)) else np.nan for r in result.rows], float)
            ok = np.isfinite(x) & np.isfinite(y)
            ax.plot(x[ok], y[ok], ".", ms=3)
            rho = spearmanr(x[ok], y[ok]).statistic if ok.sum() > 2 and np.ptp(x[ok]) > 0 and np.ptp(y[ok]) > 0 \
                else None
            ax.set_title("rank correlation " + ("n/a" if rho is None else f"{rho:+.2f}"), fontsize=8)
            if result.best is not None:
                b = result.rows[result.best]
                ax.plot([b[key]], [b[name]], "*", color="tab:orange", mec="k", ms=12)
            for c, op, b in result.constraints:
                if c == name and isinstance(b, (int, float)):     # the bound this result must meet
                    ax.axhline(b, color="tab:red", ls="--", lw=0.9, label=f"{op} {b:g}")
                    ax.legend(fontsize=7, loc="best")
            ax.set_xlabel(key, fontsize=8)
            if j == 0:
                ax.set_ylabel(name, fontsize=8)
            ax.grid(alpha=0.3)
    fig.suptitle(study_title(result), fontsize=10)
    fig.tight_layout()
    return fig
