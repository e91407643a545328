"""What stands in front of the cloud's HTTP endpoints: a per-client rate limit, a body read that
stops at the limit while it streams, and the throttled record of failed authentications.

The rate limit is a token bucket per client address (`rate` requests/s, `burst` at once) in a
bounded table: the least recently seen address is forgotten first, so invented addresses cannot
grow it. Bodies are read chunk by chunk from Starlette's `Request.stream()` (the ASGI
`http.request` messages as uvicorn receives them, https://www.starlette.io/requests/ "Request
Body"), so a chunked upload is refused with 413 once the limit is passed, without holding more
than the limit. The concurrency limit itself is uvicorn's `limit_concurrency` ("maximum number of
concurrent connections or tasks to allow, before issuing HTTP 503 responses",
https://www.uvicorn.org/settings/#resource-limits), set by the node.
"""

from __future__ import annotations

import logging
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

from starlette.requests import Request

from smdt.logs import EveryMinute

log = logging.getLogger("smdt.cloud.http")
MAX_CLIENTS = 10_000
AUTH_REASONS = ("missing", "unknown", "forbidden")


class BodyTooLargeError(Exception):
    def __init__(self, limit: int) -> None:
        super().__init__(f"body larger than {limit} bytes")
        self.limit = limit


async def read_body(request: Request, limit: int) -> bytes:
    """The request's body, read while it streams; BodyTooLargeError as soon as it passes `limit`
    (a Content-Length over the limit is refused before anything is read)."""
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limit:
        raise BodyTooLargeError(limit)
    parts: list[bytes] = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise BodyTooLargeError(limit)
        parts.append(chunk)
    return b"".join(parts)


@dataclass
class _Bucket:
    tokens: float
    at: float


class RateLimiter:
    """Token buckets per client key; `allow(key, now)` spends one token or says how long to wait."""

    def __init__(self, rate_hz: float, burst: int, max_clients: int = MAX_CLIENTS) -> None:
        self.rate, self.burst, self.max_clients = rate_hz, float(burst), max_clients
        self._buckets: OrderedDict[str, _Bucket] = OrderedDict()

    def allow(self, key: str, now: float) -> tuple[bool, float]:
        """(allowed, seconds until the next token) for one request of `key` at `now`."""
        bucket = self._buckets.get(key)
        if bucket is None:
            bucket = self._buckets[key] = _Bucket(self.burst, now)
            while len(self._buckets) > self.max_clients:
                self._buckets.popitem(last=False)
        else:
            self._buckets.move_to_end(key)
            elapsed = max(now - bucket.at, 0.0)
            bucket.tokens = min(self.burst, bucket.tokens + elapsed * self.rate)
            bucket.at = now
        if bucket.tokens >= 1.0:
            bucket.tokens -= 1.0
            return True, 0.0
        return False, (1.0 - bucket.tokens) / self.rate

    def __len__(self) -> int:
        return len(self._buckets)


def retry_after(wait_s: float) -> str:
    """A Retry-After header value (whole seconds, at least 1)."""
    return str(max(1, math.ceil(wait_s)))


class AuthFailures:
    """Failed authentications: one log line per reason per period, with the count since the
    last line (the token itself is never logged, only the client's address and the path)."""

    def __init__(self, period_s: float = 60.0) -> None:
        self.limiter = EveryMinute(period_s)
        self._since: dict[str, int] = dict.fromkeys(AUTH_REASONS, 0)
        self._lock = threading.Lock()  # sync endpoints run in Starlette's thread pool

    def record(self, reason: str, client: str, path: str, now: float) -> None:
        with self._lock:
            self._since[reason] += 1
            if not self.limiter.allow(reason, now):
                return
            count, self._since[reason] = self._since[reason], 0
        # %r: a path is the client's text (a decoded %0A must not start a forged log line)
        log.warning("failed authentication (%s) from %s on %r; %d such since the last line",
                    reason, client, path, count)
