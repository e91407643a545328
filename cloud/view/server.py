"""The live view's serving shell: the page, its two assets and the server-sent event stream.

`ViewHub` takes a frame from the DT loop's thread (`publish`) and hands the newest one to every
connected page (one bounded queue each: a slow page skips frames, never stalls the loop).
`mount(app, hub, readers)` adds to a FastAPI app:
- `GET /view`: the page; `GET /view/static/view.js|view.css`: its script and stylesheet;
- `GET /view/stream`: text/event-stream: `net` once, then every `frame` (stream.py).
All three need an operator read token (`cloud.http.readers`), as `Authorization: Bearer` or
`?token=` (EventSource cannot set headers); without any reader configured the view is off (403).
The page is read-only: nothing here changes the DT.
"""

from __future__ import annotations

import asyncio
import hashlib
import hmac
import threading
from collections.abc import AsyncIterator, Callable, Sequence
from importlib import resources

from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse, Response, StreamingResponse

from smdt.cloud.view.stream import sse
from smdt.config import HttpConfig

ASSETS = {"view.js": "text/javascript", "view.css": "text/css"}
KEEPALIVE_S = 5.0  # an SSE comment when no frame came, so a dead connection is noticed
QUEUE_FRAMES = 2


def _asset(name: str) -> bytes:
    return resources.files("smdt.cloud.view").joinpath("static", name).read_bytes()


class ViewHub:
    """The newest `net` and `frame` events, fanned out to the connected pages."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._net = b""
        self._subs: list[tuple[asyncio.AbstractEventLoop, asyncio.Queue[bytes]]] = []

    @property
    def watched(self) -> bool:
        """Whether any page is connected (the loop builds frames only then)."""
        return bool(self._subs)

    def set_net(self, message: dict[str, object]) -> None:
        with self._lock:
            self._net = sse(message)

    def publish(self, message: dict[str, object]) -> None:
        """Send a frame to every page (called from any thread)."""
        data = sse(message)
        with self._lock:
            subs = list(self._subs)
        for loop, queue in subs:
            try:
                loop.call_soon_threadsafe(_offer, queue, data)
            except RuntimeError:  # that page's server loop is gone
                self._drop(queue)

    def _drop(self, queue: asyncio.Queue[bytes]) -> None:
        with self._lock:
            self._subs = [s for s in self._subs if s[1] is not queue]

    async def events(self) -> AsyncIterator[bytes]:
        """One page's stream: retry hint, `net`, then frames (keep-alive comments between)."""
        queue: asyncio.Queue[bytes] = asyncio.Queue(maxsize=QUEUE_FRAMES)
        with self._lock:
            net = self._net
            self._subs.append((asyncio.get_running_loop(), queue))
        try:
            yield b"retry: 1000\n\n" + net
            while True:
                try:
                    yield await asyncio.wait_for(queue.get(), KEEPALIVE_S)
                except asyncio.TimeoutError:  # not the builtin TimeoutError before 3.11
                    yield b": keepalive\n\n"
        finally:
            self._drop(queue)


def _offer(queue: asyncio.Queue[bytes], data: bytes) -> None:
    if queue.full():  # the page is behind: it gets the newest frame, not a backlog
        queue.get_nowait()
    queue.put_nowait(data)


def operator_readers(http: HttpConfig) -> list[str]:
    """The sha256 digests (hex) of the operator read tokens the view accepts:
    `cloud.http.readers`. The one place that knows where reader tokens live in the config."""
    return [r.token_digest() for r in http.readers]


def reader_check(readers: Sequence[str]) -> Callable[[Request], str | None]:
    """The hook that says whether a request carries an operator read token; it returns why
    not (None when it does). `readers` are sha256 digests (hex): the given token's digest is
    compared with each, 32 bytes against 32 in constant time."""
    secrets = [bytes.fromhex(r) for r in readers]

    def check(request: Request) -> str | None:
        if not secrets:
            return "the view is off: no operator read token is configured (cloud.http.readers)"
        scheme, _, token = request.headers.get("authorization", "").partition(" ")
        given = token.strip() if scheme.lower() == "bearer" else ""
        given = given or request.query_params.get("token", "")
        if not given:
            return "an operator read token is required (Authorization: Bearer, or ?token=)"
        digest = hashlib.sha256(given.encode()).digest()
        ok = False
        for secret in secrets:
            ok |= hmac.compare_digest(secret, digest)
        return None if ok else "unknown token"

    return check


def _denied(why: str) -> JSONResponse:
    status = 403 if why.startswith("the view is off") else 401
    return JSONResponse({"detail": {"field": "token", "message": why}}, status_code=status,
                        headers={"WWW-Authenticate": "Bearer"} if status == 401 else None)


PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>SMDT live view</title>
<meta name="viewport" content="width=device-width, initial-scale=1"><link rel="icon" href="data:,">
<link rel="stylesheet" href="/view/static/view.css"></head>
<body><canvas id="map"></canvas>
<aside id="panel"><h1>SMDT <span id="site"></span> <span id="status">connecting</span></h1>
<p id="counts"></p><h2>Events</h2><ul id="events"></ul><h2>CAVs</h2><ul id="cavs"></ul>
<h2>RSUs</h2><ul id="rsus"></ul><h2>Table VII (ms)</h2><table id="latency"></table>
<h2>Packet delivery</h2><table id="pdr"></table></aside>
<script src="/view/static/view.js"></script></body></html>
"""


def mount(app: FastAPI, hub: ViewHub, readers: Sequence[str]) -> None:
    """Add the view's routes to `app`."""
    check = reader_check(readers)
    assets = {name: _asset(name) for name in ASSETS}

    @app.get("/view", response_class=Response, include_in_schema=False)
    def page(request: Request) -> Response:
        why = check(request)
        if why:
            return _denied(why)
        return Response(PAGE, media_type="text/html", headers={
            "Cache-Control": "no-store", "Referrer-Policy": "no-referrer",
            "Content-Security-Policy": "default-src 'self'; img-src 'self' data:"})

    @app.get("/view/static/{name}", response_class=Response, include_in_schema=False)
    def static(name: str) -> Response:
        # the assets hold no data and no secret: the page that loads them needs the token
        if name not in assets:
            return JSONResponse({"detail": {"field": "name", "message": f"no asset {name!r}"}},
                                status_code=404)
        return Response(assets[name], media_type=ASSETS[name],
                        headers={"Cache-Control": "no-cache"})

    @app.get("/view/stream", response_class=Response, include_in_schema=False)
    def stream(request: Request) -> Response:
        why = check(request)
        if why:
            return _denied(why)
        return StreamingResponse(hub.events(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-store",
                                          "X-Accel-Buffering": "no"})
