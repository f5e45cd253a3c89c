"""An elapsed-time line on a terminal for any command that runs longer than ~2 s.

Commands with a progress bar of their own (run-up, ``reproduce fig16``, study) draw it;
while a bar is drawing this stays quiet.  Nothing is written when stderr is not a
terminal, so redirected output and the JSON on stdout are never touched.
"""
from __future__ import annotations

import sys
import threading
import time

AFTER_S = 2.0          # silent for work shorter than this
EVERY_S = 1.0

_bars = 0               # progress bars currently drawing (ProgressBar counts itself)
_current = None         # the Elapsed line of the running command


def finish() -> None:
    """Stop and erase the elapsed-time line: called before a command prints its result."""
    if _current is not None:
        _current.stop()


def clear() -> None:
    """Erase the line for a moment (a warning is about to be printed); the next tick redraws it."""
    if _current is not None:
        _current.erase()


def bar_started() -> None:
    global _bars
    _bars += 1


def bar_closed() -> None:
    global _bars
    _bars = max(0, _bars - 1)


class Elapsed:
    """``with Elapsed("sweep"): ...``: after ``after_s`` seconds, ``rotorsim sweep: working, 3 s``
    on the terminal (``..., 3 s of about 40 s estimated`` once the command's work budget
    check has estimated it, :func:`rotorsim.budget.last_estimate`), updated every
    ``every_s``, cleared at the end."""

    def __init__(self, label: str, stream=None, after_s: float = AFTER_S, every_s: float = EVERY_S):
        self.stream = stream or sys.stderr
        self.enabled = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.label, self.after_s, self.every_s = label, after_s, every_s
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._shown = False
        self._thread = None

    def _run(self) -> None:
        t0 = time.monotonic()
        if self._stop.wait(self.after_s):
            return
        while not self._stop.is_set():
            with self._lock:
                if not _bars and not self._stop.is_set():
                    from ..budget import last_estimate
                    est = last_estimate()
                    of = f" of about {est.seconds:.0f} s estimated" if est is not None and est.seconds >= 1 else ""
                    self.stream.write(f"\rrotorsim {self.label}: working, {time.monotonic() - t0:.0f} s{of} ")
                    self.stream.flush()
                    self._shown = True
            self._stop.wait(self.every_s)

    def erase(self) -> None:
        with self._lock:
            if self._shown:   # leave the terminal line as it was
                self.stream.write("\r\033[K")
                self.stream.flush()
                self._shown = False

    def stop(self) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            self._thread = None
        self.erase()

    def __enter__(self) -> "Elapsed":
        global _current
        from ..budget import forget_estimate
        forget_estimate()            # the command's own check sets the estimate shown
        if self.enabled:
            self._thread = threading.Thread(target=self._run, daemon=True)
            self._thread.start()
            _current = self
        return self

    def __exit__(self, *exc) -> None:
        global _current
        self.stop()
        if _current is self:
            _current = None
