"""Sweeps: the command line, the core's thread pool from Python and a Dask LocalCluster of two
worker processes give identical numbers; the GIL is released while the core runs; a sweep of
400 short runs from Python takes no more than 1.5x the command line's time."""

import csv
import threading
import time

import numpy as np
import pytest

import mrarm


def linspace(start, stop, n):
    """The values of the command line's `KEY=START:STOP:N`, computed as the core does: the ends as
    given, the values between them evenly spaced to 12 significant digits."""
    if n == 1:
        return [start]
    between = [start * (1 - i / (n - 1)) + stop * (i / (n - 1)) for i in range(1, n - 1)]
    return [start] + [float(f"{v:.11e}") for v in between] + [stop]


GRID = {"terrain.height": linspace(0.02, 0.06, 3), "control.current1": linspace(0.0, 2.0, 4)}
METRICS = ["rms_dC", "peak_dC", "F_zef", "energy_1"]
CLI_PARAMS = ["--param", "terrain.height=0.02:0.06:3", "--param", "control.current1=0:2:4"]


def cli_rows(cli, tmp_path, params, metrics):
    out = tmp_path / "sweep.csv"
    cli("sweep", "default", *params, "--metric", ",".join(metrics), "--out", out)
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    # the last column, `error`, is empty where the point ran
    assert all(r.pop("error") == "" for r in rows)
    return [{k: float(v) for k, v in r.items()} for r in rows]


@pytest.fixture(scope="module")
def dask_client():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        yield client


def test_grid_order_is_the_command_lines():
    pts = mrarm.grid_points({"a": [1, 2], "b": ["x", "y", "z"]})
    assert pts == [{"a": 1, "b": "x"}, {"a": 1, "b": "y"}, {"a": 1, "b": "z"},
                   {"a": 2, "b": "x"}, {"a": 2, "b": "y"}, {"a": 2, "b": "z"}]
    linked = mrarm.grid_points({"h": [1, 2], ("i1", "i2"): [(0, 0), (1, 2)]})
    assert linked == [{"h": 1, "i1": 0, "i2": 0}, {"h": 1, "i1": 1, "i2": 2},
                      {"h": 2, "i1": 0, "i2": 0}, {"h": 2, "i1": 1, "i2": 2}]
    with pytest.raises(mrarm.ScenarioError, match="a tuple of 2 values"):
        mrarm.grid_points({("i1", "i2"): [(0, 0), (1,)]})


def test_a_linked_axis_sets_both_keys():
    rows = mrarm.sweep("default", {("control.current1", "control.current2"): [(0.5, 0.5), (2.0, 2.0)],
                                   "sim.duration": [2.0]}, "rms_dC")
    for row in rows:
        i = row["control.current1"]
        assert row["rms_dC"] == mrarm.simulate(
            "default", {"control.current1": i, "control.current2": i, "sim.duration": 2.0}
        ).summary["rms_dC"]


def test_cli_thread_pool_and_dask_are_identical(cli, tmp_path, dask_client):
    expected = cli_rows(cli, tmp_path, CLI_PARAMS, METRICS)
    pool = mrarm.sweep("default", GRID, METRICS)
    dask = mrarm.sweep("default", GRID, METRICS, client=dask_client)
    dask_small = mrarm.sweep("default", GRID, METRICS, client=dask_client, chunk_size=1)
    assert len(expected) == 12
    assert pool == expected  # exact: the same doubles
    assert dask == expected
    assert dask_small == expected
    # the points really ran on both worker processes
    pids = dask_client.run(lambda: __import__("os").getpid())
    assert len(set(pids.values())) == 2
    # and the sweep is not flat: more current, less arm motion
    rms = np.array([r["rms_dC"] for r in pool]).reshape(3, 4)
    assert np.all(np.diff(rms, axis=1) < 0)


def test_sweep_rows_equal_single_runs(dask_client):
    grid = {"damper1.model": ["bingham", "bouc-wen"], "sim.duration": [2.0]}
    rows = mrarm.sweep("default", grid, "rms_dC,peak_R1", client=dask_client)
    for row in rows:
        single = mrarm.simulate("default", {k: row[k] for k in grid}).summary
        assert row["rms_dC"] == single["rms_dC"]
        assert row["peak_R1"] == single["peak_R1"]
    assert rows[0]["peak_R1"] != rows[1]["peak_R1"]


def test_a_scenario_file_travels_to_the_workers(tmp_path, dask_client):
    text = mrarm.__file__  # any file that is not TOML must fail on the client, before submitting
    with pytest.raises(mrarm.ScenarioError):
        mrarm.sweep(text, GRID, METRICS, client=dask_client)
    path = tmp_path / "robot.toml"
    path.write_text('name = "mine"\n[terrain]\nheight = 0.03\n[sim]\nduration = 2.0\n')
    rows = mrarm.sweep(path, {"control.current1": [0.0, 2.0]}, "rms_dC", client=dask_client)
    assert rows == mrarm.sweep(str(path), {"control.current1": [0.0, 2.0]}, "rms_dC")


def test_an_error_on_a_worker_is_a_scenario_error(dask_client):
    # a point the client did not check (sent straight to a worker) fails there with the core's
    # message, and comes back as mrarm.ScenarioError
    f = dask_client.submit(mrarm._run_chunk, "default", None, [{"terrain.height": -1.0}],
                           ["rms_dC"], None, pure=False)
    with pytest.raises(mrarm.ScenarioError, match="terrain.height"):
        f.result()


def test_a_bad_combination_fails_on_the_workers(dask_client):
    # each value is fine alone; a 6 cm step is a wall for 5 cm wheels, which the workers find
    grid = {"terrain.height": [0.02, 0.06], "chassis.wheel_radius": [0.07, 0.05],
            "sim.duration": [1.0]}
    for client in (dask_client, None):
        with pytest.raises(mrarm.ScenarioError, match="terrain.height`: 0.06 .*wheel_radius"):
            mrarm.sweep("default", grid, "rms_dC", client=client)


def test_prescribed_motion_has_no_track_load_metric():
    rows = mrarm.sweep("measured-motion", {"control.current1": [0.0, 1.0]}, ["F_zef", "rms_dC"])
    assert all(np.isnan(r["F_zef"]) for r in rows)
    assert all(r["rms_dC"] > 0 for r in rows)


def longest_pause_of_python(call):
    """Runs `call` in a thread while this thread keeps executing Python; returns the call's
    duration and the longest time this thread could not run during it [s]."""
    span = {}

    def work():
        span["start"] = time.perf_counter()
        call()
        span["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    inside = [span["start"]] + [x for x in ticks if span["start"] < x < span["end"]] + [span["end"]]
    return span["end"] - span["start"], max(b - a for a, b in zip(inside, inside[1:]))


def test_the_gil_is_released_while_the_core_runs():
    """With the GIL held, the other thread could not run at all during the call: its longest
    pause would be the whole call, as for list.sort (the control, which holds the GIL)."""
    data = np.random.default_rng(1).random(1_000_000).tolist()
    duration, pause = longest_pause_of_python(data.sort)
    assert pause > 0.8 * duration, "the control should hold the GIL"
    # long enough runs (the core runs at about 1800x real time), few samples kept
    slow = {"sim.output_rate": 50.0}
    for call in (lambda: mrarm.simulate("default", {"sim.duration": 600.0, **slow}),
                 lambda: mrarm.sweep("default", {"sim.duration": [600.0, 601.0]}, "rms_dC", slow)):
        duration, pause = longest_pause_of_python(call)
        assert duration > 0.1, "the run is too short to tell"
        assert pause < 0.3 * duration


def test_400_short_runs_within_1_5x_of_the_command_line(cli, tmp_path):
    """400 runs of 1 s: Python's thread pool against `mrarm sweep`, best of three each, timed
    in the same test on the same machine."""
    params = ["--param", "sim.duration=1:1:1", "--param", "terrain.height=0.02:0.06:20",
              "--param", "control.current1=0:2:20"]
    grid = {"sim.duration": [1.0], "terrain.height": linspace(0.02, 0.06, 20),
            "control.current1": linspace(0.0, 2.0, 20)}
    out = tmp_path / "s.csv"
    cli_times, py_times = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        cli("sweep", "default", *params, "--metric", "rms_dC", "--out", out)
        cli_times.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        rows = mrarm.sweep("default", grid, "rms_dC")
        py_times.append(time.perf_counter() - t0)
    assert len(rows) == 400
    with open(out, newline="") as f:
        assert [r["rms_dC"] for r in rows] == [float(r["rms_dC"]) for r in csv.DictReader(f)]
    ratio = min(py_times) / min(cli_times)
    print(f"400 runs: command line {min(cli_times):.3f} s, Python {min(py_times):.3f} s, "
          f"ratio {ratio:.2f}")
    assert ratio <= 1.5
