"""`smdt bench transport`: one-way latency of a 20-object ObjectList through SMDT's pub/sub
(encode, zenoh put, decode and validate on the subscriber) beside a raw zenoh `put` of the same
bytes, in the same run, between two zenoh sessions on loopback TCP.
"""

from __future__ import annotations

import argparse
import json
import sys
import threading
import time
from collections.abc import Callable, Sequence

import numpy as np

from smdt.config import ZenohConfig
from smdt.fakes.rigs.ports import listening_session
from smdt.messages import Label, Object, ObjectList, encode
from smdt.transport import Publisher, open_session, subscribe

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


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench transport", description=__doc__)
    parser.add_argument("--messages", type=int, default=2000, help="messages per path")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    result = measure(args.messages)
    if args.json:
        print(json.dumps(result, indent=2))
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
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
