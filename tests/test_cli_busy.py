"""The elapsed-time line for long commands: only on a terminal, quiet under a progress bar."""
import io
import time

from rotorsim.cli.busy import Elapsed
from rotorsim.cli.progress import ProgressBar


class Tty(io.StringIO):
    def isatty(self):
        return True


def test_a_long_command_says_it_is_working_and_clears_the_line(monkeypatch):
    from rotorsim.cli import busy
    monkeypatch.setattr(busy, "_bars", 0)      # another test's bar may be left open
    out = Tty()
    with Elapsed("sweep", stream=out, after_s=0.05, every_s=0.02):
        time.sleep(0.2)
    text = out.getvalue()
    assert "rotorsim sweep: working," in text and text.endswith("\r\033[K")


def test_short_work_redirected_output_and_progress_bars_stay_quiet():
    out = Tty()
    with Elapsed("modes", stream=out, after_s=0.5):
        pass
    assert out.getvalue() == ""
    plain = io.StringIO()                      # not a terminal
    with Elapsed("sweep", stream=plain, after_s=0.01, every_s=0.01):
        time.sleep(0.1)
    assert plain.getvalue() == ""
    bar_out, line_out = Tty(), Tty()
    bar = ProgressBar("run-up", stream=bar_out)
    with Elapsed("runup", stream=line_out, after_s=0.01, every_s=0.01):
        time.sleep(0.1)
    bar.close()
    assert line_out.getvalue() == ""


def test_the_line_is_erased_before_the_result_is_printed(monkeypatch):
    from rotorsim.cli import busy
    monkeypatch.setattr(busy, "_bars", 0)
    out = Tty()
    with Elapsed("sweep", stream=out, after_s=0.01, every_s=0.01):
        time.sleep(0.1)
        busy.finish()
        n = len(out.getvalue())
        time.sleep(0.05)
        assert len(out.getvalue()) == n and out.getvalue().endswith("\r\033[K")


def test_the_line_says_the_estimated_time(monkeypatch):
    """Issue 13 item 11: slow valid work says how long it will take (the budget's estimate)."""
    from rotorsim import budget
    from rotorsim.cli import busy
    monkeypatch.setattr(busy, "_bars", 0)
    out = Tty()
    with Elapsed("campbell", stream=out, after_s=0.05, every_s=0.02):
        budget.require(budget.Estimate(1.0, 146.0, "a Campbell diagram"), "points", 49)
        time.sleep(0.2)
    assert "rotorsim campbell: working, 0 s of about 146 s estimated" in out.getvalue()
