"""The LiDAR driver's exception tree: every bad packet, table or capture raises one of these."""

from __future__ import annotations

from smdt.errors import SmdtError


class LidarError(SmdtError):
    """Base of every error the RoboSense driver raises on purpose."""


class PacketError(LidarError, ValueError):
    """A MSOP or DIFOP payload that cannot be decoded; `reason` is a short counter name."""

    reason = "bad_packet"

    def __init__(self, kind: str, detail: str, *, index: int | None = None) -> None:
        self.kind = kind
        self.detail = detail
        self.index = index
        where = f"{kind} packet {index}" if index is not None else f"{kind} packet"
        super().__init__(f"{where}: {detail}")


class WrongLengthError(PacketError):
    """The UDP payload is not the model's packet length (1248 bytes)."""

    reason = "wrong_length"


class BadMagicError(PacketError):
    """The packet does not start with the model's MSOP or DIFOP magic bytes."""

    reason = "bad_magic"


class BadBlockFlagError(PacketError):
    """A data block does not start with the model's block flag (RS32 `FF EE`, RS80 `FE`)."""

    reason = "bad_block_flag"


class BadFieldError(PacketError):
    """A header or block field holds a value the format does not allow (azimuth, timestamp)."""

    reason = "bad_field"


class CalibrationError(LidarError, ValueError):
    """An angle table (DIFOP or per-unit CSV) that is missing, truncated or out of range."""

    def __init__(self, source: str, detail: str) -> None:
        self.source = source
        self.detail = detail
        super().__init__(f"{source}: {detail}")


class CaptureError(LidarError, ValueError):
    """A capture file (pcap/pcapng) that cannot be read or holds nothing usable."""

    def __init__(self, file: str, detail: str) -> None:
        self.file = file
        self.detail = detail
        super().__init__(f"{file}: {detail}")


class LidarSourceError(LidarError, OSError):
    """A LiDAR source could not be opened (socket bind failed, unknown source name)."""
