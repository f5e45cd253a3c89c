"""Reading a measured frequency response from a CSV file.

The file is plain comma-separated text. Lines starting with ``#`` and blank
lines are ignored (analyser exports often carry a few lines of notes). The
first remaining line is the header; it names the columns, in any order:

``frequency_hz`` (or ``freq_hz``, ``f_hz``, ``freq``, ``frequency``)
    Frequency in Hz, strictly increasing, not negative (0 is allowed).
``mag`` and ``phase_deg``
    Linear magnitude (positive) and phase in degrees, or
``mag_db`` and ``phase_deg``
    Magnitude in dB (20 log10) and phase in degrees, or
``real`` and ``imag``
    Real and imaginary parts.
``coherence`` (optional)
    Coherence between 0 and 1, used as the weight of each point in the fit.

Names are case-insensitive, and a unit may be given in brackets instead of
the suffix: ``frequency [Hz]``, ``Freq (Hz)``, ``phase [deg]``, ``mag [dB]``.
Cells are separated by commas; a semicolon-separated file (a spreadsheet
export with decimal commas) is refused as such.

Row numbers in error messages are line numbers of the file, so ``row 17``
is what an editor shows as line 17.
"""
from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import MISSING, InputError, Problem
from ..number_grammar import SMALLEST_NORMAL, read_number

FORMS = {
    "mag": ("mag", "phase_deg"),
    "mag_db": ("mag_db", "phase_deg"),
    "real": ("real", "imag"),
}
KNOWN_COLUMNS = ("freq_hz", "mag", "mag_db", "phase_deg", "real", "imag", "coherence")
#: names a frequency column goes by in analyser exports, all read as freq_hz (Hz)
FREQUENCY_NAMES = ("frequency_hz", "freq_hz", "f_hz", "freq", "frequency")
_WITH_UNIT = re.compile(r"^(?P<base>.*?)\s*[\[(]\s*(?P<unit>[^\])]*?)\s*[\])]$")
_UNITS = {"hz": "hz", "deg": "deg", "degrees": "deg", "degree": "deg", "db": "db"}
_MAX_PROBLEMS = 25  # beyond this the user learns nothing new from more lines


@dataclass
class Measurement:
    """A measured frequency response.

    Parameters
    ----------
    freq_hz : ndarray
        Frequencies in Hz, strictly increasing.
    response : ndarray of complex
        The measured ratio at each frequency (before any sensitivity scaling).
    weights : ndarray or None
        Per-point weights (the coherence column), or None.
    source : str
        Where the data came from (the file name), for messages and reports.
    columns : list of str
        The header as read.

    Examples
    --------
    >>> import numpy as np
    >>> m = Measurement(np.array([1.0, 2.0]), np.array([1 + 0j, 0.5 - 0.5j]))
    >>> len(m)
    2
    """

    freq_hz: np.ndarray
    response: np.ndarray
    weights: np.ndarray | None = None
    source: str = ""
    columns: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return int(self.freq_hz.size)

    def scaled(self, factor: float) -> "Measurement":
        """Return a copy whose response is multiplied by ``factor``."""
        return Measurement(self.freq_hz.copy(), self.response * factor,
                           None if self.weights is None else self.weights.copy(),
                           self.source, list(self.columns))


def canonical_column(cell: str) -> str | None:
    """The column a header cell names (``"Frequency [Hz]"`` -> ``"freq_hz"``), or None.

    Examples
    --------
    >>> canonical_column(" Frequency [Hz] "), canonical_column("phase (deg)"), canonical_column("t")
    ('freq_hz', 'phase_deg', None)
    """
    text = cell.strip().lower()
    match = _WITH_UNIT.match(text)
    if match:
        unit = _UNITS.get(match["unit"].strip())
        if unit is None:
            return None
        text = f"{match['base'].strip()}_{unit}"
    text = "_".join(text.split())
    if text in FREQUENCY_NAMES:
        return "freq_hz"
    return text if text in KNOWN_COLUMNS else None


def _parse_header(cells: list[str], row: int, source: str):
    canon = [canonical_column(c) for c in cells]
    names = [c if c is not None else cell.strip().lower() for c, cell in zip(canon, cells)]
    problems = []
    for col, name in enumerate(canon, start=1):
        if name is None:
            problems.append(Problem(
                f"row {row}, column {col}", cells[col - 1].strip(),
                "one of the column names " + ", ".join(("frequency_hz",) + KNOWN_COLUMNS[1:])
                + " (the frequency also as " + ", ".join(FREQUENCY_NAMES[1:])
                + "; units may be in brackets: 'frequency [Hz]')", source))
    seen = set()
    for name in names:
        if name in seen and name in KNOWN_COLUMNS:
            problems.append(Problem(f"row {row}, column {name}", name,
                                    "each column name once", source))
        seen.add(name)
    if "freq_hz" not in names:
        problems.append(Problem(f"row {row}, column freq_hz", MISSING,
                                "a frequency column in Hz (frequency_hz, freq_hz, f_hz, freq or "
                                "frequency)", source))
    present = [form for form, cols in FORMS.items() if cols[0] in names]
    if not present:
        if "phase_deg" in names:
            missing_what = "a mag or mag_db column to go with phase_deg"
        elif "real" in names or "imag" in names:
            missing_what = "both real and imag columns"
        else:
            missing_what = "the response as mag + phase_deg, mag_db + phase_deg or real + imag"
        problems.append(Problem(f"row {row}, header", ",".join(names), missing_what, source))
        form = None
    elif len(present) > 1:
        problems.append(Problem(
            f"row {row}, header", ",".join(names),
            "exactly one response form (mag, mag_db or real/imag), found " + " and ".join(present),
            source))
        form = None
    else:
        form = present[0]
        partner = FORMS[form][1]
        if partner not in names:
            problems.append(Problem(f"row {row}, column {partner}", MISSING,
                                    f"a {partner} column to go with {form}", source))
        stray = {"mag": ("real", "imag"), "mag_db": ("real", "imag"),
                 "real": ("phase_deg",)}[form]
        for name in stray:
            if name in names:
                problems.append(Problem(f"row {row}, column {name}", name,
                                        f"no {name} column when the response is given as {form}",
                                        source))
    return names, form, problems


_NON_FINITE = ("nan", "+nan", "-nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity")


def _number(text: str):
    """A cell by the rig file's number grammar; NaN and inf pass, to be refused as
    not finite, and overflowing text (1e999) reads as inf."""
    if text.strip().lower() in _NON_FINITE:
        return float(text)
    return read_number(text)


def parse_measurement(text: str, source: str = "") -> Measurement:
    """Parse the text of a measurement CSV (see the module docstring).

    Parameters
    ----------
    text : str
        The file content.
    source : str
        Name used in error messages.

    Returns
    -------
    Measurement

    Raises
    ------
    InputError
        With one problem per bad header entry or cell.

    Examples
    --------
    >>> m = parse_measurement("freq_hz,real,imag\\n10,1,0\\n20,0,-1\\n")
    >>> m.response
    array([1.+0.j, 0.-1.j])
    """
    lines = [(i, line) for i, line in enumerate(text.splitlines(), start=1)
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise InputError([Problem("file", "empty",
                                  "a header line (e.g. freq_hz,mag,phase_deg) and data rows",
                                  source)])
    header_row, header_line = lines[0]
    header = next(csv.reader(io.StringIO(header_line)))
    if len(header) == 1 and ";" in header_line:
        raise InputError([Problem(
            f"row {header_row}", header_line.strip(),
            "comma-separated columns, but this file is semicolon-separated (a spreadsheet export "
            "with decimal commas?): save it with commas between cells and decimal points", source)])
    names, form, problems = _parse_header(header, header_row, source)
    if problems:
        raise InputError(problems)

    ncol = len(names)
    values = {name: [] for name in names}
    rows = []
    for row, line in lines[1:]:
        try:
            cells = next(csv.reader(io.StringIO(line)))
        except csv.Error as err:     # a field beyond csv's limit (128 KiB), a stray quote
            problems.append(Problem(f"row {row}", f"a line of {len(line)} characters",
                                    f"a CSV row of numbers ({err})", source))
            continue
        if len(cells) != ncol:
            problems.append(Problem(f"row {row}", line.strip(),
                                    f"{ncol} comma-separated cells ({','.join(names)})", source))
            continue
        rows.append(row)
        for name, cell in zip(names, cells):
            x = _number(cell.strip())
            if x is None:
                problems.append(Problem(f"row {row}, column {name}", cell.strip(),
                                        "a number", source))
                x = math.nan
            elif not math.isfinite(x):
                problems.append(Problem(f"row {row}, column {name}", cell.strip(),
                                        "a finite number (no NaN or inf)", source))
            elif x != 0.0 and abs(x) < SMALLEST_NORMAL:
                problems.append(Problem(f"row {row}, column {name}", cell.strip(),
                                        f"a number that is 0 or of magnitude >= {SMALLEST_NORMAL:.4g} "
                                        "(not subnormal)", source))
            values[name].append(x)

    freq = np.asarray(values["freq_hz"], dtype=float)
    for k, row in enumerate(rows):
        f = freq[k]
        if not math.isfinite(f):
            continue
        if f < 0 or f > MAX_FREQ_HZ or 0 < f < MIN_FREQ_HZ:
            problems.append(Problem(f"row {row}, column freq_hz", _num_repr(f),
                                    f"a frequency of 0 or {MIN_FREQ_HZ:g} to {MAX_FREQ_HZ:g} Hz",
                                    source))
        if k > 0 and math.isfinite(freq[k - 1]) and f <= freq[k - 1]:
            problems.append(Problem(
                f"row {row}, column freq_hz", _num_repr(f),
                f"a frequency above the previous row's {_num_repr(freq[k - 1])} Hz "
                "(strictly increasing)", source))
    if "phase_deg" in names:
        for k, row in enumerate(rows):
            ph = values["phase_deg"][k]
            if math.isfinite(ph) and abs(ph) > MAX_PHASE_DEG:
                problems.append(Problem(f"row {row}, column phase_deg", _num_repr(ph),
                                        f"a phase of magnitude at most {MAX_PHASE_DEG:g} deg (beyond it the "
                                        "phase's rounding in double precision grows past 1e-7 deg; at 1e20 deg "
                                        "it is 16384 deg, and the fit saw noise)", source))
    if form == "mag":
        for k, row in enumerate(rows):
            if values["mag"][k] <= 0:
                problems.append(Problem(f"row {row}, column mag", _num_repr(values["mag"][k]),
                                        "a linear magnitude > 0", source))
    if form == "real":
        for k, row in enumerate(rows):
            if values["real"][k] == 0 and values["imag"][k] == 0:
                problems.append(Problem(f"row {row}, columns real/imag", "0, 0",
                                        "a nonzero response", source))
    if "coherence" in names:
        for k, row in enumerate(rows):
            c = values["coherence"][k]
            if math.isfinite(c) and not 0 <= c <= 1:
                problems.append(Problem(f"row {row}, column coherence", _num_repr(c),
                                        "a coherence between 0 and 1", source))
        if rows and not problems and max(values["coherence"]) <= 0:
            problems.append(Problem("column coherence", "all 0",
                                    "some rows with coherence > 0 (the fit weights)", source))
    if problems:
        if len(problems) > _MAX_PROBLEMS:
            extra = len(problems) - _MAX_PROBLEMS
            problems = problems[:_MAX_PROBLEMS] + [Problem(
                "file", f"{extra} more problems", "fix the ones above first", source)]
        raise InputError(problems)

    if form == "mag":
        resp = np.asarray(values["mag"]) * np.exp(1j * np.deg2rad(values["phase_deg"]))
    elif form == "mag_db":
        resp = 10.0 ** (np.asarray(values["mag_db"]) / 20.0) * np.exp(
            1j * np.deg2rad(values["phase_deg"]))
    else:
        resp = np.asarray(values["real"]) + 1j * np.asarray(values["imag"])
    weights = np.asarray(values["coherence"], dtype=float) if "coherence" in names else None
    return Measurement(freq, resp.astype(complex), weights, source, names)


# frequencies a fit can carry: the fit scales s by a geometric-mean frequency and
# works with powers of it; a subnormal frequency (5e-324) made LAPACK fail
MIN_FREQ_HZ, MAX_FREQ_HZ = 1e-12, 1e12
# an unwrapped phase stays far below this (a 1 ms delay at 1 MHz is 3.6e8 deg); a double's
# spacing at 1e9 is 1.2e-7 deg
MAX_PHASE_DEG = 1e9
# magnitudes after scaling: the fit squares them (1e308 overflowed into inf coefficients)
MIN_MAGNITUDE, MAX_MAGNITUDE = 1e-150, 1e150


def magnitude_problems(meas: Measurement, factor: float) -> list[Problem]:
    """A problem when the scaled response holds a magnitude outside what the fit carries."""
    with np.errstate(all="ignore"):
        mag = np.abs(meas.response)
    if mag.size == 0:
        return []
    lo, hi = float(np.min(mag)), float(np.max(mag))
    if MIN_MAGNITUDE <= lo and hi <= MAX_MAGNITUDE:
        return []
    return [Problem("response", f"magnitudes from {lo:.3g} to {hi:.3g} (after scaling by {factor:.6g})",
                    f"magnitudes between {MIN_MAGNITUDE:g} and {MAX_MAGNITUDE:g} after scaling "
                    "(the fit squares them; rescale the measurement or --scale)", meas.source)]


def _num_repr(x: float) -> str:
    return f"{x:g}"


def read_measurement(path: str | Path) -> Measurement:
    """Read a measurement CSV file.

    Parameters
    ----------
    path : str or Path
        The CSV file (format in the module docstring).

    Returns
    -------
    Measurement

    Raises
    ------
    InputError
        When the file is missing, unreadable, empty or malformed.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = os.path.join(d, "m.csv")
    ...     _ = open(p, "w").write("freq_hz,mag_db,phase_deg\\n1,0,0\\n2,-6.0206,-90\\n")
    ...     m = read_measurement(p)
    >>> float(round(abs(m.response[1]), 4))
    0.5
    """
    path = Path(path)
    source = str(path)
    if not path.exists():
        raise InputError([Problem("file", MISSING, "an existing measurement CSV file", source)])
    if not path.is_file():
        raise InputError([Problem("file", "a directory", "a measurement CSV file", source)])
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError([Problem("file", "undecodable bytes", "UTF-8 text (a CSV file)",
                                  source)]) from None
    except OSError as err:
        raise InputError([Problem("file", err.strerror, "a readable file", source)]) from None
    return parse_measurement(text, source)
