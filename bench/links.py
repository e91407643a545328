"""`smdt bench links [--json]`: Multi-RAT switching, standalone, loss, resync and T_svc, measured
with the real `smdt cloud` and `smdt cav` processes and three fault-injecting radios on loopback.

Phases, in one run:
1. T_svc: WiMAX-like 20-42 ms one-way delay on every radio (paper Table VII); the vehicle drives
   route #1 at 20 km/h and the CAV asks at S_thre before each junction; each round's T_svc
   (trigger -> route loaded, plus T_local) beside the 911 ms budget (S_thre / v_free).
2. Switch: the active radio is blackholed; time until CavState arrives over the next link.
3. Standalone: every radio blackholed; time until the vehicle's ECU gets SMDT_MODE_CMD
   standalone=1. Then all restored; resync = restore -> every queued message delivered, live
   state flowing and the route fetched again.
Loss and duplicates count every CavState (and, with --objects, ObjectList) seq at a subscriber
on the cloud's router over the whole run; the baseline beside them is what the uplink had to
send again (lost without the in-flight accounting). Timings on a shared 2-core machine are
noisy: keep runs short and repeat them.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from smdt.config import s_thre, service_budget_s
from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import RigOptions

V_FREE = 20 / 3.6
WIMAX_DELAY_MS = (20.0, 42.0)
PAPER_T_SVC_MAX_MS = 810.59
MWAN3 = {"interval_s": 10.0, "timeout_s": 4.0, "down": 5}


def _svc_rounds(rig: CavRig) -> list[dict[str, Any]]:
    return [line["timing"] for line in rig.log_lines("cav", '"timing"')
            if line["timing"]["reason"] == "s_thre" and line["timing"]["outcome"] == "applied"]


def _phase_t_svc(rig: CavRig, rounds: int, timeout_s: float) -> list[dict[str, Any]]:
    for radio in rig.radios.values():
        radio.set(delay_ms=WIMAX_DELAY_MS)
    with rig.lines_changed:
        rig.lines_changed.wait_for(lambda: len(_svc_rounds(rig)) >= rounds, timeout_s)
    for radio in rig.radios.values():
        radio.set(delay_ms=(0.0, 0.0))
    return _svc_rounds(rig)


def _steady(rig: CavRig) -> None:
    ok = rig.observer.wait(lambda o: bool(o.states) and o.states[-1].active_link == "wimax"
                           and o.states[-1].mode == "autonomous", 20)
    if not ok:
        raise RuntimeError("the CAV never settled on wimax")


def _phase_switch(rig: CavRig, trials: int) -> list[float]:
    times = []
    for _ in range(trials):
        _steady(rig)
        rig.radios["wimax"].cut("blackhole")
        cut = rig.radios["wimax"].cut_at or time.time()
        if not rig.observer.wait(lambda o: o.states[-1].active_link == "wifi", 10):
            raise RuntimeError("no switch to wifi")
        times.append(next(a.received for a in rig.observer.states
                          if a.active_link == "wifi" and a.received >= cut) - cut)
        rig.radios["wimax"].restore()
    return times


def _phase_standalone(rig: CavRig) -> tuple[float, float]:
    _steady(rig)
    for radio in rig.radios.values():
        radio.cut("blackhole")
    cut = time.time()
    n = len(rig.ecu_modes)
    if not rig.wait_ecu(lambda m: any(e["standalone"] for e in m[n:]), 15):
        raise RuntimeError("the ECU was never told standalone")
    standalone_s = time.time() - cut
    rig.wait_ecu(lambda m: len(m) >= n + 20, 5)  # two more seconds of queued traffic
    before = len(rig.lines["cav"])
    for radio in rig.radios.values():
        radio.restore()
    restored = time.time()
    if not rig.observer.wait(lambda o: o.states[-1].stamp > restored
                             and o.states[-1].mode == "autonomous", 15):
        raise RuntimeError("no live state after the restore")
    live = next(a.received for a in rig.observer.states
                if a.stamp > restored and a.mode == "autonomous")
    rig.wait_log("cav", "resynchronised in", 10)
    done = [json.loads(x)["ts"] for x in rig.lines["cav"][before:] if "resynchronised in" in x]
    return standalone_s, max(live, done[0] if done else live) - restored


def _loss(arrivals: list[int], first: int) -> dict[str, int]:
    seen: set[int] = set()
    dup = late = 0
    top = -1
    for s in arrivals:
        if s < first:
            continue
        if s in seen:
            dup += 1
            continue
        if s < top:
            late += 1
        seen.add(s)
        top = max(top, s)
    lost = (top - first + 1 - len(seen)) if seen else 0
    return {"lost": lost, "duplicates": dup, "out_of_order": late, "messages": len(seen)}


def measure(workdir: Path, *, trials: int, svc_rounds: int, load_delay_ms: float,
            objects: bool = False, probe_interval_s: float = 0.1,
            probe_timeout_s: float = 0.3) -> dict[str, Any]:
    opts = RigOptions(speed_mps=V_FREE, start_s=0.0, objects=objects,
                      load_delay_s=load_delay_ms / 1e3, probe_interval_s=probe_interval_s,
                      probe_timeout_s=probe_timeout_s)
    rig = CavRig(workdir, opts)
    try:
        rig.start()
        _steady(rig)
        first_state = rig.observer.states[-1].seq
        if objects:
            rig.observer.wait(lambda o: bool(o.objects), 5)
        first_obj = rig.observer.objects[-1].seq if rig.observer.objects else 0
        svc = _phase_t_svc(rig, svc_rounds, timeout_s=60.0)
        switches = _phase_switch(rig, trials)
        standalone_s, resync_s = _phase_standalone(rig)
        settle = time.time() + 0.5  # a state made after this one follows every earlier one
        rig.observer.wait(lambda o: o.states[-1].stamp > settle, 5)
        states = _loss([a.seq for a in rig.observer.states], first_state)
        lists = _loss([a.seq for a in rig.observer.objects], first_obj)
        m = rig.metrics()
    except RuntimeError as err:
        raise RuntimeError(f"{err}\n{''.join(rig.lines.get('cav', [])[-25:])}") from err
    finally:
        rig.stop()
    t_svc = [r["t_svc_ms"] for r in svc]
    lk = opts
    return {
        "switch_s": max(switches), "switch_s_mean": statistics.fmean(switches),
        "switch_trials": len(switches),
        "standalone_s": standalone_s, "resync_s": resync_s,
        "lost": states["lost"] + lists["lost"],
        "duplicates": states["duplicates"] + lists["duplicates"],
        "out_of_order": states["out_of_order"] + lists["out_of_order"],
        "messages": states["messages"] + lists["messages"],
        "resent_by_uplink": int(m.get("smdt_cav_uplink_messages{what=resent}", 0)
                                + m.get("smdt_cav_uplink_messages{what=requeued}", 0)),
        "t_svc_max_ms": max(t_svc) if t_svc else None,
        "t_svc_mean_ms": statistics.fmean(t_svc) if t_svc else None,
        "t_svc_rounds": len(t_svc),
        "t_svc_terms_max_ms": {k: max(r[k] for r in svc) for k in (
            "local_ms", "request_ms", "cloud_ms", "comm_ms", "v2c_ms", "download_ms", "exe_ms")}
        if svc
        else {},
        "budget_ms": service_budget_s(V_FREE) * 1e3, "s_thre_m": s_thre(V_FREE),
        "paper_t_svc_max_ms": PAPER_T_SVC_MAX_MS, "v2c_delay_ms": list(WIMAX_DELAY_MS),
        "load_delay_ms": load_delay_ms, "streams": ["cav/state"] + (["cav/objects"] if objects
                                                                     else []),
        "settings": {"probe_interval_s": lk.probe_interval_s, "probe_timeout_s":
                     lk.probe_timeout_s, "down_count": lk.down_count, "up_count": lk.up_count,
                     "standalone_after_s": lk.after_s},
        "mwan3_default_detect_s": MWAN3["timeout_s"] + (MWAN3["down"] - 1) * MWAN3["interval_s"],
    }


def _print(r: dict[str, Any]) -> None:
    s = r["settings"]
    detect = s["probe_timeout_s"] + (s["down_count"] - 1) * s["probe_interval_s"]
    rows = [
        ("switch (cut active radio -> traffic on the next)",
         f"max {r['switch_s']:.3f} s, mean {r['switch_s_mean']:.3f} s over {r['switch_trials']}",
         f"target <= 1 s; detection bound {detect:.2f} s; mwan3 defaults "
         f"{r['mwan3_default_detect_s']:.0f} s"),
        ("standalone (all radios cut -> ECU told)", f"{r['standalone_s']:.3f} s",
         f"after_s {s['standalone_after_s']:g} s + detection {detect:.2f} s; mwan3: none"),
        ("messages lost across the outages", f"{r['lost']} of {r['messages']}",
         f"target 0; without resending in-flight messages: {r['resent_by_uplink']}"),
        ("duplicates at the wire (the cloud drops them by seq)", f"{r['duplicates']}",
         f"out of order: {r['out_of_order']}"),
        ("resync (restore -> queue flushed, route fetched)", f"{r['resync_s']:.3f} s",
         "target <= 2 s"),
        (f"T_svc with {r['v2c_delay_ms'][0]:g}-{r['v2c_delay_ms'][1]:g} ms one-way V2C",
         f"max {r['t_svc_max_ms']:.1f} ms, mean {r['t_svc_mean_ms']:.1f} ms over "
         f"{r['t_svc_rounds']} S_thre rounds" if r["t_svc_rounds"] else "no rounds",
         f"budget {r['budget_ms']:.1f} ms (S_thre {r['s_thre_m']:.2f} m at 20 km/h); paper max "
         f"{r['paper_t_svc_max_ms']:.1f} ms"),
    ]
    for name, value, base in rows:
        print(f"{name:<56} {value:<44} | {base}")
    if r["t_svc_terms_max_ms"]:
        terms = ", ".join(f"{k[:-3]} {v:.1f}" for k, v in r["t_svc_terms_max_ms"].items())
        print(f"{'  T_svc terms, max (ms)':<56} {terms}")
    print(f"(loopback, 2 shared cores; probe {s['probe_interval_s']} s / timeout "
          f"{s['probe_timeout_s']} s, down {s['down_count']}, up {s['up_count']}; "
          f"loader delay {r['load_delay_ms']:g} ms)")


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench links", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--trials", type=int, default=3, help="switch trials (default 3)")
    parser.add_argument("--svc-rounds", type=int, default=3,
                        help="S_thre rounds to time (default 3: junctions A, B, C)")
    parser.add_argument("--load-delay-ms", type=float, default=0.0,
                        help="extra time the fake waypoint_loader takes (paper: ~501 ms)")
    parser.add_argument("--probe-interval-s", type=float, default=0.1)
    parser.add_argument("--probe-timeout-s", type=float, default=0.3)
    parser.add_argument("--objects", action="store_true",
                        help="also send onboard perception (ObjectList) and count its seqs")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="smdt-bench-links-") as tmp:
        try:
            result = measure(Path(tmp), trials=args.trials, svc_rounds=args.svc_rounds,
                             load_delay_ms=args.load_delay_ms, objects=args.objects,
                             probe_interval_s=args.probe_interval_s,
                             probe_timeout_s=args.probe_timeout_s)
        except RuntimeError as err:
            print(f"smdt bench links: {err}", file=sys.stderr)
            return 1
    if args.json:
        print(json.dumps(result))
    else:
        _print(result)
    return 0
