"""`smdt lidar decode|info` run as subprocesses on captures written by the fake unit."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from smdt import cli
from smdt.drivers.robosense import ReturnMode, read_capture, write_angle_csv
from smdt.fakes.lidar.output import TimedPayload, timeline, write_pcap
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar

SCENE = Scene(boxes=(Box(8.0, 1.0, -1.0, 4.4, 1.8, 1.6, 0.2, "car", vx=5.0),), ground_z=-1.8)


def smdt(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "smdt.cli", "lidar", *args],
        capture_output=True, text=True, check=False, timeout=120,
    )  # fmt: skip


@pytest.fixture(scope="module")
def rs32_pcap(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("cap") / "rs32.pcap"
    write_pcap(path, FakeLidar("RS32", SCENE), revolutions=3)
    return path


def test_pcap_reader_splits_ports(rs32_pcap: Path) -> None:
    capture = read_capture(rs32_pcap)
    fake = FakeLidar("RS32", SCENE)
    assert len(capture.msop) == 3 * fake.packets_per_revolution
    assert len(capture.difop) == 1
    assert capture.msop[0].data == fake.revolution(0)[0].tobytes()
    assert capture.msop[1].ts - capture.msop[0].ts == pytest.approx(12 * 55.52e-6, abs=2e-6)
    assert not capture.truncated


def test_decode_rs32_pcap_to_npz(rs32_pcap: Path, tmp_path: Path) -> None:
    out = tmp_path / "frames.npz"
    done = smdt("decode", str(rs32_pcap), "--model", "RS32", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert "RS32, 4 frames" in done.stdout  # 3 revolutions: 3 complete + a few trailing blocks
    with np.load(out) as npz:
        for key in ("x", "y", "z", "intensity", "ring", "t", "frame"):
            assert npz[key].shape == npz["x"].shape
        counts = np.bincount(npz["frame"])
        assert list(npz["frame_complete"]) == [True, True, True, False]
        z = npz["z"][npz["frame"] == 1]
    assert counts[1] > 30_000
    for i, count in enumerate(counts):
        assert f"frame {i}: {count} points" in done.stdout
    assert np.isclose(z, -1.8, atol=0.03).mean() > 0.8  # mostly ground, the rest is the car


def test_decode_rs80_dual_pcapng_with_range_filter(tmp_path: Path) -> None:
    cap = tmp_path / "rs80.pcapng"
    write_pcap(cap, FakeLidar("RS80", SCENE, return_mode=ReturnMode.DUAL), revolutions=2)
    out = tmp_path / "f.npz"
    done = smdt("decode", str(cap), "--model", "RS80", "--max-range", "20", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert "RS80" in done.stdout
    with np.load(out) as npz:
        r = np.sqrt(npz["x"].astype(float) ** 2 + npz["y"] ** 2 + npz["z"] ** 2)
    assert r.max() <= 20.05


def test_decode_without_difop_needs_angles(tmp_path: Path) -> None:
    fake = FakeLidar("RS32", SCENE)
    items = [p for p in timeline(fake, revolutions=2) if p.kind == "msop"]
    cap = tmp_path / "nodifop.pcap"
    write_pcap(cap, FakeLidar("RS32", Scene(), serial=b"\0" * 6), revolutions=0, extra=items)
    done = smdt("decode", str(cap), "--model", "RS32", "--out", str(tmp_path / "x.npz"))
    assert done.returncode == 2
    assert "nodifop.pcap: no DIFOP packet on port 7788; pass --angles" in done.stderr
    angles = tmp_path / "unit.csv"
    write_angle_csv(angles, fake.angles)
    done = smdt("decode", str(cap), "--model", "RS32", "--angles", str(angles),
                "--out", str(tmp_path / "x.npz"))
    assert done.returncode == 0, done.stderr
    assert "3 frames" in done.stdout  # two complete revolutions and the trailing blocks


def test_info_prints_what_difop_says(rs32_pcap: Path) -> None:
    done = smdt("info", str(rs32_pcap), "--model", "RS32")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "RS32" in out
    assert "serial: 5A1B2C3D4E5F" in out
    assert "rpm: 600 (10 Hz)" in out
    assert "return mode: strongest (0x01)" in out
    assert "vertical angles: 32 found, -25.000..15.000 deg" in out
    assert "MSOP: 453 packets" in out
    assert "boards: bottom 41.5 °C, top 43.5 °C" in out  # the fake's, from the DIFOP
    assert "motor: 600.0 rpm; time lock: none" in out


def test_info_says_unknown_model_when_the_magic_is_shared(rs32_pcap: Path) -> None:
    """RS32's MSOP magic is also RS16's and RS-BP's (rs_driver): no guess, no angle tables."""
    done = smdt("info", str(rs32_pcap))
    assert done.returncode == 0, done.stderr
    assert "unknown model: its MSOP magic is sent by RS16, RS32, RS-BP; pass --model" in done.stdout
    assert "RS32:" not in done.stdout
    assert "serial: 5A1B2C3D4E5F" in done.stdout
    assert "rpm: 600 (10 Hz)" in done.stdout
    assert "angle tables: not read (pass --model)" in done.stdout


def test_decode_refuses_to_guess_the_model(tmp_path: Path) -> None:
    cap = tmp_path / "rs80.pcap"
    write_pcap(cap, FakeLidar("RS80", SCENE), revolutions=1)
    done = smdt("decode", str(cap), "--out", str(tmp_path / "o.npz"))
    assert done.returncode == 2
    assert "rs80.pcap: unknown model: its MSOP magic is sent by RS48, RS80, RS128, Helios" in (
        done.stderr)


def test_info_reports_invalid_angle_table(tmp_path: Path) -> None:
    fake = FakeLidar("RS80", SCENE)
    difop = bytearray(fake.difop())
    difop[852] = 0xFF  # horizontal table marked invalid
    items = [
        TimedPayload(p.ts, p.kind, bytes(difop) if p.kind == "difop" else p.data)
        for p in timeline(fake, revolutions=1)
    ]
    cap = tmp_path / "bad.pcap"
    write_pcap(cap, fake, revolutions=0, extra=items)
    done = smdt("info", str(cap), "--model", "RS80")
    assert done.returncode == 0, done.stderr
    assert "horizontal angles: invalid (channel 0 has sign 0xFF)" in done.stdout
    assert "vertical angles: 80 found" in done.stdout


@pytest.mark.parametrize("content", [b"", b"not a capture at all", b"\xd4\xc3\xb2\xa1\x02"])
def test_bad_files_exit_2_naming_the_file(tmp_path: Path, content: bytes, capsys) -> None:
    bad = tmp_path / "broken.pcap"
    bad.write_bytes(content)
    for args in (["info", str(bad)], ["decode", str(bad), "--out", str(tmp_path / "o.npz")]):
        assert cli.main(["lidar", *args]) == 2
        err = capsys.readouterr().err
        assert "broken.pcap" in err
        assert "Traceback" not in err
    assert cli.main(["lidar", "info", str(tmp_path / "missing.pcap")]) == 2
    assert "missing.pcap: cannot open capture" in capsys.readouterr().err


def test_truncated_capture_still_decodes(rs32_pcap: Path, tmp_path: Path) -> None:
    cut = tmp_path / "cut.pcap"
    data = rs32_pcap.read_bytes()
    cut.write_bytes(data[: len(data) // 2 + 7])
    capture = read_capture(cut)
    assert capture.truncated or len(capture.msop[-1].data) < 1248
    done = smdt("decode", str(cut), "--model", "RS32", "--out", str(tmp_path / "c.npz"))
    assert done.returncode == 0, done.stderr
    assert "frames" in done.stdout


def test_bad_arguments_exit_2(rs32_pcap: Path, tmp_path: Path, capsys) -> None:
    out = str(tmp_path / "a.npz")
    with pytest.raises(SystemExit) as info:
        cli.main(["lidar", "decode", str(rs32_pcap), "--max-range", "500", "--out", out])
    assert info.value.code == 2
    assert "not inside" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:
        cli.main(["lidar", "decode", str(rs32_pcap), "--model", "RS16", "--out", out])
    assert info.value.code == 2
