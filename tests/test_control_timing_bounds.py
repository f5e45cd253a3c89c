"""A digital controller's rate and delay within physical ranges, refused by key otherwise (issue 22:
``sample_rate_hz: 1e-300`` passed check and crashed stability; ``delay_s: 1e-300`` was reported
as "controller: found 'pd'")."""
from pathlib import Path

import pytest

import rotorsim
from rotorsim.cli import main

AVC = str(Path(__file__).resolve().parents[1] / "rigs" / "nasa_lewis_avc.yaml")


@pytest.mark.parametrize("setting, key", [("sample_rate_hz=1e-300", "controller.sample_rate_hz"),
                                          ("sample_rate_hz=0.5", "controller.sample_rate_hz"),
                                          ("sample_rate_hz=1e8", "controller.sample_rate_hz"),
                                          ("delay_s=1e-300", "controller.delay_s"),
                                          ("delay_s=1e-10", "controller.delay_s")])
def test_out_of_range_timing_is_refused_by_check_and_stability(capsys, setting, key):
    for command in ("check", "stability"):
        assert main([command, AVC, "--set", f"controller.{setting}"]) == 2
        err = capsys.readouterr().err
        assert key in err and "controller: found 'pd'" not in err


def test_the_ends_of_the_ranges_are_accepted():
    for overrides in ({"controller.sample_rate_hz": 1.0}, {"controller.delay_s": 1e-9},
                      {"controller.sample_rate_hz": 2.0e4, "controller.delay_s": 0.0}):
        rig = rotorsim.load_rig(AVC, overrides=overrides)
        assert rotorsim.build(rig).controller is not None
