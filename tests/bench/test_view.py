"""`smdt bench view` runs and reports every figure beside its empty-DT baseline (the figures
themselves are not checked here)."""

from __future__ import annotations

import json
import shutil

import pytest

from smdt.bench import view


def test_reports_build_size_and_draw_beside_the_empty_dt(
        capsys: pytest.CaptureFixture[str]) -> None:
    browser = shutil.which("chromium") is not None
    argv = ["--objects", "200", "--reps", "3", "--json", *([] if browser else ["--no-browser"])]
    assert view.main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["objects"] == 200  # every object published is in the frame
    for name in ("snapshot_ms", "frame_build_ms", "frame_bytes", *(["draw_ms"] if browser
                                                                   else [])):
        assert out[name] >= 0
        assert f"{name}_empty" in out
    assert out["frame_bytes"] > out["frame_bytes_empty"]
