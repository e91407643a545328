"""The daemons' logging options: `--log-format` and `--log-level` on all, `--plain-logs` kept."""

from __future__ import annotations

import argparse
import subprocess
import sys

import pytest

from smdt.logs import add_log_arguments


@pytest.mark.parametrize("command", [["rsu"], ["rsu", "replay"], ["cav"], ["cloud"]])
def test_every_daemon_lists_the_log_options(command: list[str]) -> None:
    out = subprocess.run([sys.executable, "-m", "smdt.cli", *command, "--help"],
                         capture_output=True, text=True, timeout=60, check=True).stdout
    assert "--log-format {json,text}" in out
    assert "--log-level" in out
    assert "--plain-logs" not in out


@pytest.mark.parametrize(("argv", "expected"), [
    ([], "json"), (["--log-format", "text"], "text"), (["--plain-logs"], "text"),
    (["--log-format", "json"], "json"),
])
def test_plain_logs_is_log_format_text(argv: list[str], expected: str) -> None:
    parser = argparse.ArgumentParser()
    add_log_arguments(parser)
    args = parser.parse_args([*argv, "--log-level", "debug"])
    assert (args.log_format, args.log_level) == (expected, "debug")


def test_a_command_may_default_to_text() -> None:
    parser = argparse.ArgumentParser()
    add_log_arguments(parser, default_format="text")
    assert parser.parse_args([]).log_format == "text"
