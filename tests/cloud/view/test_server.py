"""The view's serving shell over real loopback HTTP (the cloud node's uvicorn): tokens, the page
and its assets, and the event stream fed by the node's DT step."""

from __future__ import annotations

import json
from collections.abc import Iterator

import pytest
import requests

from smdt.cloud.node import CloudNode
from smdt.cloud.service import CloudService
from smdt.config import Deployment, ReaderConfig, TransportConfig, ZenohConfig
from smdt.messages import Label, Object, ObjectList

READER = "operator-read-token-0123456789"
pytestmark = pytest.mark.timeout(60)


def _node(dep: Deployment, readers: list[str]) -> CloudNode:
    # port 0: the node binds HTTP itself; its base_url names the port it got
    http = dep.cloud.http.model_copy(update={"port": 0, "readers": [
        ReaderConfig(name=f"view-{i}", token=token) for i, token in enumerate(readers)]})
    dep = dep.model_copy(update={
        "transport": TransportConfig(cloud=ZenohConfig(mode="peer")),
        "cloud": dep.cloud.model_copy(update={"http": http})})
    node = CloudNode(CloudService(dep))
    node.open()
    return node


@pytest.fixture
def node(field_deployment: Deployment) -> Iterator[CloudNode]:
    from pydantic import SecretStr

    node = _node(field_deployment, [SecretStr(READER)])  # type: ignore[list-item]
    yield node
    node.close()


def url(node: CloudNode, path: str) -> str:
    return f"{node.service.base_url}{path}"


def test_page_and_stream_need_a_read_token(node: CloudNode) -> None:
    cav_token = node.dep.cavs[0].token.get_secret_value()
    for path in ("/view", "/view/stream"):
        assert requests.get(url(node, path), timeout=10).status_code == 401
        assert requests.get(url(node, path), params={"token": "x" * 20},
                            timeout=10).status_code == 401
        # a CAV's token is no operator's: it reads its own routes, not the view
        assert requests.get(url(node, path), headers={"Authorization": f"Bearer {cav_token}"},
                            timeout=10).status_code == 401
    page = requests.get(url(node, "/view"), params={"token": READER}, timeout=10)
    assert page.status_code == 200
    assert page.headers["content-type"].startswith("text/html")
    assert "default-src 'self'" in page.headers["content-security-policy"]
    assert '<script src="/view/static/view.js">' in page.text
    for name, kind in (("view.js", "text/javascript"), ("view.css", "text/css")):
        asset = requests.get(url(node, f"/view/static/{name}"), timeout=10)
        assert asset.status_code == 200
        assert asset.headers["content-type"].startswith(kind)
        assert b"http://" not in asset.content
        assert b"https://" not in asset.content
    assert requests.get(url(node, "/view/static/../api.py"), timeout=10).status_code == 404


def test_without_readers_the_view_is_off(field_deployment: Deployment) -> None:
    node = _node(field_deployment, [])
    try:
        reply = requests.get(url(node, "/view"), params={"token": READER}, timeout=10)
        assert reply.status_code == 403
        assert "cloud.http.readers" in reply.json()["detail"]["message"]
    finally:
        node.close()


def _events(reply: requests.Response) -> Iterator[tuple[str, dict]]:
    name = ""
    for line in reply.iter_lines(decode_unicode=True):
        if line.startswith("event: "):
            name = line[7:]
        elif line.startswith("data: "):
            yield name, json.loads(line[6:])


def test_stream_sends_the_net_then_frames_of_each_dt_step(node: CloudNode, wait_until) -> None:
    engine = node.service.engine
    with requests.get(url(node, "/view/stream"), stream=True, timeout=30,
                      headers={"Authorization": f"Bearer {READER}"}) as reply:
        assert reply.status_code == 200
        assert reply.headers["content-type"].startswith("text/event-stream")
        events = _events(reply)
        name, net = next(events)
        assert name == "net"
        assert net["site"] == node.dep.site
        assert len(net["links"]["ids"]) == engine.net.n_links
        assert wait_until(lambda: node.service.view.watched, 10)
        obj = Object(track_id=1, label=Label.CAR, x=-1.6, y=-20.0, vy=3.0)
        now = node.service.clock()
        engine.ingest_objects(ObjectList(src="rsu-1", seq=0, stamp=now, objects=[obj]), now)
        node.step(0.0)
        name, frame = next(events)
        assert name == "frame"
        assert frame["objects"]["x"] == [-1.6]
        assert frame["objects"]["speed"] == [3.0]
        node.step(0.1)  # Table VII: the first step's monitoring time is in the next frame
        name, frame = next(events)
        assert frame["latency"]["cloud_monitoring"]["count"] == 1
    assert wait_until(lambda: not node.service.view.watched, 10)  # the page left: no frames
