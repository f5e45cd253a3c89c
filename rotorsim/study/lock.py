"""An output folder held by one run at a time: ``DIR/.rotorsim.lock``.

Two studies writing one ``--out`` interleaved their journals (issue 22: rows of one
study resumed into the other, NUL bytes where one truncated the file the other
appended to).  A run takes the folder by creating the lock file with an exclusive
link (atomic on POSIX file systems, NFS included), holds it until its files are
written, and removes it.  The file says who holds it: process id, host name, the
kernel's boot id and the process's start time (``/proc/PID/stat``, field 22), so a
lock left by a run that was killed (``kill -9``, a reboot, a power cut) is recognised
as stale and taken over: same host, and the process is gone, or its id now belongs
to a process started at another time (an id reused), or the machine was rebooted
since.  A lock held from another host cannot be judged from here: it is refused,
and the message says which file to delete if that run is known to be gone.
"""
from __future__ import annotations

import json
import os
import socket
import tempfile
import time
from pathlib import Path

from ..errors import InputError, Problem

LOCK_NAME = ".rotorsim.lock"
#: a breaker file (held for microseconds while a stale lock is removed) older than this is itself stale
BREAKER_STALE_S = 10.0


def _boot_id() -> str | None:
    try:
        return Path("/proc/sys/kernel/random/boot_id").read_text().strip()
    except OSError:
        return None


def _start_ticks(pid: int) -> int | None:
    """The process's start time in clock ticks since boot (Linux), or None."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    try:     # the command name (field 2) may hold spaces and parentheses: count from the last ')'
        return int(text[text.rindex(")") + 2:].split()[19])
    except (ValueError, IndexError):
        return None


def me() -> dict:
    """Who this process is, as written in a lock file."""
    pid = os.getpid()
    return {"pid": pid, "host": socket.gethostname(), "boot_id": _boot_id(), "start_ticks": _start_ticks(pid),
            "since": time.strftime("%Y-%m-%d %H:%M:%S %z")}


def _alive(pid) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:      # another user's process: it exists
        return True
    except (OverflowError, ValueError, OSError):
        return False
    return True


def stale(holder) -> bool:
    """Whether the run named by a lock file's content is certainly gone (see the module)."""
    if not isinstance(holder, dict):
        return True           # not a lock this code wrote (links make a lock whole or absent)
    here = me()
    if holder.get("host") != here["host"]:
        return False          # another machine's process: cannot be judged from here
    pid = holder.get("pid")
    if not isinstance(pid, int) or isinstance(pid, bool) or pid <= 0:
        return True
    if holder.get("boot_id") and here["boot_id"] and holder["boot_id"] != here["boot_id"]:
        return True           # written before this machine last started
    if not _alive(pid):
        return True
    ticks = holder.get("start_ticks")
    return ticks is not None and _start_ticks(pid) not in (None, ticks)   # the id now names another process


def _read(path: Path):
    try:
        return json.loads(path.read_bytes().decode("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None


class FolderLock:
    """Hold ``folder`` for this run (a context manager); :class:`InputError` at ``key`` when
    another live run holds it.

    Parameters
    ----------
    folder : path-like
        Made if missing.
    key : str
        The option or argument named in the refusal (``--out``).
    """

    def __init__(self, folder, key: str = "--out"):
        self.folder = Path(folder)
        self.path = self.folder / LOCK_NAME
        self.key = key
        self.mine: dict | None = None

    def __enter__(self):
        self.acquire()
        return self

    def __exit__(self, *exc):
        self.release()
        return False

    def acquire(self) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        mine = me()
        for _ in range(20):
            if self._link(self.path, mine):
                self.mine = mine
                return
            holder = _read(self.path)
            if holder is None and not self.path.exists():
                continue                  # released between the two steps: try again
            if not stale(holder):
                raise InputError([Problem(self.key, str(self.folder), self._held_by(holder), "study")])
            self._break(holder)
        raise InputError([Problem(self.key, str(self.folder), "a folder whose lock can be taken (it changed "
                                  f"hands 20 times; {self.path})", "study")])

    def _held_by(self, holder) -> str:
        where = holder.get("host", "?") if isinstance(holder, dict) else "?"
        return (f"a folder no other run is writing to: it is held by process {holder.get('pid')} on host "
                f"{where} since {holder.get('since')} ({self.path}; if that run is gone, delete the file)")

    @staticmethod
    def _link(path: Path, content: dict) -> bool:
        """Create ``path`` whole with ``content``, or False when it exists (no partial lock file)."""
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".rotorsim.lock.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(json.dumps(content))
            try:
                os.link(tmp, path)
            except FileExistsError:
                return False
            return True
        finally:
            os.unlink(tmp)

    def _break(self, judged) -> None:
        """Remove a stale lock, unless another run replaced it meanwhile (one breaker at a time)."""
        breaker = self.path.with_name(LOCK_NAME + ".break")
        if not self._link(breaker, me()):
            try:
                if time.time() - breaker.stat().st_mtime > BREAKER_STALE_S:
                    breaker.unlink(missing_ok=True)
            except OSError:
                pass
            time.sleep(0.01)
            return
        try:
            if _read(self.path) == judged:       # still the lock found stale, not a new run's
                self.path.unlink(missing_ok=True)
        finally:
            breaker.unlink(missing_ok=True)

    def release(self) -> None:
        if self.mine is not None and _read(self.path) == self.mine:
            self.path.unlink(missing_ok=True)
        self.mine = None
