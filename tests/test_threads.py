"""The public analyses run with one BLAS thread unless the user chose a count.

Observed from inside a call: a probe put in place of an analysis reads the loaded
BLAS libraries' thread counts with threadpoolctl while the wrapper is active.
"""
from __future__ import annotations

import importlib

import pytest
from threadpoolctl import threadpool_info, threadpool_limits

import rotorsim
import rotorsim.analysis
from rotorsim import registry
from rotorsim.threads import USER_VARIABLES, blas_limited


def _blas_threads() -> list[int]:
    counts = [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]
    assert counts, "no BLAS library loaded: nothing to observe"
    return counts


@pytest.fixture
def no_user_setting(monkeypatch):
    # the suite's conftest sets these to 1 for the whole run; a Python user has none
    for var in USER_VARIABLES:
        monkeypatch.delenv(var, raising=False)


@pytest.fixture
def probe(monkeypatch):
    """Replace ``rotorsim.analysis.modes`` by a probe; ``rotorsim.modes`` is wrapped anew."""
    seen = []

    def modes(rig, speed_rpm, fail=False):
        """The probe's docstring."""
        seen.append(_blas_threads())
        if fail:
            raise rotorsim.InputError([rotorsim.Problem("speed_rpm", speed_rpm, "a probe failure")])
        return ("result", rig, speed_rpm)

    cached = rotorsim.__dict__.pop("modes", None)
    # the facade takes the function the registry declares (rotorsim/registry.py)
    monkeypatch.setattr(importlib.import_module("rotorsim.analysis.modes"), "modes", modes)
    yield seen
    rotorsim.__dict__.pop("modes", None)  # drop the wrapped probe
    if cached is not None:
        rotorsim.__dict__["modes"] = cached


def test_limit_is_one_inside_and_restored_after(no_user_setting, probe):
    with threadpool_limits(limits=2, user_api="blas"):
        before = _blas_threads()
        assert set(before) == {2}
        assert rotorsim.modes("rig", 4000.0) == ("result", "rig", 4000.0)
        assert set(probe[0]) == {1}
        assert _blas_threads() == before
        # an analysis that refuses its input still gives the threads back
        with pytest.raises(rotorsim.InputError):
            rotorsim.modes("rig", -1.0, fail=True)
        assert set(probe[1]) == {1}
        assert _blas_threads() == before


@pytest.mark.parametrize("var", USER_VARIABLES)
def test_a_user_setting_wins(no_user_setting, probe, monkeypatch, var):
    monkeypatch.setenv(var, "2")
    with threadpool_limits(limits=2, user_api="blas"):
        rotorsim.modes("rig", 0.0)
        assert set(probe[0]) == {2}


def test_an_empty_variable_is_no_setting(no_user_setting, monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "")
    with threadpool_limits(limits=2, user_api="blas"), blas_limited():
        assert set(_blas_threads()) == {1}


def test_every_exported_analysis_is_wrapped_with_its_docstring():
    for name in rotorsim._ANALYSES:
        api, real = getattr(rotorsim, name), registry.analysis(name).load()
        assert api.__wrapped__ is real
        assert api.__doc__ == real.__doc__ and api.__name__ == real.__name__
        assert getattr(rotorsim, name) is api  # wrapped once, then cached
