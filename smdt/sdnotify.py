"""systemd's sd_notify protocol: datagrams to $NOTIFY_SOCKET (READY, WATCHDOG, STOPPING, STATUS)."""

from __future__ import annotations

import os
import socket


class Notifier:
    """Sends notifications when started under systemd (Type=notify); a no-op otherwise."""

    def __init__(self, address: str | None = None, env: dict[str, str] | None = None) -> None:
        env = dict(os.environ) if env is None else env
        self.address = address if address is not None else env.get("NOTIFY_SOCKET")
        self.watchdog_s = self._watchdog_interval(env)
        self._sock: socket.socket | None = None
        if self.address:
            self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM | socket.SOCK_CLOEXEC)

    @staticmethod
    def _watchdog_interval(env: dict[str, str]) -> float | None:
        usec = env.get("WATCHDOG_USEC")
        pid = env.get("WATCHDOG_PID")
        if not usec or (pid and pid != str(os.getpid())):
            return None
        try:
            value = int(usec)
        except ValueError:
            return None
        return value / 1e6 if value > 0 else None

    @property
    def enabled(self) -> bool:
        return self._sock is not None

    def notify(self, **fields: str | int) -> bool:
        """Send `KEY=value` lines; True when a datagram went out."""
        if self._sock is None or not self.address:
            return False
        # A leading '@' names a socket in the abstract namespace (systemd's convention).
        target = "\0" + self.address[1:] if self.address.startswith("@") else self.address
        payload = "\n".join(f"{k.upper()}={v}" for k, v in fields.items()).encode()
        try:
            self._sock.sendto(payload, target)
        except OSError:
            return False
        return True

    def ready(self, status: str = "") -> bool:
        return self.notify(ready=1, **({"status": status} if status else {}))

    def watchdog(self) -> bool:
        return self.notify(watchdog=1)

    def stopping(self) -> bool:
        return self.notify(stopping=1)

    def status(self, text: str) -> bool:
        return self.notify(status=text)

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None
