"""Test-wide settings.

One BLAS thread, as the command line uses (see rotorsim.cli.entry): the suite's
matrices are small, and on a shared 2-core machine BLAS threads only contend.
Set before anything imports numpy; a value already in the environment wins.
"""
import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
