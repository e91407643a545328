"""Structured logging: one JSON object per line on stdout (journald keeps them as they are).

`add_log_arguments` gives every daemon the same `--log-format` and `--log-level` options.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from typing import Any

_STANDARD = set(vars(logging.makeLogRecord({}))) | {"message", "asctime"}


class JsonLines(logging.Formatter):
    """Formats a record as {"ts", "level", "logger", "msg", ...extra fields}."""

    def format(self, record: logging.LogRecord) -> str:
        out: dict[str, Any] = {
            "ts": round(record.created, 6),
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": record.getMessage(),
        }
        for key, value in vars(record).items():
            if key not in _STANDARD and not key.startswith("_"):
                out[key] = value
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        return json.dumps(out, default=str)


def setup_logging(level: str = "info", json_lines: bool = True) -> None:
    """Route the root logger to stdout, as JSON lines or as plain text for a terminal."""
    handler = logging.StreamHandler(sys.stdout)
    if json_lines:
        handler.setFormatter(JsonLines())
    else:
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level.upper())


def add_log_arguments(parser: argparse.ArgumentParser, default_format: str = "json") -> None:
    """`--log-format {json,text}` and `--log-level`; `--plain-logs` stays as `--log-format text`."""
    parser.add_argument("--log-format", choices=("json", "text"), default=default_format,
                        help=f"JSON lines or plain text (default: {default_format})")
    parser.add_argument("--log-level", default="info",
                        help="debug, info, warning or error (default: info)")
    parser.add_argument("--plain-logs", dest="log_format", action="store_const", const="text",
                        help=argparse.SUPPRESS)


def setup_logging_from(args: argparse.Namespace) -> None:
    """`setup_logging` as the options of `add_log_arguments` ask."""
    setup_logging(args.log_level, json_lines=args.log_format == "json")


class EveryMinute:
    """Lets one log line per key through per period: bad input is logged, not flooded."""

    def __init__(self, period_s: float = 60.0) -> None:
        self.period_s = period_s
        self._last: dict[str, float] = {}

    def allow(self, key: str, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        last = self._last.get(key)
        if last is not None and now - last < self.period_s:
            return False
        self._last[key] = now
        return True
