"""Shared fixtures: the `sepa` CLI of this checkout, run on JSON."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `sepa` binary: $SEPA_CLI, or this checkout's debug build, brought up to date first
    (a no-op after `cargo test`), so the CLI compared is the same code as the package."""
    given = os.environ.get("SEPA_CLI")
    if given:
        return Path(given)
    subprocess.run(
        ["cargo", "build", "--quiet", "--locked", "--bin", "sepa"],
        cwd=ROOT,
        check=True,
    )
    return ROOT / "target" / "debug" / "sepa"


class Cli:
    """`sepa COMMAND ... -` with a JSON value on stdin."""

    def __init__(self, binary: Path) -> None:
        self.binary = binary

    def run(self, *args: str, value: Any) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [str(self.binary), *args],
            input=json.dumps(value),
            capture_output=True,
            text=True,
            check=False,
        )

    def answer(self, *args: str, value: Any) -> Any:
        """The JSON the command writes, failing the test if it does not succeed."""
        out = self.run(*args, value=value)
        assert out.returncode == 0, out.stderr
        return json.loads(out.stdout)

    def failure(self, *args: str, value: Any) -> tuple[int, str]:
        """The exit code and the one stderr line (without `sepa: `) of a refused run."""
        out = self.run(*args, value=value)
        assert out.returncode != 0, "the CLI accepted it"
        assert out.stdout == ""
        lines = out.stderr.splitlines()
        assert len(lines) == 1, out.stderr
        return out.returncode, lines[0].removeprefix("sepa: ")


@pytest.fixture(scope="session")
def sepa_cli(cli: Path) -> Cli:
    return Cli(cli)
