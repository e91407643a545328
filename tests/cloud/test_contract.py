"""The cloud's HTTP contract tells the truth: schemathesis (`st run --checks all`: every status,
content type, header and body against the OpenAPI document; schema-valid data accepted, invalid
data rejected; requests without or with a wrong token refused) against a real `smdt cloud`
process on loopback must find zero failures.

schemathesis 4's CLI and `schemathesis.toml` (`[auth.openapi.<scheme>]` bearer tokens per
security scheme, `[[operations]]` with `parameters`, including `body.<path>` overrides, and a
per-check `expected-statuses`) are read from the installed package (schemathesis/config/).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

CONFIG = """
[auth.openapi.cav]
bearer = "demo-token-cav-1-robocar"

[auth.openapi.reader]
bearer = "demo-read-token-operator"

# Only cav-1's own path and a position on the field's network reach the planner; every other
# field of the body is generated.
[[operations]]
include-path = "/v1/cavs/{cav_id}/route"
parameters = { cav_id = "cav-1", "body.src" = "cav-1", "body.x" = -1.6, "body.y" = -15.0 }

# A schema-valid request can still name a place the network does not have (an unknown edge id,
# a map position far from every lane): the documented 422 naming the field is the answer.
[operations.checks.positive_data_acceptance]
expected-statuses = ["2xx", "401", "403", "404", "422", "429"]
"""


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_schemathesis_all_checks_find_no_failure(start_cloud, tmp_path: Path) -> None:
    # one fuzzer from one address sends hundreds of requests a second: no rate limit here
    cloud = start_cloud(rate_per_client_hz=100_000, rate_burst=100_000,
                        health_rate_per_client_hz=100_000)
    config = tmp_path / "schemathesis.toml"
    config.write_text(CONFIG)
    st = Path(sys.executable).with_name("st")
    done = subprocess.run(
        [str(st), "--config-file", str(config), "--no-color", "run",
         f"{cloud['http']}/openapi.json", "--checks", "all", "--workers", "1",
         "--max-examples", "40", "--request-timeout", "30"],
        capture_output=True, text=True, timeout=840, cwd=tmp_path, check=False)
    report = done.stdout + done.stderr
    print(report[-3000:])
    assert done.returncode == 0, report[-6000:]
    assert "failure" not in report.split("SUMMARY")[-1].lower(), report[-6000:]
    assert cloud["proc"].poll() is None, "".join(cloud["lines"])
