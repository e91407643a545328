"""How a benchmark prints a flat result: one JSON object, or one `name: value` line a field."""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any


def print_fields(out: Mapping[str, Any], *, as_json: bool, width: int) -> None:
    """`out` as JSON, or as lines with the names right-aligned in `width` columns."""
    if as_json:
        print(json.dumps(out))
        return
    for key, value in out.items():
        print(f"{key:>{width}}: {value}")
