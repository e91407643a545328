"""One demo case on fresh processes: the cloud, the radios, the SUMO world, three RSUs and two
CAVs start in dependency order (each waited on by its READY), the world is told to begin, and
when the ego vehicle has arrived everything the report needs is collected before the stop."""

from __future__ import annotations

import json
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import requests
import zenoh

from smdt import keys
from smdt.bound_ports import port_of
from smdt.config import ZenohConfig, load_deployment
from smdt.demo.cases import CaseSpec
from smdt.demo.collect import collect, explain
from smdt.demo.processes import DemoError, Supervisor
from smdt.demo.setup import Ports, write_run
from smdt.fakes.rigs.ports import runtime_env, wait_ports
from smdt.messages import Event, Health
from smdt.security.pki import CLOUD_ID
from smdt.security.tls import device_settings
from smdt.transport import open_session, subscribe

Progress = Callable[[str], None]
READY_S = 120.0


@dataclass(frozen=True)
class RunOptions:
    lidar_rpm: int = 600
    rsu_rate_hz: float = 5.0
    v2c_delay_ms: tuple[float, float] | None = None
    # `--view`: every case's cloud serves /view on this port; 0: the first case's cloud binds
    # one and reports it (the result's "view_port"), the later cases' clouds are given it
    view_port: int | None = None
    view_token: str = ""
    tls: bool = True  # mutual TLS + access control, the run's own CA (`--insecure`: plain)


def view_url(port: int, token: str, *, tls: bool = True) -> str:
    """The live view of a case's cloud (`smdt demo --view`); https with TLS on (the browser is
    told the run's CA, RUN/pki/ca.crt, or asked to accept it)."""
    return f"{'https' if tls else 'http'}://127.0.0.1:{port}/view?token={token}"


class CaseRun:
    def __init__(self, spec: CaseSpec, run: Path, options: RunOptions, progress: Progress) -> None:
        self.spec, self.run, self.o, self.say = spec, run, options, progress
        view = options.view_port is not None
        self.ports = Ports(http=options.view_port or 0) if view else Ports()
        self.config = write_run(run, self.ports, rsu_rate_hz=options.rsu_rate_hz,
                                readers=[options.view_token] if view else [],
                                tls=options.tls)
        self.dep = load_deployment(self.config)
        self._sockets = tempfile.TemporaryDirectory(prefix="smdt-demo-")  # short unix paths
        self.sup = Supervisor(run / "logs", Path(self._sockets.name))
        self.done = threading.Event()
        self.stages: list[dict[str, Any]] = []
        self.events: list[Event] = []
        self.health: list[Health] = []
        self._t0 = time.monotonic()
        self.begun_at = time.time()  # set again when the case begins
        self.env: dict[str, dict[str, str]] = {}  # a part's own environment (e.g. STATE_DIRECTORY)

    def _stamp(self) -> str:
        return f"[case {self.spec.number} {time.monotonic() - self._t0:5.1f} s]"

    def _on_world(self, line: str) -> None:
        try:
            stage = json.loads(line)
        except ValueError:
            return
        if not isinstance(stage, dict) or "stage" not in stage:
            return
        self.stages.append(stage)
        kind = stage["stage"]
        what = {"depart": lambda s: f"{s['cav']} departs",
                "stop": lambda s: f"{s['cav']} stops {s['gap_m']:.1f} m before an obstacle",
                "loaded": lambda s: f"{s['cav']} Autoware loaded {' '.join(s['edges'])}",
                "arrive": lambda s: f"{s['cav']} arrives at the destination",
                "timeout": lambda _s: "the case timed out"}.get(kind)
        if what is not None and (kind != "loaded" or stage.get("t") is not None):
            t = stage.get("t")
            self.say(f"{self._stamp()} world t={t:.1f} s: {what(stage)}" if t is not None
                     else f"{self._stamp()} {what(stage)}")
        if kind == "done":
            self.done.set()

    def _on_event(self, _key: str, event: Event) -> None:
        self.events.append(event)
        self.say(f"{self._stamp()} cloud: event {event.event_id} {event.state} "
                 f"(evidence {', '.join(event.evidence) or 'none'})")

    def _spawn(self, name: str, argv: list[str], **kw: Any) -> Path:
        """Start a part with its own runtime folder (where it reports its ports)."""
        folder = self.run / "runtime" / name
        self.sup.spawn(name, argv, env={**self.env.get(name, {}), **runtime_env(folder)}, **kw)
        return folder

    def _ports_of(self, name: str, folder: Path, need: tuple[str, ...] = ()
                  ) -> dict[str, int | str]:
        child = self.sup.children[name]
        try:
            return wait_ports(folder, child.proc, timeout=READY_S, need=need, log=child.log)
        except RuntimeError as err:
            raise DemoError(f"{name} did not report its ports: {err}") from err

    def _write(self) -> None:
        """The deployment again, with every port reported so far (before a process dials it)."""
        write_run(self.run, self.ports, rsu_rate_hz=self.o.rsu_rate_hz,
                  readers=[self.o.view_token] if self.o.view_port else [], tls=self.o.tls)
        self.dep = load_deployment(self.config)

    def _radios(self, folders: dict[str, Path]) -> None:
        for cav in self.dep.cavs:
            name = f"radios-{cav.id}"
            bound = self._ports_of(name, folders[cav.id], ("control",))
            self.ports.radio_control[cav.id] = int(bound["control"])
            self.ports.links[cav.id] = {
                link.name: (int(bound[f"{link.name}.http"]), int(bound[f"{link.name}.zenoh"]))
                for link in cav.links}
            url = f"http://127.0.0.1:{self.ports.radio_control[cav.id]}/radios"
            try:
                requests.get(url, timeout=5).raise_for_status()
            except requests.RequestException as err:
                raise DemoError(f"the radios of {cav.id} do not answer on {url}: {err}\n"
                                f"{self.sup.children[name].tail()}") from err
            if self.o.v2c_delay_ms is not None:
                for link in cav.links:
                    requests.post(f"{url}/{link.name}", timeout=2,
                                  json={"delay_ms": list(self.o.v2c_delay_ms)}).raise_for_status()

    def start(self) -> None:
        cfg, n = str(self.config), str(self.spec.number)
        cloud = self._spawn("cloud", ["smdt.cli", "cloud", "--config", cfg])
        self.sup.wait_ready(["cloud"], READY_S)
        bound = self._ports_of("cloud", cloud, ("zenoh", "http"))
        self.ports.zenoh, self.ports.http = port_of(str(bound["zenoh"])), int(bound["http"])
        self._write()
        self.say(f"{self._stamp()} cloud ready")
        self._cloud_ready()
        if self.o.view_port is not None:
            url = view_url(self.ports.http, self.o.view_token, tls=self.o.tls)
            self.say(f"{self._stamp()} live view: {url}")
        self._observe()
        radios = {cav.id: self._spawn(f"radios-{cav.id}", [
            "smdt.fakes.radio.cav_radios", "--config", cfg, "--id", cav.id,
            "--control", "127.0.0.1:0"], notify=False) for cav in self.dep.cavs}
        world = self._spawn("world", ["smdt.demo.world", "--config", cfg, "--case", n,
                                      "--out", str(self.run / "world.json"),
                                      "--listen", "tcp/127.0.0.1:0"], on_line=self._on_world)
        self._radios(radios)
        self.sup.wait_ready(["world"], READY_S)
        bound = self._ports_of("world", world, ("world",))
        self.ports.world = port_of(str(bound["world"]))
        for cav in self.dep.cavs:
            self.ports.autoware[cav.id] = port_of(str(bound[f"autoware.{cav.id}"]))
        self._write()
        self.say(f"{self._stamp()} radios and SUMO world ready")
        lidars = [f"lidar-{r.id}" for r in self.dep.rsus]
        edges = [r.id for r in self.dep.rsus] + [c.id for c in self.dep.cavs]
        rsus = {rsu.id: self._spawn(rsu.id, ["smdt.cli", "rsu", "--config", cfg, "--id", rsu.id])
                for rsu in self.dep.rsus}
        for cav in self.dep.cavs:
            self._spawn(cav.id, ["smdt.cli", "cav", "--config", cfg, "--id", cav.id])
        for rsu_id, folder in rsus.items():  # an RSU binds its LiDAR ports, then waits for data
            bound = self._ports_of(rsu_id, folder, ("msop", "difop"))
            self.ports.lidar[rsu_id] = (int(bound["msop"]), int(bound["difop"]))
        self._write()
        world_at = f"tcp/127.0.0.1:{self.ports.world}"
        for rsu in self.dep.rsus:  # an RSU is READY once its LiDAR's packets come in
            # a fake LiDAR stands in for a sensor with its own processor: on this host it yields
            # the cores to the daemons under test (it drops revolutions when it lags, never sends
            # stale ones)
            self.sup.spawn(f"lidar-{rsu.id}", [
                "smdt.demo.lidars", "--config", cfg, "--id", rsu.id, "--world", world_at,
                "--rpm", str(self.o.lidar_rpm)], nice=10)
        self.sup.wait_ready(lidars + edges, READY_S)
        for cav in self.dep.cavs:
            bound = self._ports_of(cav.id, self.run / "runtime" / cav.id, ("metrics",))
            self.ports.metrics[cav.id] = int(bound["metrics"])
        self.say(f"{self._stamp()} {len(lidars)} LiDARs, {', '.join(edges)} ready")

    def _cloud_ready(self) -> None:
        """Called once the cloud's ports are known, before any edge starts (a subclass may put
        something between the edges and the cloud, then `_write`)."""

    def _observe(self) -> None:
        # The harness watches as the cloud would (its certificate reads the whole site).
        self.session = open_session(ZenohConfig(mode="client", connect=list(
            self.dep.transport.edge.connect)), device_settings(self.dep, CLOUD_ID))
        site = self.dep.site
        self._subs: list[zenoh.Subscriber] = [
            subscribe(self.session, keys.dt_events(site), Event, self._on_event),
            subscribe(self.session, keys.all_of(site, "rsu", "health"), Health,
                      lambda _k, h: self.health.append(h)),
        ]

    def play(self) -> dict[str, Any]:
        """Begin the case, wait for its end, collect; the processes still run."""
        self.begun_at = time.time()
        self.sup.send("world", "begin")
        self.say(f"{self._stamp()} case {self.spec.number} begins: {self.spec.title}")
        if not self.done.wait(self.spec.timeout_s + 30.0):
            raise DemoError(f"case {self.spec.number}: the world never finished:\n"
                            f"{self.sup.children['world'].tail()}")
        return collect(self)

    def stop(self) -> dict[str, int | None]:
        names = list(self.sup.children)
        self.cpu = {n: c.cpu_s() for n, c in self.sup.children.items()}
        order = ([c.id for c in self.dep.cavs] + [r.id for r in self.dep.rsus],
                 ["world"] + [n for n in names if n.startswith(("radios-", "lidar-"))],
                 ["cloud"])
        codes: dict[str, int | None] = {}
        for group in order:
            codes.update(self.sup.stop([n for n in group if n in self.sup.children]))
        return codes

    def close(self) -> None:
        for sub in getattr(self, "_subs", []):
            sub.undeclare()
        if hasattr(self, "session"):
            self.session.close()
        self.sup.close()
        self._sockets.cleanup()


def failed_case(spec: CaseSpec, err: BaseException, wall_s: float,
                logs: dict[str, str]) -> dict[str, Any]:
    """The result of a case that could not run to its end: one failed check saying why, with
    the end of every log; the report still has a row for it."""
    check = "the case ran to its end"
    lines = [f"{name}.log: {line}" for name, text in logs.items()
             for line in text.splitlines()[-6:]]
    return {"case": spec.number, "title": spec.title, "event": None, "events": [],
            "detected_by": [], "route_given": None, "route_given_edges": [], "routes_given": [],
            "driven_route": None, "driven_edges": [], "pdr": {},
            "expected": {"kind": spec.expected_kind, "element": spec.expected_element,
                         "source": spec.expected_source, "route": spec.expected_route},
            "checks": {check: False}, "pass": False,
            "why": {check: {"why": f"{type(err).__name__}: {err}", "log": lines}},
            "error": str(err), "latency": {}, "latency_lifetime": {}, "timings": {},
            "request": None, "t_rsu_ms": [], "t_rsu_max_ms": [], "wall_s": round(wall_s, 2),
            "startup_s": round(wall_s, 2), "cpu_s": {}}


def run_case(spec: CaseSpec, run: Path, options: RunOptions, progress: Progress
             ) -> dict[str, Any]:
    """Run one case on its own processes; the collected result with exit codes and timing. A
    case that cannot run to its end (a part that does not start, a world that never finishes)
    is a failed result saying why, not an exception."""
    t0 = time.monotonic()
    try:
        case = CaseRun(spec, run, options, progress)
    except Exception as err:  # whatever stops a case is reported as its failure
        return failed_case(spec, err, time.monotonic() - t0, {})
    try:
        result = _run(case, t0)
    except Exception as err:
        progress(f"{case._stamp()} case {spec.number} failed: {err}")
        logs = {name: child.tail(6) for name, child in case.sup.children.items()}
        result = failed_case(spec, err, time.monotonic() - t0, logs)
    finally:
        case.close()
    if options.view_port is not None and case.ports.http:
        result["view_port"] = case.ports.http  # as the cloud bound it: the next case's
    return result


def _run(case: CaseRun, t0: float) -> dict[str, Any]:
    daemons = [r.id for r in case.dep.rsus] + [c.id for c in case.dep.cavs]
    case.start()
    started = time.monotonic() - t0
    result = case.play()
    result["exit_codes"] = case.stop()
    result["checks"]["every process exited 0 on SIGTERM"] = all(
        code == 0 for code in result["exit_codes"].values())
    result["pass"] = all(result["checks"].values())
    result["why"] = explain(result, case)
    result["startup_s"] = round(started, 2)
    result["cpu_s"] = case.cpu
    result["wall_s"] = round(time.monotonic() - t0, 2)
    result["ready_after_s"] = {n: c.ready_after_s for n, c in case.sup.children.items()}
    result["watchdog_pings"] = {n: c.count("WATCHDOG") for n, c in case.sup.children.items()
                                if n in ("cloud", *daemons)}
    return result
