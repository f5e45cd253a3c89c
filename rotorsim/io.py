"""Atomic output files and whole output sets.

Each file is written through a temporary file and renamed, so a reader never sees
a half-written file.  A run's files are one set (:func:`write_file_set`): all of
them are written in full before the first one replaces its old version.
"""
from __future__ import annotations

import csv
import io
import json
import os
import shutil
import tempfile
from pathlib import Path


#: the longest file name and path most file systems take (ext4, XFS, APFS: 255 bytes a name;
#: Linux: 4096 bytes a path); a longer --out ended in "OSError: File name too long"
NAME_MAX_BYTES = 255
PATH_MAX_BYTES = 4096
#: the longest name written inside an output folder: ".<stem>.partial-XXXXXXXX/" and the files
LONGEST_INNER_NAME = 40


def path_length_problem(path: str | os.PathLike) -> str | None:
    """Why ``path`` cannot be a folder of results by its length alone, or None.

    Each component must fit the file system's name limit (``os.pathconf``'s
    ``PC_NAME_MAX`` where it answers, else 255 bytes) and the whole, with the files
    written inside it, the path limit (4096 bytes).
    """
    raw = os.fsencode(os.path.abspath(os.fspath(path)))
    limit = NAME_MAX_BYTES
    try:
        limit = os.pathconf(next((str(q) for q in Path(os.fsdecode(raw)).parents if q.exists()), "/"),
                            "PC_NAME_MAX")
    except (OSError, ValueError):
        pass
    longest = max(raw.split(b"/"), key=len)
    if len(longest) > limit:
        return (f"a folder path whose every name is at most {limit} bytes (the file system's limit; "
                f"one here is {len(longest)} bytes)")
    if len(raw) + LONGEST_INNER_NAME > PATH_MAX_BYTES:
        return f"a folder path of at most {PATH_MAX_BYTES - LONGEST_INNER_NAME} bytes (here {len(raw)})"
    return None


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        # mkstemp makes the file 0600; give it the mode an ordinary open() would
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _utf8(text: str) -> bytes:
    # a lone surrogate (a YAML "\\ud800" escape) has no UTF-8 form: written escaped
    return text.encode("utf-8", "backslashreplace")


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    return write_bytes_atomic(path, _utf8(text))


def json_bytes(obj) -> bytes:
    return _utf8(json.dumps(obj, indent=2) + "\n")


def csv_bytes(header: list[str], rows) -> bytes:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in row])
    return _utf8(buf.getvalue())


def png_bytes(fig, dpi: int = 120) -> bytes:
    """The figure as PNG, its texts shown literally (see :func:`rotorsim.plots.base.plain_texts`)."""
    from .plots.base import plain_texts
    plain_texts(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def svg_bytes(fig) -> bytes:
    """The figure as SVG (text kept as text, so it can be searched and edited)."""
    import matplotlib
    from .plots.base import plain_texts
    plain_texts(fig)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": "none"}):
        fig.savefig(buf, format="svg", bbox_inches="tight")
    return buf.getvalue()


def plot_png(result) -> bytes:
    """``result.plot()`` as PNG bytes, the figure closed afterwards (also when rendering fails)."""
    import matplotlib.pyplot as plt
    fig = result.plot()
    try:
        return png_bytes(fig)
    finally:
        plt.close(fig)


def write_json_atomic(path: str | os.PathLike, obj) -> Path:
    return write_bytes_atomic(path, json_bytes(obj))


def write_csv_atomic(path: str | os.PathLike, header: list[str], rows) -> Path:
    return write_bytes_atomic(path, csv_bytes(header, rows))


def save_figure_atomic(fig, path: str | os.PathLike, dpi: int = 120) -> Path:
    """Render a matplotlib figure to PNG in memory, then write it atomically."""
    return write_bytes_atomic(path, png_bytes(fig, dpi))


def write_file_set(folder: str | os.PathLike, stem: str, files: dict[str, bytes]) -> list[Path]:
    """Write ``files`` (name -> content, all rendered already) into ``folder`` as one set.

    Every file is first written in full into a fresh hidden folder inside ``folder``
    (same file system), and only then are they renamed into place, one rename each.
    A run killed while writing leaves the old set untouched (plus the hidden folder,
    ``.<stem>.partial-*``, which the next run of ``stem`` removes); only a kill in the
    microseconds between two renames can mix old and new files.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for stale in folder.glob(f".{stem}.partial-*"):
        shutil.rmtree(stale, ignore_errors=True)
    staging = Path(tempfile.mkdtemp(dir=folder, prefix=f".{stem}.partial-"))
    try:
        for name, data in files.items():
            with open(staging / name, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            os.chmod(staging / name, 0o666 & ~_umask())
        out = []
        for name in files:
            os.replace(staging / name, folder / name)
            out.append(folder / name)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return out
