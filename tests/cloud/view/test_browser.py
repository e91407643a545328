"""The live view in a real browser: Debian's chromium driven by Playwright, a real `smdt cloud`
process fed by real zenoh publishers on loopback.

Read back from the page (window.__smdt, which view.js keeps): an empty DT draws an empty map;
the objects published are drawn, as many and where they are; an event the cloud publishes as
open appears within 2 s; a CAV's route change is drawn; a dropped stream (the cloud restarted)
reconnects by itself; no console errors. A screenshot of each state goes to the test's tmp dir.
"""

from __future__ import annotations

import os
import queue
import shutil
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from smdt import keys
from smdt.config import ZenohConfig
from smdt.fakes.rigs.ports import Daemon, start_daemon
from smdt.messages import CavState, Event, Label, Object, ObjectList, Place
from smdt.transport import Publisher, open_session, subscribe

ROOT = Path(__file__).resolve().parents[3]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
READER = "operator-read-token-browser-test"
SITE = "tokyotech"
pytestmark = [pytest.mark.slow, pytest.mark.timeout(180)]

if not Path(CHROMIUM).exists():  # CI installs it (.ci/run); say so rather than pass quietly
    if os.environ.get("CI"):
        raise RuntimeError(f"chromium is not installed at {CHROMIUM} (apt-get install chromium)")
    pytest.skip(f"no chromium at {CHROMIUM}: apt-get install chromium", allow_module_level=True)
from playwright import sync_api  # noqa: E402  (the test extra installs it)


class Cloud:
    """`smdt cloud` in its own process. The first start binds zenoh and HTTP on port 0 and
    reports them (ports.json); the config is then rewritten to name those ports, so a restart
    binds them again, as a systemd restart of a configured cloud does (the page reconnects to
    the same URL, the publishers to the same locator)."""

    def __init__(self, config: Path, workdir: Path) -> None:
        self.config, self.workdir = config, workdir
        self.daemon: Daemon | None = None
        self.starts = 0
        self.zenoh, self.http = "", ""

    def start(self) -> None:
        self.daemon = start_daemon(f"cloud-{self.starts}",
                                   ["smdt.cli", "cloud", "--config", str(self.config)],
                                   self.workdir, need=("zenoh", "http"))
        self.starts += 1
        zenoh_at, http_port = str(self.daemon.ports["zenoh"]), int(self.daemon.ports["http"])
        if self.starts == 1:
            data = yaml.safe_load(self.config.read_text())
            data["transport"]["cloud"]["listen"] = [zenoh_at]
            data["cloud"]["http"]["port"] = http_port
            self.config.write_text(yaml.safe_dump(data))
            self.zenoh, self.http = zenoh_at, f"http://127.0.0.1:{http_port}"
        assert (zenoh_at, f"http://127.0.0.1:{http_port}") == (self.zenoh, self.http)

    def stop(self) -> None:
        if self.daemon is not None:
            self.daemon.stop(20.0)


@pytest.fixture
def cloud(tmp_path: Path) -> Iterator[dict[str, Any]]:
    data = yaml.safe_load((ROOT / "deploy" / "field.yaml").read_text())
    data["network"]["net"] = str(ROOT / "deploy" / "field.net.xml")
    data["transport"]["cloud"]["listen"] = ["tcp/127.0.0.1:0"]
    data["cloud"]["http"].update(port=0, readers=[{"name": "browser", "token": READER}])
    data["cloud"]["thresholds"].update(accident_persist_s=1.0, event_open_s=0.5)
    for cav in data["cavs"]:
        cav["can"]["dbc"] = str(ROOT / "deploy" / "field_vehicle.dbc")
    path = tmp_path / "field.yaml"
    path.write_text(yaml.safe_dump(data))
    proc = Cloud(path, tmp_path)
    proc.start()
    yield {"zenoh": proc.zenoh, "http": proc.http, "proc": proc}
    proc.stop()


class Field:
    """Publishers of one RSU's objects and one CAV's state, re-sent at 10 Hz from a thread."""

    def __init__(self, locator: str) -> None:
        self.session = open_session(ZenohConfig(mode="client", connect=[locator]))
        self.rsu = Publisher(self.session, keys.rsu_objects(SITE, "rsu-1"))
        self.cav = Publisher(self.session, keys.cav_state(SITE, "cav-1"))
        self.objects: list[Object] = []
        self.cav_y: float | None = None
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        seq = 0
        while not self.stop.wait(0.1):
            now = time.time()
            self.rsu.put(ObjectList(src="rsu-1", seq=seq, stamp=now, sensed_at=now - 0.02,
                                    objects=list(self.objects)))
            if self.cav_y is not None:
                self.cav.put(CavState(src="cav-1", seq=seq, stamp=now, x=-1.6, y=self.cav_y,
                                      yaw=1.5708, speed=2.0, active_link="wimax",
                                      destination=Place(edge="C2E", pos=30.0)))
            seq += 1

    def close(self) -> None:
        self.stop.set()
        self.thread.join(5)
        self.session.close()


def state(page: Any) -> dict[str, Any]:
    return page.evaluate("""() => { const s = window.__smdt; return {
        connected: s.connected, connects: s.connects, frames: s.frames, net: !!s.net,
        links: s.drawn.links, objects: s.drawn.objects, ids: s.drawn.ids, sx: s.drawn.sx,
        sy: s.drawn.sy, events: s.drawn.events, routes: s.drawn.routes,
        errors: s.errors }; }""")


def test_the_view_in_chromium(cloud: dict[str, Any], tmp_path: Path, field_net) -> None:
    console: list[tuple[float, str, str]] = []
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.on("console", lambda m: console.append((time.monotonic(), m.type, m.text)))
        page.on("pageerror", lambda e: console.append((time.monotonic(), "error", str(e))))
        field = Field(cloud["zenoh"])
        try:
            _run(page, cloud=cloud, field=field, net=field_net, out=tmp_path, console=console)
        finally:
            field.close()
            browser.close()


def _run(page: Any, *, cloud: dict[str, Any], field: Field, net: Any, out: Path,
         console: list[tuple[float, str, str]]) -> None:
    page.goto(f"{cloud['http']}/view?token={READER}")
    frames = "n => window.__smdt.frames >= n"

    # an empty DT is an empty map, not an error
    page.wait_for_function(frames, arg=2, timeout=30_000)
    s = state(page)
    assert s["net"]
    assert s["connected"]
    assert (s["links"], s["objects"], s["events"], s["routes"]) == (net.n_links, 0, [], {})
    page.screenshot(path=out / "1-empty.png")

    # the objects published are drawn: as many, where they are (people standing beside the
    # road, away from junctions: the DT's position is the published one, and no event opens)
    published = [Object(track_id=i, label=Label.PEDESTRIAN if i % 2 else Label.BICYCLE,
                        x=8.0 + 4.0 * (i % 4), y=-26.0 + 8.0 * (i // 4)) for i in range(8)]
    field.objects = published
    page.wait_for_function("n => window.__smdt.drawn.objects === n", arg=len(published),
                           timeout=30_000)
    s = state(page)
    to_screen = "([x, y]) => window.__smdt.toScreen(x, y)"
    want = sorted(tuple(round(v) for v in page.evaluate(to_screen, [o.x, o.y]))
                  for o in published)
    drawn = sorted((round(x), round(y)) for x, y in zip(s["sx"], s["sy"], strict=True))
    assert drawn == want
    assert all(0 <= x <= 1280 and 0 <= y <= 800 for x, y in drawn)
    page.screenshot(path=out / "2-objects.png")

    # zoom (wheel) and pan (drag) move what is drawn; a double-click fits the network again
    scale = page.evaluate("() => window.__smdt.view.scale")
    page.mouse.move(400, 400)
    page.mouse.wheel(0, -400)
    page.wait_for_function("s => window.__smdt.view.scale > s * 1.5", arg=scale, timeout=10_000)
    page.mouse.down()
    page.mouse.move(500, 450, steps=5)
    page.mouse.up()
    page.wait_for_function("n => window.__smdt.frames > n", arg=state(page)["frames"] + 1,
                           timeout=10_000)
    moved = state(page)
    assert sorted(zip(moved["sx"], moved["sy"], strict=True)) != sorted(
        zip(s["sx"], s["sy"], strict=True))
    page.mouse.dblclick(400, 400)
    page.wait_for_function("s => Math.abs(window.__smdt.view.scale - s) < 1e-9", arg=scale,
                           timeout=10_000)

    # a CAV gets its route (the default, over B); stopped cars on A2B open an accident, the
    # CAV is re-planned over D and the page draws the new route
    index = {str(lid): i for i, lid in enumerate(net.link_ids.tolist())}
    field.cav_y = -25.0
    page.wait_for_function("() => (window.__smdt.drawn.routes['cav-1'] || []).length > 0",
                           timeout=30_000)
    assert state(page)["routes"]["cav-1"] == [index[k] for k in ("O2A", "A2B", "B2C", "C2E")]
    page.screenshot(path=out / "3-route.png")

    events: queue.Queue[Event] = queue.Queue()
    sub = subscribe(field.session, keys.dt_events(SITE), Event, lambda _k, e: events.put(e))
    field.objects = [*published[:3],
                     Object(track_id=100, label=Label.CAR, x=-1.6, y=30.0, length=4.5, width=1.8),
                     Object(track_id=101, label=Label.CAR, x=-1.6, y=38.0, length=4.5, width=1.8)]
    event = events.get(timeout=30)
    sub.undeclare()
    assert (event.state, event.kind, event.element) == ("open", "accident", "A2B")
    page.wait_for_function("id => window.__smdt.drawn.events.includes(id)", arg=event.event_id,
                           timeout=2_000)
    route_2 = [index[k] for k in ("O2A", "A2D", "D2C", "C2E")]
    page.wait_for_function("r => JSON.stringify(window.__smdt.drawn.routes['cav-1']) === r",
                           arg=str(route_2).replace(" ", ""), timeout=30_000)
    assert page.locator("#events li").first.inner_text().startswith("accident at link A2B")
    page.screenshot(path=out / "4-event-and-reroute.png")

    # a dropped stream reconnects by itself: the cloud restarts on the same ports
    dropped_at = time.monotonic()
    cloud["proc"].stop()
    page.wait_for_function("() => !window.__smdt.connected", timeout=30_000)
    page.screenshot(path=out / "5-dropped.png")
    cloud["proc"].start()
    page.wait_for_function("() => window.__smdt.connects >= 2 && window.__smdt.connected",
                           timeout=60_000)
    back_at = time.monotonic()
    n = state(page)["frames"]
    page.wait_for_function(frames, arg=n + 3, timeout=30_000)
    page.wait_for_function("() => window.__smdt.drawn.objects >= 3", timeout=60_000)
    page.screenshot(path=out / "6-reconnected.png")

    # no console errors, but the browser's own word for the refused reconnects while the cloud
    # was down
    def expected(t: float, text: str) -> bool:
        return dropped_at <= t <= back_at and ("ERR_CONNECTION_REFUSED" in text
                                               or "Failed to load resource" in text)

    errors = [(t, text) for t, kind, text in console if kind == "error" and not expected(t, text)]
    assert errors == [], errors
    assert state(page)["errors"] == []
    for name in ("1-empty", "2-objects", "3-route", "4-event-and-reroute", "6-reconnected"):
        assert (out / f"{name}.png").stat().st_size > 0
