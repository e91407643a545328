"""Fault-injecting radio proxies: forwarding, delay, bandwidth, loss, outages, runtime control."""

from __future__ import annotations

import socket
import socketserver
import threading
import time

import pytest
from fastapi.testclient import TestClient

from smdt.fakes.radio.cav_radios import Radio, control_app, host_port
from smdt.fakes.radio.proxy import RadioProxy


class _Echo(socketserver.BaseRequestHandler):
    def handle(self) -> None:
        while data := self.request.recv(65536):
            self.request.sendall(data)


@pytest.fixture
def echo():
    server = socketserver.ThreadingTCPServer(("127.0.0.1", 0), _Echo)
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield server.server_address
    server.shutdown()
    server.server_close()


@pytest.fixture
def proxy(echo):
    p = RadioProxy("wimax", echo, seed=1).start()
    yield p
    p.stop()


def _roundtrip(port: int, payload: bytes = b"ping", timeout: float = 2.0) -> bytes:
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(payload)
        got = b""
        while len(got) < len(payload):
            chunk = s.recv(65536)
            if not chunk:
                raise ConnectionResetError("the proxy closed the connection")
            got += chunk
        return got


def _refused(port: int) -> bool:
    try:
        _roundtrip(port)
    except OSError:
        return True
    return False


def _broken(s: socket.socket, payload: bytes) -> bool:
    """True when the proxy reset or closed this connection."""
    try:
        s.sendall(payload)
        return not s.recv(100)
    except OSError:
        return True


def test_forwards_both_ways(proxy):
    assert _roundtrip(proxy.port, b"hello radio") == b"hello radio"
    assert proxy.stats.bytes_up == proxy.stats.bytes_down == len(b"hello radio")


def test_one_way_delay_is_added_in_each_direction(proxy):
    proxy.set(delay_ms=(40.0, 40.0))
    t0 = time.perf_counter()
    assert _roundtrip(proxy.port) == b"ping"
    assert time.perf_counter() - t0 >= 0.08


def test_jittered_delay_keeps_order(proxy):
    proxy.set(delay_ms=(1.0, 30.0))
    with socket.create_connection(("127.0.0.1", proxy.port), timeout=3) as s:
        for i in range(50):
            s.sendall(f"{i:03d}".encode())
            time.sleep(0.001)  # separate chunks, each with its own random delay
        got = b""
        while len(got) < 150:
            got += s.recv(4096)
    assert got == b"".join(f"{i:03d}".encode() for i in range(50))


def test_segment_loss_and_reordering_stall_the_stream_but_keep_every_byte_in_order(proxy):
    proxy.set(loss_pct=20.0, reorder_pct=20.0)
    with socket.create_connection(("127.0.0.1", proxy.port), timeout=10) as s:
        for i in range(60):
            s.sendall(f"{i:03d}".encode())
            time.sleep(0.002)  # separate chunks, each lost or late on its own
        got = b""
        while len(got) < 180:
            got += s.recv(4096)
    assert got == b"".join(f"{i:03d}".encode() for i in range(60))  # TCP: whole and in order
    assert proxy.stats.lost > 0
    assert proxy.stats.reordered > 0


def test_the_control_api_sets_segment_loss_and_reordering(echo):
    radio = Radio("wifi", {"http": echo}).start()
    try:
        client = TestClient(control_app({"wifi": radio}))
        body = client.post("/radios/wifi", json={"loss_pct": 5, "reorder_pct": 5}).json()
        assert body["faults"]["loss_pct"] == body["faults"]["reorder_pct"] == 5
        assert client.post("/radios/wifi", json={"loss_pct": 101}).status_code == 422
    finally:
        radio.stop()


def test_bandwidth_limit_sets_the_transfer_time(proxy):
    proxy.set(bandwidth_bps=2e6)
    payload = b"x" * 50_000  # 400 kbit each way at 2 Mbit/s: >= 0.2 s per direction
    t0 = time.perf_counter()
    assert _roundtrip(proxy.port, payload, timeout=5) == payload
    assert time.perf_counter() - t0 >= 0.35


def test_connection_loss_resets_new_connections(proxy):
    proxy.set(drop_conn_pct=100.0)
    assert _refused(proxy.port)
    assert proxy.stats.dropped >= 1


def test_blackhole_swallows_bytes_and_resets_survivors_when_it_ends(proxy):
    s = socket.create_connection(("127.0.0.1", proxy.port), timeout=0.3)
    s.sendall(b"before")
    assert s.recv(100) == b"before"
    proxy.cut("blackhole")
    s.sendall(b"during")
    with pytest.raises(TimeoutError):
        s.recv(100)
    proxy.restore()
    s.settimeout(2)
    assert _broken(s, b"after")
    s.close()
    assert proxy.stats.reset == 1
    assert _roundtrip(proxy.port) == b"ping"  # a new connection works again


def test_refuse_resets_everything_at_once(proxy):
    s = socket.create_connection(("127.0.0.1", proxy.port), timeout=2)
    proxy.cut("refuse")
    assert _broken(s, b"x")
    s.close()
    assert _refused(proxy.port)
    proxy.restore()
    assert _roundtrip(proxy.port) == b"ping"


def test_scheduled_outage_window(proxy):
    done = threading.Event()
    proxy.outage_in(0.0, 0.3, "refuse")
    deadline = time.monotonic() + 3
    while proxy.faults.outage is None and time.monotonic() < deadline:
        done.wait(0.01)
    assert proxy.faults.outage == "refuse"
    while proxy.faults.outage is not None and time.monotonic() < deadline:
        done.wait(0.01)
    assert proxy.faults.outage is None
    assert _roundtrip(proxy.port) == b"ping"


def test_control_api_sets_faults_on_a_radio(echo):
    radio = Radio("wifi", {"http": echo}).start()
    try:
        client = TestClient(control_app({"wifi": radio}))
        body = client.post("/radios/wifi", json={"outage": "refuse", "delay_ms": [20, 42]}).json()
        assert body["faults"]["outage"] == "refuse"
        assert body["faults"]["delay_ms"] == [20, 42]
        assert _refused(radio.port("http"))
        client.post("/radios/wifi", json={"outage": None})
        assert _roundtrip(radio.port("http")) == b"ping"
        assert client.post("/radios/nope", json={}).status_code == 404
        assert client.post("/radios/wifi", json={"outage": "fog"}).status_code == 422
    finally:
        radio.stop()


def test_host_port_parses_locators_and_urls():
    assert host_port("tcp/127.0.0.1:7447") == ("127.0.0.1", 7447)
    assert host_port("http://10.0.0.2:8080/x") == ("10.0.0.2", 8080)
    assert host_port("tcp/[::1]:7447") == ("::1", 7447)
    assert host_port("http://127.0.0.1:0") == ("127.0.0.1", 0)  # port 0: bind, then report
    assert host_port("http://h") == ("h", 80)


def test_radios_for_a_cav_of_the_field_listen_on_its_link_ports(field_deployment):
    from smdt.fakes.radio.cav_radios import radios_for

    radios = radios_for(field_deployment, "cav-1")
    assert list(radios) == ["wimax", "wifi", "mmwave"]
    wimax = radios["wimax"].proxies
    assert (wimax["http"].port, wimax["zenoh"].port) == (18081, 17481)
    assert wimax["http"].target == ("127.0.0.1", 8080)
    assert wimax["zenoh"].target == ("127.0.0.1", 7447)
