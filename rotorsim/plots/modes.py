"""Mode-shape plots."""
from __future__ import annotations

import numpy as np

from .base import new_figure


def plot_mode_shapes(result, max_modes: int = 8):
    """One panel per mode: x and y shapes along the shaft, and the orbit size."""
    n = min(len(result.frequency_hz), max_modes)
    cols = 2 if n > 1 else 1
    rows = max(1, int(np.ceil(n / cols)))
    fig, axes = new_figure(rows, cols, figsize=(5.5 * cols, 2.4 * rows), squeeze=False)
    z = result.node_x
    for m in range(n):
        ax = axes[m // cols][m % cols]
        X, Y = result.shape_x[:, m], result.shape_y[:, m]
        # a snapshot at the instant the largest translation peaks: rotate that entry to real
        both = np.concatenate([X, Y])
        turn = np.exp(-1j * np.angle(both[np.argmax(np.abs(both))]))
        rf, rb = np.abs(X + 1j * Y) / 2, np.abs(X - 1j * Y) / 2
        ax.plot(z, (X * turn).real, "-", label="x (snapshot)")
        ax.plot(z, (Y * turn).real, "--", label="y (same instant)")
        ax.plot(z, rf + rb, ":", color="k", label="orbit major semi-axis")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_title(f"mode {m + 1}: {result.frequency_hz[m]:.2f} Hz, zeta {result.damping_ratio[m]:.4f}, "
                     f"{result.whirl[m]}", fontsize=9)
        ax.set_xlabel("axial position (m)")
        if m == 0:
            ax.legend(fontsize=7)
    for m in range(n, rows * cols):
        axes[m // cols][m % cols].set_visible(False)
    fig.suptitle(f"{result.rig_name}: mode shapes at {result.speed_rpm:g} rpm", fontsize=10)
    fig.tight_layout()
    return fig
