"""``--scheduler``: what is not a Dask scheduler is refused (exit 2) in bounded time, never a hang.

Issue 22 item 5: an HTTP server at the address made ``study`` wait forever (Dask's client
waits for a handshake an HTTP server never sends); garbage answers gave exit 1 or a false
"not enough memory".  The servers here are local sockets; the wait is injected small.
"""
import http.server
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.study.scheduler import parse_address, probe

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def study_file(tmp_path):
    shutil.copy(ROOT / "rigs" / "housing_example.yaml", tmp_path / "base.yaml")
    path = tmp_path / "s.yaml"
    path.write_text("rig: base.yaml\nvary:\n  - {key: bearings[0].kxx, values: [1.0e7]}\n"
                    "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    return path


class _Server:
    """A TCP server on 127.0.0.1 whose connections are answered by ``answer(conn)``."""

    def __init__(self, answer):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.port = self.sock.getsockname()[1]
        self.answer = answer
        self.conns = []
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            self.conns.append(conn)
            self.answer(conn)

    def close(self):
        self.sock.close()
        for c in self.conns:
            c.close()


@pytest.fixture
def http_server():
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield server.server_address[1]
    server.shutdown()
    server.server_close()


def test_an_http_server_is_refused_after_the_timeout(study_file, http_server, capsys):
    start = time.monotonic()
    code = main(["study", str(study_file), "--scheduler", f"tcp://127.0.0.1:{http_server}",
                 "--scheduler-timeout-s", "0.5"])
    assert code == 2 and time.monotonic() - start < 60      # bounded (the test's guard, not a speed claim)
    err = capsys.readouterr().err
    assert "--scheduler" in err and "sent nothing" in err and "HTTP" in err


@pytest.mark.parametrize("answer, said", [
    (lambda c: c.sendall(b"HELLO garbage\r\n"), "HELLO garbage"),
    (lambda c: c.sendall(b"\xff" * 5000), "not a Dask handshake"),
    (lambda c: c.close(), "closed the connection without a word"),
])
def test_garbage_answers_are_named(study_file, capsys, answer, said):
    server = _Server(answer)
    try:
        assert main(["study", str(study_file), "--scheduler", f"tcp://127.0.0.1:{server.port}",
                     "--scheduler-timeout-s", "0.5"]) == 2
    finally:
        server.close()
    err = capsys.readouterr().err
    assert "--scheduler" in err and said in err


def test_nothing_listening(study_file, capsys):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    assert main(["study", str(study_file), "--scheduler", f"tcp://127.0.0.1:{port}"]) == 2
    assert "--scheduler" in capsys.readouterr().err


@pytest.mark.parametrize("address", ["http://x y", "inproc://x", "garbage", "tcp://host:0", "tcp://host:99999",
                                     "tcp://:8786", "tcp://a b:1", "ucx://h:1", "", "tcp://h:12\n"])
def test_addresses_that_are_not_one(study_file, capsys, address):
    assert main(["study", str(study_file), "--scheduler", address, "--engine", "dask"]) == 2
    assert "--scheduler" in capsys.readouterr().err


def test_address_forms():
    assert parse_address("tcp://10.0.0.5:8786") == ("tcp", "10.0.0.5", 8786)
    assert parse_address("node-3.cluster:8786") == ("tcp", "node-3.cluster", 8786)
    assert parse_address("tcp://[::1]:8786") == ("tcp", "::1", 8786)
    with pytest.raises(InputError, match="not reachable from here"):
        parse_address("inproc://x")


def test_a_dask_scheduler_answers_the_probe():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=0, processes=False, dashboard_address=None, protocol="tcp",
                                  host="127.0.0.1") as cluster:
        assert probe(cluster.scheduler_address, 5.0) == cluster.scheduler_address


def test_a_study_files_scheduler_is_named_by_its_key(study_file, http_server, capsys):
    text = study_file.read_text()
    study_file.write_text(text + "engine: {type: dask, scheduler: 'inproc://x'}\n")
    assert main(["study", str(study_file)]) == 2
    assert "engine.scheduler: found 'inproc://x'" in capsys.readouterr().err
    study_file.write_text(text + f"engine: {{type: dask, scheduler: 'tcp://127.0.0.1:{http_server}'}}\n")
    from rotorsim.study import study
    with pytest.raises(InputError) as err:
        study(study_file, scheduler_timeout_s=0.5)
    assert err.value.problems[0].key_path == "engine.scheduler"
