"""The bearing-model layer: tables keep their semantics, plug-ins by entry point, and
the statics (bearing loads under gravity) against the lever rule and a continuous beam
worked by hand."""
import importlib

import numpy as np
import pytest

from rotorsim.bearings import (BearingLoadError, BearingModel, Coefficient, ConstantBearing,
                               TabulatedBearing, get_bearing_type, registered_bearing_types)
from rotorsim.fe.statics import GRAVITY, static_solution
from rotorsim.plant.build import build_structure
from rotorsim.rig import load_rig
from rotorsim.rig.loader import rig_from_dict


def test_tabulated_bearing_interpolates_and_holds_like_the_speed_table():
    kxx = Coefficient((1.0e7, 3.0e7, 2.0e7), (100.0, 1100.0, 2100.0))
    b = TabulatedBearing({"kxx": kxx, "cyy": Coefficient(50.0)})
    speeds = np.array([0.0, 100.0, 600.0, 1100.0, 1600.0, 2100.0, 5000.0])
    # by hand: held below and above the table, linear between its points
    expected = [1.0e7, 1.0e7, 2.0e7, 3.0e7, 2.5e7, 2.0e7, 2.0e7]
    np.testing.assert_array_equal(b.coefficients(speeds).K[:, 0, 0], expected)
    np.testing.assert_array_equal(b.coefficients(speeds).C[:, 1, 1], 50.0)
    assert b.coefficients(600.0).K[1, 1] == 0.0 and b.entry("kxx") is kxx
    assert not b.is_constant and ConstantBearing(K=np.eye(2)).is_constant


def test_from_table_round_trip():
    speeds = [0.0, 1000.0]
    K = np.array([[[1, 2], [3, 4]], [[5, 6], [7, 8]]], float)
    b = TabulatedBearing.from_table(speeds, K, 10 * K)
    np.testing.assert_array_equal(b.coefficients(500.0).K, [[3, 4], [5, 6]])
    np.testing.assert_array_equal(b.coefficients(500.0).C, [[30, 40], [50, 60]])


def _disk_masses(rig):
    return {d.name: (d.x, d.mass) for d in rig.disks}


def test_statics_equal_the_lever_rule_on_two_bearings():
    rig = load_rig("rigs/friswell_5_9_1.yaml")
    st = build_structure(rig)
    sol = static_solution(st.layout, st.elements)
    # by hand: shaft weight half on each bearing, each disk by the lever rule (b1 x=0, b2 x=1.5)
    length, od, rho = 1.5, 0.05, 7810.0
    shaft = rho * np.pi * od ** 2 / 4 * length * GRAVITY
    w1, w2 = shaft / 2, shaft / 2
    for x, m in _disk_masses(rig).values():
        w1 += m * GRAVITY * (length - x) / length
        w2 += m * GRAVITY * x / length
    assert sol.bearing_loads["b1"][1] == pytest.approx(-w1, rel=1e-10)
    assert sol.bearing_loads["b2"][1] == pytest.approx(-w2, rel=1e-10)
    assert abs(sol.bearing_loads["b1"][0]) < 1e-9 * w1
    assert sol.total_force[1] == pytest.approx(-(w1 + w2), rel=1e-12)
    # a given station force: 120 N down at x = 1.2 m adds 120 * 0.3/1.5 and 120 * 1.2/1.5
    more = static_solution(st.layout, st.elements, forces=[(1.0, 30.0, -120.0)])
    assert more.bearing_loads["b1"] - sol.bearing_loads["b1"] == pytest.approx([10.0, -40.0], rel=1e-9)
    assert more.bearing_loads["b2"] - sol.bearing_loads["b2"] == pytest.approx([20.0, -80.0], rel=1e-9)


def _three_bearing_beam(k):
    """A uniform Euler beam on three equally spaced bearings, no disks."""
    return rig_from_dict({
        "name": "two spans", "beam": "euler",
        "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 2.0, "od": 0.05, "material": "steel", "elements": 40}],
        "bearings": [{"name": n, "x": x, "kxx": k, "kyy": k}
                     for n, x in (("a", 0.0), ("b", 1.0), ("c", 2.0))]})


def test_statics_on_three_bearings_equal_the_continuous_beam_by_hand():
    """Two equal spans l under a uniform load w on rigid supports: reactions 3/8 wl, 10/8 wl,
    3/8 wl (three-moment equation).  Very stiff bearings stand for rigid ones."""
    rig = _three_bearing_beam(1.0e13)
    st = build_structure(rig)
    sol = static_solution(st.layout, st.elements)
    wl = 7800.0 * np.pi * 0.05 ** 2 / 4 * 1.0 * GRAVITY
    assert sol.bearing_loads["a"][1] == pytest.approx(-3 / 8 * wl, rel=1e-5)
    assert sol.bearing_loads["b"][1] == pytest.approx(-10 / 8 * wl, rel=1e-5)
    assert sol.bearing_loads["c"][1] == pytest.approx(-3 / 8 * wl, rel=1e-5)
    # soft bearings: the shares move toward the rigid-body ones (each 1/3 of 2 wl)
    soft = static_solution(*(lambda s: (s.layout, s.elements))(build_structure(_three_bearing_beam(10.0))))
    assert soft.bearing_loads["b"][1] == pytest.approx(-2 / 3 * wl, rel=1e-3)


@pytest.fixture
def bearing_plugins(tmp_path, monkeypatch):
    dist = tmp_path / "rst_bearing_plugins-0.0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: rst-bearing-plugins\nVersion: 0.0.1\n")
    (dist / "entry_points.txt").write_text(
        "[rotorsim.bearings]\n"
        "rst_spring = rst_bearing_plugin:Spring\n"
        "rst_exploding = rst_bearing_exploding:Thing\n"
        "rst_wrong = rst_bearing_plugin:NotAModel\n")
    (tmp_path / "rst_bearing_exploding.py").write_text("raise SystemExit('bye')\n")
    (tmp_path / "rst_bearing_plugin.py").write_text(
        "import numpy as np\n"
        "from rotorsim.bearings import BearingCoefficients, BearingModel\n"
        "class NotAModel:\n    pass\n"
        "class Spring(BearingModel):\n"
        "    type_name = 'rst_spring'\n"
        "    description = 'k grows with speed'\n"
        "    def __init__(self, k):\n        self.k = k\n"
        "    @classmethod\n"
        "    def from_params(cls, params, key_path='params'):\n        return cls(float(params['k']))\n"
        "    def coefficients(self, speed_rpm, load=None):\n"
        "        s = np.asarray(speed_rpm, float)\n"
        "        K = (self.k * (1 + s / 1000.0))[..., None, None] * np.eye(2)\n"
        "        return BearingCoefficients(K, np.zeros_like(K), np.zeros_like(K))\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    return tmp_path


def test_plugin_models_by_entry_point(bearing_plugins):
    cls = get_bearing_type("rst_spring")
    assert issubclass(cls, BearingModel)
    model = cls.from_params({"k": 2.0e6})
    assert model.entry("kyy").at(1000.0) == pytest.approx(4.0e6)
    assert model.entry("kxy").at(1000.0) == 0.0
    assert "rst_spring" in registered_bearing_types()
    with pytest.raises(BearingLoadError, match="rst_exploding.*SystemExit"):
        get_bearing_type("rst_exploding")
    with pytest.raises(BearingLoadError, match="not a subclass"):
        get_bearing_type("rst_wrong")
    with pytest.raises(KeyError):
        get_bearing_type("no_such_bearing")


def test_a_plugin_model_in_a_rig(bearing_plugins):
    from rotorsim.errors import InputError
    import rotorsim

    def rig(bearing):
        return rig_from_dict({
            "name": "plug-in", "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
            "shaft": [{"length": 1.0, "od": 0.05, "material": "steel", "elements": 4}],
            "bearings": [dict(bearing, name="a", x=0.0), {"name": "b", "x": 1.0, "kxx": 1e7, "kyy": 1e7}]})

    plant = rotorsim.build(rig({"type": "rst_spring", "params": {"k": 2.0e6}}))
    element = next(e for e in plant.structure.elements if getattr(e, "name", None) == "a")
    assert element.model.type_name == "rst_spring"
    K, _ = plant.mats.stiffness_damping_at(3000.0)
    d = plant.structure.free_index[plant.structure.layout.node_dof_at(0.0)]
    K0, _ = plant.mats.stiffness_damping_at(0.0)
    # the model's stiffness enters the assembled K: 2e6 (1 + 3000/1000) at 3000 rpm
    assert K[plant.mats.bw, d] - K0[plant.mats.bw, d] == pytest.approx(2.0e6 * 3.0, rel=1e-12)
    with pytest.raises(InputError, match=r"bearings\[0\].params"):
        rig({"type": "rst_spring", "params": {"kk": 1.0}})
    with pytest.raises(InputError, match=r"bearings\[0\].type"):
        rig({"type": "rst_exploding"})
    with pytest.raises(InputError, match=r"bearings\[0\].type"):
        rig({"type": "no_such_model"})
