"""The worked example runs unchanged on the thread pool and on a Dask cluster, with the same
table."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "current_for_bump.py"


def run(tmp_path, *args):
    p = subprocess.run([sys.executable, str(EXAMPLE), "--heights", "3", "--currents", "3", *args],
                       cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_example_on_threads_and_on_a_local_cluster(tmp_path):
    pytest.importorskip("distributed")
    threads = run(tmp_path, "--out", "threads")
    dask = run(tmp_path, "--local-cluster", "2", "--out", "dask")
    assert "9 runs of default on the core's thread pool" in threads
    assert "9 runs of default on Dask at tcp://" in dask
    table = lambda out: out[out.index("bump [cm]"):out.index("wrote")]
    assert table(threads) == table(dask)
    assert (tmp_path / "threads.csv").read_text() == (tmp_path / "dask.csv").read_text()
    assert len((tmp_path / "threads.csv").read_text().splitlines()) == 10
