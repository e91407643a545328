"""Real network namespaces, modelled on a real vehicle: the CAV runs in a "vehicle" namespace
with three radio interfaces, each its own path (its own gateway) to ONE cloud address, and a
fourth interface for its Autoware. Each link is bound to its interface (links.interface), so
cutting the active interface (`ip link set ... down`) moves the traffic to the next, and the
bytes each interface sent prove which one carried it.

Skips (saying why) only where namespaces cannot be made, and never under CI; namespaces and
links are removed even when the test fails.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import subprocess
import time

import pytest

from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import LINKS, RigOptions

pytestmark = pytest.mark.timeout(180)


def ip(*args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ip", *args], capture_output=True, text=True, check=check)


class Vehicle:
    """netns `smdt-veh-<n>`: veth i joins host 10.<n>.<i>.1 to vehicle 10.<n>.<i>.2; the cloud's
    one address 10.<n>.250.1 is reached from the vehicle through every radio's gateway."""

    def __init__(self) -> None:
        self.n = random.randint(100, 199)
        self.ns = f"smdt-veh-{self.n}-{os.getpid() % 1000}"
        self.host_ends: list[str] = []
        self.vehicle_ends: list[str] = []
        self.cloud = f"10.{self.n}.250.1"

    def host(self, i: int) -> str:
        return f"10.{self.n}.{i}.1"

    def make(self, radios: int) -> None:
        ip("netns", "add", self.ns)
        ip("-n", self.ns, "link", "set", "lo", "up")
        for i in range(radios + 1):  # the last one is Autoware's
            h, v = f"svh{self.n}{i}{os.getpid() % 100}", f"svv{self.n}{i}"
            ip("link", "add", h, "type", "veth", "peer", "name", v)
            self.host_ends.append(h)
            self.vehicle_ends.append(v)
            ip("link", "set", v, "netns", self.ns)
            ip("addr", "add", f"{self.host(i)}/30", "dev", h)
            ip("link", "set", h, "up")
            ip("-n", self.ns, "addr", "add", f"10.{self.n}.{i}.2/30", "dev", v)
            ip("-n", self.ns, "link", "set", v, "up")
        ip("addr", "add", f"{self.cloud}/32", "dev", self.host_ends[-1])
        for i in range(radios):  # one route per radio; without binding, all use the first
            ip("-n", self.ns, "route", "add", f"{self.cloud}/32", "via", self.host(i), "dev",
               self.vehicle_ends[i], "metric", str(100 * (i + 1)))

    def set(self, i: int, state: str) -> None:
        ip("link", "set", self.host_ends[i], state)

    def tx_bytes(self) -> list[int]:
        links = json.loads(ip("-n", self.ns, "-s", "-j", "link", "show").stdout)
        sent = {link["ifname"]: link["stats64"]["tx"]["bytes"] for link in links}
        return [sent[v] for v in self.vehicle_ends]

    def remove(self) -> None:
        ip("netns", "del", self.ns, check=False)  # takes the vehicle ends, and so their peers
        for h in self.host_ends:
            ip("link", "del", h, check=False)


@pytest.fixture
def vehicle():
    # CI installs iproute2 and runs as root on a machine where namespaces work: there a missing
    # tool or a refused namespace is a failure, never a silent skip of the multi-radio test
    give_up = pytest.fail if os.environ.get("CI") else pytest.skip
    if shutil.which("ip") is None:
        give_up("no `ip` command (iproute2) on this machine")
    v = Vehicle()
    try:
        v.make(len(LINKS))
    except subprocess.CalledProcessError as err:
        v.remove()
        reason = f"cannot make network namespaces here: {err.stderr.strip() or err}"
        print(reason)
        give_up(reason)
    yield v
    v.remove()
    assert ip("netns", "list").stdout.find(v.ns) < 0


def rates(vehicle: Vehicle, seconds: float) -> list[float]:
    """Bytes per second each interface sent over SECONDS."""
    before = vehicle.tx_bytes()
    time.sleep(seconds)  # a measuring window, not a synchronisation
    return [(b - a) / seconds for a, b in zip(before, vehicle.tx_bytes(), strict=True)]


def test_each_radio_is_its_own_interface_to_one_cloud_address(vehicle, tmp_path):
    hosts = {name: vehicle.cloud for name, _ in LINKS}  # one cloud address for every link
    ifaces = {name: vehicle.vehicle_ends[i] for i, (name, _) in enumerate(LINKS)}
    opts = RigOptions(can=False, start_s=0.0, speed_mps=1.0, link_hosts=hosts,
                      link_interfaces=ifaces, probe_interval_s=0.2, probe_timeout_s=0.5,
                      cloud_host="0.0.0.0", autoware_host=vehicle.host(len(LINKS)),
                      cav_wrapper=("ip", "netns", "exec", vehicle.ns))
    rig = CavRig(tmp_path, opts)
    wimax, wifi, mmwave = range(3)
    try:
        rig.start()
        obs = rig.observer
        assert obs.wait(lambda o: bool(o.states) and o.states[-1].active_link == "wimax", 30)
        start = obs.states[-1].seq
        sent = rates(vehicle, 3.0)
        print(f"tx bytes/s on wimax active: {[round(r) for r in sent[:3]]}")
        # every radio carries its own probes (without binding they would all leave by the
        # first route); the active one carries the states as well
        assert min(sent[:3]) > 0
        assert sent[wimax] > 1.3 * max(sent[wifi], sent[mmwave])
        vehicle.set(wimax, "down")  # the WiMAX interface goes
        cut = time.time()
        assert obs.wait(lambda o: o.states[-1].active_link == "wifi", 20), obs.states[-3:]
        print(f"netns switch wimax -> wifi seen {time.time() - cut:.2f} s after link down")
        sent = rates(vehicle, 3.0)
        print(f"tx bytes/s on wifi active: {[round(r) for r in sent[:3]]}")
        assert sent[wifi] > 1.3 * sent[mmwave]  # the states now leave by the Wi-Fi interface
        vehicle.set(wimax, "up")
        assert obs.wait(lambda o: o.states[-1].active_link == "wimax", 30)
        for i in range(len(LINKS)):
            vehicle.set(i, "down")
        down = time.time()
        assert rig.wait_log("cav", "standalone: no link up", 20)
        print(f"netns standalone {time.time() - down:.2f} s after all links down")
        for i in range(len(LINKS)):
            vehicle.set(i, "up")
        up = time.time()
        assert obs.wait(lambda o: o.states[-1].stamp > up and o.states[-1].mode == "autonomous",
                        30)
        seqs = {a.seq for a in obs.states if a.seq >= start}
        assert seqs == set(range(start, max(seqs) + 1)), "a state was lost"
        assert any(a.mode == "standalone" for a in obs.states if down < a.stamp < up)
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}
