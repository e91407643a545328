"""free_port: one process never gets the same port twice, though the kernel may offer it again."""

from __future__ import annotations

import socket

from smdt.fakes.rigs.ports import free_port


def test_many_ports_are_all_different_for_tcp_and_udp() -> None:
    # 1500 draws from ~28000 ephemeral ports repeat with near certainty if nothing remembers them.
    ports = [free_port() for _ in range(1000)] + [free_port(socket.SOCK_DGRAM) for _ in range(500)]
    assert len(set(ports)) == len(ports)
    assert all(1024 < p < 65536 for p in ports)
