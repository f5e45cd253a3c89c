"""The study's journal, ``DIR/cases.partial.jsonl``: rows as batches finish, validated on ``--resume``.

The first line names the study by the fingerprint of what determines its table
(:func:`fingerprint`: the base rig, every case's values, the computes).  Each
further line is one row, ``{"check": H, "row": {...}}``, where ``H`` hashes the
study's fingerprint, the row's case index, the values the spec gives that case and
the whole row: a row written by another study, edited by hand or cut by a kill
does not carry a matching check.

On resume every row is validated (:meth:`Journal.validate`): its line parses, its
check matches, its case index is one of the study's, its varied values are the
spec's values of that case, its results are finite numbers (or empty) when its
status is ``ok``, else its status is a recorded refusal or failure; two different
valid rows of one case keep neither.  What does not validate is computed again and
:attr:`Journal.rejected` says how many and why.  A journal with another study's
header is refused (never mixed in).  The journal is then rewritten with only the
valid rows (through a temporary file and a rename) before new rows are appended.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from collections import Counter
from pathlib import Path

from ..errors import InputError, Problem

JOURNAL = "cases.partial.jsonl"
#: how a row that is not ok must begin (rotorsim/study/case.py writes these)
FAILED = ("refused: ", "failed: ")


def _canonical(obj) -> str:
    return json.dumps(obj, sort_keys=True, default=repr, allow_nan=True)


def fingerprint(base: dict, cases: list, compute) -> str:
    """A hash of what determines the table: the base rig's data, the cases and the computes."""
    text = _canonical({"base": base, "cases": cases, "compute": [(c.analysis, c.params) for c in compute]})
    return hashlib.sha256(text.encode("utf-8", "backslashreplace")).hexdigest()


def row_check(study_key: str, values: dict, row: dict) -> str:
    """The check of one journal row: the study, the case's spec values and the whole row."""
    text = _canonical({"study": study_key, "case": row.get("case"), "values": values, "row": row})
    return hashlib.sha256(text.encode("utf-8", "backslashreplace")).hexdigest()


def _finite(value) -> bool:
    """A result value a row may hold: None, a bool, text, a finite number, or lists of them."""
    if value is None or isinstance(value, (bool, str)):
        return True
    if isinstance(value, (int, float)):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return False


class Journal:
    """Appends finished rows; on resume keeps the rows that validate against ``cases``.

    Parameters
    ----------
    folder : path-like
    key : str
        The study's :func:`fingerprint`.
    resume : bool
        Read the rows an interrupted run of the same study journalled.
    cases : dict, optional
        Case index -> the values the spec sets (validated rows must carry exactly these).
    """

    def __init__(self, folder, key: str, resume: bool, cases: dict | None = None):
        self.path = Path(folder) / JOURNAL
        self.key = key
        self.cases = {} if cases is None else cases
        self.done: dict[int, dict] = {}
        self.rejected: Counter = Counter()
        Path(folder).mkdir(parents=True, exist_ok=True)
        if resume and self.path.exists():
            self.done = self.validate(self._lines())
        self._rewrite()
        self._fh = open(self.path, "a", encoding="utf-8")

    def _lines(self) -> list[bytes]:
        try:
            return self.path.read_bytes().split(b"\n")
        except OSError as err:
            raise InputError([Problem("--resume", str(self.path), f"a readable journal ({err.strerror or err})",
                                      "study")]) from None

    def validate(self, lines: list[bytes]) -> dict:
        """The valid rows by case index; :attr:`rejected` counts the others by reason."""
        head = _parse(lines[0]) if lines else None
        if not isinstance(head, dict) or head.get("study") != self.key:
            raise InputError([Problem("--resume", str(self.path), "the partial table of this same study "
                                      "(it was written by a study with other cases, computes or base rig; "
                                      "run without --resume to start over)", "study")])
        found: dict[int, list] = {}
        for line in lines[1:]:
            if not line.strip():
                continue
            row, reason = self._check_line(line)
            if reason is not None:
                self.rejected[reason] += 1
            elif row not in found.setdefault(row["case"], []):
                found[row["case"]].append(row)
        done = {}
        for index, rows in found.items():
            if len(rows) == 1:
                done[index] = rows[0]
            else:
                self.rejected["two different rows of one case"] += len(rows)
        return done

    def _check_line(self, line: bytes):
        entry = _parse(line)
        if not isinstance(entry, dict) or set(entry) != {"check", "row"} or not isinstance(entry["row"], dict):
            return None, "not a journal row (unreadable, cut or of an older format)"
        row = entry["row"]
        index = row.get("case")
        if isinstance(index, bool) or not isinstance(index, int) or index not in self.cases:
            return None, f"a case index outside 0..{len(self.cases) - 1}"
        values = self.cases[index]
        if any(_canonical(row.get(k)) != _canonical(v) for k, v in values.items()):
            return None, "values other than the spec's for its case"
        if entry["check"] != row_check(self.key, values, row):
            return None, "a check that does not match (another study's row, or edited)"
        status = row.get("status")
        if status == "ok":
            if not all(_finite(v) for k, v in row.items() if k not in values):
                return None, "a result that is not a finite number"
        elif not (isinstance(status, str) and status.startswith(FAILED)):
            return None, "no status (ok, refused or failed)"
        return row, None

    def rejected_text(self) -> str:
        """``"4 (2 with a case index outside 0..23, ...)"``, or "" when every row validated."""
        total = sum(self.rejected.values())
        if not total:
            return ""
        return f"{total} (" + ", ".join(f"{n} with {why}" for why, n in self.rejected.most_common()) + ")"

    def _rewrite(self) -> None:
        """The journal holds the header and the valid rows only (written whole, then renamed)."""
        text = json.dumps({"study": self.key}) + "\n" + "".join(self._line(r) for _, r in sorted(self.done.items()))
        fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=f".{JOURNAL}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def _line(self, row: dict) -> str:
        values = self.cases.get(row.get("case"), {})
        return json.dumps({"check": row_check(self.key, values, row), "row": row}) + "\n"

    def add(self, rows: list[dict]) -> None:
        for row in rows:
            self._fh.write(self._line(row))
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self, finished: bool) -> None:
        self._fh.close()
        if finished:
            self.path.unlink(missing_ok=True)


def _parse(line: bytes):
    try:
        return json.loads(line.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError):
        return None
