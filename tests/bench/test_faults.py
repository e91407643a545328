"""`smdt bench faults`: each fault on one field of real processes (the demo's daemons on loopback,
both CAVs driving laps), shared by the tests of this module in the bench's order; they assert
what must hold (recovered, nothing lost, no duplicate in the DT, routes kept), never a time.
The ledger, the route checks and the unit's RestartSec are tested on their own first."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from smdt.bench.faults import (
    FAULTS,
    Bench,
    Durations,
    Ledger,
    Seen,
    cloud_figures,
    fault_field,
    restart_sec,
    routes_kept,
    version_conflicts,
)
from smdt.cloud.monitoring.seq_journal import SeqJournal
from smdt.cloud.monitoring.seq_stats import IngestStats
from smdt.demo.run import RunOptions

# short faults: the properties are the bench's, the minute of flapping is the bench's alone
SHORT = Durations(settle_s=3.0, flap_s=12.0, flap_period_s=2.0, loss_s=10.0, skew_s=4.0)


def test_the_ledger_counts_lost_seqs_and_what_a_restarted_cloud_took_twice():
    led = Ledger()
    for seq in (0, 1, 2, 4):  # 3 never came
        led.arrive("cav/state", "cav-1", seq, 100.0 + seq)
    led.arrive("cav/state", "cav-1", 2, 102.0)  # a resend in the same cloud lifetime: dropped
    assert led.totals()["lost"] == 1
    assert led.totals()["resent"] == 1
    assert led.totals()["twice_without_memory"] == 0
    led.cloud_restarted()
    led.arrive("cav/state", "cav-1", 4, 104.0)  # a cloud without memory would take it again
    led.arrive("cav/state", "cav-1", 5, 105.0)
    assert led.totals()["twice_without_memory"] == 1
    led.arrive("cav/state", "cav-1", 3, 103.0)  # late, not lost
    assert led.totals()["lost"] == 0
    assert led.totals()["lost_cav"] == 0


def test_an_rsu_that_restarts_starts_its_seqs_over_without_a_loss():
    led = Ledger()
    for seq in range(5):
        led.arrive("rsu/objects", "rsu-2", seq, 10.0 + seq)
    for seq in range(3):
        led.arrive("rsu/objects", "rsu-2", seq, 30.0 + seq)
    assert led.totals()["lost"] == 0
    assert led.restarts("rsu/objects", "rsu-2") == 1


def test_the_clouds_own_seq_record_gives_lost_and_twice_taken(tmp_path: Path):
    stats, journal = IngestStats(), SeqJournal(tmp_path / "ingest.sqlite")
    for seq in (0, 1, 2, 4):  # 3 missing
        stats.accept("cav/state", "cav-1", seq, 100.0 + seq, 105.0)
    for seq in (0, 2):  # 1 missing
        stats.accept("rsu/objects", "rsu-1", seq, 100.0 + seq, 105.0)
    journal.save(stats)
    assert cloud_figures(tmp_path / "ingest.sqlite") == {
        "lost": 2, "lost_rsu": 1, "lost_cav": 1, "dt_duplicates": 0}
    stats.stream("cav/state", "cav-1").messages += 1  # a cloud that took one seq twice
    journal.save(stats)
    assert cloud_figures(tmp_path / "ingest.sqlite")["dt_duplicates"] == 1
    assert cloud_figures(tmp_path / "none.sqlite")["lost"] == 0


def test_a_route_is_kept_while_every_state_names_it_and_no_version_goes_back():
    ok = [Seen(1, 1, "autonomous", "wimax", "r1", 1), Seen(2, 2, "standalone", "", "r1", 1),
          Seen(3, 4, "autonomous", "wifi", "r1", 2),
          Seen(4, 3, "autonomous", "wifi", "r1", 1),  # flushed late: older in the CAV's order
          Seen(5, 4, "autonomous", "wifi", "r1", 2)]  # resent
    back = [Seen(1, 1, "autonomous", "wimax", "r1", 2), Seen(2, 2, "autonomous", "wimax", "r1", 1)]
    lost = [Seen(1, 1, "autonomous", "wimax", "", 0)]
    assert routes_kept({"a": ok, "b": back, "c": lost, "d": []}) == 1


def test_a_version_handed_out_twice_with_other_links_is_a_conflict():
    before = {"cav-1": [{"route_id": "r", "version": 1, "links": ["A2B"]}]}
    same = {"cav-1": [{"route_id": "r", "version": 1, "links": ["A2B"]},
                      {"route_id": "r", "version": 2, "links": ["A2D"]}]}
    other = {"cav-1": [{"route_id": "r", "version": 1, "links": ["A2D"]}]}
    assert version_conflicts(before, same) == 0
    assert version_conflicts(before, other) == 1


def test_the_restart_delay_is_the_units(tmp_path: Path):
    assert restart_sec() > 0
    unit = tmp_path / "x.service"
    unit.write_text("[Service]\nRestart=on-failure\nRestartSec=7\n")
    assert restart_sec(unit) == 7.0
    unit.write_text("[Service]\nRestart=on-failure\n")
    assert restart_sec(unit) == 0.1  # systemd's default


def test_the_bench_is_wired_into_the_cli():
    done = subprocess.run([sys.executable, "-m", "smdt.cli", "bench", "faults", "--help"],
                          check=False, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    assert "--json" in done.stdout


# -- each fault with real processes, on one field ------------------------------------------


@pytest.fixture(scope="module")
def bench(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Bench]:
    run = tmp_path_factory.mktemp("faults")
    with fault_field(run, print, RunOptions(lidar_rpm=300)) as f:
        yield Bench(f, SHORT, print)


def _run(bench: Bench, name: str) -> dict[str, Any]:
    row = FAULTS[name](bench)
    assert "error" not in row, row
    assert row["lost_cav"] == 0, row  # a CAV queues what it could not send
    assert row["dt_duplicates"] == 0, row
    assert row["routes_kept"] == row["cavs"] == 2, row
    return row


@pytest.mark.timeout(900)
def test_the_cloud_killed_and_restarted_comes_back_whole_with_versions_going_on(bench: Bench):
    row = _run(bench, "cloud_kill")
    assert row["version_conflicts"] == 0
    assert row["versions_continue"]
    for cav, after in row["standalone_after_s"].items():
        # standalone only once the outage outlasted the configured time, counted from the
        # CAV's last link up: on a busy host a link may already have been failing its probes
        # when the cloud died (once in CI: 0.93 s after the kill, 1.0 s configured)
        slack = max(link.probe_timeout_s for link in bench.f.dep.cav(cav).links)
        assert after is None or after >= row["standalone_configured_s"][cav] - slack


@pytest.mark.timeout(300)
def test_an_rsu_killed_and_restarted_leaves_the_dt_then_returns(bench: Bench):
    row = _run(bench, "rsu_restart")
    assert row["lost_rsu"] == 0
    assert row["expired_in_dt"]
    assert row["back_in_dt"]
    assert row["health_restarts"] >= 1  # the cloud's counters show the gap


@pytest.mark.timeout(300)
def test_the_router_restarted_is_the_cloud_restarted(bench: Bench):
    row = _run(bench, "router_restart")
    assert row["version_conflicts"] == 0
    assert row["versions_continue"]


@pytest.mark.timeout(300)
def test_a_flapping_link_does_not_oscillate_beyond_its_hysteresis(bench: Bench):
    row = _run(bench, "link_flap")
    assert row["lost"] == 0
    assert row["returns_to_link"] <= row["flaps"]  # back at most once per flap
    assert row["back_on_first_link"]


@pytest.mark.timeout(300)
def test_loss_and_reordering_on_every_link_lose_nothing(bench: Bench):
    row = _run(bench, "loss_reorder")
    assert row["lost"] == 0
    assert row["held_chunks"] > 0  # the wire did hold segments back


@pytest.mark.timeout(300)
def test_an_edge_whose_clock_is_ahead_stays_in_the_dt(bench: Bench):
    row = _run(bench, "clock_skew")
    assert row["lost"] == 0
    assert row["in_dt"]
    assert row["still_whole"]

