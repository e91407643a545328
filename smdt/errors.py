"""One exception tree for SMDT: every user-facing failure is an SmdtError naming what was wrong."""

from __future__ import annotations


class SmdtError(Exception):
    """Base of every error SMDT raises on purpose; the CLI prints these without a traceback."""


class ConfigError(SmdtError, ValueError):
    """A deployment YAML that cannot be used: `problems` lists (path, message) pairs."""

    def __init__(self, file: str, problems: list[tuple[str, str]]) -> None:
        self.file = file
        self.problems = problems
        lines = [f"{file}: {path}: {msg}" if path else f"{file}: {msg}" for path, msg in problems]
        super().__init__("\n".join(lines))


class MessageError(SmdtError, ValueError):
    """A wire message that failed to decode or validate; `field` names where (``$`` = whole)."""

    def __init__(self, msg_type: str, field: str, reason: str) -> None:
        self.msg_type = msg_type
        self.field = field
        self.reason = reason
        super().__init__(f"{msg_type}.{field}: {reason}" if field else f"{msg_type}: {reason}")


class RoadNetError(SmdtError, ValueError):
    """A road network file that cannot be loaded, or a query against it that makes no sense."""

    def __init__(self, file: str, reason: str) -> None:
        self.file = file
        self.reason = reason
        super().__init__(f"{file}: {reason}")


class TransportError(SmdtError, OSError):
    """The zenoh session or an HTTP link could not be opened or used."""
