"""A run-up's closed loop split at its controller: the same trapezoid, a step in O(N).

A controller of ``n_c`` states (a 300-state ``state_space`` block) made every step of the
dense kernel (:func:`rotorsim.fe.transient_kernels.trapezoid_block`) a product with an
``N x N`` matrix, ``N = n_p + n_c``, and every speed band two ``N x N`` solves and three
``N x N x N`` products.  The controller's block ``A_c`` of the closed loop does not depend
on speed, its couplings to the plant have rank at most the number of actuators (commands)
and of sensors (readings), and in the real modal coordinates of ``A_c`` (``A_c = V Lambda
V^-1``, Lambda of 1x1 and 2x2 blocks) the implicit matrix of the trapezoid is block
diagonal there.  :func:`~rotorsim.fe.transient_kernels.split_block` solves the step by a
Schur complement on the plant's ``n_p`` states.  It is the same recurrence in other
coordinates (the trapezoid is invariant under a change of basis), so it agrees with the
dense kernel to round-off times ``cond(V)`` (tests/test_runup_split.py).

The split is used when the controller has at least ``MIN_STATES`` states, is continuous,
its modal basis is well conditioned (``cond(V) <= MAX_COND``) and the explicit terms
(speed and alpha derivatives, inputs) act on the plant's states only; otherwise the dense
kernel runs as before.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MIN_STATES = 24          # below this the dense kernel is as fast (N^2 small next to the overheads)
MAX_COND = 1e6           # of the controller's modal basis: at most ~1e-10 lost to the change of basis
RANK_TOL = 1e-13         # singular values below this fraction of the largest are round-off


def _real_modal(Ac):
    """``(V, Vinv, first, size, Lambda blocks)`` or None when ``Ac`` has no well-conditioned
    real block-diagonal form."""
    lam, W = np.linalg.eig(Ac)
    n = Ac.shape[0]
    scale = max(float(np.max(np.abs(lam))), 1e-300)
    cols, first, size, used = [], [], [], np.zeros(n, bool)
    for k in np.argsort(-lam.imag, kind="stable"):      # Im > 0 first; each takes its conjugate
        if used[k]:
            continue
        used[k] = True
        if abs(lam[k].imag) <= 1e-12 * scale:
            first.append(len(cols))
            size.append(1)
            cols.append(W[:, k].real if np.linalg.norm(W[:, k].real) >= np.linalg.norm(W[:, k].imag)
                        else W[:, k].imag)
            continue
        mate = np.flatnonzero(~used & (np.abs(lam - np.conj(lam[k])) <= 1e-10 * scale))
        if not mate.size:
            return None
        used[mate[0]] = True
        first.append(len(cols))
        size.append(2)
        cols.extend([W[:, k].real, W[:, k].imag])
    V = np.array(cols).T
    if len(cols) != n or not np.all(np.isfinite(V)) or np.linalg.cond(V) > MAX_COND:
        return None
    Vinv = np.linalg.inv(V)
    Lam = Vinv @ Ac @ V
    mask = np.zeros((n, n), bool)
    for j, s in zip(first, size):
        mask[j:j + s, j:j + s] = True
    if np.max(np.abs(Lam[~mask]), initial=0.0) > 1e-9 * max(np.max(np.abs(Ac)), 1e-300):
        return None
    return V, Vinv, np.array(first), np.array(size), Lam


def _factor(M):
    """``(P, Q)`` with ``P @ Q == M`` to ``RANK_TOL`` of its norm, of the smallest rank."""
    if not np.any(M):
        return np.zeros((M.shape[0], 1)), np.zeros((1, M.shape[1]))
    Us, s, Vt = np.linalg.svd(M, full_matrices=False)
    k = int(np.sum(s > RANK_TOL * s[0]))
    return np.ascontiguousarray(Us[:, :k] * s[:k]), np.ascontiguousarray(Vt[:k])


@dataclass
class ControllerSplit:
    """The change of basis and the constant parts of the split (made once per run-up)."""

    n_p: int
    V: np.ndarray
    Vinv: np.ndarray
    first: np.ndarray        # each Lambda block's first index among the controller states
    size: np.ndarray
    Lam: np.ndarray

    @classmethod
    def make(cls, plant, cl):
        """The split of the closed loop ``cl`` (a FirstOrder), or None when it does not apply."""
        ctrl = plant.controller if plant.closed else None
        if ctrl is None or ctrl.sampled or ctrl.n_states < MIN_STATES:
            return None
        xc = cl.parts["controller_states"]
        if xc.stop != cl.A.shape[0] or not np.array_equal(cl.A[xc, xc], ctrl.A):
            return None
        modal = _real_modal(np.asarray(ctrl.A, float))
        return None if modal is None else cls(xc.start, *modal)

    def to_split(self, x):
        return np.concatenate([x[:self.n_p], self.Vinv @ x[self.n_p:]])

    def from_split(self, x):
        return np.concatenate([x[:self.n_p], self.V @ x[self.n_p:]])

    def columns(self, R):
        """Rows over the state (outputs, commands) in split coordinates."""
        return np.ascontiguousarray(np.hstack([R[:, :self.n_p], R[:, self.n_p:] @ self.V]))

    def explicit_on_plant(self, *mats) -> bool:
        """Whether the explicit terms' matrices act on and from the plant's states only."""
        n = self.n_p
        return all(not np.any(M[n:]) and (M.shape[1] != M.shape[0] or not np.any(M[:, n:])) for M in mats)

    def block(self, Af, h):
        """The per-band arrays of :func:`split_block`: ``(Sinv, P1, P2, W1, Q2, first, size,
        blocks)`` for the frozen matrix ``Af`` (original coordinates) and step ``h``."""
        n = self.n_p
        Lpp = np.eye(n) - 0.5 * h * Af[:n, :n]
        Apc, Acp = Af[:n, n:], Af[n:, :n]
        key = getattr(self, "_key", None)
        if key is None or key[0] != h or not (np.array_equal(key[1], Apc) and np.array_equal(key[2], Acp)):
            # the couplings do not depend on speed (but for a speed-dependent bearing mass):
            # factored once
            P1, P2 = _factor(-0.5 * h * (Apc @ self.V))
            Q1, Q2 = _factor(-0.5 * h * (self.Vinv @ Acp))
            blocks = self._inverse_blocks(h)
            W1 = np.zeros((self.Lam.shape[0], Q1.shape[1]))
            for b, (j, s) in enumerate(zip(self.first, self.size)):
                W1[j:j + s] = blocks[b, :s, :s] @ Q1[j:j + s]
            self._key = (h, Apc.copy(), Acp.copy(), P1, P2, np.ascontiguousarray(W1), Q2, blocks,
                         P1 @ ((P2 @ W1) @ Q2))
        _, _, _, P1, P2, W1, Q2, blocks, low = self._key
        return (np.ascontiguousarray(np.linalg.inv(Lpp - low)), P1, P2, W1, Q2, self.first + n,
                np.ascontiguousarray(self.size), blocks)

    def _inverse_blocks(self, h):
        """``(I - h/2 Lambda_b)^-1`` of each 1x1 / 2x2 block, in closed form."""
        blocks = np.zeros((self.first.size, 2, 2))
        for b, (j, s) in enumerate(zip(self.first, self.size)):
            m = np.eye(s) - 0.5 * h * self.Lam[j:j + s, j:j + s]
            if s == 1:
                blocks[b, 0, 0] = 1.0 / m[0, 0]
            else:
                det = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
                blocks[b] = np.array([[m[1, 1], -m[0, 1]], [-m[1, 0], m[0, 0]]]) / det
        return blocks
