"""Frame integrity as vehicle DBCs lay it out: a rolling counter and a one-byte checksum.

A DBC names the signals (a vendor's `*_Counter` / `*_BZ`, `*_Checksum` / `*_CRC`) but not the
algorithm; the deployment says which one (`can.frames.<FRAME>.algorithm`). The CRC is SAE J1850
(polynomial 0x1D, init 0xFF, final XOR 0xFF; AUTOSAR's CRC8, as used on many vehicle buses),
computed with the `crccheck` package; `xor8` and `sum8` are the simple byte XOR and byte sum
found on older buses. The checksum covers every byte of the frame but its own.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from functools import reduce

from crccheck.crc import Crc8SaeJ1850


def checksum(algorithm: str, data: bytes, skip: int) -> int:
    """The checksum of DATA without its byte SKIP (where the checksum itself goes)."""
    covered = data[:skip] + data[skip + 1:]
    if algorithm == "crc8_sae_j1850":
        return int(Crc8SaeJ1850.calc(covered))
    if algorithm == "xor8":
        return reduce(lambda a, b: a ^ b, covered, 0)
    if algorithm == "sum8":
        return sum(covered) & 0xFF
    raise ValueError(f"unknown checksum algorithm {algorithm!r}")


class Counter(Enum):
    """What a received rolling counter says about its frame."""

    FIRST = "first"  # nothing to compare with yet
    NEXT = "next"  # one step on: fresh
    SKIPPED = "skipped"  # frames were lost on the bus; this one is fresh
    REPEATED = "repeated"  # the sender is stuck (or replaying): stale, not to be used


@dataclass
class CounterTrack:
    """The last counter seen on one frame; `modulo` is 2**bits of the counter signal."""

    modulo: int
    last: int | None = None

    def step(self, value: int) -> Counter:
        previous, self.last = self.last, value
        if previous is None:
            return Counter.FIRST
        if value == previous:
            return Counter.REPEATED
        return Counter.NEXT if value == (previous + 1) % self.modulo else Counter.SKIPPED
