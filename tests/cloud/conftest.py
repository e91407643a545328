"""`smdt cloud` as a real process on loopback (deploy/field.yaml with free ports), for the daemon,
HTTP guard and contract tests of this folder."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from smdt.fakes.rigs.ports import free_port

ROOT = Path(__file__).resolve().parents[2]
CloudProcess = dict[str, Any]


@pytest.fixture
def start_cloud(tmp_path: Path) -> Iterator[Callable[..., CloudProcess]]:
    """A factory: start_cloud(**cloud.http keys) starts one `smdt cloud` and waits for READY;
    each is killed at the end of the test if it still runs."""
    procs: list[subprocess.Popen[str]] = []

    def start(**http: Any) -> CloudProcess:
        data = yaml.safe_load((ROOT / "deploy" / "field.yaml").read_text())
        zport, hport = free_port(), free_port()
        data["network"]["net"] = str(ROOT / "deploy" / "field.net.xml")
        data["transport"]["cloud"]["listen"] = [f"tcp/127.0.0.1:{zport}"]
        data["cloud"]["http"].update(port=hport, **http)
        data["cloud"]["thresholds"].update(accident_persist_s=1.0, event_open_s=0.5)
        for cav in data["cavs"]:
            cav["can"]["dbc"] = str(ROOT / "deploy" / "field_vehicle.dbc")
        path = tmp_path / f"field-{len(procs)}.yaml"
        path.write_text(yaml.safe_dump(data))
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        proc = subprocess.Popen([sys.executable, "-m", "smdt.cli", "cloud", "--config", str(path)],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=env)
        procs.append(proc)
        ready = threading.Event()
        lines: list[str] = []

        def read() -> None:
            assert proc.stdout is not None
            for line in proc.stdout:
                lines.append(line)
                if "ready" in line and "cloud" in line:
                    ready.set()

        threading.Thread(target=read, daemon=True).start()
        assert ready.wait(60), "".join(lines)
        return {"zenoh": f"tcp/127.0.0.1:{zport}", "http": f"http://127.0.0.1:{hport}",
                "port": hport, "proc": proc, "lines": lines}

    yield start
    for proc in procs:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


@pytest.fixture
def cloud(start_cloud: Callable[..., CloudProcess]) -> CloudProcess:
    """One `smdt cloud` with deploy/field.yaml's HTTP settings."""
    return start_cloud()
