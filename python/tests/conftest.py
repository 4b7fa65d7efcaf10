"""Shared fixtures: the repository root (for examples and data) and the pararoll CLI binary
whose numbers the bindings must equal. The CLI is $PARAROLL_CLI, or else the newer of
target/release/pararoll and target/debug/pararoll; tests that need it are skipped with the
reason when there is none. Build it from the same commit as the package."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


def _cli_path():
    given = os.environ.get("PARAROLL_CLI")
    if given:
        return pathlib.Path(given)
    built = [ROOT / "target" / p / "pararoll" for p in ("release", "debug")]
    built = [p for p in built if p.is_file()]
    return max(built, key=lambda p: p.stat().st_mtime) if built else None


@pytest.fixture(scope="session")
def cli():
    path = _cli_path()
    if path is None or not path.is_file():
        pytest.skip("the pararoll CLI is not built (cargo build -p pararoll-cli, or set PARAROLL_CLI)")

    def run(*args):
        out = subprocess.run([str(path), *args], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run
