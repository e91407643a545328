"""A man in the middle for the cloud's HTTP API: forwards to the real cloud and spoils on demand.

Set `TamperModes` at runtime to make route requests fail (5xx, timeout, garbage), lie about
the waypoint file's sha256, or spoil the file itself (5xx, timeout, corrupt values, a gap in
the path, garbage). A spoiled file comes with a reply whose sha256 matches it, re-signed with
the cloud's route key when the tamperer is given it (a cloud that signs what it got wrong), so
the CAV's own checks of the file are what must catch it; "forge" changes the reply without
the key (an attacker in the path), which the CAV's signature check must catch. Used to check
that the CAV keeps its last good route and says why.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import time
from dataclasses import dataclass
from typing import Literal
from urllib.parse import urlsplit

import requests
from fastapi import FastAPI, Request, Response

from smdt.fakes.rigs.ports import HttpThread
from smdt.messages import RouteReply, decode_json, encode_json
from smdt.route_signature import RouteSigner

SPOILERS = ("corrupt", "gap", "garbage")

RouteMode = Literal["pass", "5xx", "timeout", "garbage", "bad_sha", "forge"]
CsvMode = Literal["pass", "5xx", "timeout", "corrupt", "gap", "garbage"]


@dataclass
class TamperModes:
    route: RouteMode = "pass"
    csv: CsvMode = "pass"
    delay_s: float = 5.0  # how long "timeout" stalls


def spoil_csv(data: bytes, mode: CsvMode) -> bytes:
    lines = data.decode().splitlines()
    if mode == "corrupt":  # one value becomes NaN, the file is otherwise fine
        cells = lines[len(lines) // 2].split(",")
        cells[1] = "nan"
        lines[len(lines) // 2] = ",".join(cells)
    elif mode == "gap":  # a chunk of the path is missing
        lines = lines[: len(lines) // 3] + lines[2 * len(lines) // 3 :]
    elif mode == "garbage":
        return b"\x00\xffnot,a,waypoint,file\n"
    return ("\n".join(lines) + "\n").encode()


def tamper_app(upstream: str, modes: TamperModes, signer: RouteSigner | None = None) -> FastAPI:
    app = FastAPI(title="cloud tamper")
    http = requests.Session()
    spoiled: dict[str, bytes] = {}  # waypoints path -> the spoiled file served for it

    def forward(request: Request, body: bytes) -> requests.Response:
        headers = {k: v for k, v in request.headers.items()
                   if k.lower() in ("authorization", "content-type")}
        url = upstream.rstrip("/") + request.url.path
        if request.url.query:
            url += f"?{request.url.query}"
        return http.request(request.method, url, data=body or None, headers=headers, timeout=10)

    @app.get("/healthz")
    def healthz(request: Request) -> Response:
        r = forward(request, b"")
        return Response(r.content, r.status_code, media_type="application/json")

    @app.post("/v1/cavs/{cav_id}/route")
    async def route(cav_id: str, request: Request) -> Response:  # noqa: ARG001
        body = await request.body()
        if modes.route == "5xx":
            return Response(b'{"detail": "planner crashed"}', 503, media_type="application/json")
        if modes.route == "timeout":
            await asyncio.sleep(modes.delay_s)
        if modes.route == "garbage":
            return Response(b'{"route_id": 7', 200, media_type="application/json")
        r = await asyncio.to_thread(forward, request, body)
        content = r.content
        if r.status_code == 200 and (modes.route in ("bad_sha", "forge")
                                     or modes.csv in SPOILERS):
            reply = json.loads(content)
            if modes.route in ("bad_sha", "forge"):
                reply["sha256"] = "0" * 64
            else:
                url = urlsplit(reply["waypoints_url"])
                got = await asyncio.to_thread(http.get, upstream.rstrip("/") + url.path,
                                              params=url.query, timeout=10, headers={
                                                  "authorization": request.headers.get(
                                                      "authorization", "")})
                bad = spoil_csv(got.content, modes.csv)
                spoiled[url.path] = bad
                reply["sha256"] = hashlib.sha256(bad).hexdigest()
            content = json.dumps(reply).encode()
            if signer is not None and modes.route != "forge":
                content = encode_json(signer.sign(decode_json(content, RouteReply)))
        return Response(content, r.status_code, media_type="application/json")

    @app.get("/v1/routes/{route_id}/waypoints.csv")
    def waypoints(route_id: str, request: Request) -> Response:  # noqa: ARG001
        if modes.csv == "5xx":
            return Response(b"internal error", 500)
        if modes.csv == "timeout":
            time.sleep(modes.delay_s)
        if modes.csv in SPOILERS and request.url.path in spoiled:
            return Response(spoiled[request.url.path], 200, media_type="text/csv")
        r = forward(request, b"")
        return Response(r.content, r.status_code, media_type="text/csv")

    return app


class TamperServer:
    """Runs the tamper app with uvicorn on a thread, on a port it binds (0: the kernel's pick);
    `url` is its base."""

    def __init__(self, upstream: str, port: int = 0, modes: TamperModes | None = None, *,
                 signer: RouteSigner | None = None) -> None:
        self.modes = modes or TamperModes()
        self._http = HttpThread(tamper_app(upstream, self.modes, signer), port=port,
                                name="tamper")
        self.url = self._http.url

    def start(self, timeout: float = 10.0) -> TamperServer:
        self._http.start(timeout)
        return self

    def stop(self) -> None:
        self._http.stop()
