"""Loopback ports for rigs, the demo, benches and tests: the one place that picks a free one."""

from __future__ import annotations

import socket
import threading

_given: set[int] = set()
_lock = threading.Lock()


def free_port(kind: socket.SocketKind = socket.SOCK_STREAM) -> int:
    """A port on 127.0.0.1 that nothing was bound to a moment ago (TCP, or UDP with SOCK_DGRAM).

    The kernel may hand the same ephemeral port out twice once the probe socket is closed, so a
    port is never returned twice by one process: a rig that asks for 27 ports gets 27 different.
    """
    while True:
        with socket.socket(socket.AF_INET, kind) as s:
            s.bind(("127.0.0.1", 0))
            port = int(s.getsockname()[1])
        with _lock:
            if port not in _given:
                _given.add(port)
                return port
