"""Reading measurement CSV files, and refusing bad ones with useful problems."""
import numpy as np
import pytest

from rotorsim.errors import MISSING, InputError
from rotorsim.identify import identify, read_measurement

GOOD_ROWS = [(10.0, 2.0, -30.0), (20.0, 1.5, -60.0), (40.0, 1.0, -90.0), (80.0, 0.5, -120.0)]


def write(tmp_path, text, name="m.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_three_forms_read_the_same_response(tmp_path):
    mag = "freq_hz,mag,phase_deg\n" + "".join(f"{f},{a},{p}\n" for f, a, p in GOOD_ROWS)
    db = "# exported by an analyser\n\nphase_deg,freq_hz,mag_db\n" + "".join(
        f"{p},{f},{float(20 * np.log10(a))!r}\n" for f, a, p in GOOD_ROWS)
    ri = "FREQ_HZ,real,imag,coherence\n" + "".join(
        f"{f},{float(a * np.cos(np.deg2rad(p)))!r},{float(a * np.sin(np.deg2rad(p)))!r},0.9\n"
        for f, a, p in GOOD_ROWS)
    ms = [read_measurement(write(tmp_path, t, f"{i}.csv")) for i, t in enumerate((mag, db, ri))]
    for m in ms[1:]:
        np.testing.assert_allclose(m.freq_hz, ms[0].freq_hz)
        np.testing.assert_allclose(m.response, ms[0].response, rtol=1e-12)
    assert ms[0].weights is None
    np.testing.assert_allclose(ms[2].weights, 0.9)
    assert abs(ms[0].response[2]) == pytest.approx(1.0)
    assert np.angle(ms[0].response[2], deg=True) == pytest.approx(-90.0)


HEADER = "freq_hz,mag,phase_deg\n"

# content, key_path of a problem, value found (None: do not check)
BAD_FILES = [
    ("", "file", "empty"),
    ("# only a comment\n\n", "file", "empty"),
    ("mag,phase_deg\n1,0\n", "row 1, column freq_hz", MISSING),
    ("freq_hz,magnitude,phase_deg\n1,1,0\n", "row 1, column 2", "magnitude"),
    ("freq_hz,mag\n1,1\n", "row 1, column phase_deg", MISSING),
    ("freq_hz,phase_deg\n1,1\n", "row 1, header", None),
    ("freq_hz,real\n1,1\n", "row 1, column imag", MISSING),
    ("freq_hz,mag,phase_deg,real,imag\n1,1,0,1,0\n", "row 1, header", None),
    ("freq_hz,mag,mag,phase_deg\n1,1,1,0\n", "row 1, column mag", "mag"),
    (HEADER + "10,1,0\n20,1,0\n20,1,0\n", "row 4, column freq_hz", "20"),
    (HEADER + "10,1,0\n30,1,0\n20,1,0\n", "row 4, column freq_hz", "20"),
    (HEADER + "-5,1,0\n20,1,0\n", "row 2, column freq_hz", "-5"),
    (HEADER + "10,1,0\n20,nan,0\n", "row 3, column mag", "nan"),
    (HEADER + "10,1,0\n20,1,inf\n", "row 3, column phase_deg", "inf"),
    (HEADER + "10,1,0\n20,abc,0\n", "row 3, column mag", "abc"),
    (HEADER + "10,1,0\n20,,0\n", "row 3, column mag", ""),
    (HEADER + "10,1,0\n20,1\n", "row 3", "20,1"),
    (HEADER + "10,1,0\n20,0,0\n", "row 3, column mag", "0"),
    ("freq_hz,real,imag\n10,0,0\n", "row 2, columns real/imag", "0, 0"),
    ("freq_hz,mag,phase_deg,coherence\n10,1,0,1.5\n", "row 2, column coherence", "1.5"),
    ("# note\nfreq_hz,mag,phase_deg\n10,1,0\nx,1,0\n", "row 4, column freq_hz", "x"),
]


@pytest.mark.parametrize("text, key, value", BAD_FILES)
def test_bad_files_are_refused_with_where_and_what(tmp_path, text, key, value):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as err:
        read_measurement(path)
    problems = err.value.problems
    hits = [p for p in problems if p.key_path == key]
    assert hits, [p.message() for p in problems]
    if value is not None:
        assert hits[0].value == value
    assert all(p.source == str(path) for p in problems)
    assert all(p.expected for p in problems)
    assert str(path) in hits[0].message()


def test_missing_file(tmp_path):
    with pytest.raises(InputError) as err:
        read_measurement(tmp_path / "absent.csv")
    (p,) = err.value.problems
    assert p.value is MISSING and p.key_path == "file"
    assert "absent.csv" in p.message()


def test_directory_is_refused(tmp_path):
    with pytest.raises(InputError, match="directory"):
        read_measurement(tmp_path)


def test_too_few_points_for_the_order(tmp_path):
    path = write(tmp_path, HEADER + "".join(f"{f},{a},{p}\n" for f, a, p in GOOD_ROWS))
    with pytest.raises(InputError) as err:
        identify(path, 2, 2)       # needs 2 + 2 + 1 = 5 points, file has 4
    (p,) = err.value.problems
    assert p.key_path == "points" and p.value == 4 and "5" in p.expected
    assert p.source == str(path)
    identify(path, 1, 2)           # 4 points are enough for 1/2


def test_many_problems_are_capped(tmp_path):
    path = write(tmp_path, HEADER + "".join(f"{i},x,y\n" for i in range(1, 60)))
    with pytest.raises(InputError) as err:
        read_measurement(path)
    assert len(err.value.problems) == 26
    assert "more problems" in err.value.problems[-1].message()


def test_a_phase_beyond_double_precisions_reach_is_refused(tmp_path):
    """Issue 22 item 12: phases of 1e20 deg (spacing of doubles there: 16384 deg) fitted a wrong
    model with exit 0.  A large unwrapped phase that doubles still carry is read exactly."""
    p = tmp_path / "m.csv"
    p.write_text("freq_hz,mag,phase_deg\n1,1,0\n2,0.9,-10\n3,0.8,1e20\n4,0.7,-30\n")
    with pytest.raises(InputError) as err:
        read_measurement(p)
    (problem,) = err.value.problems
    assert problem.key_path == "row 4, column phase_deg" and "1e+09 deg" in problem.expected
    # -3.6e8 deg is -1e6 turns: the same response as 0 deg, to double precision
    p.write_text("freq_hz,mag,phase_deg\n1,1,-3.6e8\n2,1,0\n")
    m = read_measurement(p)
    assert abs(m.response[0] - m.response[1]) < 1e-9
