"""`smdt bench transport`: one-way latency of a 20-object ObjectList through SMDT's pub/sub
(encode, zenoh put, decode and validate on the subscriber) beside a raw zenoh `put` of the same
bytes, in the same run, between two zenoh sessions on loopback TCP; then what TLS costs: an RSU
client publishing to the cloud's router over mutual TLS with the generated access control,
beside the same pair over plain TCP, blocks alternating in one run (certificates from a CA made
for the run in a temporary folder).
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import zenoh

from smdt import keys
from smdt.config import Deployment, ZenohConfig, parse_deployment
from smdt.fakes.rigs.ports import listening_session
from smdt.messages import Label, Object, ObjectList, encode
from smdt.security import pki
from smdt.security.tls import cloud_settings, device_settings
from smdt.transport import Publisher, listen_locators, open_session, subscribe

SITE = "bench"

# The paper's wired I2C link (Table VII), for context in the printout.
PAPER_I2C_MEAN_MS = 1.37
PAPER_I2C_MAX_MS = 1.74


def sample_list(seq: int) -> ObjectList:
    objs = [
        Object(track_id=i, label=Label.CAR if i % 3 else Label.PEDESTRIAN, x=100.0 + i,
               y=-50.0 + 0.5 * i, z=0.8, yaw=0.1 * i, vx=5.0, vy=0.2, length=4.5, width=1.8,
               height=1.5, existence=0.9)
        for i in range(20)
    ]
    return ObjectList(src="rsu-1", seq=seq, stamp=time.time(), sensed_at=time.time(), objects=objs)


class _Probe:
    """Times sends against arrivals: one message in flight at a time."""

    def __init__(self) -> None:
        self.arrived = threading.Event()
        self.t_arrive = 0

    def mark(self) -> None:
        self.t_arrive = time.perf_counter_ns()
        self.arrived.set()

    def one(self, send: Callable[[], None]) -> float:
        self.arrived.clear()
        t0 = time.perf_counter_ns()
        send()
        if not self.arrived.wait(5):
            raise RuntimeError("a message did not arrive within 5 s")
        return (self.t_arrive - t0) / 1e6


def measure(n: int, block: int = 50, warmup: int = 200) -> dict[str, float]:
    a, locator = listening_session("peer")
    b = open_session(ZenohConfig(mode="peer", connect=[locator]))
    try:
        smdt_probe, raw_probe = _Probe(), _Probe()
        subs = [
            subscribe(b, "bench/smdt", ObjectList, lambda _k, _m: smdt_probe.mark()),
            b.declare_subscriber("bench/raw", lambda s: (s.payload.to_bytes(), raw_probe.mark())),
        ]
        smdt_pub: Publisher[ObjectList] = Publisher(a, "bench/smdt")
        raw_pub = a.declare_publisher("bench/raw", express=True)
        deadline = time.monotonic() + 5
        while not (smdt_pub.has_subscribers() and raw_pub.matching_status.matching):
            if time.monotonic() > deadline:
                raise RuntimeError("subscribers did not match within 5 s")
            time.sleep(0.01)
        msgs = [sample_list(i) for i in range(block)]
        raw_bytes = [encode(m) for m in msgs]
        smdt_ms: list[float] = []
        raw_ms: list[float] = []
        done = -warmup
        while done < n:
            # Alternate blocks so both paths see the same machine conditions.
            s = [smdt_probe.one(lambda m=m: smdt_pub.put(m)) for m in msgs]
            r = [raw_probe.one(lambda d=d: raw_pub.put(d)) for d in raw_bytes]
            if done >= 0:
                smdt_ms += s
                raw_ms += r
            done += block
        for sub in subs:
            sub.undeclare()
    finally:
        b.close()
        a.close()
    s_arr, r_arr = np.array(smdt_ms[:n]), np.array(raw_ms[:n])
    result = {
        "messages": n,
        "payload_bytes": len(raw_bytes[0]),
        "smdt_p50_ms": float(np.percentile(s_arr, 50)),
        "smdt_p99_ms": float(np.percentile(s_arr, 99)),
        "smdt_mean_ms": float(s_arr.mean()),
        "smdt_max_ms": float(s_arr.max()),
        "raw_p50_ms": float(np.percentile(r_arr, 50)),
        "raw_p99_ms": float(np.percentile(r_arr, 99)),
        "raw_mean_ms": float(r_arr.mean()),
        "raw_max_ms": float(r_arr.max()),
    }
    result["ratio_p50"] = result["smdt_p50_ms"] / result["raw_p50_ms"]
    result["ratio_p99"] = result["smdt_p99_ms"] / result["raw_p99_ms"]
    return result


def _bench_deployment(folder: Path) -> tuple[Deployment, Deployment]:
    """A one-RSU site, plain and TLS (a CA and the cloud's and rsu-1's certificates); the
    routers listen on port 0 and the clients are pointed at what they bound (`_Pair`)."""
    now = dt.datetime.now(dt.timezone.utc)
    pki.init_folder(folder, now)
    pki.issue_into(folder, pki.CLOUD_ID, ["127.0.0.1"], now)
    pki.issue_into(folder, "rsu-1", [], now)

    def dep(proto: str, security: dict[str, object]) -> Deployment:
        ep = f"{proto}/127.0.0.1:0"
        return parse_deployment({
            "site": SITE, "network": {"net": str(folder / "unused.net.xml")},
            "transport": {"cloud": {"mode": "router", "listen": [ep]},
                          "edge": {"mode": "client", "connect": [ep]}, **security},
            "rsus": [{"id": "rsu-1", "pose": {"x": 0, "y": 0}, "lidar": {"model": "RS80"}}]})

    tls = {"tls": {"ca": str(folder / pki.CA_CERT), "dir": str(folder)}}
    return dep("tcp", {"insecure": True}), dep("tls", tls)


class _Pair:
    """The cloud's router and an RSU client of one deployment, smdt pub/sub between them."""

    def __init__(self, dep: Deployment) -> None:
        self.router = open_session(dep.transport.cloud, cloud_settings(dep))
        bound = listen_locators(self.router, "router")[0]
        edge = dep.transport.edge.model_copy(update={"connect": [bound]})
        self.client = open_session(edge, device_settings(dep, "rsu-1"))
        self.probe = _Probe()
        key = keys.rsu_objects(SITE, "rsu-1")
        self.sub: zenoh.Subscriber = subscribe(self.router, keys.all_of(SITE, "rsu", "objects"),
                                               ObjectList, lambda _k, _m: self.probe.mark())
        self.pub: Publisher[ObjectList] = Publisher(self.client, key)

    def close(self) -> None:
        self.sub.undeclare()
        self.pub.close()
        self.client.close()
        self.router.close()


def measure_tls(n: int, block: int = 50, warmup: int = 200) -> dict[str, float]:
    """p50/p99 of RSU -> cloud router over plain TCP and over mTLS + ACL, in one run."""
    with tempfile.TemporaryDirectory(prefix="smdt-bench-pki-") as tmp:
        plain_dep, tls_dep = _bench_deployment(Path(tmp))
        pairs = {"plain": _Pair(plain_dep)}
        try:
            pairs["tls"] = _Pair(tls_dep)
            deadline = time.monotonic() + 10
            while not all(p.pub.has_subscribers() for p in pairs.values()):
                if time.monotonic() > deadline:
                    raise RuntimeError("the routers' subscribers did not match within 10 s")
                time.sleep(0.01)
            msgs = [sample_list(i) for i in range(block)]
            ms: dict[str, list[float]] = {name: [] for name in pairs}
            done = -warmup
            while done < n:
                for name, pair in pairs.items():  # alternate blocks: same machine conditions
                    got = [pair.probe.one(lambda m=m, p=pair: p.pub.put(m)) for m in msgs]
                    if done >= 0:
                        ms[name] += got
                done += block
        finally:
            for pair in pairs.values():
                pair.close()
    out: dict[str, float] = {"messages": n}
    for name, values in ms.items():
        arr = np.array(values[:n])
        out[f"{name}_p50_ms"] = float(np.percentile(arr, 50))
        out[f"{name}_p99_ms"] = float(np.percentile(arr, 99))
        out[f"{name}_mean_ms"] = float(arr.mean())
    out["tls_cost_p50_ms"] = out["tls_p50_ms"] - out["plain_p50_ms"]
    out["tls_cost_p99_ms"] = out["tls_p99_ms"] - out["plain_p99_ms"]
    return out


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench transport", description=__doc__)
    parser.add_argument("--messages", type=int, default=2000, help="messages per path")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    result = measure(args.messages)
    tls = measure_tls(args.messages)
    if args.json:
        print(json.dumps({**result, "tls": tls}, indent=2))
        return 0
    print(f"ObjectList of 20 objects ({result['payload_bytes']} bytes), "
          f"{args.messages} messages per path, loopback TCP, one in flight")
    print(f"{'path':<28}{'p50 ms':>9}{'p99 ms':>9}{'mean ms':>9}{'max ms':>9}")
    for name, key in (("smdt pub/sub (validated)", "smdt"), ("raw zenoh put", "raw")):
        print(f"{name:<28}{result[f'{key}_p50_ms']:>9.3f}{result[f'{key}_p99_ms']:>9.3f}"
              f"{result[f'{key}_mean_ms']:>9.3f}{result[f'{key}_max_ms']:>9.3f}")
    print(f"ratio smdt/raw: p50 {result['ratio_p50']:.2f}x, p99 {result['ratio_p99']:.2f}x "
          f"(goal: p99 within 2x); paper's wired I2C: mean {PAPER_I2C_MEAN_MS} ms, "
          f"max {PAPER_I2C_MAX_MS} ms")
    print(f"\nRSU client -> cloud router (access control on with TLS), {args.messages} messages "
          "per path, blocks alternating")
    print(f"{'path':<28}{'p50 ms':>9}{'p99 ms':>9}{'mean ms':>9}")
    for name, key in (("plain TCP (insecure)", "plain"), ("mutual TLS + ACL", "tls")):
        print(f"{name:<28}{tls[f'{key}_p50_ms']:>9.3f}{tls[f'{key}_p99_ms']:>9.3f}"
              f"{tls[f'{key}_mean_ms']:>9.3f}")
    print(f"TLS costs p50 {tls['tls_cost_p50_ms']:+.3f} ms, p99 {tls['tls_cost_p99_ms']:+.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
