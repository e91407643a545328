"""The CAV's route service: ask at S_thre over the active link, take pushed routes while they can
still act, download, check and deliver the waypoint file, and time every step.

`track()` runs on the daemon's loop (pose -> progress -> trigger); requests, pushes and
deliveries run one at a time on a worker thread, so a slow cloud never stalls the state
uplink, and a push that arrives while a round is running waits its turn (deferred) and is
judged when it is taken. Whatever goes wrong (timeouts, 5xx, bad bytes, wrong sha256, a loader
that does not answer, Autoware refusing a reroute) keeps the route being driven and leaves the
reason in `last_refusal`, the log and the metrics.
"""

from __future__ import annotations

import logging
import math
import queue
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

from smdt.agents.cav.autoware.sink import DeliveryError, RouteSink
from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.metrics import CavMetrics
from smdt.agents.cav.routing.confirmed import DrivenRoute, RouteMemory, make_route
from smdt.agents.cav.routing.fetch import RoundOver, ask, fetch
from smdt.agents.cav.routing.geometry import Progress
from smdt.agents.cav.routing.timing import ServiceTiming
from smdt.agents.cav.routing.trigger import RequestTrigger, judge
from smdt.messages import Place, RouteReply, RouteRequest
from smdt.roadnet.net import RoadNet

log = logging.getLogger(__name__)
OFF_ROUTE_M = 10.0


@dataclass(frozen=True)
class VehiclePose:
    """The vehicle's latest map pose and speed from Autoware, as the route service tracks it."""

    x: float
    y: float
    yaw: float = 0.0
    speed: float = 0.0
    local_ms: float = 0.0  # T_local of this pose


@dataclass
class _Job:
    kind: str  # request, push, deliver
    timing: ServiceTiming
    t0: float = field(default_factory=time.perf_counter)
    reply: RouteReply | None = None
    route: DrivenRoute | None = None
    keep_path: bool = False  # after a refused reroute: only the current path is acceptable


class RouteService:
    def __init__(self, *, cav_id: str, sink: RouteSink, clients: dict[str, CloudClient],
                 active_link: Callable[[], str | None],
                 destination: Callable[[], Place | None], next_seq: Callable[[str], int],
                 net: RoadNet | None, s_thre_m: float, budget_ms: float, max_gap_m: float,
                 memory: RouteMemory, metrics: CavMetrics,
                 clock: Callable[[], float] = time.time) -> None:
        self.cav_id, self.sink, self.clients = cav_id, sink, clients
        self.active_link, self.destination, self.next_seq = active_link, destination, next_seq
        self.net, self.s_thre_m, self.budget_ms = net, s_thre_m, budget_ms
        self.max_gap_m = max_gap_m
        self.memory, self.metrics, self.clock = memory, metrics, clock
        self.online = False  # the daemon clears it in standalone: no requests then
        self.current: DrivenRoute | None = None
        self.progress: Progress | None = None
        self.pose: VehiclePose | None = None
        self.last_refusal = ""
        self.timings: deque[ServiceTiming] = deque(maxlen=200)
        self.done = threading.Condition()
        self.rounds = 0
        self.trigger = RequestTrigger(s_thre_m)
        self._hint: float | None = None
        self._initial: DrivenRoute | None = None
        self._lock = threading.Lock()
        self._jobs: queue.Queue[_Job | None] = queue.Queue()
        self._busy = False
        self._deadline: float | None = None
        self._seen: set[tuple[str, int]] = set()
        self._worker = threading.Thread(target=self._run, name="route-service", daemon=True)

    # -- daemon side -------------------------------------------------------------------------
    def start(self, initial: DrivenRoute | None) -> None:
        """Drive `initial` (restored or default route): delivered once a pose is known."""
        if initial is not None:
            self._set_current(initial)
            self._initial = initial
        self._worker.start()

    def track(self, pose: VehiclePose) -> None:
        """New pose: progress along the route; at S_thre of the next junction, a request."""
        self.pose = pose
        if self._initial is not None:
            self._submit(_Job("deliver", ServiceTiming(
                "initial", triggered_at=self.clock(), budget_ms=self.budget_ms,
                route_id=self._initial.route_id, version=self._initial.version),
                route=self._initial))
            self._initial = None
        with self._lock:
            cur, hint = self.current, self._hint
        if cur is None or cur.geometry is None:
            return
        p = cur.geometry.locate(pose.x, pose.y, hint)
        if p.lateral_m > OFF_ROUTE_M:
            self.progress = None
            return
        prev = self.progress
        if prev is not None and prev.junction not in (None, p.junction):
            self.trigger.passed(prev.junction)  # type: ignore[arg-type]
        self.progress, self._hint = p, p.s
        junction = self.trigger.check(p)
        if junction is None:
            return
        if not self.online:
            log.info("S_thre of %s reached while standalone: keeping %s", junction, cur.route_id)
            return
        self.request("s_thre" if cur.source == "cloud" else "initial", junction, p.to_junction_m)

    def request(self, reason: str, junction: str = "", distance_m: float = math.nan) -> None:
        t = ServiceTiming(reason, junction=junction, distance_m=distance_m,
                          triggered_at=self.clock(), budget_ms=self.budget_ms)
        self._submit(_Job("request", t, keep_path=reason == "reroute_failed"))

    def on_push(self, link: str, reply: RouteReply) -> None:
        """A route the cloud pushed (zenoh thread); repeats from other links are dropped."""
        key = (reply.route_id, reply.version)
        with self._lock:
            if reply.cav_id != self.cav_id or key in self._seen:
                return
            self._seen.add(key)
            busy = self._busy or not self._jobs.empty()
        if busy:
            log.info("push %s v%d deferred: a route round is running", *key)
        self._submit(_Job("push", ServiceTiming("push", link=link, triggered_at=self.clock(),
                                                budget_ms=self.budget_ms), reply=reply))

    def _submit(self, job: _Job) -> None:
        self._jobs.put(job)

    def stop(self) -> None:
        self._jobs.put(None)
        self._worker.join(timeout=5.0)

    def deadline(self) -> float | None:
        """time.monotonic() when the running round's budget (S_thre / v_free from its trigger)
        is spent: the vehicle is at the junction; None outside a round."""
        with self._lock:
            return self._deadline

    def wait_rounds(self, n: int, timeout: float) -> bool:
        with self.done:
            return self.done.wait_for(lambda: self.rounds >= n, timeout)

    # -- worker ------------------------------------------------------------------------------
    def _run(self) -> None:
        while (job := self._jobs.get()) is not None:
            with self._lock:
                self._busy = True
                waited = time.perf_counter() - job.t0  # t0 is the trigger (perf_counter)
                self._deadline = (time.monotonic() - waited + self.budget_ms / 1e3
                                  if math.isfinite(self.budget_ms) else None)
            try:
                outcome, detail = {"request": self._do_request, "push": self._do_push,
                                   "deliver": self._do_deliver}[job.kind](job)
            except RoundOver as over:
                outcome, detail = over.outcome, over.detail
            except Exception as err:  # a bug here must not end the service
                log.exception("route service round failed")
                outcome, detail = "failed", f"internal error: {err}"
            finally:
                with self._lock:
                    self._busy, self._deadline = False, None
            self._finish(job, outcome, detail)
            if outcome == "refused" and not job.keep_path:
                self.request("reroute_failed")

    def _finish(self, job: _Job, outcome: str, detail: str) -> None:
        t = job.timing
        t.total_ms = (time.perf_counter() - job.t0) * 1e3
        t.outcome, t.detail = outcome, detail
        if outcome not in ("applied", "same"):
            self.last_refusal = f"{t.reason}: {detail}"
            log.warning("route %s %s: %s (keeping %s)", t.reason, outcome, detail,
                        self.current.route_id if self.current else "no route")
        else:
            log.info("route %s %s: %s", t.reason, outcome, detail, extra={"timing": t.as_dict()})
        self.timings.append(t)
        self.metrics.timing(t)
        with self.done:
            self.rounds += 1
            self.done.notify_all()

    def _client(self) -> CloudClient | None:
        link = self.active_link()
        return self.clients.get(link) if link else None

    def _count(self, kind: str) -> None:
        self.metrics.bad_input.labels(kind).inc()

    def _do_request(self, job: _Job) -> tuple[str, str]:
        pose, dest, t = self.pose, self.destination(), job.timing
        if pose is None or dest is None:
            raise RoundOver("failed", "no pose yet" if pose is None else "no destination")

        def build() -> RouteRequest:
            cur = self.current
            return RouteRequest(
                src=self.cav_id, seq=self.next_seq("cav/route"), stamp=self.clock(), x=pose.x,
                y=pose.y, yaw=pose.yaw, speed=max(pose.speed, 0.0), destination=dest,
                reason=t.reason,  # type: ignore[arg-type]
                current_route_id=cur.route_id if cur and cur.source != "default" else "")

        client, reply, t.request_ms = ask(self._client, build, self._count)
        t.link, t.local_ms, t.cloud_ms = client.link, pose.local_ms, reply.planner_ms
        return self._take(job, reply, 0.0)

    def _do_push(self, job: _Job) -> tuple[str, str]:
        assert job.reply is not None
        job.timing.cloud_ms = job.reply.planner_ms
        return self._take(job, job.reply, self.s_thre_m)

    def _judge(self, links: list[str], min_distance_m: float) -> str:
        cur = self.current
        verdict = judge(cur.geometry if cur else None, self.progress, links, min_distance_m)
        if not verdict.apply:
            raise RoundOver("rejected", verdict.reason)
        return verdict.reason

    def _take(self, job: _Job, reply: RouteReply, min_distance_m: float) -> tuple[str, str]:
        t, cur = job.timing, self.current
        t.route_id, t.version = reply.route_id, reply.version
        if reply.status == "unreachable" or not reply.route_id:
            raise RoundOver("failed", f"cloud has no route: {reply.reason or reply.status}")
        if cur is not None and cur.sha256 == reply.sha256 and cur.links == tuple(reply.links):
            self._adopt(cur, reply)
            return "same", f"{reply.route_id} v{reply.version}: same file"
        if job.keep_path and cur is not None and not judge(
                cur.geometry, self.progress, reply.links, math.inf).apply:
            raise RoundOver("rejected", "after a refused reroute only the current path is taken")
        self._judge(reply.links, min_distance_m)
        data, wp, t.download_ms, t.validate_ms = fetch(self._client(), reply, self.max_gap_m,
                                                       self._count)
        why = self._judge(reply.links, min_distance_m)  # the vehicle moved while the file came
        route = make_route(self.net, route_id=reply.route_id, version=reply.version,
                           links=tuple(reply.links), source="cloud", data=data, wp=wp)
        return self._deliver(job, route, why)

    def _do_deliver(self, job: _Job) -> tuple[str, str]:
        assert job.route is not None
        return self._deliver(job, job.route, f"{job.route.source} route")

    def _deliver(self, job: _Job, route: DrivenRoute, why: str) -> tuple[str, str]:
        t = job.timing
        try:
            done = self.sink.deliver(route.route_id, route.version, route.data, route.waypoints)
        except DeliveryError as err:
            raise RoundOver("refused" if err.code == "reroute_failed" else "failed",
                            str(err)) from err
        t.install_ms, t.load_ms = done.install_ms, done.load_ms
        self._set_current(route)
        if route.source == "cloud":
            self.memory.save(route)
        return "applied", f"{route.route_id} v{route.version} ({why}); {done.detail}"

    def _set_current(self, route: DrivenRoute) -> None:
        with self._lock:
            self.current, self._hint = route, 0.0 if route.source == "cloud" else None

    def _adopt(self, cur: DrivenRoute, reply: RouteReply) -> None:
        """Same file under a new id/version: remember the cloud's name for it."""
        self._set_current(DrivenRoute(reply.route_id, reply.version, cur.links, "cloud", cur.data,
                                      cur.waypoints, cur.geometry))
        with self._lock:
            self._hint = self.progress.s if self.progress else None
