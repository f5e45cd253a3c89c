"""Refusals that name the right key, once (issue 22 item 11: misleading refusals)."""
import shutil
import tracemalloc
from pathlib import Path

import pytest

from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.study import study_from_dict

ROOT = Path(__file__).resolve().parents[1]
AVC = str(ROOT / "rigs" / "nasa_lewis_avc.yaml")
HOUSING = str(ROOT / "rigs" / "housing_example.yaml")


def test_a_bad_samples_value_is_one_problem(tmp_path):
    shutil.copy(HOUSING, tmp_path / "base.yaml")
    with pytest.raises(InputError) as err:
        study_from_dict({"rig": "base.yaml", "samples": 1_000_000_000,
                         "vary": [{"key": "bearings[0].kxx", "distribution": "normal", "mean": 1e7, "std": 1e6}],
                         "compute": [{"analysis": "modes", "speed_rpm": 0}]}, "s.yaml", base=tmp_path)
    assert [p.key_path for p in err.value.problems] == ["samples"]
    assert "missing" not in err.value.problems[0].message()


def test_an_absurd_frequency_names_the_flag_not_a_plug_in(capsys):
    assert main(["frf", AVC, "--speed-rpm", "3000", "--input", "ax1", "--output", "px", "--to-hz", "1e300"]) == 2
    err = capsys.readouterr().err
    assert "--to-hz" in err and "piezohydraulic" not in err


def test_margins_blames_freq_points_and_refuses_before_allocating(capsys):
    assert main(["margins", AVC, "--freq-points", "3000000"]) == 2
    err = capsys.readouterr().err
    assert "--freq-points: found 3000000" in err and "--points" not in err.replace("--freq-points", "")
    tracemalloc.start()
    try:
        assert main(["margins", AVC, "--freq-points", "1e9"]) == 2
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 200e6          # 1e9 frequencies are 8 GB: refused before the grid is made
    assert "--freq-points: found 1000000000" in capsys.readouterr().err
    assert main(["margins", AVC, "--points", "3000000"]) == 2
    assert "--points: found 3000000" in capsys.readouterr().err


def test_report_speeds_out_of_order_name_the_flags(capsys):
    assert main(["report", HOUSING, "--min-rpm", "9000", "--max-rpm", "3000"]) == 2
    err = capsys.readouterr().err
    # the two flags out of order are named; no rig key, and no trip speed was given: none is named
    assert "--max-rpm" in err and "analysis.operating" not in err and "not given" not in err
