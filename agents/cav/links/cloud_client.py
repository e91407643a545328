"""The cloud's HTTP API as one radio link reaches it: route requests and waypoint downloads.

Every link has its own base URL (its path to the cloud). The waypoints URL in a RouteReply is
the cloud's public address; only its path and query are kept, and fetched through the link the
CAV is using. Failures become a `CloudRequestError` whose `kind` says what went wrong (timeout,
connection, http, body), so the route service can keep the last good route and say why.
"""

from __future__ import annotations

import time
from typing import Literal
from urllib.parse import urlsplit

import requests

from smdt.agents.cav.links.interface import http_session
from smdt.config import LinkConfig
from smdt.errors import MessageError, SmdtError
from smdt.messages import RouteReply, RouteRequest, decode_json, encode_json

ErrorKind = Literal["timeout", "connection", "http", "body"]
REQUEST_TIMEOUT_S = 2.0
DOWNLOAD_TIMEOUT_S = 2.0
MAX_CSV_BYTES = 16 * 1024 * 1024


class CloudRequestError(SmdtError, OSError):
    """An HTTP request to the cloud that failed; `kind` says how, `what` which request."""

    def __init__(self, kind: ErrorKind, what: str, reason: str, status: int | None = None) -> None:
        self.kind, self.what, self.reason, self.status = kind, what, reason, status
        super().__init__(f"{what}: {reason}")


def link_url(base: str, url: str) -> str:
    """`url`'s path and query on `base` (the link's own way to the cloud)."""
    parts = urlsplit(url)
    tail = parts.path + (f"?{parts.query}" if parts.query else "")
    return base.rstrip("/") + (tail if tail.startswith("/") else f"/{tail}")


class CloudClient:
    """HTTP to the cloud through one link; one requests.Session (keep-alive) per link."""

    def __init__(self, link: LinkConfig, cav_id: str, token: str, *,
                 request_timeout_s: float = REQUEST_TIMEOUT_S,
                 download_timeout_s: float = DOWNLOAD_TIMEOUT_S) -> None:
        self.link = link.name
        self.base = link.http.rstrip("/")
        self.cav_id = cav_id
        self.request_timeout_s = request_timeout_s
        self.download_timeout_s = download_timeout_s
        self._http = http_session(link)  # leaves by the link's own interface
        self._http.headers.update({"Authorization": f"Bearer {token}"})

    def _get_or_post(self, what: str, method: str, url: str, timeout: float,
                     body: bytes | None = None) -> requests.Response:
        try:
            resp = self._http.request(method, url, data=body, timeout=timeout, headers={
                "Content-Type": "application/json"} if body is not None else None)
        except requests.Timeout as err:
            raise CloudRequestError("timeout", what, f"no answer within {timeout:g} s via "
                                    f"{self.link}") from err
        except requests.RequestException as err:
            raise CloudRequestError("connection", what, f"{type(err).__name__} via {self.link}: "
                                    f"{err}") from err
        if resp.status_code >= 300:
            detail = resp.text[:200].replace("\n", " ")
            raise CloudRequestError("http", what,
                                    f"HTTP {resp.status_code} via {self.link}: {detail}",
                                    resp.status_code)
        return resp

    def route(self, req: RouteRequest) -> tuple[RouteReply, float]:
        """POST the request; (reply, round trip in ms)."""
        url = f"{self.base}/v1/cavs/{self.cav_id}/route"
        t0 = time.perf_counter()
        resp = self._get_or_post("route request", "POST", url, self.request_timeout_s,
                                 encode_json(req))
        elapsed = (time.perf_counter() - t0) * 1e3
        try:
            reply = decode_json(resp.content, RouteReply)
        except MessageError as err:
            raise CloudRequestError("body", "route reply", str(err)) from err
        if reply.cav_id != self.cav_id:
            raise CloudRequestError("body", "route reply", f"cav_id {reply.cav_id!r} is not "
                             f"{self.cav_id!r}")
        return reply, elapsed

    def waypoints(self, url: str) -> tuple[bytes, float]:
        """GET a waypoint file through this link; (bytes, time in ms)."""
        t0 = time.perf_counter()
        resp = self._get_or_post("waypoint download", "GET", link_url(self.base, url),
                                 self.download_timeout_s)
        data = resp.content
        if len(data) > MAX_CSV_BYTES:
            raise CloudRequestError("body", "waypoint download", f"{len(data)} bytes is too large")
        return data, (time.perf_counter() - t0) * 1e3

    def close(self) -> None:
        self._http.close()
