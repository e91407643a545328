"""Real network namespaces: the CAV runs in a "vehicle" namespace with three veth links to the
host (one per radio) and a fourth for its Autoware; links go down with `ip link set ... down`.

Skips (saying why) only where namespaces cannot be made; namespaces and links are removed even
when the test fails.
"""

from __future__ import annotations

import os
import random
import shutil
import subprocess
import time

import pytest

from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import LINKS, RigOptions

pytestmark = pytest.mark.timeout(150)


def ip(*args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ip", *args], capture_output=True, text=True, check=check)


class Vehicle:
    """netns `smdt-veh-<n>`: veth i joins host 10.<n>.<i>.1 to vehicle 10.<n>.<i>.2."""

    def __init__(self) -> None:
        self.n = random.randint(100, 199)
        self.ns = f"smdt-veh-{self.n}-{os.getpid() % 1000}"
        self.host_ends: list[str] = []

    def host(self, i: int) -> str:
        return f"10.{self.n}.{i}.1"

    def make(self, links: int) -> None:
        ip("netns", "add", self.ns)
        ip("-n", self.ns, "link", "set", "lo", "up")
        for i in range(links):
            h, v = f"svh{self.n}{i}{os.getpid() % 100}", f"svv{self.n}{i}"
            ip("link", "add", h, "type", "veth", "peer", "name", v)
            self.host_ends.append(h)
            ip("link", "set", v, "netns", self.ns)
            ip("addr", "add", f"{self.host(i)}/30", "dev", h)
            ip("link", "set", h, "up")
            ip("-n", self.ns, "addr", "add", f"10.{self.n}.{i}.2/30", "dev", v)
            ip("-n", self.ns, "link", "set", v, "up")

    def set(self, i: int, state: str) -> None:
        ip("link", "set", self.host_ends[i], state)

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
        v.make(len(LINKS) + 1)
    except subprocess.CalledProcessError as err:
        v.remove()
        reason = f"cannot make network namespaces here: {err.stderr.strip() or err}"
        print(reason)
        give_up(reason)
    yield v
    v.remove()
    assert ip("netns", "list").stdout.find(v.ns) < 0


def test_links_taken_down_in_a_vehicle_namespace(vehicle, tmp_path):
    hosts = {name: vehicle.host(i) for i, (name, _) in enumerate(LINKS)}
    opts = RigOptions(can=False, start_s=0.0, speed_mps=1.0, link_hosts=hosts,
                      cloud_host="0.0.0.0", autoware_host=vehicle.host(len(LINKS)),
                      cav_wrapper=("ip", "netns", "exec", vehicle.ns))
    rig = CavRig(tmp_path, opts)
    try:
        rig.start()
        obs = rig.observer
        assert obs.wait(lambda o: bool(o.states) and o.states[-1].active_link == "wimax", 20)
        start = obs.states[-1].seq
        vehicle.set(0, "down")  # the WiMAX interface goes
        cut = time.time()
        assert obs.wait(lambda o: o.states[-1].active_link == "wifi", 10), obs.states[-3:]
        print(f"netns switch wimax -> wifi seen {time.time() - cut:.2f} s after link down")
        vehicle.set(0, "up")
        assert obs.wait(lambda o: o.states[-1].active_link == "wimax", 15)
        for i in range(len(LINKS)):
            vehicle.set(i, "down")
        down = time.time()
        assert rig.wait_log("cav", "standalone: no link up", 10)
        print(f"netns standalone {time.time() - down:.2f} s after all links down")
        for i in range(len(LINKS)):
            vehicle.set(i, "up")
        up = time.time()
        assert obs.wait(lambda o: o.states[-1].stamp > up and o.states[-1].mode == "autonomous",
                        20)
        seqs = {a.seq for a in obs.states if a.seq >= start}
        assert seqs == set(range(start, max(seqs) + 1)), "a state was lost"
        assert any(a.mode == "standalone" for a in obs.states if down < a.stamp < up)
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}
