"""Minimality: controllable/observable parts by orthogonal staircase, Hankel singular values."""
from __future__ import annotations

import numpy as np
from scipy import linalg

from .statespace import StateSpace


def _controllable_basis(A: np.ndarray, B: np.ndarray, tol: float) -> np.ndarray:
    """Orthonormal basis of the controllable subspace (Van Dooren's staircase).

    Only orthogonal transformations are used, unlike the controllability matrix
    ``[B, AB, A^2 B, ...]`` whose columns lose all accuracy for spread eigenvalues.
    """
    n = A.shape[0]
    scale_a = max(np.linalg.norm(A, 2), 1e-300)
    # each input on its own scale: channels in V and in m may differ by many decades,
    # and scaling an input changes nothing about what it can reach
    norms = np.linalg.norm(B, axis=0)
    B = B[:, norms > 0] / norms[norms > 0]
    T = np.eye(n)
    At = A / scale_a
    block = B
    done = 0
    while done < n:
        U, s, _ = np.linalg.svd(block, full_matrices=True)
        r = int(np.count_nonzero(s > tol))
        if r == 0:
            break
        Q = np.eye(n)
        Q[done:, done:] = U
        T = T @ Q
        At = Q.T @ At @ Q
        block = At[done + r:, done:done + r]
        done += r
    return T[:, :done]


def minreal(sys: StateSpace, tol: float = 1e-9) -> StateSpace:
    """Remove uncontrollable and unobservable states.

    Examples
    --------
    >>> from rotorsim.lti import ss
    >>> g = ss([[-1.0, 0.0], [0.0, -2.0]], [[1.0], [0.0]], [[1.0, 1.0]], [[0.0]])
    >>> minreal(g).n_states
    1
    """
    if sys.n_states == 0:
        return sys
    Vc = _controllable_basis(sys.A, sys.B, tol)
    A, B, C = Vc.T @ sys.A @ Vc, Vc.T @ sys.B, sys.C @ Vc
    if A.shape[0] == 0:
        return StateSpace(np.zeros((0, 0)), np.zeros((0, sys.n_inputs)),
                          np.zeros((sys.n_outputs, 0)), sys.D)
    Vo = _controllable_basis(A.T, C.T, tol)
    return StateSpace(Vo.T @ A @ Vo, Vo.T @ B, C @ Vo, sys.D)


def hankel_singular_values(sys: StateSpace) -> np.ndarray:
    """Hankel singular values of a stable system, largest first."""
    if not sys.is_stable():
        raise ValueError("Hankel singular values need a stable system")
    Wc = linalg.solve_continuous_lyapunov(sys.A, -sys.B @ sys.B.T)
    Wo = linalg.solve_continuous_lyapunov(sys.A.T, -sys.C.T @ sys.C)
    ev = np.linalg.eigvals(Wc @ Wo)
    return np.sort(np.sqrt(np.abs(ev.real)))[::-1]
