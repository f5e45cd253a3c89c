"""Refused parameters: one clear problem per mistake, naming the key path."""
import copy

import pytest

from actuators import get_actuator_type
from rotorsim.errors import MISSING, InputError

PIEZO = {"Ke": 33.0e6, "KH": 15.0e6, "m": 0.09, "me": 0.023, "CH": 500.0, "d33n": 9.0e-7}
HYD = {"G21_inv": {"num": [1.36e6, 8.726], "den": [1.0, 1.285e-4, 1.2638e-8]},
       "G22": {"num": [-0.42, -1.189e-3], "den": [1.0, 1.041e-3, 4.86e-7]}}
GOOD = {"piezo": PIEZO, "hydraulic": HYD}
KP = "actuators[2].params"


def refuse(kind, params):
    with pytest.raises(InputError) as info:
        get_actuator_type(kind).from_params(params, key_path=KP)
    return info.value.problems


def edit(path, value, base=GOOD):
    params = copy.deepcopy(base)
    node = params
    for key in path[:-1]:
        node = node[key]
    if value is MISSING:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return params


def test_good_params_are_accepted():
    get_actuator_type("piezohydraulic").from_params(GOOD, key_path=KP)


def test_missing_parameter():
    (p,) = refuse("piezohydraulic", edit(("piezo", "Ke"), MISSING))
    assert p.key_path == f"{KP}.piezo.Ke" and p.value is MISSING
    assert "missing" in p.message()


def test_negative_parameter():
    (p,) = refuse("piezohydraulic", edit(("piezo", "m"), -0.09))
    assert p.key_path == f"{KP}.piezo.m" and p.value == -0.09 and "> 0" in p.expected


def test_several_mistakes_are_reported_together():
    params = edit(("piezo", "CH"), "lots", edit(("piezo", "me"), -1.0))
    paths = {p.key_path for p in refuse("piezohydraulic", params)}
    assert paths == {f"{KP}.piezo.CH", f"{KP}.piezo.me"}


def test_unknown_key_is_not_ignored():
    (p,) = refuse("piezohydraulic", edit(("piezo", "Kee"), 1.0))
    assert p.key_path == f"{KP}.piezo.Kee" and "allowed keys" in p.expected


def test_wrong_shapes():
    (p,) = refuse("piezohydraulic", edit(("hydraulic", "G22", "num"), -0.42))
    assert p.key_path == f"{KP}.hydraulic.G22.num" and "list of numbers" in p.expected
    (p,) = refuse("piezohydraulic", edit(("hydraulic", "G21_inv"), [1.36e6, 8.726]))
    assert p.key_path == f"{KP}.hydraulic.G21_inv" and "{num" in p.expected
    (p,) = refuse("piezohydraulic", edit(("piezo",), [1, 2, 3]))
    assert p.key_path == f"{KP}.piezo"
    (p,) = refuse("piezohydraulic", edit(("hydraulic", "G22", "den"), []))
    assert p.key_path == f"{KP}.hydraulic.G22.den"
    (p,) = refuse("pusher", "k = 5")
    assert p.key_path == KP and "mapping" in p.expected


def test_improper_transfer_function():
    bad = edit(("hydraulic", "G21_inv", "num"), [1.36e6, 8.726, 1.0e-3, 1.0e-9])
    (p,) = refuse("piezohydraulic", bad)
    assert p.key_path == f"{KP}.hydraulic.G21_inv.num" and "proper" in p.expected
    (p,) = refuse("transfer_function", {"command": {"num": [1.0, 1.0], "den": [1.0]}})
    assert p.key_path == f"{KP}.command.num"


def test_literal_eq66_is_refused_naming_block_and_pole():
    literal = edit(("hydraulic", "G21_inv", "den"), [1.0, 1.285e-4, -1.2638e-8])
    (p,) = refuse("piezohydraulic", literal)
    assert p.key_path == f"{KP}.hydraulic.G21_inv.den"
    assert "G21_inv" in p.expected and "right-half-plane" in p.expected
    # the pole named is the real one: 1 + 1.285e-4 s - 1.2638e-8 s^2 = 0 at s = +15329
    assert "+15329" in p.expected or "15329" in p.expected
    assert "allow_unstable" in p.expected


def test_literal_eq67_is_refused_too():
    literal = edit(("hydraulic", "G22", "den"), [1.0, 1.041e-3, -4.86e-7])
    (p,) = refuse("piezohydraulic", literal)
    assert "G22" in p.expected and "2861" in p.expected


def test_allow_unstable_lets_it_through():
    literal = edit(("hydraulic", "G21_inv", "den"), [1.0, 1.285e-4, -1.2638e-8])
    literal["allow_unstable"] = True
    act = get_actuator_type("piezohydraulic").from_params(literal, key_path=KP)
    assert max(act.poles().real) > 0
    assert act.state_space().n_states == 8
    problems = refuse("piezohydraulic", dict(literal, allow_unstable="yes"))
    assert f"{KP}.allow_unstable" in {p.key_path for p in problems}


def test_wrong_sign_of_g22_is_a_negative_stiffness():
    flipped = edit(("hydraulic", "G22", "num"), [0.42, 1.189e-3])
    (p,) = refuse("piezohydraulic", flipped)
    assert p.key_path == f"{KP}.hydraulic.G22.num" and "G22(0) < 0" in p.expected


def test_piezo_drive_constant_forms():
    both = edit(("piezo", "d33"), 5e-10)
    both["piezo"]["n"] = 1800
    (p,) = refuse("piezohydraulic", both)
    assert p.key_path == f"{KP}.piezo.d33n"
    parts = copy.deepcopy(GOOD)
    del parts["piezo"]["d33n"]
    (p,) = refuse("piezohydraulic", parts)
    assert p.key_path == f"{KP}.piezo.d33n" and "d33 " in p.expected
    parts["piezo"].update(d33=5.0e-10, n=1800)
    get_actuator_type("piezohydraulic").from_params(parts, key_path=KP)


def test_capacitance_needs_n_and_must_not_make_the_stack_unstable():
    (p,) = refuse("piezohydraulic", edit(("piezo", "c0"), 1e-7))
    assert p.key_path == f"{KP}.piezo.c0" and "d33 and n" in p.expected
    parts = copy.deepcopy(GOOD)
    del parts["piezo"]["d33n"]
    parts["piezo"].update(d33=5.0e-10, n=1800, c0=1.0e-12)
    (p,) = refuse("piezohydraulic", parts)
    assert p.key_path == f"{KP}.piezo.c0" and "indefinite" in p.expected


def test_mass_form_choice():
    (p,) = refuse("piezohydraulic", edit(("piezo", "mass_form"), "lumped"))
    assert p.key_path == f"{KP}.piezo.mass_form" and "consistent" in p.expected


def test_transfer_function_sign_conventions():
    (p,) = refuse("transfer_function", {"command": {"num": [-1.0], "den": [1.0]}})
    assert p.key_path == f"{KP}.command" and "positive command pushes" in p.expected
    (p,) = refuse("transfer_function", {"command": {"num": [1.0], "den": [1.0]},
                                        "motion": {"num": [1.0e5], "den": [1.0, 1e-3]}})
    assert p.key_path == f"{KP}.motion" and "negative stiffness" in p.expected


def test_zpk_form_errors():
    (p,) = refuse("transfer_function", {"command": {"poles": ["-1+2j"], "gain": 1.0}})
    assert p.key_path == f"{KP}.command.poles" and "conjugate" in p.expected
    (p,) = refuse("transfer_function", {"command": {"poles": ["abc"], "gain": 1.0}})
    assert p.key_path == f"{KP}.command.poles"
    (p,) = refuse("transfer_function", {"command": {"poles": [-1.0]}})
    assert p.key_path == f"{KP}.command.gain"
    (p,) = refuse("transfer_function", {"command": {"poles": [2.0], "gain": 1.0}})
    assert "right-half-plane" in p.expected


def test_pusher_params():
    problems = refuse("pusher", {"k": 0.0})
    assert {p.key_path for p in problems} == {f"{KP}.k", f"{KP}.gain"}


def test_hydraulic_type_params():
    (p,) = refuse("hydraulic", dict(HYD, input_gain=-1.0))
    assert p.key_path == f"{KP}.input_gain"
    (p,) = refuse("hydraulic", {"G22": HYD["G22"]})
    assert p.key_path == f"{KP}.G21_inv" and p.value is MISSING
