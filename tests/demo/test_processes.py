"""The demo's process supervisor: a child started at a lower priority than the demo's."""

from __future__ import annotations

import os
from pathlib import Path

from smdt.demo.processes import Supervisor


def test_a_niced_child_runs_at_the_lower_priority(tmp_path: Path) -> None:
    sup = Supervisor(tmp_path / "logs", tmp_path / "sockets")
    (tmp_path / "sockets").mkdir()
    base = os.getpriority(os.PRIO_PROCESS, 0)
    child = sup.spawn("child", ["http.server", "--bind", "127.0.0.1", "0"], notify=False,
                      nice=7)
    try:
        assert os.getpriority(os.PRIO_PROCESS, child.proc.pid) == min(base + 7, 19)
    finally:
        child.proc.terminate()
        child.proc.wait(timeout=10)
