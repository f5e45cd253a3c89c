"""Connecting to a Dask scheduler: the address checked, what answers there identified, in bounded time.

``dask.distributed.Client(address, timeout=...)`` waits forever when something other
than a Dask scheduler accepts the connection (an HTTP server sends nothing and waits
for a request; Dask waits for the scheduler's handshake), and a server that answers
garbage makes it read a frame length from the garbage (a false "not enough memory").
So before the client is made:

1. the address must be ``tcp://HOST:PORT`` (or ``HOST:PORT``, or ``tls://HOST:PORT``):
   a host name or address (IPv6 in brackets) and a port 1..65535; ``inproc://``
   (another process cannot reach it), spaces, other schemes are refused;
2. a TCP connection is opened within ``timeout_s`` (default :data:`DEFAULT_TIMEOUT_S`);
3. over plain TCP, the scheduler's handshake is awaited: a Dask scheduler sends it at
   once on every connection (a msgpack map with ``compression``, ``python`` and
   ``pickle-protocol``).  Nothing within ``timeout_s``, the connection closed, or other
   bytes: not a Dask scheduler, and the message says what answered.

Every refusal is an :class:`~rotorsim.errors.InputError` at ``--scheduler`` (exit 2).
"""
from __future__ import annotations

import re
import socket
import time

from ..errors import InputError, Problem

DEFAULT_TIMEOUT_S = 10.0
ADDRESS_RULE = "a Dask scheduler address tcp://HOST:PORT (a port 1..65535; tls://HOST:PORT for TLS)"
_HOST = r"(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9](?:[A-Za-z0-9._-]{0,252}))"
_ADDRESS = re.compile(rf"(?:(tcp|tls)://)?({_HOST}):([0-9]{{1,5}})/?", re.ASCII)
_HANDSHAKE = b"pickle-protocol"        # a key of the scheduler's handshake map


def _refuse(address, expected: str, key: str = "--scheduler") -> InputError:
    return InputError([Problem(key, address, expected, "study")])


def parse_address(address, key: str = "--scheduler") -> tuple[str, str, int]:
    """``(scheme, host, port)`` of a scheduler address, or :class:`InputError` at ``--scheduler``.

    Examples
    --------
    >>> parse_address("tcp://10.0.0.5:8786")
    ('tcp', '10.0.0.5', 8786)
    >>> parse_address("[::1]:8786")
    ('tcp', '::1', 8786)
    """
    m = _ADDRESS.fullmatch(address) if isinstance(address, str) else None
    if m is None or not 1 <= int(m.group(3)) <= 65535:
        found = address.split("://", 1)[0] + "://" if isinstance(address, str) and "://" in address else None
        why = f" (a scheduler at {found} is not reachable from here)" if found and found != "tcp://" \
            and found != "tls://" else ""
        raise _refuse(address, ADDRESS_RULE + why, key)
    return m.group(1) or "tcp", m.group(2).strip("[]"), int(m.group(3))


def _shown(data: bytes) -> str:
    text = data[:60].decode("latin-1")
    return repr(text) + ("..." if len(data) > 60 else "")


def probe(address, timeout_s: float = DEFAULT_TIMEOUT_S, key: str = "--scheduler") -> str:
    """Check that a Dask scheduler answers at ``address`` within ``timeout_s``; the address
    to give the client (``tcp://`` added).  :class:`InputError` at ``key`` otherwise."""
    scheme, host, port = parse_address(address, key)
    refuse = lambda expected: _refuse(address, expected, key)   # noqa: E731
    start = time.monotonic()
    try:
        sock = socket.create_connection((host, port), timeout=timeout_s)
    except socket.timeout:
        raise refuse(f"a reachable Dask scheduler (no connection within {timeout_s:g} s; "
                               "--scheduler-timeout-s sets the wait)") from None
    except OSError as err:
        raise refuse(f"a reachable Dask scheduler ({err.strerror or err})") from None
    data = b""
    try:
        if scheme == "tls":
            return f"{scheme}://{address.split('://')[-1]}"     # the handshake is encrypted: the client checks it
        while _HANDSHAKE not in data and len(data) < 4096:
            left = timeout_s - (time.monotonic() - start)
            if left <= 0:
                raise socket.timeout
            sock.settimeout(left)
            chunk = sock.recv(4096)
            if not chunk:
                raise refuse("a Dask scheduler (the server there closed the connection "
                                       + (f"after sending {_shown(data)})" if data else "without a word)"))
            data += chunk
    except socket.timeout:
        what = f"sent {_shown(data)} and then nothing" if data else "accepted the connection but sent nothing"
        raise refuse(f"a Dask scheduler (the server there {what} within {timeout_s:g} s: a Dask "
                               "scheduler sends its handshake at once; an HTTP server, such as the "
                               "dashboard's port, waits for a request; --scheduler-timeout-s sets the wait)") from None
    except OSError as err:
        raise refuse(f"a Dask scheduler (the connection failed: {err.strerror or err})") from None
    finally:
        sock.close()
    if _HANDSHAKE not in data:
        raise refuse(f"a Dask scheduler (the server there answered {_shown(data)}, not a Dask handshake)")
    return f"{scheme}://{address.split('://')[-1]}"


def connect(address, timeout_s: float = DEFAULT_TIMEOUT_S, key: str = "--scheduler"):
    """A ``dask.distributed.Client`` of the scheduler at ``address``, after :func:`probe`
    (``key``: what gave the address, named in a refusal: ``--scheduler`` or ``engine.scheduler``)."""
    try:
        from dask.distributed import Client
    except ImportError:
        raise InputError([Problem("engine", "dask", "dask.distributed installed (pip install "
                                  "'rotorsim[dask]')", "study")]) from None
    if not address:
        raise _refuse(None, "the address of a running Dask scheduler (tcp://HOST:PORT) for the dask engine", key)
    if not (isinstance(timeout_s, (int, float)) and 0 < timeout_s <= 3600):
        raise InputError([Problem("--scheduler-timeout-s", timeout_s, "a wait of more than 0 and at most "
                                  "3600 s", "study")])
    target = probe(address, timeout_s, key)
    try:
        return Client(target, timeout=f"{timeout_s}s")
    except (OSError, TimeoutError) as err:
        raise _refuse(address, f"a reachable Dask scheduler ({err})", key) from None
