"""Band-storage helpers: restriction to free DOFs, and LAPACK band LU.

Band storage follows LAPACK's general-band layout with kl = ku = bw:
``ab[bw + i - j, j] = A[i, j]``.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack


def band_to_sparse(ab: np.ndarray, bw: int) -> sp.csr_matrix:
    n = ab.shape[1]
    offsets = bw - np.arange(2 * bw + 1)
    return sp.dia_matrix((ab, offsets), shape=(n, n)).tocsr()


def sparse_to_band(A: sp.spmatrix, bw: int) -> np.ndarray:
    A = sp.coo_matrix(A)
    ab = np.zeros((2 * bw + 1, A.shape[0]), dtype=A.dtype)
    np.add.at(ab, (bw + A.row - A.col, A.col), A.data)
    return ab


def restrict_band(ab: np.ndarray, bw: int, free: np.ndarray) -> np.ndarray:
    """The band of A[free][:, free]; removing DOFs never widens the band."""
    A = band_to_sparse(ab, bw)[free][:, free]
    return sparse_to_band(A, bw)


class BandLU:
    """LU factorization of a band matrix (LAPACK ?gbtrf), reused for many solves.

    Examples
    --------
    >>> import numpy as np
    >>> ab = np.array([[0.0, 1.0, 1.0], [4.0, 4.0, 4.0], [1.0, 1.0, 0.0]])
    >>> lu = BandLU(ab, 1)
    >>> x = lu.solve(np.array([5.0, 6.0, 5.0]))
    >>> np.allclose(x, 1.0)
    True
    """

    def __init__(self, ab: np.ndarray, bw: int):
        complex_ = np.iscomplexobj(ab)
        self._trf, self._trs = (lapack.zgbtrf, lapack.zgbtrs) if complex_ else (lapack.dgbtrf, lapack.dgbtrs)
        n = ab.shape[1]
        work = np.zeros((3 * bw + 1, n), dtype=ab.dtype)
        work[bw:] = ab
        self.bw = bw
        self.lu, self.piv, info = self._trf(work, bw, bw)
        if info > 0:
            raise np.linalg.LinAlgError(f"band matrix is singular (pivot {info})")
        if info < 0:  # pragma: no cover - argument error inside LAPACK
            raise ValueError(f"gbtrf argument {-info} invalid")

    def solve(self, b: np.ndarray) -> np.ndarray:
        x, info = self._trs(self.lu, self.bw, self.bw, b, self.piv)
        if info != 0:  # pragma: no cover
            raise ValueError(f"gbtrs argument {-info} invalid")
        return x


def solve_band(ab: np.ndarray, bw: int, b: np.ndarray) -> np.ndarray:
    """Solve A x = b for band-stored A (one right-hand side or several columns)."""
    gbsv = lapack.zgbsv if (np.iscomplexobj(ab) or np.iscomplexobj(b)) else lapack.dgbsv
    dtype = np.complex128 if gbsv is lapack.zgbsv else np.float64
    work = np.zeros((3 * bw + 1, ab.shape[1]), dtype=dtype)
    work[bw:] = ab
    _, _, x, info = gbsv(bw, bw, work, np.asarray(b, dtype=dtype), overwrite_ab=1, overwrite_b=1)
    if info > 0:
        raise np.linalg.LinAlgError(f"band matrix is singular (pivot {info})")
    return x
