"""An edge host whose clock is off: `python -m smdt.fakes.clock_skew --offset-s 2 -- smdt.cli rsu
--config RUN/field.yaml --id rsu-3` runs the module after `--` with the wall clock it reads
(`time.time`, `time.time_ns`) shifted by `--offset-s` seconds (negative: behind).

Used only by `smdt bench faults` and its tests, never by a daemon itself: what an RSU or CAV
stamps its messages with (`stamp`, `sensed_at`) comes from that wall clock, as on a host whose
NTP is off. The monotonic clock is left alone (a host's skew does not change how long a second
is), and so is native code (zenoh's own timestamps): only what the daemon writes into its
messages is skewed, which is what the cloud has to cope with.
"""

from __future__ import annotations

import argparse
import runpy
import sys
import time
from collections.abc import Sequence


def skew(offset_s: float) -> None:
    """Shift this process's wall clock by `offset_s` from now on."""
    real, real_ns = time.time, time.time_ns
    offset_ns = int(offset_s * 1e9)
    time.time = lambda: real() + offset_s  # type: ignore[assignment]
    time.time_ns = lambda: real_ns() + offset_ns  # type: ignore[assignment]


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m smdt.fakes.clock_skew",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--offset-s", type=float, required=True,
                        help="seconds the wall clock is ahead (negative: behind)")
    parser.add_argument("module", help="the module to run as __main__ (e.g. smdt.cli)")
    parser.add_argument("args", nargs=argparse.REMAINDER, help="its arguments")
    args = parser.parse_args(argv)
    if abs(args.offset_s) > 86_400:
        parser.error("--offset-s: at most a day either way")
    skew(args.offset_s)  # before the module imports anything that binds time.time
    sys.argv = [args.module, *args.args]
    runpy.run_module(args.module, run_name="__main__", alter_sys=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
