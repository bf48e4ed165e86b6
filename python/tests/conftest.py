"""Shared fixtures: the mrarm command line to compare against, and the repository's files.

The command line is `$MRARM_CLI`, else `release/mrarm` in the repository's cargo target
directory (as `cargo metadata` reports it; `cargo build --release` builds it)."""

import csv
import json
import os
import subprocess
from pathlib import Path

import pytest

import mrarm

REPO = Path(__file__).resolve().parents[2]


def _cli_path() -> Path:
    if os.environ.get("MRARM_CLI"):
        return Path(os.environ["MRARM_CLI"])
    meta = subprocess.run(["cargo", "metadata", "--format-version", "1", "--no-deps"], cwd=REPO,
                          capture_output=True, text=True, check=True)
    return Path(json.loads(meta.stdout)["target_directory"]) / "release" / "mrarm"


@pytest.fixture(scope="session")
def cli():
    """Runs the command line; returns its stdout, fails the test on a non-zero exit."""
    exe = _cli_path()
    assert exe.is_file(), f"no mrarm binary at {exe}: run `cargo build --release` or set MRARM_CLI"

    def run(*args, check=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if check:
            assert p.returncode == 0, f"mrarm {' '.join(map(str, args))} failed:\n{p.stderr}"
        return p

    run.exe = exe
    return run


@pytest.fixture(scope="session")
def installed():
    """The package under test is the installed one, with its compiled core."""
    assert hasattr(mrarm, "_core"), "mrarm is not the installed package (no compiled core)"
    return mrarm


def read_csv(path):
    """A CSV of numbers as {column: list of floats}, exactly as written (Rust prints the
    shortest digits that read back to the same double)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}


def read_json(path):
    with open(path) as f:
        return json.load(f)
