"""The cloud's HTTP API (DESIGN.md): route requests, waypoint files, the DT and its events.

Bodies are decoded with msgspec (`decode_json`), so a bad body gets a 422 naming the field, and
the OpenAPI document carries the msgspec JSON schemas of the bodies. A route request and a
waypoint file need the CAV's bearer token (401 without or unknown); a route request for another
CAV is 403 without naming the token's owner, and another CAV's route is the same 404 as a route
that does not exist, so a probe learns no route ids. `/metrics` and the DT views (`/v1/dt`,
`/v1/events`, `/v1/latency`) need an operator's read token (`cloud.http.readers`). Every answer
but 2xx carries `{"detail": {"field", "message"}}` and the OpenAPI document says so, status by
status. Beyond DESIGN.md's table, `GET /v1/latency?since=T` gives the Table VII terms (max / min /
mean ms, count) over the samples since T, e.g. over one test drive, and
`GET /v1/cavs/{id}/routes?since=T` every route reply the cloud served or pushed to that CAV
(its own token only), kept for the run. What guards the endpoints
(rate limit, streamed body limit, failed-authentication record) is in `http_guard`;
the operators' live view is under /view (cloud/view/server.py, the same read tokens).
"""

from __future__ import annotations

import math
from typing import Any

import msgspec
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Receive, Scope, Send

from smdt.cloud.http_guard import BodyTooLargeError, RateLimiter, read_body, retry_after
from smdt.cloud.openapi import document
from smdt.cloud.service import CloudService
from smdt.cloud.twin import PlaceError
from smdt.cloud.view.server import mount
from smdt.errors import MessageError
from smdt.messages import Event, RouteReply, RouteRequest, Snapshot, decode_json

JSON = "application/json"
_SCHEMAS, _COMPONENTS = msgspec.json.schema_components(
    (RouteRequest, RouteReply, Snapshot, Event), ref_template="#/components/schemas/{name}")
REQUEST_SCHEMA, REPLY_SCHEMA, SNAPSHOT_SCHEMA, EVENT_SCHEMA = _SCHEMAS


class ApiError(Exception):
    def __init__(self, status: int, field: str, message: str) -> None:
        super().__init__(message)
        self.status, self.field, self.message = status, field, message


def _body(status: int, field: str, message: str) -> JSONResponse:
    return JSONResponse({"detail": {"field": field, "message": message}}, status_code=status)


def _json(data: Any) -> Response:
    return Response(msgspec.json.encode(data), media_type=JSON)


def create_app(service: CloudService) -> FastAPI:
    app = FastAPI(title="SMDT cloud", version="1", docs_url=None, redoc_url=None)
    _errors(app, service)
    _operations(app, service)
    _v1(app, service)
    mount(app, service.view, service.readers)
    http = service.dep.cloud.http
    app.add_middleware(RateLimit, service=service,
                       limiter=RateLimiter(http.rate_per_client_hz, http.rate_burst),
                       health=RateLimiter(http.health_rate_per_client_hz,
                                          max(1, round(2 * http.health_rate_per_client_hz))))

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            schema = get_openapi(title=app.title, version=app.version, routes=app.routes)
            schema.setdefault("components", {}).setdefault("schemas", {}).update(_COMPONENTS)
            app.openapi_schema = document(schema, CONTENT_TYPE_LATEST)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
    return app


class RateLimit:
    """ASGI middleware: one token of the client address's bucket per request, 429 when empty
    (the link probes' /healthz has a bucket of its own, so probing never starves the API)."""

    def __init__(self, app: ASGIApp, service: CloudService, limiter: RateLimiter,
                 health: RateLimiter) -> None:
        self.app, self.service, self.limiter, self.health = app, service, limiter, health

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        client = scope.get("client") or ("?", 0)
        path = scope.get("path", "")
        limiter = self.health if path == "/healthz" else self.limiter
        ok, wait = limiter.allow(str(client[0]), self.service.clock())
        if ok:
            await self.app(scope, receive, send)
            return
        self.service.metrics.http_errors.labels(_endpoint(path), "429").inc()
        response = _body(429, "", f"more than {limiter.rate:g} requests/s from this "
                                  "address; slow down")
        response.headers["Retry-After"] = retry_after(wait)
        await response(scope, receive, send)


def _endpoint(path: str) -> str:
    """A bounded label for a path: the first part after /v1/, or the known top-level paths."""
    if path.startswith("/v1/"):
        part = path.split("/")[2]
        return part if part in {"cavs", "routes", "dt", "events", "latency"} else "other"
    return path.strip("/") if path in {"/healthz", "/metrics", "/openapi.json"} else "other"


def _bearer(service: CloudService, request: Request) -> str:
    header = request.headers.get("authorization", "")
    scheme, _, token = header.partition(" ")
    if scheme.lower() != "bearer" or not token.strip():
        _auth_failed(service, request, "missing")
        raise ApiError(401, "authorization", "a bearer token is required")
    return token.strip()


def _auth_failed(service: CloudService, request: Request, reason: str) -> None:
    service.metrics.auth_failures.labels(reason).inc()
    client = request.client.host if request.client else "?"
    service.auth_failures.record(reason, client, request.url.path[:120], service.clock())


def _caller(service: CloudService, request: Request) -> str:
    """The CAV whose bearer token came with the request (401 otherwise)."""
    cav = service.cav_for_token(_bearer(service, request))
    if cav is None:
        _auth_failed(service, request, "unknown")
        raise ApiError(401, "authorization", "unknown token")
    return cav


def _reader(service: CloudService, request: Request) -> None:
    """An operator's read token must come with the request (401 without, 403 for a CAV's)."""
    token = _bearer(service, request)
    if service.is_reader(token):
        return
    if service.cav_for_token(token) is not None:
        _auth_failed(service, request, "forbidden")
        raise ApiError(403, "authorization", "this token may not read the DT or the metrics")
    _auth_failed(service, request, "unknown")
    raise ApiError(401, "authorization", "unknown token")


def _errors(app: FastAPI, service: CloudService) -> None:
    @app.exception_handler(ApiError)
    async def _api_error(request: Request, err: ApiError) -> JSONResponse:
        service.metrics.http_errors.labels(_endpoint(request.url.path), str(err.status)).inc()
        response = _body(err.status, err.field, err.message)
        if err.status == 401:
            response.headers["WWW-Authenticate"] = "Bearer"
        return response

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, err: RequestValidationError) -> JSONResponse:
        first = err.errors()[0] if err.errors() else {"loc": (), "msg": "invalid request"}
        field = ".".join(str(p) for p in first.get("loc", ()) if p not in ("query", "path"))
        return _body(422, field, str(first.get("msg", "invalid request")))

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, err: StarletteHTTPException) -> JSONResponse:
        # unknown paths (404) and methods (405) get the same error body as everything else
        service.metrics.http_errors.labels(_endpoint(request.url.path), str(err.status_code)).inc()
        response = _body(err.status_code, "", str(err.detail))
        response.headers.update(err.headers or {})
        return response


def _operations(app: FastAPI, service: CloudService) -> None:
    @app.get("/healthz")
    def healthz() -> JSONResponse:
        with service.lock:
            body = {"live": True, "ready": service.ready, "site": service.dep.site,
                    "objects": len(service.engine.fusion.objects),
                    "events": len(service.engine.events.active()),
                    "users": len(service.engine.nav.store.users)}
        return JSONResponse(body, status_code=200 if service.ready else 503)

    @app.get("/metrics")
    def metrics(request: Request) -> Response:
        _reader(service, request)
        with service.lock:
            service.metrics.objects.set(len(service.engine.fusion.objects))
            service.metrics.events.set(len(service.engine.events.active()))
            service.metrics.users.set(len(service.engine.nav.store.users))
        return Response(generate_latest(service.metrics.registry), media_type=CONTENT_TYPE_LATEST)

    @app.get("/v1/latency")
    def latency(request: Request, since: float = 0.0) -> JSONResponse:
        """Table VII terms over the samples since `since` (epoch s): max/min/mean ms, count."""
        _reader(service, request)
        if not math.isfinite(since):
            raise ApiError(422, "since", "must be a finite time in seconds since the epoch")
        return JSONResponse(service.metrics.window(since))


def _v1(app: FastAPI, service: CloudService) -> None:
    @app.post("/v1/cavs/{cav_id}/route", openapi_extra={
        "requestBody": {"required": True, "content": {JSON: {"schema": REQUEST_SCHEMA}}},
        "responses": {"200": {"description": "the route (or why there is none)",
                              "content": {JSON: {"schema": REPLY_SCHEMA}}}}})
    async def route(cav_id: str, request: Request) -> Response:
        who = _caller(service, request)
        if who != cav_id:
            _auth_failed(service, request, "forbidden")
            raise ApiError(403, "cav_id", "this token may not ask for this CAV's route")
        try:
            raw = await read_body(request, service.dep.cloud.http.max_body_bytes)
        except BodyTooLargeError as err:
            raise ApiError(413, "", str(err)) from None
        try:
            req = decode_json(raw, RouteRequest)
        except MessageError as err:
            raise ApiError(422, err.field, err.reason) from None
        if req.src != cav_id:
            raise ApiError(422, "src", f"src {req.src!r} must be the CAV in the path ({cav_id})")
        try:
            reply = service.request_route(cav_id, req)
        except PlaceError as err:
            raise ApiError(422, err.field, err.reason) from None
        # every field, defaults included: a client should not have to know the defaults
        return _json(msgspec.structs.asdict(reply))

    @app.get("/v1/cavs/{cav_id}/routes")
    def given(cav_id: str, request: Request, since: float = 0.0) -> JSONResponse:
        """Every route reply the cloud served or pushed to this CAV since `since` (epoch s),
        oldest first; `dropped` counts the oldest ones no longer kept."""
        who = _caller(service, request)
        if who != cav_id:
            raise ApiError(403, "cav_id", f"this token is not {cav_id!r}'s")  # names no owner
        if not math.isfinite(since):
            raise ApiError(422, "since", "must be a finite time in seconds since the epoch")
        return JSONResponse({"cav_id": cav_id, "dropped": service.given.dropped(cav_id),
                             "given": [g.as_dict() for g in service.given.of(cav_id, since)]})

    @app.get("/v1/routes/{route_id}/waypoints.csv", response_class=Response,
             responses={200: {"content": {"text/csv": {}}}})
    def waypoints(route_id: str, request: Request, version: int | None = None) -> Response:
        who = _caller(service, request)
        with service.lock:
            route = service.engine.route(route_id, version)
            if route is None or route.user_id != who:
                # another CAV's route answers as one that does not exist: ids stay private
                what = "this version of the route" if version is not None else "this route"
                raise ApiError(404, "route_id", f"{what} is not known for this token")
            csv, sha = route.csv(), route.sha256()
        return Response(csv, media_type="text/csv", headers={
            "ETag": f'"{sha}"', "X-Route-Version": str(route.version)})

    @app.get("/v1/dt", responses={200: {"content": {JSON: {"schema": SNAPSHOT_SCHEMA}}}})
    def dt(request: Request) -> Response:
        _reader(service, request)
        return Response(msgspec.json.encode(service.snapshot()), media_type=JSON)

    events_schema = {"type": "object", "properties": {
        "active": {"type": "array", "items": EVENT_SCHEMA},
        "cleared": {"type": "array", "items": EVENT_SCHEMA}}}

    @app.get("/v1/events", responses={200: {"content": {JSON: {"schema": events_schema}}}})
    def events(request: Request) -> Response:
        _reader(service, request)
        active, cleared = service.events()
        return _json({"active": active, "cleared": cleared})
