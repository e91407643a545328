"""The cloud's HTTP API as one radio link reaches it: route requests and waypoint downloads.

Every link has its own base URL (its path to the cloud). The waypoints URL in a RouteReply is
the cloud's public address; only its path and query are kept, and fetched through the link the
CAV is using. Failures become a `CloudRequestError` whose `kind` says what went wrong (timeout,
connection, http, body), so the route service can keep the last good route and say why.

Bodies are read as a stream and the read stops at the size limit (`MAX_CSV_BYTES` for a
waypoint file, `MAX_REPLY_BYTES` for a reply) and at the request's timeout as a whole, so a
hostile or broken server can neither fill the CAV's memory nor drip a file forever.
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
MAX_REPLY_BYTES = 1024 * 1024  # a RouteReply of 4096 links is ~0.2 MB of JSON
CHUNK_BYTES = 64 * 1024


class CloudRequestError(SmdtError, OSError):
    """An HTTP request to the cloud that failed; `kind` says how, `what` which request."""

    def __init__(self, kind: ErrorKind, what: str, reason: str, status: int | None = None) -> None:
        self.kind, self.what, self.reason, self.status = kind, what, reason, status
        super().__init__(f"{what}: {reason}")


def _head(resp: requests.Response, n: int = 200) -> bytes:
    """The first bytes of an error body (the rest is never read)."""
    return next(resp.iter_content(n), b"")[:n]


def link_url(base: str, url: str) -> str:
    """`url`'s path and query on `base` (the link's own way to the cloud)."""
    parts = urlsplit(url)
    tail = parts.path + (f"?{parts.query}" if parts.query else "")
    return base.rstrip("/") + (tail if tail.startswith("/") else f"/{tail}")


class CloudClient:
    """HTTP to the cloud through one link; one requests.Session (keep-alive) per link."""

    def __init__(self, link: LinkConfig, cav_id: str, token: str, *,
                 request_timeout_s: float = REQUEST_TIMEOUT_S,
                 download_timeout_s: float = DOWNLOAD_TIMEOUT_S,
                 verify: str | bool = True) -> None:
        self.link = link.name
        self.base = link.http.rstrip("/")
        self.cav_id = cav_id
        self.request_timeout_s = request_timeout_s
        self.download_timeout_s = download_timeout_s
        self._http = http_session(link)  # leaves by the link's own interface
        # the field's CA file with TLS (smdt.security.tls), passed on every request: requests
        # lets REQUESTS_CA_BUNDLE / CURL_CA_BUNDLE override a session's own `verify`
        self._verify = verify
        self._http.headers.update({"Authorization": f"Bearer {token}"})

    def _get_or_post(self, what: str, method: str, url: str, timeout: float, *, limit: int,
                     body: bytes | None = None) -> bytes:
        """The body of a 2xx answer, at most `limit` bytes, within `timeout` in all."""
        deadline = time.monotonic() + timeout
        try:
            with self._http.request(method, url, data=body, timeout=timeout, stream=True,
                                    verify=self._verify,
                                    headers={"Content-Type": "application/json"}
                                    if body is not None else None) as resp:
                if resp.status_code >= 300:
                    detail = _head(resp).decode("utf-8", "replace").replace("\n", " ")
                    raise CloudRequestError("http", what,
                                            f"HTTP {resp.status_code} via {self.link}: {detail}",
                                            resp.status_code)
                return self._read(resp, what, limit, deadline, timeout)
        except requests.Timeout as err:
            raise CloudRequestError("timeout", what, f"no answer within {timeout:g} s via "
                                    f"{self.link}") from err
        except requests.RequestException as err:
            raise CloudRequestError("connection", what, f"{type(err).__name__} via {self.link}: "
                                    f"{err}") from err

    def _read(self, resp: requests.Response, what: str, limit: int, deadline: float,
              timeout: float) -> bytes:
        declared = resp.headers.get("Content-Length", "")
        if declared.isdigit() and int(declared) > limit:
            raise CloudRequestError("body", what, f"{declared} bytes is over the {limit} limit")
        chunks, size = [], 0
        for chunk in resp.iter_content(CHUNK_BYTES):
            size += len(chunk)
            if size > limit:  # stop reading: the rest never reaches memory
                raise CloudRequestError("body", what, f"over the {limit} byte limit")
            if time.monotonic() > deadline:
                raise CloudRequestError("timeout", what, f"not complete within {timeout:g} s "
                                        f"via {self.link}")
            chunks.append(chunk)
        return b"".join(chunks)

    def route(self, req: RouteRequest) -> tuple[RouteReply, float]:
        """POST the request; (reply, round trip in ms)."""
        url = f"{self.base}/v1/cavs/{self.cav_id}/route"
        t0 = time.perf_counter()
        content = self._get_or_post("route request", "POST", url, self.request_timeout_s,
                                    limit=MAX_REPLY_BYTES, body=encode_json(req))
        elapsed = (time.perf_counter() - t0) * 1e3
        try:
            reply = decode_json(content, RouteReply)
        except MessageError as err:
            raise CloudRequestError("body", "route reply", str(err)) from err
        if reply.cav_id != self.cav_id:
            raise CloudRequestError("body", "route reply", f"cav_id {reply.cav_id!r} is not "
                             f"{self.cav_id!r}")
        return reply, elapsed

    def waypoints(self, url: str) -> tuple[bytes, float]:
        """GET a waypoint file through this link; (bytes, time in ms)."""
        t0 = time.perf_counter()
        data = self._get_or_post("waypoint download", "GET", link_url(self.base, url),
                                 self.download_timeout_s, limit=MAX_CSV_BYTES)
        return data, (time.perf_counter() - t0) * 1e3

    def close(self) -> None:
        self._http.close()
