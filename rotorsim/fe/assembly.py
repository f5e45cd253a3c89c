"""Assembly of global M, K, C, G in LAPACK band storage.

Equation of motion, spin speed Omega (rad/s):

    M q'' + (C(Omega) + Omega G) q' + K(Omega) q = f(t)

Shaft elements are computed together and scattered by the numba kernels in
:mod:`rotorsim.fe.shaft_kernels`; disks, housings and bearings are few and are
placed with vectorized numpy.  Bearing and housing coefficients that depend on
speed are kept apart as (row, col, sign, coefficient) entries and added per
speed.

Shaft damping, where a section gives it, is ``alpha M_e + beta K_e`` per element
(stationary frame) plus internal damping ``eta K_e`` acting on the velocity
relative to the spinning shaft: in the fixed frame that is
``eta K_e q' - Omega eta K_e J q``, so it adds ``eta K_e`` to C and the
circulatory (skew-symmetric) ``Kc = -eta K_e J`` per unit spin speed to K, ``J``
turning each node's (x, y) and (rot_x, rot_y) by +90 degrees about z.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..model.model import Model
from ..rig.types import BEARING_COEFFICIENTS, Coefficient
from .shaft_kernels import scatter_banded, shaft_element_matrices

_SHEAR = {"timoshenko": True, "rayleigh": False, "euler": False}
_ROTARY = {"timoshenko": True, "rayleigh": True, "euler": False}
_PAIR = {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}
RPM = 2.0 * np.pi / 60.0       # rad/s per rpm
# +90 degrees about z on one element's DOFs (x, y, rot_x, rot_y) of both nodes
_TURN = np.kron(np.eye(4), np.array([[0.0, -1.0], [1.0, 0.0]]))


@dataclass
class SpeedEntries:
    """Speed-dependent coefficients: global (row, col) += sign * coefficient(speed)."""

    rows: np.ndarray
    cols: np.ndarray
    signs: np.ndarray
    which: np.ndarray          # index into ``coefficients``
    coefficients: list         # list[Coefficient]

    def values(self, speeds_rpm) -> np.ndarray:
        """(n_speeds, n_entries) signed values at every speed."""
        speeds = np.atleast_1d(np.asarray(speeds_rpm, float))
        if not self.coefficients or not self.rows.size:
            return np.zeros((speeds.size, self.rows.size))
        table = np.array([np.broadcast_to(c.at(speeds), speeds.shape) for c in self.coefficients])
        return (table[self.which] * self.signs[:, None]).T


@dataclass
class GlobalMatrices:
    """Global matrices in band storage, ``ab[bw + i - j, j] = A[i, j]``."""

    n: int
    bw: int
    M: np.ndarray
    K: np.ndarray          # speed-independent part of K
    C: np.ndarray          # speed-independent part of C
    G: np.ndarray          # gyroscopic matrix per unit spin speed (rad/s)
    Kc: np.ndarray         # circulatory stiffness per unit spin speed (internal damping)
    k_speed: SpeedEntries
    c_speed: SpeedEntries
    fixed_dofs: np.ndarray

    def stiffness_damping_at(self, speed_rpm: float) -> tuple[np.ndarray, np.ndarray]:
        """Band-stored K and C at one speed (speed-dependent entries and Omega Kc added)."""
        K = self.K + (speed_rpm * RPM) * self.Kc
        C = self.C.copy()
        for target, entries in ((K, self.k_speed), (C, self.c_speed)):
            if entries.rows.size:
                vals = entries.values([speed_rpm])[0]
                np.add.at(target, (self.bw + entries.rows - entries.cols, entries.cols), vals)
        return K, C

    def to_sparse(self, ab: np.ndarray) -> sp.csr_matrix:
        offsets = self.bw - np.arange(2 * self.bw + 1)
        return sp.dia_matrix((ab, offsets), shape=(self.n, self.n)).tocsr()

    def to_dense(self, ab: np.ndarray) -> np.ndarray:
        return self.to_sparse(ab).toarray()


def _connection_entries(model: Model):
    """(kind, row, col, sign, Coefficient) of every bearing and housing coefficient."""
    out = []
    for b in model.rig.bearings:
        shaft = int(model.node_dof[model.mesh.node_at(b.x)])
        house = model.housing_dof.get(b.name)
        for key in BEARING_COEFFICIENTS:
            coef = b.coefficient(key)
            if coef.is_constant and coef.value == 0.0:
                continue
            a, c = _PAIR[key[1:]]
            out.append((key[0], shaft + a, shaft + c, 1.0, coef))
            if house is not None:
                out.append((key[0], shaft + a, house + c, -1.0, coef))
                out.append((key[0], house + a, shaft + c, -1.0, coef))
                out.append((key[0], house + a, house + c, 1.0, coef))
        if house is not None:
            for key in BEARING_COEFFICIENTS:
                coef = b.housing.coefficient(key)
                if coef.is_constant and coef.value == 0.0:
                    continue
                a, c = _PAIR[key[1:]]
                out.append((key[0], house + a, house + c, 1.0, coef))
    return out


def _speed_entries(items) -> SpeedEntries:
    coefs: list[Coefficient] = []
    index: dict[int, int] = {}
    which = []
    for *_, coef in items:
        if id(coef) not in index:
            index[id(coef)] = len(coefs)
            coefs.append(coef)
        which.append(index[id(coef)])
    arr = lambda k, dt: np.array([it[k] for it in items], dtype=dt).reshape(-1)  # noqa: E731
    return SpeedEntries(rows=arr(1, np.int64), cols=arr(2, np.int64), signs=arr(3, float),
                        which=np.array(which, dtype=np.int64), coefficients=coefs)


def assemble_global_matrices(model: Model) -> GlobalMatrices:
    """Assemble M, K, C and G of ``model`` in band storage."""
    n, bw = model.n_dof, model.bandwidth
    mesh = model.mesh
    shape = (2 * bw + 1, n)
    M, K, C, G, Kc = (np.zeros(shape) for _ in range(5))
    beam = model.beam
    if mesh.n_elements:
        Ke, Me, Ge = shaft_element_matrices(mesh.length, mesh.od, mesh.id, mesh.E, mesh.G,
                                            mesh.rho, mesh.kappa, _SHEAR[beam], _ROTARY[beam])
        dofs = model.element_dofs()
        scatter_banded(K, bw, dofs, Ke)
        scatter_banded(M, bw, dofs, Me)
        scatter_banded(G, bw, dofs, Ge)
        eta = mesh.damping_internal[:, None, None]
        if np.any(mesh.damping_alpha) or np.any(mesh.damping_beta) or np.any(eta):
            beta = mesh.damping_beta[:, None, None] + eta
            scatter_banded(C, bw, dofs, mesh.damping_alpha[:, None, None] * Me + beta * Ke)
        if np.any(eta):
            scatter_banded(Kc, bw, dofs, np.ascontiguousarray(-eta * (Ke @ _TURN)))
    disks = model.rig.disks
    if disks:
        d0 = model.node_dof[[mesh.node_at(d.x) for d in disks]]
        mass = np.array([d.mass for d in disks])
        Id = np.array([d.Id for d in disks])
        Ip = np.array([d.Ip for d in disks])
        np.add.at(M[bw], d0, mass)
        np.add.at(M[bw], d0 + 1, mass)
        np.add.at(M[bw], d0 + 2, Id)
        np.add.at(M[bw], d0 + 3, Id)
        # rot_x row: +Ip Omega rot_y'; rot_y row: -Ip Omega rot_x'
        np.add.at(G, (bw + (d0 + 2) - (d0 + 3), d0 + 3), Ip)
        np.add.at(G, (bw + (d0 + 3) - (d0 + 2), d0 + 2), -Ip)
    for b in model.rig.bearings:
        if b.housing is not None:
            h = model.housing_dof[b.name]
            M[bw, h] += b.housing.mass
            M[bw, h + 1] += b.housing.mass
    constant = {"k": [], "c": []}
    varying = {"k": [], "c": []}
    for item in _connection_entries(model):
        (constant if item[4].is_constant else varying)[item[0]].append(item)
    for kind, target in (("k", K), ("c", C)):
        for _, i, j, sign, coef in constant[kind]:
            target[bw + i - j, j] += sign * float(coef.value)
    return GlobalMatrices(n=n, bw=bw, M=M, K=K, C=C, G=G, Kc=Kc,
                          k_speed=_speed_entries(varying["k"]),
                          c_speed=_speed_entries(varying["c"]),
                          fixed_dofs=model.fixed_dofs)


def restrict_to_free(mats: GlobalMatrices) -> tuple[GlobalMatrices, np.ndarray]:
    """The matrices on the free DOFs (ideal supports removed), and those DOFs."""
    from .banded import restrict_band

    free = np.setdiff1d(np.arange(mats.n), mats.fixed_dofs)
    if free.size == mats.n:
        return mats, free
    new_index = -np.ones(mats.n, dtype=np.int64)
    new_index[free] = np.arange(free.size)

    def entries(e: SpeedEntries) -> SpeedEntries:
        keep = (new_index[e.rows] >= 0) & (new_index[e.cols] >= 0)
        return SpeedEntries(rows=new_index[e.rows[keep]], cols=new_index[e.cols[keep]],
                            signs=e.signs[keep], which=e.which[keep], coefficients=e.coefficients)

    band = lambda ab: restrict_band(ab, mats.bw, free)  # noqa: E731
    return GlobalMatrices(n=free.size, bw=mats.bw, M=band(mats.M), K=band(mats.K), C=band(mats.C),
                          G=band(mats.G), Kc=band(mats.Kc), k_speed=entries(mats.k_speed),
                          c_speed=entries(mats.c_speed),
                          fixed_dofs=np.zeros(0, dtype=np.int64)), free
