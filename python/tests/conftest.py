"""What the tests share: the repository's fixtures and the ``veer`` CLI to compare against.

The CLI is ``$VEER_CLI`` (``cargo xtask test`` sets it to the one the native tests built), else
``target/debug/veer`` under ``$CARGO_TARGET_DIR`` or the repository; tests that compare with
it are skipped, saying so, where there is none.
"""

from __future__ import annotations

import os
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional

import pytest

REPO = Path(__file__).resolve().parents[2]
FIXTURES = REPO / "tests" / "fixtures"
EXAMPLE = FIXTURES / "scenario.json"


def scenario_fixtures() -> List[Path]:
    """Every scenario file of tests/fixtures (the CLI tests' own), sorted."""
    files = sorted(p for p in FIXTURES.rglob("*.json") if p.name != "dubins_cases.json")
    assert len(files) >= 20, files
    return files


def fixture_id(path: Path) -> str:
    return str(path.relative_to(FIXTURES))


@dataclass
class Run:
    """One run of the CLI."""

    code: int
    stdout: str
    stderr: str


class Cli:
    """The ``veer`` binary."""

    def __init__(self, exe: Path) -> None:
        self.exe = exe

    def __call__(self, *args: str, stdin: Optional[str] = None) -> Run:
        done = subprocess.run(
            [str(self.exe), *args],
            input=stdin if stdin is not None else "",
            capture_output=True,
            text=True,
            timeout=120,
        )
        return Run(done.returncode, done.stdout, done.stderr)


def _find_cli() -> Optional[Path]:
    given = os.environ.get("VEER_CLI")
    if given:
        if not Path(given).is_file():
            pytest.fail(f"VEER_CLI={given} is not a file")
        return Path(given)
    target = Path(os.environ.get("CARGO_TARGET_DIR") or REPO / "target")
    if not target.is_absolute():
        target = REPO / target
    exe = target / "debug" / "veer"
    return exe if exe.is_file() else None


@pytest.fixture(scope="session")
def cli() -> Cli:
    exe = _find_cli()
    if exe is None:
        pytest.skip("no veer CLI to compare with: set VEER_CLI or build it (cargo build)")
    return Cli(exe)
