"""`smdt bench links`: its loss accounting and the T_svc terms it reports (the run itself is a
benchmark, not a test: `smdt bench links`)."""

from __future__ import annotations

import math
import subprocess
import sys

from smdt.agents.cav.routing.timing import ServiceTiming
from smdt.bench.links import _loss


def test_loss_counts_gaps_duplicates_and_late_first_arrivals():
    got = _loss([3, 4, 5, 5, 7, 6, 8, 8, 10], first=4)
    assert got == {"lost": 1, "duplicates": 2, "out_of_order": 1, "messages": 6}
    assert _loss([], first=0)["lost"] == 0


def test_t_svc_terms_split_the_round_as_the_paper_does():
    t = ServiceTiming("s_thre", local_ms=6.0, request_ms=250.0, cloud_ms=184.0,
                      download_ms=70.0, validate_ms=2.0, install_ms=3.0, load_ms=501.0,
                      total_ms=830.0, budget_ms=911.3)
    assert t.comm_ms == 136.0  # both round trips on the radio
    assert t.v2c_ms == 34.0  # four one-way legs
    assert t.exe_ms == 506.0
    assert t.t_svc_ms == 836.0
    assert t.within_budget
    d = ServiceTiming("initial").as_dict()
    assert d["distance_m"] is None  # NaN never reaches the JSON logs
    assert math.isinf(ServiceTiming("x").budget_ms)


def test_the_bench_is_wired_into_the_cli():
    done = subprocess.run([sys.executable, "-m", "smdt.cli", "bench", "links", "--help"],
                          check=False, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    assert "--json" in done.stdout
