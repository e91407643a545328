"""The CAV's HTTP client against a real loopback server that answers too much: an endless
chunked file, an oversize Content-Length, a slow drip. Reading stops at the limit."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import ClassVar

import pytest

from smdt.agents.cav.links import cloud_client
from smdt.agents.cav.links.cloud_client import CloudClient, CloudRequestError
from smdt.config import LinkConfig

LIMIT = 256 * 1024


class Hostile(BaseHTTPRequestHandler):
    sent: ClassVar[dict[str, int]] = {}
    done: ClassVar[threading.Event] = threading.Event()

    def log_message(self, *_args: object) -> None:  # quiet
        pass

    def do_GET(self) -> None:
        self.send_response(200)
        self.send_header("Content-Type", "text/csv")
        if self.path.startswith("/huge"):  # says so up front
            self.send_header("Content-Length", str(10 * LIMIT))
            self.end_headers()
            return
        self.send_header("Transfer-Encoding", "chunked")
        self.end_headers()
        sent = 0
        try:
            while sent < 1000 * LIMIT:  # "endless": far more than anyone should read
                chunk = b"x" * 16384
                self.wfile.write(b"%x\r\n%s\r\n" % (len(chunk), chunk))
                sent += len(chunk)
                if self.path.startswith("/drip"):
                    time.sleep(0.05)
        except OSError:  # the client hung up: what we want
            pass
        finally:
            Hostile.sent[self.path] = sent
            Hostile.done.set()


@pytest.fixture
def server() -> Iterator[str]:
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), Hostile)  # bound by the server itself
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    Hostile.sent.clear()
    Hostile.done.clear()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture
def client(server: str, monkeypatch: pytest.MonkeyPatch) -> Iterator[CloudClient]:
    monkeypatch.setattr(cloud_client, "MAX_CSV_BYTES", LIMIT)
    link = LinkConfig(name="wimax", kind="wimax", priority=1, http=server)
    c = CloudClient(link, "cav-1", "x" * 16, download_timeout_s=1.0)
    yield c
    c.close()


def test_an_endless_file_is_cut_at_the_limit(client: CloudClient) -> None:
    with pytest.raises(CloudRequestError, match="over the 262144 byte limit") as err:
        client.waypoints("http://cloud/endless.csv")
    assert err.value.kind == "body"
    assert Hostile.done.wait(10)
    # the server could push only what fits in the socket buffers past the limit
    assert Hostile.sent["/endless.csv"] < 100 * LIMIT


def test_an_oversize_content_length_is_refused_before_reading(client: CloudClient) -> None:
    with pytest.raises(CloudRequestError, match="2621440 bytes is over the 262144 limit"):
        client.waypoints("http://cloud/huge.csv")


def test_a_drip_feed_ends_at_the_timeout(client: CloudClient, monkeypatch) -> None:
    monkeypatch.setattr(cloud_client, "MAX_CSV_BYTES", 1000 * LIMIT)
    with pytest.raises(CloudRequestError, match="not complete within 1 s") as err:
        client.waypoints("http://cloud/drip.csv")
    assert err.value.kind == "timeout"
