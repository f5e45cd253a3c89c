"""The elapsed-time line for long commands: only on a terminal, quiet under a progress bar.

The ticker thread runs on an injected clock (:class:`Ticks` replaces its stop event and
``time.monotonic``): each :meth:`Ticks.advance` lets one wait time out and returns once
the thread is waiting again, so every assertion sees a definite number of ticks, never
a race between a sleep and the thread."""
import io
import threading
import types

import pytest

from rotorsim.cli import busy
from rotorsim.cli.busy import Elapsed
from rotorsim.cli.progress import ProgressBar

HANG_GUARD_S = 60.0   # only against a deadlock in the test itself; never reached when it works


class Tty(io.StringIO):
    def isatty(self):
        return True


class Ticks(threading.Event):
    """A stop event whose ``wait(timeout)`` times out only when the test advances it, and
    the clock that moves by that timeout."""

    def __init__(self):
        super().__init__()
        self.now = 0.0
        self._cond = threading.Condition()
        self._entered = 0       # waits the ticker thread has begun
        self._released = 0      # waits the test has let time out

    def monotonic(self):
        return self.now

    def wait(self, timeout=None):
        with self._cond:
            self._entered += 1
            mine = self._entered
            self._cond.notify_all()
            self._cond.wait_for(lambda: self._released >= mine or self.is_set(), HANG_GUARD_S)
            if self.is_set():
                return True
            self.now += timeout
            return False

    def set(self):
        super().set()
        with self._cond:
            self._cond.notify_all()

    def advance(self, n=1):
        """Let the thread's next ``n`` waits time out; return when it waits again."""
        for _ in range(n):
            with self._cond:
                assert self._cond.wait_for(lambda: self._entered > self._released, HANG_GUARD_S)
                self._released += 1
                self._cond.notify_all()
                assert self._cond.wait_for(lambda: self._entered > self._released, HANG_GUARD_S)


@pytest.fixture
def elapsed(monkeypatch):
    """``elapsed(label, stream, **kw)``: an Elapsed line and the Ticks it runs on."""
    monkeypatch.setattr(busy, "_bars", 0)      # another test's bar may be left open

    def make(label, stream, **kw):
        ticks = Ticks()
        monkeypatch.setattr(busy, "time", types.SimpleNamespace(monotonic=ticks.monotonic))
        el = Elapsed(label, stream=stream, **kw)
        el._stop = ticks
        return el, ticks
    return make


def test_a_long_command_says_it_is_working_and_clears_the_line(elapsed):
    out = Tty()
    el, ticks = elapsed("sweep", out, after_s=2.0, every_s=1.0)
    with el:
        ticks.advance()                        # 2 s: the first line
        assert out.getvalue() == "\rrotorsim sweep: working, 2 s "
        ticks.advance()
        assert out.getvalue().endswith("\rrotorsim sweep: working, 3 s ")
    assert out.getvalue().endswith("\r\033[K")


def test_short_work_redirected_output_and_progress_bars_stay_quiet(elapsed):
    out = Tty()
    el, _ = elapsed("modes", out, after_s=0.5)
    with el:
        pass                                   # ended before the first timeout
    assert out.getvalue() == ""
    plain = io.StringIO()                      # not a terminal: no ticker at all
    el, _ = elapsed("sweep", plain)
    with el:
        assert el._thread is None
    assert plain.getvalue() == ""
    bar_out, line_out = Tty(), Tty()
    bar = ProgressBar("run-up", stream=bar_out)
    el, ticks = elapsed("runup", line_out, after_s=0.01, every_s=0.01)
    with el:
        ticks.advance(3)                       # three ticks under the bar
    bar.close()
    assert line_out.getvalue() == ""


def test_the_line_is_erased_before_the_result_is_printed(elapsed):
    out = Tty()
    el, ticks = elapsed("sweep", out, after_s=0.01, every_s=0.01)
    with el:
        ticks.advance()
        assert "working" in out.getvalue()
        busy.finish()
        assert el._thread is None              # stopped: nothing can be drawn after this
        assert out.getvalue().endswith("\r\033[K")


def test_the_line_says_the_estimated_time(elapsed):
    """Issue 13 item 11: slow valid work says how long it will take (the budget's estimate)."""
    from rotorsim import budget
    out = Tty()
    el, ticks = elapsed("campbell", out, after_s=0.05, every_s=0.02)
    with el:
        budget.require(budget.Estimate(1.0, 146.0, "a Campbell diagram"), "points", 49)
        ticks.advance()
    assert "rotorsim campbell: working, 0 s of about 146 s estimated" in out.getvalue()
