"""The guards in front of the cloud's HTTP API: per-client rate limit (pure, then through the
app), and a chunked upload stopped at the body limit while it streams, on a real `smdt cloud`."""

from __future__ import annotations

import contextlib
import json
import select
import socket
import time

import pytest
import requests
from fastapi.testclient import TestClient

from smdt.cloud.api import create_app
from smdt.cloud.http_guard import RateLimiter, retry_after
from smdt.cloud.service import CloudService
from smdt.config import Deployment

T1 = {"Authorization": "Bearer demo-token-cav-1-robocar"}
R = {"Authorization": "Bearer demo-read-token-operator"}


def test_token_bucket_per_client() -> None:
    limiter = RateLimiter(rate_hz=2.0, burst=3)
    assert [limiter.allow("a", 10.0)[0] for _ in range(4)] == [True, True, True, False]
    ok, wait = limiter.allow("a", 10.0)
    assert not ok
    assert wait == pytest.approx(0.5)
    assert limiter.allow("b", 10.0) == (True, 0.0)  # another address has its own bucket
    assert limiter.allow("a", 10.5)[0]  # one token back after 1 / rate
    assert not limiter.allow("a", 10.5)[0]
    assert retry_after(0.2) == "1"
    assert retry_after(2.1) == "3"


def test_invented_addresses_cannot_grow_the_table() -> None:
    limiter = RateLimiter(rate_hz=1.0, burst=1, max_clients=100)
    for i in range(10_000):
        limiter.allow(f"10.0.{i // 256}.{i % 256}", 1.0)
    assert len(limiter) == 100
    assert limiter.allow("10.0.39.15", 1.0)[0] is False  # a recent one is still remembered


def test_rate_limit_answers_429(field_deployment: Deployment) -> None:
    http = field_deployment.cloud.http.model_copy(update={"rate_per_client_hz": 1.0,
                                                          "rate_burst": 2})
    dep = field_deployment.model_copy(update={"cloud": field_deployment.cloud.model_copy(
        update={"http": http})})
    clock = [1000.0]
    service = CloudService(dep, clock=lambda: clock[0])
    service.ready = True
    client = TestClient(create_app(service))
    assert client.get("/v1/events", headers=R).status_code == 200
    assert client.get("/v1/events", headers=R).status_code == 200
    limited = client.get("/v1/events", headers=R)
    assert limited.status_code == 429
    assert limited.headers["Retry-After"] == "1"
    assert limited.json()["detail"]["field"] == ""
    assert "requests/s" in limited.json()["detail"]["message"]
    clock[0] += 1.0
    assert client.get("/v1/events", headers=R).status_code == 200
    # probes of /healthz have their own bucket: an exhausted API bucket does not fail them
    assert client.get("/v1/events", headers=R).status_code == 429
    assert all(client.get("/healthz").status_code == 200 for _ in range(5))
    counted = service.metrics.registry.get_sample_value(
        "smdt_http_client_errors_total", {"endpoint": "events", "code": "429"})
    assert counted == 2.0


def _chunked_upload(port: int, path: str, headers: dict[str, str], chunk: bytes,
                    max_bytes: int) -> tuple[bytes, int]:
    """Send a chunked body until the server answers (or max_bytes went); (answer, bytes sent)."""
    sock = socket.create_connection(("127.0.0.1", port), timeout=30)
    head = "".join(f"{k}: {v}\r\n" for k, v in headers.items())
    sock.sendall(f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n"
                 f"Content-Type: application/json\r\n{head}\r\n".encode())
    frame = f"{len(chunk):x}\r\n".encode() + chunk + b"\r\n"
    sent = 0
    answer = b""
    deadline = time.monotonic() + 60
    try:
        while sent < max_bytes and time.monotonic() < deadline:
            readable, _, _ = select.select([sock], [], [], 0)
            if readable:
                break
            sock.sendall(frame)
            sent += len(chunk)
        sock.settimeout(30)
        while b"\r\n\r\n" not in answer:
            data = sock.recv(65536)
            if not data:
                break
            answer += data
    except (BrokenPipeError, ConnectionResetError):
        # the server may close as soon as it answered; the answer is still in the buffer
        with contextlib.suppress(OSError):
            answer += sock.recv(65536)
    finally:
        sock.close()
    return answer, sent


@pytest.mark.slow
def test_chunked_upload_stops_at_the_limit_while_streaming(start_cloud) -> None:
    cloud = start_cloud(max_body_bytes=64 * 1024)
    big = json.dumps({"pad": "x" * 16_000}).encode()
    answer, sent = _chunked_upload(cloud["port"], "/v1/cavs/cav-1/route", T1, big,
                                   max_bytes=400 * 1024 * 1024)
    assert answer.startswith(b"HTTP/1.1 413"), (answer[:200], sent)
    print(f"413 after {sent / 1e6:.1f} MB of a 400 MB chunked upload")
    # the server answered long before the 400 MB the attacker meant to send
    assert sent < 64 * 1024 * 1024, sent
    # without a valid token nothing is read at all: 401 at once
    answer, _ = _chunked_upload(cloud["port"], "/v1/cavs/cav-1/route",
                                {"Authorization": "Bearer wrong-token-0123456789"}, big,
                                max_bytes=400 * 1024 * 1024)
    assert answer.startswith(b"HTTP/1.1 401"), answer[:200]
    # and the daemon still serves
    assert requests.get(f"{cloud['http']}/v1/events", headers=R, timeout=30).status_code == 200


@pytest.mark.slow
def test_concurrency_limit_answers_503_then_recovers(start_cloud, wait_until) -> None:
    cloud = start_cloud(max_concurrency=4)
    idle = [socket.create_connection(("127.0.0.1", cloud["port"]), timeout=30) for _ in range(4)]
    try:
        # uvicorn counts open connections: with four held idle, the next request is refused
        assert wait_until(lambda: requests.get(f"{cloud['http']}/healthz",
                                               timeout=30).status_code == 503, timeout=30)
    finally:
        for sock in idle:
            sock.close()
    assert wait_until(lambda: requests.get(f"{cloud['http']}/healthz",
                                           timeout=30).status_code == 200, timeout=30)
