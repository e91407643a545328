"""The daemon's side of the ROS 1 adapter: starts `adapter.py` with the Python that has rospy
and hands it messages serialized here (rosbags), one request at a time.

The adapter is started on first use and again after it died; its environment names the ROS
master (ROS_MASTER_URI), this host on the ROS network (ROS_IP or ROS_HOSTNAME) and where rospy
may write its logs (ROS_HOME, ROS_LOG_DIR: a systemd unit has no home directory).
"""

from __future__ import annotations

import base64
import contextlib
import json
import logging
import os
import queue
import subprocess
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from smdt.drivers.autoware.ros1.lane import definition, ros1_name
from smdt.errors import SmdtError

log = logging.getLogger(__name__)
ADAPTER = Path(__file__).resolve().parent / "adapter.py"


class Ros1Error(SmdtError, RuntimeError):
    """The ROS 1 side did not take a message: adapter down, master unreachable, bad type."""


def ros1_node_name(device_id: str) -> str:
    """A ROS 1 node name for a device id: /smdt_<id>, other characters as '_'."""
    return "/smdt_" + "".join(c if c.isalnum() else "_" for c in device_id)


@dataclass(frozen=True)
class Ros1Settings:
    master_uri: str
    node_name: str
    python: str = "/usr/bin/python3"
    ros_ip: str = ""
    ros_hostname: str = ""
    log_dir: Path | None = None
    start_timeout_s: float = 60.0  # bounds a hang only: rospy imports in about a second


class Ros1Adapter:
    """One adapter process; `publish` is thread-safe and raises Ros1Error on any failure."""

    def __init__(self, settings: Ros1Settings) -> None:
        self.settings = settings
        self._proc: subprocess.Popen[str] | None = None
        self._lines: queue.Queue[str | None] = queue.Queue()
        self._lock = threading.Lock()
        self._stderr: IO[str] | None = None
        self.node = ""

    def _env(self) -> dict[str, str]:
        s = self.settings
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("ROS_", "PYTHON", "VIRTUAL_ENV"))}
        env["ROS_MASTER_URI"] = s.master_uri
        if s.ros_ip:
            env["ROS_IP"] = s.ros_ip
        if s.ros_hostname:
            env["ROS_HOSTNAME"] = s.ros_hostname
        if s.log_dir is not None:
            s.log_dir.mkdir(parents=True, exist_ok=True)
            env["ROS_HOME"] = env["ROS_LOG_DIR"] = str(s.log_dir)
        return env

    def _start(self) -> None:
        s = self.settings
        env = self._env()
        if s.log_dir is not None:
            self._stderr = (s.log_dir / "adapter.stderr").open("a", encoding="utf-8")
        try:
            proc = subprocess.Popen(
                [s.python, str(ADAPTER), "--name", s.node_name], env=env, text=True,
                stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=self._stderr if self._stderr is not None else subprocess.DEVNULL)
        except OSError as err:
            raise Ros1Error(f"cannot start the ROS 1 adapter with {s.python}: {err}") from err
        self._proc, self._lines = proc, queue.Queue()
        assert proc.stdout is not None
        threading.Thread(target=self._read, args=(proc.stdout, self._lines), daemon=True,
                         name="ros1-adapter-out").start()
        hello = self._answer(s.start_timeout_s, "start")
        self.node = str(hello.get("node", ""))
        log.info("ROS 1 adapter up: node %s, master %s", self.node, s.master_uri)

    @staticmethod
    def _read(stream: IO[str], lines: queue.Queue[str | None]) -> None:
        for line in stream:
            lines.put(line)
        lines.put(None)

    def _answer(self, timeout_s: float, what: str) -> dict[str, Any]:
        try:
            line = self._lines.get(timeout=timeout_s)
        except queue.Empty:
            self._stop()
            raise Ros1Error(f"the ROS 1 adapter did not answer {what} within {timeout_s} s"
                            ) from None
        if line is None:
            code = self._proc.wait() if self._proc else None
            self._stop()
            raise Ros1Error(f"the ROS 1 adapter exited (code {code}) during {what}; is rospy "
                            f"installed for {self.settings.python}?")
        try:
            answer = json.loads(line)
        except ValueError as err:
            raise Ros1Error(f"unreadable answer from the ROS 1 adapter: {line[:200]!r}") from err
        if not isinstance(answer, dict) or not answer.get("ok"):
            error = answer.get("error") if isinstance(answer, dict) else answer
            raise Ros1Error(f"ROS 1 {what}: {error}")
        return answer

    def publish(self, topic: str, msgtype: str, data: bytes, *, latch: bool = True,
                timeout_s: float = 2.0) -> list[str]:
        """Publish ROS 1 serialized `data` of `msgtype` (rosbags name); the topic's subscribers
        once the master lists the adapter as its publisher."""
        text, md5 = definition(msgtype)
        req = {"op": "publish", "topic": topic, "type": ros1_name(msgtype), "md5": md5,
               "definition": text, "data": base64.b64encode(data).decode(), "latch": latch,
               "timeout_s": timeout_s}
        with self._lock:
            if self._proc is None or self._proc.poll() is not None:
                self._stop()
                self._start()
            assert self._proc is not None
            assert self._proc.stdin is not None
            try:
                self._proc.stdin.write(json.dumps(req) + "\n")
                self._proc.stdin.flush()
            except OSError as err:
                self._stop()
                raise Ros1Error(f"the ROS 1 adapter is gone: {err}") from err
            answer = self._answer(timeout_s + 5.0, f"publish on {topic}")
        return [str(s) for s in answer.get("subscribers", [])]

    def _stop(self) -> None:
        proc, self._proc = self._proc, None
        err, self._stderr = self._stderr, None
        if err is not None:
            err.close()
        if proc is None:
            return
        if proc.stdin is not None:
            with contextlib.suppress(OSError):
                proc.stdin.close()
        try:
            proc.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

    def start(self) -> None:
        """Start the adapter now rather than at the first message (Ros1Error if it fails)."""
        with self._lock:
            if self._proc is None or self._proc.poll() is not None:
                self._stop()
                self._start()

    def wait_exit(self, timeout_s: float | None = None) -> int | None:
        """Block until the adapter process ends (asked to shut down by ROS, or died); its exit
        code, None when it is not running or still runs after `timeout_s`."""
        proc = self._proc
        if proc is None:
            return None
        try:
            return proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return None

    def close(self) -> None:
        with self._lock:
            self._stop()
