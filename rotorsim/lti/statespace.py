"""State-space systems ``x' = A x + B u, y = C x + D u`` and their interconnection."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class StateSpace:
    """A continuous-time LTI system.

    Create with :func:`ss`, or realize a transfer function with
    :func:`rotorsim.lti.realize`.  Systems with no states (pure gains) are allowed.

    Examples
    --------
    >>> g = ss([[-2.0]], [[2.0]], [[1.0]], [[0.0]])
    >>> g.dcgain()
    array([[1.]])
    >>> g.poles()
    array([-2.+0.j])
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray

    def __post_init__(self):
        A = np.atleast_2d(np.asarray(self.A, dtype=float)) if np.size(self.A) else np.zeros((0, 0))
        D = np.atleast_2d(np.asarray(self.D, dtype=float))
        n = A.shape[0]
        p, m = D.shape
        B = np.asarray(self.B, dtype=float).reshape(n, m)
        C = np.asarray(self.C, dtype=float).reshape(p, n)
        if A.shape != (n, n):
            raise ValueError(f"A must be square, got {A.shape}")
        for name, mat in (("A", A), ("B", B), ("C", C), ("D", D)):
            if not np.all(np.isfinite(mat)):
                raise ValueError(f"{name} has non-finite entries")
        for name, mat in (("A", A), ("B", B), ("C", C), ("D", D)):
            object.__setattr__(self, name, mat)

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def n_inputs(self) -> int:
        return self.D.shape[1]

    @property
    def n_outputs(self) -> int:
        return self.D.shape[0]

    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.A).astype(complex) if self.n_states else np.zeros(0, complex)

    def is_stable(self) -> bool:
        return bool(np.all(self.poles().real < 0))

    def __call__(self, s) -> np.ndarray:
        """Response ``C (sI - A)^-1 B + D`` at complex ``s``: shape ``s.shape + (p, m)``."""
        s = np.asarray(s, dtype=complex)
        flat = s.reshape(-1)
        out = np.empty((flat.size, self.n_outputs, self.n_inputs), dtype=complex)
        out[:] = self.D
        if self.n_states:
            eye = np.eye(self.n_states)
            lhs = flat[:, None, None] * eye - self.A
            x = np.linalg.solve(lhs, np.broadcast_to(self.B, (flat.size,) + self.B.shape))
            out += self.C @ x
        return out.reshape(s.shape + (self.n_outputs, self.n_inputs))

    def freqresp(self, f_hz) -> np.ndarray:
        """Response at frequencies in Hz, shape ``(len(f), p, m)``."""
        return self(2j * np.pi * np.asarray(f_hz, dtype=float))

    def dcgain(self) -> np.ndarray:
        """Static gain ``D - C A^-1 B`` (real), shape ``(p, m)``."""
        return self(np.array(0.0)).real

    def similarity(self, T: np.ndarray) -> "StateSpace":
        """The same system in coordinates ``x = T z``."""
        Ti = np.linalg.inv(T)
        return StateSpace(Ti @ self.A @ T, Ti @ self.B, self.C @ T, self.D)

    def __repr__(self) -> str:
        return (f"StateSpace(states={self.n_states}, inputs={self.n_inputs}, "
                f"outputs={self.n_outputs})")


def ss(A, B, C, D) -> StateSpace:
    """State-space system from its four matrices."""
    return StateSpace(A, B, C, D)


def resolvent_at(points, A, B) -> np.ndarray:
    """``(p I - A)^-1 B`` at every point ``p``: (len(points), n, m).

    A point on an eigenvalue of ``A`` (an integrator's pole at s = 0, or z = 1 of its
    sampled form) has no value: there the response is taken at the point moved by 1e-12 of
    ``A``'s scale, a finite stand-in for the limit (the loop through such a block is then
    stiff, as the limit makes it: an integrator holds its input at zero).

    Examples
    --------
    >>> out = resolvent_at(np.array([0.0, 1.0j]), np.zeros((1, 1)), np.ones((1, 1)))
    >>> bool(abs(out[0, 0, 0]) > 1e8), complex(out[1, 0, 0])
    (True, -1j)
    """
    points = np.atleast_1d(np.asarray(points, complex))
    n = A.shape[0]
    lhs = points[:, None, None] * np.eye(n)[None] - A[None]
    rhs = np.broadcast_to(B, (points.size,) + B.shape)
    try:
        return np.linalg.solve(lhs, rhs)
    except np.linalg.LinAlgError:
        scale = max(float(np.max(np.abs(np.linalg.eigvals(A)))) if n else 0.0, 1.0)
        moved = points.copy()
        for k in range(points.size):
            if np.linalg.cond(lhs[k]) > 1e15:
                moved[k] = points[k] + 1e-12 * scale
        lhs = moved[:, None, None] * np.eye(n)[None] - A[None]
        return np.linalg.solve(lhs, rhs)


def gain(D) -> StateSpace:
    """A static gain (no states)."""
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return StateSpace(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D)


def _blockdiag(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.zeros((a.shape[0] + b.shape[0], a.shape[1] + b.shape[1]))
    out[: a.shape[0], : a.shape[1]] = a
    out[a.shape[0]:, a.shape[1]:] = b
    return out


def series(first: StateSpace, second: StateSpace) -> StateSpace:
    """``second`` driven by the output of ``first`` (y = G2 G1 u).

    Examples
    --------
    >>> g = series(gain([[2.0]]), gain([[3.0]]))
    >>> g.D
    array([[6.]])
    """
    if first.n_outputs != second.n_inputs:
        raise ValueError("series: outputs of the first must match inputs of the second")
    n1 = first.n_states
    A = _blockdiag(first.A, second.A)
    A[n1:, :n1] = second.B @ first.C
    B = np.vstack([first.B, second.B @ first.D])
    C = np.hstack([second.D @ first.C, second.C])
    return StateSpace(A, B, C, second.D @ first.D)


def parallel(a: StateSpace, b: StateSpace) -> StateSpace:
    """Same inputs, outputs added: ``y = (Ga + Gb) u``."""
    if (a.n_inputs, a.n_outputs) != (b.n_inputs, b.n_outputs):
        raise ValueError("parallel: systems must have the same inputs and outputs")
    return StateSpace(_blockdiag(a.A, b.A), np.vstack([a.B, b.B]),
                      np.hstack([a.C, b.C]), a.D + b.D)


def join_inputs(a: StateSpace, b: StateSpace) -> StateSpace:
    """Inputs stacked, outputs added: ``y = Ga u1 + Gb u2``."""
    if a.n_outputs != b.n_outputs:
        raise ValueError("join_inputs: systems must have the same number of outputs")
    return StateSpace(_blockdiag(a.A, b.A), _blockdiag(a.B, b.B),
                      np.hstack([a.C, b.C]), np.hstack([a.D, b.D]))


def feedback(plant: StateSpace, controller: StateSpace, sign: float = -1.0) -> StateSpace:
    """Closed loop ``u = r + sign * K y``: returns the map from ``r`` to ``y``.

    Examples
    --------
    >>> cl = feedback(ss([[0.0]], [[1.0]], [[1.0]], [[0.0]]), gain([[4.0]]))
    >>> cl.poles()
    array([-4.+0.j])
    """
    P, K = plant, controller
    if K.n_inputs != P.n_outputs or K.n_outputs != P.n_inputs:
        raise ValueError("feedback: controller shape does not fit the plant")
    # u = r + sign K (C x + D u) with K's own states: solve the algebraic loop.
    E = np.eye(P.n_inputs) - sign * K.D @ P.D
    Ei = np.linalg.inv(E)
    np_, nk = P.n_states, K.n_states
    # u = Ei (r + sign (Kc xk + Kd Pc xp))
    Ux = Ei @ np.hstack([sign * K.D @ P.C, sign * K.C])
    Ur = Ei
    Y = np.hstack([P.C, np.zeros((P.n_outputs, nk))]) + P.D @ Ux
    A = _blockdiag(P.A, K.A) + np.vstack([P.B @ Ux, np.zeros((nk, np_ + nk))])
    # the controller sees y
    A[np_:, :] += K.B @ Y
    B = np.vstack([P.B @ Ur, K.B @ P.D @ Ur])
    return StateSpace(A, B, Y, P.D @ Ur)
