"""The fake edge host's skewed clock: the module it runs reads a wall clock `--offset-s` off,
its monotonic clock is untouched, and its exit code is the module's."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

PROBE = "import time, sys; print(time.time(), time.time_ns(), time.monotonic()); sys.exit(3)"


@pytest.mark.parametrize("offset", [2.0, -2.0])
def test_the_module_reads_a_clock_off_by_the_offset(tmp_path, offset):
    (tmp_path / "skew_probe.py").write_text(PROBE)
    before, mono_before = time.time(), time.monotonic()
    done = subprocess.run([sys.executable, "-m", "smdt.fakes.clock_skew", "--offset-s",
                           str(offset), "skew_probe"], capture_output=True, text=True,
                          timeout=60, check=False, cwd=tmp_path)
    after, mono_after = time.time(), time.monotonic()
    assert done.returncode == 3, done.stderr  # the module's own exit code
    wall, wall_ns, mono = (float(x) for x in done.stdout.split())
    skew = wall - (before + after) / 2
    assert abs(skew - offset) < (after - before) / 2 + 0.1
    assert abs(wall_ns / 1e9 - wall) < (after - before) + 0.1
    assert mono_before <= mono <= mono_after  # the monotonic clock is the host's


def test_an_offset_beyond_a_day_is_refused():
    done = subprocess.run([sys.executable, "-m", "smdt.fakes.clock_skew", "--offset-s", "1e6",
                           "json.tool"], capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 2
    assert "--offset-s" in done.stderr
