"""Link probes on loopback: a kept-alive (TLS) connection per link, the handshake reported apart
from the RTT, TLS session resumption, a dead link lost at the probe's timeout, a late answer
that keeps its connection, and recovery after an outage; through a real uvicorn and radio proxy."""

from __future__ import annotations

import asyncio
import datetime as dt
import queue
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi import FastAPI

from smdt.agents.cav.links.probe import LinkProbe, Prober, ProbeResult, _Report
from smdt.config import LinkConfig
from smdt.fakes.radio.proxy import RadioProxy
from smdt.fakes.rigs.ports import HttpThread
from smdt.security import pki

TIMEOUT = 20.0


class Slow:
    """How long /healthz waits before it answers (changed by a test)."""

    delay_s = 0.0


def health_app(slow: Slow) -> FastAPI:
    app = FastAPI()

    @app.get("/healthz")
    async def healthz() -> dict[str, bool]:
        if slow.delay_s:
            await asyncio.sleep(slow.delay_s)
        return {"ok": True}

    return app


@pytest.fixture(scope="module")
def ca(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("pki")
    now = dt.datetime.now(dt.timezone.utc)
    pki.init_folder(folder, now)
    pki.issue_into(folder, pki.CLOUD_ID, ["127.0.0.1"], now)
    return folder


@pytest.fixture(params=["http", "https"])
def served(request: pytest.FixtureRequest, ca: Path) -> Iterator[tuple[HttpThread, Slow, str]]:
    slow = Slow()
    files = pki.device_files(ca, pki.CLOUD_ID)
    ssl = ({"ssl_certfile": str(files.cert), "ssl_keyfile": str(files.key)}
           if request.param == "https" else None)
    server = HttpThread(health_app(slow), ssl=ssl).start()
    try:
        yield server, slow, request.param
    finally:
        server.stop()


@pytest.fixture
def radio(served: tuple[HttpThread, Slow, str]) -> Iterator[RadioProxy]:
    proxy = RadioProxy("wifi", (served[0].host, served[0].port)).start()
    try:
        yield proxy
    finally:
        proxy.stop()


def link_via(radio: RadioProxy, scheme: str, **extra: float) -> LinkConfig:
    return LinkConfig(name="wifi", kind="wifi", priority=1,
                      http=f"{scheme}://127.0.0.1:{radio.port}", **extra)


def probe_once(probe: LinkProbe, timeout_s: float = TIMEOUT) -> ProbeResult:
    results: queue.SimpleQueue[ProbeResult] = queue.SimpleQueue()
    probe.run(_Report(probe.name, time.monotonic(), time.monotonic() + timeout_s, results))
    return results.get(timeout=TIMEOUT)


def test_probes_reuse_one_connection_and_report_its_handshake_apart(served, radio, ca) -> None:
    _, _, scheme = served
    probe = LinkProbe(link_via(radio, scheme), verify=str(ca / pki.CA_CERT))
    try:
        first = probe_once(probe)
        assert first.rtt_ms is not None, first.error
        assert first.handshake_ms is not None
        assert first.handshake_ms > 0
        later = [probe_once(probe) for _ in range(5)]
        assert all(r.rtt_ms is not None and r.handshake_ms is None for r in later), later
        assert radio.stats.accepted == 1  # one connection carried all six probes
    finally:
        probe.close()


@pytest.mark.parametrize("served", ["https"], indirect=True)
def test_a_new_tls_connection_resumes_the_links_session(served, radio, ca) -> None:
    _, _, scheme = served
    probe = LinkProbe(link_via(radio, scheme), verify=str(ca / pki.CA_CERT))
    try:
        first = probe_once(probe)
        assert first.rtt_ms is not None, first
        assert not first.resumed
        radio.cut("refuse")  # resets the kept connection
        assert probe_once(probe).rtt_ms is None
        radio.restore()
        again = probe_once(probe)
        assert again.rtt_ms is not None, again.error
        assert again.handshake_ms is not None
        assert again.resumed
    finally:
        probe.close()


@pytest.mark.parametrize("served", ["https"], indirect=True)
def test_the_field_ca_is_required(served, radio, tmp_path) -> None:
    _, _, scheme = served
    other = tmp_path / "other"
    pki.init_folder(other, dt.datetime.now(dt.timezone.utc))
    probe = LinkProbe(link_via(radio, scheme), verify=str(other / pki.CA_CERT))
    try:
        result = probe_once(probe)
        assert result.rtt_ms is None
        assert "SSL" in result.error, result
    finally:
        probe.close()


def collect(results: queue.SimpleQueue[ProbeResult], until, timeout: float = TIMEOUT
            ) -> list[ProbeResult]:
    got: list[ProbeResult] = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            got.append(results.get(timeout=0.5))
        except queue.Empty:
            continue
        if until(got):
            return got
    raise AssertionError(f"not seen within {timeout} s: {got[-20:]}")


def test_a_dead_link_is_lost_at_the_probe_timeout_and_recovers(served, radio, ca) -> None:
    _, _, scheme = served
    link = link_via(radio, scheme, probe_interval_s=0.1, probe_timeout_s=0.5)
    results: queue.SimpleQueue[ProbeResult] = queue.SimpleQueue()
    prober = Prober([link], results, verify=str(ca / pki.CA_CERT))
    prober.start()
    try:
        collect(results, lambda got: sum(r.rtt_ms is not None for r in got) >= 5)
        radio.cut("blackhole")
        lost = collect(results, lambda got: len(got) >= 3 and all(r.rtt_ms is None
                                                                    for r in got[-3:]))
        # reported when their timeout passed, while the kept connection and the new
        # handshake still wait (SLOW_S): each names what it was waiting for
        assert all(r.error.startswith("timeout") for r in lost[-3:]), lost[-3:]
        radio.restore()
        collect(results, lambda got: len(got) >= 5 and all(r.rtt_ms is not None
                                                           for r in got[-5:]))
    finally:
        prober.stop()


def test_a_late_answer_is_lost_but_keeps_its_connection(served, radio, ca) -> None:
    _, slow, scheme = served
    probe = LinkProbe(link_via(radio, scheme, probe_timeout_s=0.5), verify=str(ca / pki.CA_CERT))
    try:
        assert probe_once(probe).rtt_ms is not None
        slow.delay_s = 0.8  # over the timeout, under SLOW_S
        late = probe_once(probe, timeout_s=0.5)
        assert late.rtt_ms is None
        assert late.error == "late", late
        slow.delay_s = 0.0
        again = probe_once(probe)
        assert again.rtt_ms is not None, again
        assert again.handshake_ms is None
        assert radio.stats.accepted == 1
    finally:
        probe.close()


def test_a_handshake_of_a_probe_already_lost_goes_out_with_the_next_result(served, radio,
                                                                          ca) -> None:
    _, _, scheme = served
    probe = LinkProbe(link_via(radio, scheme), verify=str(ca / pki.CA_CERT))
    try:
        results: queue.SimpleQueue[ProbeResult] = queue.SimpleQueue()
        lost = _Report(probe.name, time.monotonic(), time.monotonic() + TIMEOUT, results)
        lost.expire()  # as the deadline thread does while the handshake still runs
        probe.run(lost)
        assert results.get_nowait().error == "timeout (queued)"
        assert results.empty()  # nothing posted twice
        nxt = probe_once(probe)
        assert nxt.rtt_ms is not None, nxt
        assert nxt.handshake_ms is not None  # the opening is counted, once
        assert probe_once(probe).handshake_ms is None
        assert radio.stats.accepted == 1
    finally:
        probe.close()


def test_stop_ends_a_handshake_that_hangs_on_a_dead_link(served, radio, ca, wait_until) -> None:
    import threading

    _, _, scheme = served
    radio.cut("blackhole")  # connections are accepted, nothing comes back
    link = link_via(radio, scheme, probe_interval_s=0.1, probe_timeout_s=0.3)
    results: queue.SimpleQueue[ProbeResult] = queue.SimpleQueue()
    # without an interrupt a hanging handshake or request would hold its thread 600 s
    prober = Prober([link], results, verify=str(ca / pki.CA_CERT), slow_s=600.0)
    prober.start()
    waiting = "timeout (handshake)" if scheme == "https" else "timeout (request)"
    collect(results, lambda got: any(r.error == waiting for r in got))
    prober.stop()
    assert wait_until(lambda: not [t for t in threading.enumerate()
                                   if t.name.startswith("probe-wifi")], TIMEOUT)
