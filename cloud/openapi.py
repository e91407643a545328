"""The cloud API's OpenAPI document as the API really answers: every status, one error body.

FastAPI's generated document names only the 200s and its own 422 list (`HTTPValidationError`);
the API answers 401/403/404/413/422/429 (and uvicorn's 503 over the concurrency limit) with
`{"detail": {"field", "message"}}` (api._body). `document` rewrites each operation's responses
from one table, declares the two bearer schemes (a CAV's token, an operator's read token) and
`/metrics`' Prometheus text format, so a schema-driven fuzzer (schemathesis, `--checks all`,
tests/cloud/test_contract.py) finds the contract true.
"""

from __future__ import annotations

from typing import Any

JSON = "application/json"
ERROR_REF = {"$ref": "#/components/schemas/Error"}
ERROR_SCHEMA: dict[str, Any] = {
    "type": "object", "required": ["detail"], "additionalProperties": False,
    "properties": {"detail": {
        "type": "object", "required": ["field", "message"], "additionalProperties": False,
        "properties": {
            "field": {"type": "string", "description": "the request field at fault ('' = all)"},
            "message": {"type": "string"}}}}}
WHY = {
    401: "no bearer token, or an unknown one",
    403: "the token may not do this",
    404: "no such resource for this token (another CAV's route answers the same)",
    405: "method not allowed on this path",
    413: "the body passed cloud.http.max_body_bytes (refused while it streamed)",
    422: "a field is invalid: `field` names it",
    429: "this client address passed cloud.http.rate_per_client_hz",
}
CAV, READER = "cav", "reader"
SECURITY_SCHEMES = {
    CAV: {"type": "http", "scheme": "bearer",
          "description": "a CAV's own token (cavs[].token_sha256 holds its sha256)"},
    READER: {"type": "http", "scheme": "bearer",
             "description": "an operator's read token (cloud.http.readers)"},
}
# path, method -> (operationId, who may call it, the error statuses it answers)
OPERATIONS: dict[tuple[str, str], tuple[str, str | None, tuple[int, ...]]] = {
    ("/healthz", "get"): ("healthz", None, (429,)),
    ("/metrics", "get"): ("metrics", READER, (401, 403, 429)),
    ("/v1/latency", "get"): ("latency", READER, (401, 403, 422, 429)),
    ("/v1/dt", "get"): ("dt", READER, (401, 403, 429)),
    ("/v1/events", "get"): ("events", READER, (401, 403, 429)),
    ("/v1/cavs/{cav_id}/route", "post"): ("route", CAV, (401, 403, 413, 422, 429)),
    ("/v1/cavs/{cav_id}/routes", "get"): ("routes_given", CAV, (401, 403, 422, 429)),
    ("/v1/routes/{route_id}/waypoints.csv", "get"): ("waypoints", CAV, (401, 404, 422, 429)),
}
# a reply's route id and version are how its waypoint file is fetched (an OpenAPI link)
ROUTE_LINKS = {"waypoints": {"operationId": "waypoints", "parameters": {
    "route_id": "$response.body#/route_id", "version": "$response.body#/version"}}}
PLACE_NEEDS = [{"required": ["edge"], "properties": {"edge": {"type": "string"}}},
               {"required": ["x", "y"], "properties": {"x": {"type": "number"},
                                                       "y": {"type": "number"}}}]
OVERLOADED = {"description": "over uvicorn's limit_concurrency (cloud.http.max_concurrency)",
              "content": {"text/plain": {"schema": {"type": "string"}}}}
HEALTH = {"type": "object", "required": ["live", "ready"], "properties": {
    "live": {"type": "boolean"}, "ready": {"type": "boolean"}, "site": {"type": "string"},
    "objects": {"type": "integer"}, "events": {"type": "integer"}, "users": {"type": "integer"}}}


def _error(status: int) -> dict[str, Any]:
    out: dict[str, Any] = {"description": WHY[status], "content": {JSON: {"schema": ERROR_REF}}}
    if status == 401:
        out["headers"] = {"WWW-Authenticate": {"schema": {"type": "string"}}}
    if status == 429:
        out["headers"] = {"Retry-After": {"schema": {"type": "integer"},
                                          "description": "seconds until a request is allowed"}}
    return out


def document(schema: dict[str, Any], metrics_type: str) -> dict[str, Any]:
    """`schema` (FastAPI's) with every operation's real answers; `metrics_type` is the
    Content-Type /metrics sends (prometheus_client's CONTENT_TYPE_LATEST)."""
    components = schema.setdefault("components", {})
    schemas = components.setdefault("schemas", {})
    for name in ("HTTPValidationError", "ValidationError"):
        schemas.pop(name, None)
    schemas["Error"] = ERROR_SCHEMA
    if "Place" in schemas:
        # messages.Place.__post_init__: an edge id, or both x and y (msgspec cannot say so)
        schemas["Place"]["anyOf"] = PLACE_NEEDS
    components["securitySchemes"] = SECURITY_SCHEMES
    for (path, method), (operation_id, who, statuses) in OPERATIONS.items():
        op = schema["paths"][path][method]
        op["operationId"] = operation_id
        responses = {code: r for code, r in op.get("responses", {}).items()
                     if code.startswith("2")}
        responses.update({str(s): _error(s) for s in statuses})
        responses["503"] = OVERLOADED
        if who is not None:
            op["security"] = [{who: []}]
        op["responses"] = responses
    schema["paths"]["/healthz"]["get"]["responses"]["200"] = {
        "description": "live and ready", "content": {JSON: {"schema": HEALTH}}}
    schema["paths"]["/healthz"]["get"]["responses"]["503"] = {
        "description": "live, not ready yet (or over the concurrency limit: text/plain)",
        "content": {JSON: {"schema": HEALTH}, "text/plain": {"schema": {"type": "string"}}}}
    schema["paths"]["/metrics"]["get"]["responses"]["200"] = {
        "description": "Prometheus text exposition format",
        "content": {metrics_type: {"schema": {"type": "string"}}}}
    schema["paths"]["/v1/cavs/{cav_id}/route"]["post"]["responses"]["200"]["links"] = ROUTE_LINKS
    waypoints = schema["paths"]["/v1/routes/{route_id}/waypoints.csv"]["get"]["responses"]
    waypoints["200"] = {
        "description": "the route as an Autoware.AI waypoint file (ver3)",
        "headers": {"ETag": {"schema": {"type": "string"}, "description": "its sha256, quoted"},
                    "X-Route-Version": {"schema": {"type": "string"}}},
        "content": {"text/csv": {"schema": {"type": "string"}}}}
    return schema
