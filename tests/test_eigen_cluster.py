"""Issue 13 item 11: modes of a rotor with internal damping with the overdamped cluster
filtered out (rotorsim/analysis/eigen_cluster.py), checked against the dense solve."""
import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim import budget
from rotorsim.analysis import eigen_cluster
from rotorsim.analysis.eigen import backward_error, classify_whirl, damped_modes, lowest_oscillatory, system_at
from rotorsim.rig import rig_from_dict


def _rig(elements, internal=True):
    d = yaml.safe_load(open("rigs/internal_damping.yaml"))
    d["shaft"][0]["elements"] = elements
    if not internal:
        d["shaft"][0].pop("damping")
    return rig_from_dict(d, source="<eta>")


@pytest.fixture(scope="module")
def plant100():
    return rotorsim.build(_rig(100))


@pytest.mark.parametrize("speed", [0.0, 1000.0, 6000.0, 12000.0])
def test_filtered_modes_are_the_dense_modes(plant100, speed, monkeypatch):
    """404 DOFs, 12 modes (the heaviest damped, zeta 0.6 at 725 Hz, beside the cluster at
    -5000 + i Omega): eigenvalues to 1e-8 of the dense solve (measured <= 3.3e-11), backward
    errors at round-off, the same whirl directions; the filtered path is the one that ran."""
    used = []
    real = eigen_cluster.cluster_filtered_modes
    monkeypatch.setattr(eigen_cluster, "cluster_filtered_modes", lambda *a: used.append(1) or real(*a))
    etas = eigen_cluster.internal_damping_values(plant100)
    assert etas == (2e-4,)
    px, py = plant100.structure.pairs()
    a = damped_modes(plant100.mats, speed, 12, px, py, internal_damping=etas)
    b = damped_modes(plant100.mats, speed, 12, px, py, method="dense")
    assert used and real(*system_at(plant100.mats, speed), plant100.mats.bw, 12, speed * np.pi / 30, etas,
                         lowest_oscillatory, 0.9) is not None
    assert np.max(np.abs(a.eigenvalues - b.eigenvalues) / np.abs(b.eigenvalues)) < 1e-8
    M, D, K = system_at(plant100.mats, speed)
    assert np.max(backward_error(M, D, K, plant100.mats.bw, a.eigenvalues, a.shapes)) < 1e-12
    if speed > 0:   # at rest the pairs are degenerate: either basis is right
        assert classify_whirl(a.shapes, px, py) == classify_whirl(b.shapes, px, py)


def test_region_floor_is_below_every_inside_point():
    """|p(1/lambda)| over the region {|lambda| <= R, zeta <= 0.9} is least on its boundary."""
    rng = np.random.default_rng(3)
    roots = [complex(-5000.0, 1257.0)]
    R = 5600.0
    floor = eigen_cluster._region_floor(roots, R, 0.9)
    lam = R * np.sqrt(rng.uniform(0, 1, 20000)) * np.exp(1j * rng.uniform(-np.pi, np.pi, 20000))
    inside = (-lam.real / np.abs(lam)) <= 0.9
    lam = lam[inside]
    val = np.abs(lam - roots[0]) * np.abs(lam - np.conj(roots[0])) / np.abs(lam) ** 3
    assert floor < np.min(val)
    assert floor > 0.2 * np.min(val)            # and not vacuous


def test_campbell_estimate_knows_internal_damping_costs_more():
    on, off = (budget.campbell_estimate(_rig(2000, internal), 49, 8) for internal in (True, False))
    assert on.seconds > 2 * off.seconds and "internal damping" in on.work
