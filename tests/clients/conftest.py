"""Fixtures of the client tests: the service fixtures of ``tests/services`` and a TCP proxy
that counts what a client sends."""

from __future__ import annotations

import contextlib
import socket
import threading
from collections.abc import Iterator

import pytest

from tests.services.conftest import recording_tar, service_env  # noqa: F401 (fixtures)


class CountingProxy:
    """Forwards TCP connections on a free local port to ``127.0.0.1:target_port`` and counts
    the bytes clients send through it (``sent``): what reached the server, headers included."""

    def __init__(self, target_port: int):
        self.target_port = target_port
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.base = f"http://127.0.0.1:{self.listener.getsockname()[1]}"
        self.sent = 0
        self._lock = threading.Lock()
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        while True:
            try:
                client, _ = self.listener.accept()
            except OSError:
                return
            upstream = socket.create_connection(("127.0.0.1", self.target_port))
            threading.Thread(target=self._pipe, args=(client, upstream, True),
                             daemon=True).start()
            threading.Thread(target=self._pipe, args=(upstream, client, False),
                             daemon=True).start()

    def _pipe(self, src: socket.socket, dst: socket.socket, count: bool) -> None:
        try:
            while data := src.recv(1 << 16):
                if count:
                    with self._lock:
                        self.sent += len(data)
                dst.sendall(data)
        except OSError:
            pass
        finally:
            for s in (src, dst):
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)

    def close(self) -> None:
        self.listener.close()


@pytest.fixture()
def counting_proxy() -> Iterator[type[CountingProxy]]:
    """``counting_proxy(port)`` makes a :class:`CountingProxy`; all are closed afterwards."""
    made: list[CountingProxy] = []

    def make(port: int) -> CountingProxy:
        made.append(CountingProxy(port))
        return made[-1]

    yield make
    for proxy in made:
        proxy.close()
