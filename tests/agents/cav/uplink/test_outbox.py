"""The disk queue survives its own corruption: a damaged file is moved aside, counted, and a
fresh queue starts (the daemon must still start)."""

from __future__ import annotations

from pathlib import Path

import pytest

from smdt.agents.cav.uplink.outbox import DiskQueue


def _filled(path: Path, n: int = 400) -> None:
    q = DiskQueue(path, 10_000)
    for i in range(n):
        q.push(i, "smdt/tokyotech/cav/cav-1/state", q.next_seq("cav/state"), bytes(200))
    q.close()


def _garbage(path: Path) -> None:
    path.write_bytes(b"this is not an SQLite file" * 100)


def _torn_pages(path: Path) -> None:
    data = bytearray(path.read_bytes())
    page = 4096
    for start in range(page, len(data), page):  # every page but the header's, half wiped
        data[start + 100:start + 2000] = b"\xff" * 1900
    path.write_bytes(bytes(data))


def _truncated(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 3 + 17])


@pytest.mark.parametrize("damage", [_garbage, _torn_pages, _truncated])
def test_a_damaged_queue_file_is_moved_aside_and_a_fresh_queue_starts(tmp_path, damage) -> None:
    path = tmp_path / "outbox.sqlite"
    _filled(path)
    damage(path)
    damaged = path.read_bytes()
    q = DiskQueue(path, 100)
    assert q.recovered == 1
    assert len(q) == 0
    assert q.next_seq("cav/state") == 0  # the cloud takes it for a sender restart
    q.push(0, "k", 0, b"x")
    assert [e.payload for e in q.peek(5)] == [b"x"]
    q.close()
    aside = tmp_path / "outbox.sqlite.corrupt-1"
    assert aside.read_bytes() == damaged  # kept for a post-mortem, byte for byte
    again = DiskQueue(path, 100)  # the fresh file is healthy: nothing more moved aside
    assert (again.recovered, len(again)) == (0, 1)
    again.close()


def test_a_second_damage_does_not_overwrite_the_first_file_set_aside(tmp_path) -> None:
    path = tmp_path / "outbox.sqlite"
    for _ in range(2):
        _garbage(path)
        DiskQueue(path, 10).close()
    assert sorted(p.name for p in tmp_path.iterdir() if "corrupt" in p.name) == [
        "outbox.sqlite.corrupt-1", "outbox.sqlite.corrupt-2"]
