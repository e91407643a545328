"""`smdt bench faults [--json]`: crashes, restarts and bad links, injected while both CAVs drive.

The field is the demo's (smdt.demo.run: the real `smdt cloud`, three `smdt rsu` with fake
LiDARs, two `smdt cav` behind fake radios, the SUMO world) on loopback, running
`FAULT_FIELD`: both CAVs drive laps of route #1 beside a car standing on A2D (an accident
rsu-3 sees). The RSUs reach the cloud's router through a wire (a `RadioProxy` here), the CAVs
through their radios (`smdt.fakes.radio.cav_radios`, set over its control port). In order:

1. cloud_kill: `smdt cloud` SIGKILLed, restarted after the unit's RestartSec (as systemd's
   Restart=on-failure would) with the same state folder (STATE_DIRECTORY: its route, event and
   seq journals);
2. rsu_restart: rsu-2 SIGKILLed and restarted; its objects expire in the DT, then return; the
   cloud's Health figures (staleness, sender restarts) show the gap;
3. router_restart: the zenoh router is the cloud's own session (`transport.cloud.mode:
   router`): the deployment has no separate router, so restarting the router is restarting
   the cloud: this one stops it with SIGTERM (a planned restart) where cloud_kill crashed it;
4. link_flap: cav-1's first radio (WiMAX) blackholed and restored every few seconds;
5. loss_reorder: 5 % segment loss, 5 % reordering and 5 % lost connections on every link (the
   radios of both CAVs and the RSUs' wire);
6. clock_skew: rsu-3 restarted on a host whose clock is 2 s ahead (smdt.fakes.clock_skew).

Figures per fault, all from this run: `lost` = uplink seqs (RSU objects and health, CAV state
and objects) the cloud still misses after the fault and its recovery, from its own seq record
(its ingest journal, which outlives its restarts; `lost_rsu` / `lost_cav`; target 0);
`dt_duplicates` = messages of a CAV stream the cloud took in beyond its distinct seqs (target
0), beside `twice_without_memory`: what a cloud that forgot its seqs at a restart would have
taken twice (its seq rule replayed per lifetime on what a subscriber on its router saw);
`routes_kept` = CAVs that kept a route through the fault (every state names one, no version
goes back, in the CAV's seq order); `recovery_s` = end of the fault (restart issued, link
restored) -> the field whole again: every RSU and CAV fresh at the cloud's router (younger
than `FRESH_S`), the DT stepping and the accident open.
"""

from __future__ import annotations

import argparse
import json
import re
import sqlite3
import sys
import tempfile
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import requests
import zenoh

from smdt import keys
from smdt.cloud.monitoring.seq_stats import IngestStats
from smdt.config import ZenohConfig
from smdt.demo.cases import FAULT_FIELD
from smdt.demo.run import CaseRun, RunOptions
from smdt.fakes.radio.proxy import RadioProxy
from smdt.messages import CavState, Health, ObjectList, Snapshot
from smdt.security import pki
from smdt.security.tls import device_settings, http_verify
from smdt.transport import open_session, subscribe

ROOT = Path(__file__).resolve().parents[1]
UNIT = ROOT / "systemd" / "smdt-cloud.service"
FRESH_S = 3.0  # a source is reporting when its last message is younger than this (busy host)
WHOLE_S = 90.0  # the longest a recovery is waited for
LOSS_PCT = 5.0
SKEW_S = 2.0
INGEST_DB = "ingest.sqlite"  # the cloud's seq journal (smdt.cloud.monitoring.seq_journal)

Progress = Callable[[str], None]


def restart_sec(unit: Path = UNIT) -> float:
    """RestartSec= of a unit file (systemd's default, 100 ms, when it has none)."""
    m = re.search(r"^RestartSec=(\d+(?:\.\d+)?)\s*$", unit.read_text(), re.MULTILINE)
    return float(m.group(1)) if m else 0.1


@dataclass
class Durations:
    """How long each fault lasts (the bench's defaults; tests shorten them)."""

    settle_s: float = 5.0  # after recovery, before the next fault: late seqs still count
    flap_s: float = 60.0
    flap_period_s: float = 3.0  # each WiMAX cut and each restore lasts this long
    loss_s: float = 30.0
    skew_s: float = 15.0


class Ledger:
    """Every uplink message seen at the cloud's router: lost seqs over the whole run, and what
    the cloud's seq rule would accept twice across its restarts."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.run = IngestStats()  # never reset: a seq missing from it was never delivered
        self.life = IngestStats()  # the cloud's ingest in its current lifetime
        self.accepted: Counter[tuple[str, str, int, float]] = Counter()
        self.twice_without_memory = 0  # what a cloud forgetting its seqs would take twice
        self.resent = 0  # arrivals the cloud drops as duplicates (a CAV's queue resending)
        self._last: dict[str, float] = {}  # device -> when its RSU objects / CAV state came

    def arrive(self, topic: str, src: str, seq: int, stamp: float) -> None:
        now = time.time()
        with self.lock:
            if topic in ("rsu/objects", "cav/state"):
                self._last[src] = now
            self.run.accept(topic, src, seq, stamp, now)
            if not self.life.accept(topic, src, seq, stamp, now):
                self.resent += 1
                return
            key = (topic, src, seq, stamp)
            self.accepted[key] += 1
            if self.accepted[key] > 1:
                self.twice_without_memory += 1

    def last_seen(self) -> dict[str, float]:
        with self.lock:
            return dict(self._last)

    def restarts(self, topic: str, src: str) -> int:
        """Times `src` started its numbering over on `topic` (a restart of its daemon)."""
        with self.lock:
            return self.run.stream(topic, src).restarts

    def cloud_restarted(self) -> None:
        with self.lock:
            self.life = IngestStats()

    def lost(self) -> int:
        with self.lock:
            return sum(s.missing for s in self.run.streams.values())

    def totals(self) -> dict[str, int]:
        with self.lock:
            streams = self.run.streams.values()
            return {"lost": sum(s.missing for s in streams),
                    "lost_rsu": sum(s.missing for s in streams if s.topic.startswith("rsu/")),
                    "lost_cav": sum(s.missing for s in streams if s.topic.startswith("cav/")),
                    "twice_without_memory": self.twice_without_memory, "resent": self.resent,
                    "messages": sum(s.messages for s in self.run.streams.values())}


@dataclass
class Seen:
    """One CavState as it reached the router."""

    at: float
    seq: int
    mode: str
    link: str
    route_id: str
    version: int


@dataclass
class Watch:
    """The CAVs' states over the run."""

    states: dict[str, list[Seen]] = field(default_factory=dict)
    changed: threading.Condition = field(default_factory=threading.Condition)

    def add(self, cav: str, seen: Seen) -> None:
        with self.changed:
            self.states.setdefault(cav, []).append(seen)
            self.changed.notify_all()

    def since(self, cav: str, t0: float, t1: float = float("inf")) -> list[Seen]:
        with self.changed:
            return [s for s in self.states.get(cav, []) if t0 <= s.at <= t1]

    def last(self, cav: str) -> Seen | None:
        with self.changed:
            rows = self.states.get(cav)
            return rows[-1] if rows else None


@dataclass
class LastSnapshot:
    """The cloud's last DT snapshot and when it came."""

    last: Snapshot | None = None
    at: float | None = None
    source_at: dict[str, float] = field(default_factory=dict)  # last snapshot naming each

    def on(self, _key: str, snap: Snapshot) -> None:
        self.last, self.at = snap, time.time()
        for obj in snap.objects:
            for src in obj.sources:
                self.source_at[src] = self.at


class FaultField(CaseRun):
    """The demo's field running FAULT_FIELD, with a wire between the RSUs and the cloud, the
    cloud's state folder kept across its restarts, and a ledger of what reaches its router."""

    def __init__(self, run: Path, progress: Progress, options: RunOptions | None = None) -> None:
        # TLS + access control as the demo's field (the run's own CA); the ledger's subscriber
        # and the reads here hold the cloud's certificate, as an operator's tools on its host
        super().__init__(FAULT_FIELD, run, options or RunOptions(), progress)
        self.env["cloud"] = {"STATE_DIRECTORY": str(run / "state" / "cloud")}
        self.ledger = Ledger()
        self.watch = Watch()
        self.dt = LastSnapshot()
        self.wire: RadioProxy | None = None

    # -- hooks of CaseRun --------------------------------------------------------------------
    def _cloud_ready(self) -> None:
        self.wire = RadioProxy("rsu-wire", ("127.0.0.1", self.ports.zenoh)).start()
        self.ports.edge_zenoh = self.wire.port
        self._write()

    def _observe(self) -> None:
        # straight to the cloud's router, not through the wire: what reached the cloud
        proto = "tls" if self.o.tls else "tcp"
        self.session = open_session(ZenohConfig(mode="client", connect=[
            f"{proto}/127.0.0.1:{self.ports.zenoh}"]), device_settings(self.dep, pki.CLOUD_ID))
        site = self.dep.site

        def objects(_key: str, m: ObjectList) -> None:
            role = "rsu" if m.src.startswith("rsu") else "cav"
            self.ledger.arrive(f"{role}/objects", m.src, m.seq, m.stamp)

        def health(_key: str, m: Health) -> None:
            self.ledger.arrive("rsu/health", m.src, m.seq, m.stamp)

        def state(_key: str, m: CavState) -> None:
            self.ledger.arrive("cav/state", m.src, m.seq, m.stamp)
            self.watch.add(m.src, Seen(time.time(), m.seq, m.mode.value, m.active_link,
                                       m.route_id, m.route_version))

        self._subs: list[zenoh.Subscriber] = [
            subscribe(self.session, keys.all_of(site, "rsu", "objects"), ObjectList, objects),
            subscribe(self.session, keys.all_of(site, "cav", "objects"), ObjectList, objects),
            subscribe(self.session, keys.all_of(site, "rsu", "health"), Health, health),
            subscribe(self.session, keys.all_of(site, "cav", "state"), CavState, state),
            subscribe(self.session, keys.dt_snapshot(site), Snapshot, self.dt.on)]

    def close(self) -> None:
        super().close()
        if self.wire is not None:
            self.wire.stop()

    # -- the field as the cloud's router sees it -------------------------------------------
    def staleness(self) -> dict[str, float]:
        """Seconds since each configured edge's main stream (RSU objects, CAV state) last
        reached the cloud's router."""
        now = time.time()
        last = self.ledger.last_seen()
        return {d: now - last[d] if d in last else float("inf")
                for d in [r.id for r in self.dep.rsus] + [c.id for c in self.dep.cavs]}

    def dt_sources(self) -> set[str]:
        """Every source of an object in the cloud's last DT snapshot."""
        snap = self.dt.last
        return {s for o in snap.objects for s in o.sources} if snap else set()

    def accident_open(self) -> bool:
        snap = self.dt.last
        return snap is not None and any(e.kind == FAULT_FIELD.expected_kind
                                        and e.element == FAULT_FIELD.expected_element
                                        for e in snap.events)

    def whole(self, since: float = 0.0) -> tuple[bool, str]:
        """The cloud stepping its DT, every RSU and CAV fresh at its router (a CAV in
        standalone mode sends nothing live), the accident open (restored or detected again);
        when not, what is missing."""
        now = time.time()
        if self.dt.at is None or now - self.dt.at > FRESH_S or self.dt.at < since:
            return False, "no fresh DT snapshot"
        fresh = min(FRESH_S, now - since)  # and every edge heard from since `since`
        missing = [f"{d} ({s:.1f} s)" for d, s in self.staleness().items() if s > fresh]
        if missing:
            return False, f"stale: {', '.join(missing)}"
        if not self.accident_open():
            return False, "accident not open"
        return True, "whole"

    def wait_whole(self, timeout: float = WHOLE_S) -> float:
        """Seconds from now until the field is whole with every edge heard from since now (a
        RuntimeError saying what is missing if never)."""
        t0, since = time.monotonic(), time.time()
        why = ""
        while time.monotonic() - t0 < timeout:
            ok, why = self.whole(since)
            if ok:
                return time.monotonic() - t0
            time.sleep(0.1)
        raise RuntimeError(f"the field was not whole again within {timeout:.0f} s: {why}")

    def cloud_figures(self) -> dict[str, int]:
        return cloud_figures(self.run / "state" / "cloud" / INGEST_DB)

    def given(self) -> dict[str, list[dict[str, Any]]]:
        """Every route reply the cloud (this lifetime) gave each CAV (its own record, read
        with the CAV's token; a busy cloud is asked again)."""
        out = {}
        base = f"{'https' if self.o.tls else 'http'}://127.0.0.1:{self.ports.http}"
        for cav in self.dep.cavs:
            for attempt in range(10):
                try:
                    r = requests.get(f"{base}/v1/cavs/{cav.id}/routes", timeout=10,
                                     verify=http_verify(self.dep), headers={
                        "Authorization": f"Bearer {cav.token.get_secret_value()}"})
                    r.raise_for_status()
                    out[cav.id] = r.json()["given"]
                    break
                except requests.RequestException:
                    if attempt == 9:
                        raise
                    time.sleep(1.0)
        return out

    def records(self, name: str, since: float, needle: str) -> list[dict[str, Any]]:
        """The JSON log records of part `name` since `since` (epoch s) containing `needle`."""
        out = []
        for line in self.sup.children[name].log.read_text(errors="replace").splitlines():
            if needle not in line:
                continue
            try:
                rec = json.loads(line)
            except ValueError:
                continue
            if rec.get("ts", 0) >= since:
                out.append(rec)
        return out

    def switches(self, cav: str, since: float) -> list[tuple[str | None, str | None]]:
        """Every link switch the CAV logged since `since`: (from, to)."""
        return [(r.get("from_link"), r.get("to_link"))
                for r in self.records(cav, since, '"to_link"')]

    def standalone_after(self, cav: str, since: float) -> float | None:
        """Seconds from `since` until the CAV said it went standalone (its own log)."""
        recs = [r for r in self.records(cav, since, '"standalone: ')
                if str(r.get("msg", "")).startswith("standalone:")]
        return round(recs[0]["ts"] - since, 2) if recs else None

    # -- faults --------------------------------------------------------------------------------
    def radios(self, cav: str, link: str | None = None, **faults: Any) -> None:
        url = f"http://127.0.0.1:{self.ports.radio_control[cav]}/radios"
        links = [link] if link else [lk.name for lk in self.dep.cav(cav).links]
        for name in links:
            requests.post(f"{url}/{name}", json=faults, timeout=5).raise_for_status()

    def restart_cloud(self, *, crash: bool) -> None:
        if crash:
            self.sup.kill("cloud")
        else:
            self.sup.stop(["cloud"])
        self.ledger.cloud_restarted()

    def start_cloud_again(self) -> None:
        self.sup.restart("cloud")
        self.sup.wait_ready(["cloud"], 120.0)


def cloud_figures(path: Path) -> dict[str, int]:
    """From the cloud's own seq record (its ingest journal in its state folder, which outlives
    its restarts): seqs still missing (lost), split by role, and messages taken in beyond the
    distinct seqs of a stream (in the DT twice; CAV streams, the ones that resend: seqs from
    0, no sender restart)."""
    out = {"lost": 0, "lost_rsu": 0, "lost_cav": 0, "dt_duplicates": 0}
    if not path.exists():
        return out
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=10)
    try:
        rows = db.execute("SELECT topic, state FROM streams").fetchall()
    finally:
        db.close()
    for topic, text in rows:
        st = json.loads(text)
        out["lost"] += st["missing"]
        out["lost_rsu" if topic.startswith("rsu/") else "lost_cav"] += st["missing"]
        if topic.startswith("cav/") and not st["restarts"] and not st["jumps"]:
            out["dt_duplicates"] += max(0, st["messages"] - (st["max_seq"] + 1 - st["missing"]))
    return out


def routes_kept(states: dict[str, list[Seen]]) -> int:
    """CAVs whose every state in the window names a route and whose version of a route never
    went back, in the CAV's own order (its seq: a queue flushed after an outage delivers old
    states after new ones, and resends some)."""
    kept = 0
    for rows in states.values():
        highest: dict[str, int] = {}
        ok = bool(rows)
        for s in sorted({s.seq: s for s in rows}.values(), key=lambda s: s.seq):
            if not s.route_id or s.version < highest.get(s.route_id, 0):
                ok = False
                break
            highest[s.route_id] = s.version
        kept += ok
    return kept


def version_conflicts(before: dict[str, list[dict[str, Any]]],
                      after: dict[str, list[dict[str, Any]]]) -> int:
    """Route versions the cloud handed out with two different contents (across its restart)."""
    seen: dict[tuple[str, int], tuple[str, ...]] = {}
    conflicts = 0
    for given in (before, after):
        for rows in given.values():
            for g in rows:
                key, links = (g["route_id"], int(g["version"])), tuple(g["links"])
                if seen.setdefault(key, links) != links:
                    conflicts += 1
    return conflicts


class Bench:
    """Runs the faults in order on one field; each returns its row of figures."""

    def __init__(self, field_: FaultField, durations: Durations, progress: Progress) -> None:
        self.f, self.d, self.say = field_, durations, progress

    @contextmanager
    def window(self, fault: str, row: dict[str, Any]) -> Iterator[dict[str, Any]]:
        """Figures of one fault: from just before it to its recovery plus `settle_s`."""
        self.say(f"fault {fault}: injecting")
        t0, before, cloud0 = time.time(), self.f.ledger.totals(), self.f.cloud_figures()
        yield row
        time.sleep(self.d.settle_s)  # late seqs still arrive: they are not lost
        after, cloud = self.f.ledger.totals(), self.f.cloud_figures()
        states = {c.id: self.f.watch.since(c.id, t0) for c in self.f.dep.cavs}
        row.update(fault=fault, **{k: cloud[k] - cloud0[k] for k in cloud},
                   lost_at_observer=after["lost"] - before["lost"],
                   twice_without_memory=(after["twice_without_memory"]
                                         - before["twice_without_memory"]),
                   resent=after["resent"] - before["resent"],
                   messages=after["messages"] - before["messages"],
                   routes_kept=routes_kept(states), cavs=len(states),
                   standalone={c.id: self.f.standalone_after(c.id, t0) is not None
                               for c in self.f.dep.cavs})
        self.say(f"fault {fault}: recovered in {row.get('recovery_s')} s, lost {row['lost']}, "
                 f"dt duplicates {row['dt_duplicates']}, routes kept {row['routes_kept']}/"
                 f"{row['cavs']}")

    def cloud(self, fault: str, *, crash: bool) -> dict[str, Any]:
        with self.window(fault, {}) as row:
            before = self.f.given()
            killed = time.time()
            self.f.restart_cloud(crash=crash)
            time.sleep(restart_sec())
            restarted = time.time()
            self.f.start_cloud_again()  # the restart as systemd issues it, until READY
            row["ready_s"] = round(time.time() - restarted, 2)
            self.f.wait_whole()
            whole = time.time()
            row["recovery_s"] = round(whole - restarted, 2)  # restart issued -> whole
            row["outage_s"] = round(whole - killed, 2)  # crash -> whole
            after = self.f.given()
            row["version_conflicts"] = version_conflicts(before, after)
            row["versions_continue"] = all(
                max((int(g["version"]) for g in after[c] if g["route_id"] == rid), default=v)
                >= v for c in before for rid, v in _highest(before[c]).items())
            row["standalone_after_s"] = {c.id: self.f.standalone_after(c.id, killed)
                                         for c in self.f.dep.cavs}
            row["standalone_configured_s"] = {c.id: c.standalone.after_s
                                              for c in self.f.dep.cavs}
            row["restart_sec"] = round(restarted - killed, 2)
        return row

    def rsu(self, rsu_id: str = "rsu-3") -> dict[str, Any]:
        with self.window("rsu_restart", {"rsu": rsu_id}) as row:
            restarts0 = self.f.ledger.restarts("rsu/health", rsu_id)
            self.f.sup.kill(rsu_id)
            killed = time.monotonic()
            row["expired_in_dt"] = self._wait(lambda: rsu_id not in self.f.dt_sources(), WHOLE_S)
            row["expired_after_s"] = round(time.monotonic() - killed, 2)
            time.sleep(restart_sec())
            row["gap_s"] = round(self.f.staleness()[rsu_id], 2)
            self.f.sup.restart(rsu_id)
            row["recovery_s"] = round(self.f.wait_whole(), 2)
            row["back_in_dt"] = self._wait(lambda: rsu_id in self.f.dt_sources(), WHOLE_S)
            # Health comes once a period and a new numbering is recognised over a few
            # messages: wait (bounded) for the gap to show before reading it
            self._wait(lambda: self.f.ledger.restarts("rsu/health", rsu_id) > restarts0,
                       WHOLE_S)
            row["health_restarts"] = self.f.ledger.restarts("rsu/health", rsu_id) - restarts0
        return row

    def flap(self, cav: str = "cav-1") -> dict[str, Any]:
        link = self.f.dep.cav(cav).links[0].name
        with self.window("link_flap", {"cav": cav, "link": link}) as row:
            t0, flaps = time.time(), 0
            while time.time() - t0 < self.d.flap_s:
                self.f.radios(cav, link, outage="blackhole")
                time.sleep(self.d.flap_period_s)
                self.f.radios(cav, link, outage=None)
                flaps += 1
                time.sleep(self.d.flap_period_s)
            restored = time.monotonic()
            row["recovery_s"] = round(self.f.wait_whole(), 2)
            switches = self.f.switches(cav, t0)
            row["flaps"] = flaps
            row["switches"] = len(switches)
            # the hysteresis (up_count good probes) lets a link come back once per up phase
            row["returns_to_link"] = sum(1 for _, to in switches if to == link)
            row["back_on_first_link"] = self._wait(
                lambda: (self.f.watch.last(cav) or Seen(0, 0, "", "", "", 0)).link == link,
                WHOLE_S)
            row["back_after_s"] = round(time.monotonic() - restored, 2)
        return row

    def loss(self) -> dict[str, Any]:
        bad = {"loss_pct": LOSS_PCT, "reorder_pct": LOSS_PCT, "drop_conn_pct": LOSS_PCT}
        with self.window("loss_reorder", dict(bad)) as row:
            assert self.f.wire is not None
            for cav in self.f.dep.cavs:
                self.f.radios(cav.id, **bad)
            self.f.wire.set(**bad)
            time.sleep(self.d.loss_s)
            for cav in self.f.dep.cavs:
                self.f.radios(cav.id, loss_pct=0, reorder_pct=0, drop_conn_pct=0)
            self.f.wire.set(loss_pct=0.0, reorder_pct=0.0, drop_conn_pct=0.0)
            row["held_chunks"] = self.f.wire.stats.lost + self.f.wire.stats.reordered
            row["recovery_s"] = round(self.f.wait_whole(), 2)
        return row

    def skew(self, rsu_id: str = "rsu-3") -> dict[str, Any]:
        with self.window("clock_skew", {"rsu": rsu_id, "offset_s": SKEW_S}) as row:
            child = self.f.sup.children[rsu_id]
            restarts0 = self.f.ledger.restarts("rsu/objects", rsu_id)
            self.f.sup.stop([rsu_id])
            self.f.sup.restart(rsu_id, ["smdt.fakes.clock_skew", "--offset-s", str(SKEW_S),
                                        *child.argv])
            row["recovery_s"] = round(self.f.wait_whole(), 2)
            row["restarted_skewed"] = self._wait(
                lambda: self.f.ledger.restarts("rsu/objects", rsu_id) > restarts0, WHOLE_S)
            back = time.time()
            time.sleep(self.d.skew_s)
            row["max_stamp_ahead_s"] = self.f.dep.cloud.max_stamp_ahead_s
            # its objects in the DT since it came back (a detection may flicker frame to frame)
            row["in_dt"] = self.f.dt.source_at.get(rsu_id, 0.0) >= back
            row["still_whole"] = self.f.whole()[0]
        return row

    @staticmethod
    def _wait(pred: Callable[[], bool], timeout: float = 30.0) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                if pred():
                    return True
            except (requests.RequestException, ValueError):
                pass
            time.sleep(0.1)
        return False


def _highest(given: list[dict[str, Any]]) -> dict[str, int]:
    out: dict[str, int] = {}
    for g in given:
        out[g["route_id"]] = max(out.get(g["route_id"], 0), int(g["version"]))
    return out


FAULTS: dict[str, Callable[[Bench], dict[str, Any]]] = {
    "cloud_kill": lambda b: b.cloud("cloud_kill", crash=True),
    "rsu_restart": lambda b: b.rsu(),
    "router_restart": lambda b: b.cloud("router_restart", crash=False),
    "link_flap": lambda b: b.flap(),
    "loss_reorder": lambda b: b.loss(),
    "clock_skew": lambda b: b.skew(),
}


@contextmanager
def fault_field(run: Path, progress: Progress, options: RunOptions | None = None
                ) -> Iterator[FaultField]:
    """The field started, both CAVs driving and the DT whole; stopped at the end."""
    f = FaultField(run, progress, options)
    try:
        f.start()
        f.sup.send("world", "begin")
        progress("both CAVs drive; waiting for the field to be whole")
        f.wait_whole(300.0)
        yield f
    finally:
        f.close()


def run_faults(field_: FaultField, names: Sequence[str], durations: Durations,
               progress: Progress) -> list[dict[str, Any]]:
    bench = Bench(field_, durations, progress)
    rows = []
    for name in names:
        try:
            rows.append(FAULTS[name](bench))
        except Exception as err:  # a fault that breaks the field is its row's finding
            progress(f"fault {name}: FAILED: {err}")
            rows.append({"fault": name, "error": f"{type(err).__name__}: {err}",
                         "recovery_s": None, "lost": None, "dt_duplicates": None,
                         "routes_kept": None})
    return rows


COLUMNS = ("fault", "recovery_s", "lost", "lost_rsu", "lost_cav", "dt_duplicates", "routes_kept",
           "twice_without_memory", "resent", "messages")


def table(rows: list[dict[str, Any]]) -> str:
    lines = ["  ".join(f"{c:>14}" for c in COLUMNS)]
    for r in rows:
        lines.append("  ".join(f"{r.get(c, '')!s:>14}" for c in COLUMNS))
    notes = [f"{r['fault']}: " + ", ".join(f"{k}={v}" for k, v in r.items()
                                          if k not in COLUMNS and k != "cavs")
             for r in rows]
    return "\n".join([*lines, "", *notes])


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench faults", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--only", action="append", choices=list(FAULTS),
                        help="run only this fault (repeatable; default all, in order)")
    parser.add_argument("--flap-s", type=float, default=Durations.flap_s)
    parser.add_argument("--loss-s", type=float, default=Durations.loss_s)
    parser.add_argument("--lidar-rpm", type=int, default=RunOptions.lidar_rpm,
                        help="the fake LiDARs' spin (lower: less CPU on a busy host)")
    parser.add_argument("--out", type=Path, help="keep the run (logs, state) in this folder")
    parser.add_argument("--insecure", action="store_true",
                        help="plain zenoh and HTTP (default: TLS + access control, as the demo)")
    args = parser.parse_args(argv)
    names = [n for n in FAULTS if not args.only or n in args.only]
    durations = Durations(flap_s=args.flap_s, loss_s=args.loss_s)
    t0 = time.monotonic()

    def progress(line: str) -> None:
        print(f"[{time.monotonic() - t0:6.1f} s] {line}", file=sys.stderr, flush=True)

    with tempfile.TemporaryDirectory(prefix="smdt-bench-faults-") as tmp, \
            fault_field(args.out or Path(tmp), progress,
                        RunOptions(lidar_rpm=args.lidar_rpm, tls=not args.insecure)) as f:
        rows = run_faults(f, names, durations, progress)
        summary = {"faults": rows, "at_router_subscriber": f.ledger.totals(),
                   "targets": {"lost": 0, "dt_duplicates": 0, "routes_kept": len(f.dep.cavs)},
                   "fresh_s": FRESH_S, "restart_sec": restart_sec()}
    if args.json:
        print(json.dumps(summary))
    else:
        print(table(rows))
    ok = all(r.get("lost_cav") == 0 and r.get("dt_duplicates") == 0 for r in rows)
    return 0 if ok else 1
