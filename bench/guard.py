"""`smdt bench guard [--json]`: what invented devices cost the cloud with the ingest guard of
`cloud/node.py`, beside the same arrivals fed past it (the baseline: the cloud before issue
13), in one run; and what signing a RouteReply costs beside encoding it.

The scene is the field deployment (deploy/field.yaml) in-process: `--ghosts` invented CAVs send
a state with a destination, then one engine step plans; `--ids` invented sources each send one
message, then `/metrics` is rendered. Guarded, the arrivals go through the node's zenoh
callbacks; unguarded, straight into the engine, as they did before.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey
from prometheus_client import generate_latest

from smdt.bench.output import print_fields
from smdt.cloud.node import CloudNode
from smdt.cloud.service import CloudService
from smdt.config import TransportConfig, ZenohConfig, load_deployment
from smdt.messages import CavState, ObjectList, Place, RouteReply, encode
from smdt.route_signature import RouteSigner, RouteVerifier, parse_public_key

FIELD = Path(__file__).resolve().parents[1] / "deploy" / "field.yaml"


def _node() -> CloudNode:
    dep = load_deployment(FIELD)
    dep = dep.model_copy(update={"transport": TransportConfig(cloud=ZenohConfig(mode="peer"))})
    return CloudNode(CloudService(dep))


def _ghost(i: int, now: float) -> tuple[str, CavState]:
    return (f"smdt/tokyotech/cav/ghost-{i}/state",
            CavState(src=f"ghost-{i}", seq=0, stamp=now, x=-1.6, y=-15.0 - (i % 20),
                     yaw=1.5708, destination=Place(edge="C2E", pos=30)))


def _planning(ghosts: int, guarded: bool) -> dict[str, float]:
    node = _node()
    try:
        now = time.time()
        on_state, _ = node._on("cav", "state")
        for i in range(ghosts):
            key, msg = _ghost(i, now)
            if guarded:
                on_state(key, msg)
            else:
                node.service.engine.ingest_state(msg, now)
        while not node.inbox.empty():  # what the callbacks queued (nothing, guarded)
            node._apply(node.inbox.get_nowait())
        result = node.service.engine.step(now + 0.1)  # plans every new trip
        return {"planning_ms": result.planning_ms,
                "users": float(len(node.service.engine.nav.store.users))}
    finally:
        node.close()


def _metrics_bytes(ids: int, guarded: bool) -> tuple[int, float]:
    node = _node()
    try:
        on_objects, _ = node._on("rsu", "objects")
        now = time.time()
        for i in range(ids):
            msg = ObjectList(src=f"x{i}", seq=0, stamp=now)
            if guarded:
                on_objects(f"smdt/tokyotech/rsu/x{i}/objects", msg)
            else:
                node.service.engine.ingest.accept("rsu/objects", msg.src, 0, now, now)
        t0 = time.perf_counter()
        size = len(generate_latest(node.service.metrics.registry))
        return size, (time.perf_counter() - t0) * 1e3
    finally:
        node.close()


def _signing(n: int) -> dict[str, float]:
    signer = RouteSigner(Ed25519PrivateKey.generate())
    verifier = RouteVerifier(parse_public_key(signer.public_text))
    reply = RouteReply(src="cloud", seq=1, stamp=time.time(), cav_id="cav-1", route_id="cav-1-1",
                       version=1, links=[f"L{i}" for i in range(40)],
                       nodes=[f"N{i}" for i in range(41)], sha256="ab" * 32,
                       waypoints_url="http://127.0.0.1:8080/v1/routes/cav-1-1/waypoints.csv")
    t0 = time.perf_counter()
    for _ in range(n):
        encode(reply)
    t1 = time.perf_counter()
    signed = [signer.sign(reply) for _ in range(n)]
    t2 = time.perf_counter()
    assert all(verifier.verify(s) == "" for s in signed)
    t3 = time.perf_counter()
    return {"encode_us": (t1 - t0) / n * 1e6, "sign_us": (t2 - t1) / n * 1e6,
            "verify_us": (t3 - t2) / n * 1e6}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench guard", description=__doc__)
    parser.add_argument("--ghosts", type=int, default=2000, help="invented CAVs with a trip")
    parser.add_argument("--ids", type=int, default=20000, help="invented sources, one message")
    parser.add_argument("--replies", type=int, default=2000, help="replies signed and verified")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if min(args.ghosts, args.ids, args.replies) < 1:
        parser.error("--ghosts, --ids and --replies must be at least 1")
    guarded, unguarded = _planning(args.ghosts, True), _planning(args.ghosts, False)
    size, scrape = _metrics_bytes(args.ids, True)
    base_size, base_scrape = _metrics_bytes(args.ids, False)
    out: dict[str, Any] = {
        "ghosts": args.ghosts,
        "planning_ms": round(guarded["planning_ms"], 2),
        "baseline_planning_ms": round(unguarded["planning_ms"], 2),
        "users": int(guarded["users"]), "baseline_users": int(unguarded["users"]),
        "ids": args.ids,
        "metrics_bytes": size, "baseline_metrics_bytes": base_size,
        "scrape_ms": round(scrape, 2), "baseline_scrape_ms": round(base_scrape, 2),
        **{k: round(v, 1) for k, v in _signing(args.replies).items()},
    }
    print_fields(out, as_json=args.json, width=22)
    return 0
