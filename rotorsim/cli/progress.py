"""A one-line progress bar on a terminal (nothing when output is redirected)."""
from __future__ import annotations

import sys


class ProgressBar:
    def __init__(self, label: str, stream=None, width: int = 40):
        self.stream = stream or sys.stderr
        self.enabled = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.label, self.width, self._last = label, width, -1

    def __call__(self, fraction: float) -> None:
        if not self.enabled:
            return
        filled = int(round(self.width * min(max(fraction, 0.0), 1.0)))
        if filled != self._last:
            self._last = filled
            bar = "#" * filled + "-" * (self.width - filled)
            self.stream.write(f"\r{self.label} [{bar}] {100 * fraction:5.1f}%")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
