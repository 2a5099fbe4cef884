"""Shared fixtures: the CLI binary the results are compared with, the presets, scratch files."""

import os
import pathlib
import shutil

import pytest

import trackride

ROOT = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(__file__).resolve().parent / "data"


def cli_path() -> str:
    """The `trackride` CLI: $TRACKRIDE_CLI, else the workspace's release or debug build, else PATH."""
    given = os.environ.get("TRACKRIDE_CLI")
    if given:
        return given
    for build in ("release", "debug"):
        candidate = ROOT / "target" / build / "trackride"
        if candidate.exists():
            return str(candidate)
    found = shutil.which("trackride")
    if found is None:
        pytest.fail("no trackride CLI: build it (cargo build -p trackride-cli) or set TRACKRIDE_CLI")
    return found


@pytest.fixture(scope="session")
def cli() -> str:
    return cli_path()


@pytest.fixture(scope="session")
def a1() -> trackride.Vehicle:
    return trackride.Vehicle.preset("m113a1")
