"""One BLAS thread around the public analyses, unless the user chose a thread count.

rotorsim's dense products are small (ARPACK's shift-invert steps, eigenproblems of a
few hundred states): BLAS threads buy nothing there and, on a busy machine, cost far
more in contention than they save (on a loaded 2-core machine ``rotorsim.modes`` of a
200-element rotor took 0.38 s with the default threads against 0.045 s with one). The
command line sets the thread variables before numpy loads (``rotorsim.cli.entry``);
Python users import numpy themselves, so the limit is applied per call instead, with
threadpoolctl, and lifted when the call returns.

Examples
--------
>>> from rotorsim.threads import one_blas_thread, blas_limited
>>> @one_blas_thread
... def my_analysis(rig):
...     ...
>>> with blas_limited():                # doctest: +SKIP
...     rotorsim.analysis.modes(rig, 4000.0)
"""
from __future__ import annotations

import functools
import os
import threading
from contextlib import contextmanager

#: variables through which a user sets BLAS threads; any one set (non-empty) is respected
USER_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def user_chose_threads() -> bool:
    """True when one of :data:`USER_VARIABLES` is set: the user's choice then stands."""
    return any(os.environ.get(var, "").strip() for var in USER_VARIABLES)


@contextmanager
def blas_limited():
    """Run the block with one BLAS thread, restoring the previous counts afterwards.

    Does nothing when the user set a thread variable (:func:`user_chose_threads`).
    Only BLAS libraries already loaded are limited; the wrapped analyses load numpy
    and scipy before they are called.
    """
    if user_chose_threads() or getattr(_inside, "depth", 0):
        # nested (an analysis called by a study case or another analysis): already one
        # thread, and threadpoolctl's scan of the loaded libraries costs ~3 ms a call
        yield
        return
    from threadpoolctl import threadpool_limits

    _inside.depth = 1
    try:
        with threadpool_limits(limits=1, user_api="blas"):
            yield
    finally:
        _inside.depth = 0


_inside = threading.local()


def one_blas_thread(func):
    """Decorator: ``func`` runs inside :func:`blas_limited`; name and docstring kept."""
    @functools.wraps(func)
    def limited(*args, **kwargs):
        with blas_limited():
            return func(*args, **kwargs)
    return limited
