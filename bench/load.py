"""`smdt bench load [--json]`: how many RSUs one real `smdt cloud` takes in.

Simulated RSUs publish 20-object ObjectLists at 10 Hz over real zenoh (a few publisher
processes, each one session publishing for many RSU ids on their own keys, paced by absolute
deadlines) into one `smdt cloud` process whose deployment lists them all. As in a city, each
RSU stands at its own junction (a 32-wide grid, GRID_M apart) and sees its own 20 vehicles round
its pole (no two within the fusion gate): a scene where every RSU reported the same 20 cars
would make fusion pair every RSU's copy with every other's, which no city does (an earlier
version did, and one engine step at 500 RSUs never ended). The load steps up
(default 3 -> 100 -> 250 -> 500 -> 1,000 RSUs; 3 is the paper's field, the baseline row); for
each step, after a warm-up: the objects per second taken into the DT, the DT age p50/p99 (an
object list's stamp -> taken into the DT, the cloud's `dt_age` term), the cloud's CPU share and
RSS, and what its ingest queue shed. A step is *held* when nothing was shed and the DT age p99
is under 100 ms; `max_rsus_held` is the largest such step. `--soak-s S` then runs the highest
held step for S seconds and reports the cloud's RSS growth after warm-up (the issue's figure is
a 10-minute soak, under 10 %). The load average is printed beside the figures: on a busy host
they measure the host.

The transport is the field's: mutual TLS with the access control generated for all N RSUs
(a CA made for the run in its folder; `--insecure` runs plain TCP/HTTP for a comparison, with a
warning). A publisher process is one TLS session standing for many RSUs, as a site router
meshing into the cloud would be, so it holds the cloud's certificate (the site's keys); each
RSU's own rules are what tests/cloud/test_node_tls.py exercises.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import requests
import yaml
from prometheus_client.parser import text_string_to_metric_families

from smdt import keys
from smdt.bench.output import print_fields
from smdt.bound_ports import port_of
from smdt.config import ZenohConfig, load_deployment
from smdt.fakes.rigs.ports import runtime_env, wait_ports
from smdt.messages import Label, Object, ObjectList, encode
from smdt.security import pki
from smdt.security.tls import device_settings, http_verify
from smdt.transport import open_session

FIELD = Path(__file__).resolve().parents[1] / "deploy" / "field.yaml"
OBJECTS = 20
RATE_HZ = 10.0
HELD_P99_MS = 100.0
GRID_COLS, GRID_M = 32, 120.0
# the vehicles round a pole: 5 x 4 slots 8 m apart, well outside the 2 m fusion gate
SLOTS = [(-16.0 + 8.0 * (k % 5), -12.0 + 8.0 * (k // 5)) for k in range(OBJECTS)]


def pole(i: int) -> tuple[float, float]:
    """Where RSU number i stands."""
    return (i % GRID_COLS) * GRID_M, (i // GRID_COLS) * GRID_M
# a cloud that answers its operator this late is itself a finding; the bench still reports
SCRAPE_TIMEOUT_S = 60.0


def deployment(rsus: int, ports: dict[str, int], folder: Path, *, tls: bool = True) -> Path:
    """The field's deployment with RSUs rsu-0000.. cloned from the field's first one; with
    `tls`, a CA and the cloud's certificate in folder/pki."""
    dep = yaml.safe_load(FIELD.read_text())
    proto = dep["rsus"][0]
    dep["rsus"] = [{**proto, "id": f"rsu-{i:04d}",
                    "pose": {**proto["pose"], "x": pole(i)[0], "y": pole(i)[1]},
                    "lidar": {**proto["lidar"], "msop_port": 10_000 + 2 * i,
                              "difop_port": 10_001 + 2 * i}} for i in range(rsus)]
    dep["network"]["net"] = str((FIELD.parent / dep["network"]["net"]).resolve())
    for cav in dep["cavs"]:
        cav["can"]["dbc"] = str((FIELD.parent / cav["can"]["dbc"]).resolve())
        cav["standalone"]["queue_dir"] = str(folder / cav["id"])
        if cav["autoware"]["flavour"] == "ai":
            cav["autoware"]["waypoint_dir"] = str(folder / cav["id"] / "wp")
    router = f"{'tls' if tls else 'tcp'}/127.0.0.1:{ports['zenoh']}"
    dep["transport"] = {"cloud": {"mode": "router", "listen": [router]},
                        "edge": {"mode": "client", "connect": [router]}}
    if tls:
        now = dt.datetime.now(dt.timezone.utc)
        if not (folder / "pki" / pki.CA_CERT).is_file():  # written once, kept on a rewrite
            pki.init_folder(folder / "pki", now)
            pki.issue_into(folder / "pki", pki.CLOUD_ID, ["127.0.0.1"], now)
        dep["transport"]["tls"] = {"ca": str(folder / "pki" / pki.CA_CERT),
                                   "dir": str(folder / "pki")}
        for link in (link for cav in dep["cavs"] for link in cav["links"]):  # no CAV runs
            link["zenoh"] = link["zenoh"].replace("tcp/", "tls/", 1)
            link["http"] = link["http"].replace("http://", "https://", 1)
    else:
        dep["transport"]["insecure"] = True
    dep["cloud"]["http"] = {**dep["cloud"].get("http", {}), "host": "127.0.0.1",
                            "port": ports["http"]}
    path = folder / "load.yaml"
    path.write_text(yaml.safe_dump(dep))
    return path


def publisher(config: str, site: str, ids: list[str], active: Any, stop: Any) -> None:
    """One process: one zenoh session (the cloud's certificate with TLS), ObjectLists for the
    first `active.value` of IDS (each "rsu-NNNN" round its own pole)."""
    dep = load_deployment(Path(config))
    session = open_session(ZenohConfig(mode="client", connect=list(dep.transport.edge.connect)),
                           device_settings(dep, pki.CLOUD_ID))
    pubs = [session.declare_publisher(keys.rsu_objects(site, rsu)) for rsu in ids]
    seq = [0] * len(ids)
    poles = [pole(int(rsu.rsplit("-", 1)[1])) for rsu in ids]
    period = 1.0 / RATE_HZ
    next_at = time.monotonic()
    try:
        while not stop.is_set():
            now = time.time()
            for i in range(min(active.value, len(ids))):
                px, py = poles[i]
                objs = [Object(track_id=k, label=Label.CAR, x=px + dx, y=py + dy, vx=3.0,
                               length=4.5, width=1.8) for k, (dx, dy) in enumerate(SLOTS)]
                pubs[i].put(encode(ObjectList(src=ids[i], seq=seq[i], stamp=now,
                                              sensed_at=now, objects=objs)))
                seq[i] += 1
            next_at += period
            delay = next_at - time.monotonic()
            if delay > 0:
                stop.wait(delay)
            else:
                next_at = time.monotonic()  # behind: skip, never burst to catch up
    finally:
        for p in pubs:
            p.undeclare()
        session.close()


def _proc(pid: int) -> tuple[float, float]:
    """(CPU seconds, RSS MB) of a process, from /proc."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    rss = next(int(line.split()[1]) for line in Path(f"/proc/{pid}/status").read_text()
               .splitlines() if line.startswith("VmRSS:")) / 1024
    return cpu, rss


def _metrics(base: str, token: str, verify: str | bool) -> dict[str, float]:
    text = requests.get(f"{base}/metrics", timeout=SCRAPE_TIMEOUT_S, verify=verify,
                        headers={"Authorization": f"Bearer {token}"}).text
    out = {"messages": 0.0, "shed": 0.0, "pdr_min": 1.0}
    for family in text_string_to_metric_families(text):
        for sample in family.samples:
            if sample.name == "smdt_source_pdr":  # each sender over the run so far
                out["pdr_min"] = min(out["pdr_min"], sample.value)
            if (sample.name == "smdt_ingest_messages_total"
                    and sample.labels.get("topic") == "rsu/objects"):
                out["messages"] += sample.value
            elif sample.name == "smdt_ingest_shed_total":
                out["shed"] += sample.value
    return out


def _step(base: str, token: str, verify: str | bool, pid: int, rsus: int, *, warmup_s: float,
          measure_s: float) -> dict[str, Any]:
    time.sleep(warmup_s)  # the publishers ramp to the new count; the cloud settles
    m0, (cpu0, _), t0 = _metrics(base, token, verify), _proc(pid), time.time()
    time.sleep(measure_s)
    m1, (cpu1, rss), t1 = _metrics(base, token, verify), _proc(pid), time.time()
    window = requests.get(f"{base}/v1/latency", params={"since": t0}, verify=verify,
                          timeout=SCRAPE_TIMEOUT_S,
                          headers={"Authorization": f"Bearer {token}"}).json()
    age = window.get("dt_age", {})
    return {"rsus": rsus,
            "objects_per_s": round((m1["messages"] - m0["messages"]) * OBJECTS / (t1 - t0)),
            "dt_age_p50_ms": round(age.get("p50_ms", float("nan")), 1),
            "dt_age_p99_ms": round(age.get("p99_ms", float("nan")), 1),
            "cloud_cpu": round((cpu1 - cpu0) / (t1 - t0), 2),
            "cloud_rss_mb": round(rss, 1), "shed": int(m1["shed"] - m0["shed"]),
            "pdr_min": round(m1["pdr_min"], 5),
            "load_avg": round(os.getloadavg()[0], 1)}


def run(steps: list[int], *, warmup_s: float, measure_s: float, soak_s: float,
        publishers: int, quiet: bool, tls: bool = True) -> dict[str, Any]:
    top = max(steps)
    with tempfile.TemporaryDirectory(prefix="smdt-load-") as tmp:
        # port 0: the cloud binds and reports what it got (ports.json in its runtime folder)
        config = deployment(top, {"zenoh": 0, "http": 0}, Path(tmp), tls=tls)
        dep = yaml.safe_load(config.read_text())
        token = dep["cloud"]["http"]["readers"][0]["token"]  # an operator's read token
        runtime = Path(tmp) / "cloud.run"
        cloud = subprocess.Popen([sys.executable, "-m", "smdt.cli", "cloud", "--config",
                                  str(config), "--log-level", "warning"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                 env={**os.environ, **runtime_env(runtime)})
        try:
            bound = wait_ports(runtime, cloud, timeout=120.0, need=("zenoh", "http"))
        except RuntimeError as err:
            cloud.kill()
            raise SystemExit(f"smdt cloud did not start: {err}: "
                             f"{(cloud.stderr.read() if cloud.stderr else '')[-2000:]}") from err
        ports = {"zenoh": port_of(str(bound["zenoh"])), "http": int(bound["http"])}
        deployment(top, ports, Path(tmp), tls=tls)  # the bound ports, for the publishers
        verify = http_verify(load_deployment(config))
        base = f"{'https' if tls else 'http'}://127.0.0.1:{ports['http']}"
        ctx = multiprocessing.get_context("spawn")
        stop, active = ctx.Event(), ctx.Value("i", 0)
        ids = [r["id"] for r in dep["rsus"]]
        procs = [ctx.Process(target=publisher, daemon=True,
                             args=(str(config), dep["site"],
                                   ids[k::publishers], active, stop))
                 for k in range(publishers)]
        try:
            _wait_healthy(base, cloud, verify)
            for p in procs:
                p.start()
            rows = []
            for n in steps:
                active.value = -(-n // publishers)  # each process takes its share of n
                row = _step(base, token, verify, cloud.pid, n, warmup_s=warmup_s,
                            measure_s=measure_s)
                rows.append(row)
                if not quiet:
                    print(json.dumps(row), file=sys.stderr)
            held = [r["rsus"] for r in rows
                    if r["shed"] == 0 and r["dt_age_p99_ms"] < HELD_P99_MS]
            out: dict[str, Any] = {"transport": "mutual TLS + access control" if tls
                                   else "plain TCP/HTTP (insecure)",
                                   "steps": rows, "max_rsus_held": max(held, default=0)}
            if soak_s > 0 and held:
                active.value = -(-max(held) // publishers)
                time.sleep(warmup_s)
                _, rss0 = _proc(cloud.pid)
                time.sleep(soak_s)
                _, rss1 = _proc(cloud.pid)
                out["soak"] = {"rsus": max(held), "seconds": soak_s, "rss_start_mb":
                               round(rss0, 1), "rss_end_mb": round(rss1, 1),
                               "rss_growth_pct": round(100 * (rss1 - rss0) / rss0, 2)}
            return out
        finally:
            stop.set()
            for p in procs:
                p.join(timeout=10)
            cloud.terminate()
            try:
                cloud.wait(timeout=30)
            except subprocess.TimeoutExpired:
                cloud.kill()


def _wait_healthy(base: str, cloud: subprocess.Popen[str], verify: str | bool,
                  timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cloud.poll() is not None:
            raise SystemExit(f"smdt cloud exited {cloud.returncode}: "
                             f"{(cloud.stderr.read() if cloud.stderr else '')[-2000:]}")
        try:
            if requests.get(f"{base}/healthz", timeout=2, verify=verify).ok:
                return
        except requests.RequestException:
            pass
        time.sleep(0.2)
    raise SystemExit("smdt cloud did not answer /healthz")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench load", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", default="3,100,250,500,1000",
                        help="RSU counts, comma-separated (3 = the paper's field, the baseline)")
    parser.add_argument("--warmup-s", type=float, default=3.0)
    parser.add_argument("--measure-s", type=float, default=8.0)
    parser.add_argument("--soak-s", type=float, default=0.0,
                        help="then run the highest held step this long (the issue's: 600)")
    parser.add_argument("--publishers", type=int, default=2, help="publisher processes")
    parser.add_argument("--insecure", action="store_true",
                        help="plain TCP/HTTP without access control (a comparison only)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.insecure:
        print("WARNING: smdt bench load --insecure: the cloud runs WITHOUT TLS or access "
              "control", file=sys.stderr)
    steps = sorted({int(s) for s in args.steps.split(",") if s.strip()})
    if not steps or steps[0] < 1:
        parser.error("--steps needs positive RSU counts")
    out = run(steps, warmup_s=args.warmup_s, measure_s=args.measure_s, soak_s=args.soak_s,
              publishers=args.publishers, quiet=args.json, tls=not args.insecure)
    if args.json:
        print(json.dumps(out))
        return 0
    print(f"{'rsus':>6} {'objects/s':>10} {'age p50':>8} {'age p99':>8} {'cpu':>5} "
          f"{'rss MB':>7} {'shed':>6} {'PDR min':>8} {'load':>5}")
    for r in out["steps"]:
        print(f"{r['rsus']:>6} {r['objects_per_s']:>10} {r['dt_age_p50_ms']:>8} "
              f"{r['dt_age_p99_ms']:>8} {r['cloud_cpu']:>5} {r['cloud_rss_mb']:>7} "
              f"{r['shed']:>6} {r['pdr_min'] * 100:>7.2f}% {r['load_avg']:>5}")
    print_fields({"transport": out["transport"], "max_rsus_held": out["max_rsus_held"],
                  "held means": f"nothing shed and DT age p99 < {HELD_P99_MS:.0f} ms",
                  "PDR": "worst source's smdt_source_pdr over the run (paper: > 95 % "
                         "required; a shed list never reaches the seq count, so it counts as "
                         "not delivered)",
                  **({"soak": out["soak"]} if "soak" in out else {})}, as_json=False, width=13)
    return 0
