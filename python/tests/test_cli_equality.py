"""The package gives the command line's numbers, bit for bit: every preset's time series and
summary, overrides as --set, scenario files and TOML text, and the analysis commands."""

import json

import numpy as np
import pytest

import mrarm
from conftest import REPO, read_csv, read_json

PRESETS = [p["name"] for p in mrarm.presets()]


def test_presets_are_the_command_lines(cli):
    listed = [line.split()[0] for line in cli("presets").stdout.splitlines()[: len(PRESETS) + 1]
              if line.strip() and not line.startswith("Run one")]
    assert listed == PRESETS
    assert len(PRESETS) >= 7


def test_keys_are_the_registrys(cli):
    keys = mrarm.keys()
    assert keys == json.loads(cli("keys", "--json").stdout)
    by_key = {k["key"]: k for k in keys}
    h = by_key["terrain.height"]
    assert h["unit"] == "m" and h["kind"] == "number" and h["max"] == 0.5
    assert set(by_key["damper1.model"]["choices"]) >= {"bingham", "bouc-wen", "maxwell", "viscous", "none"}
    assert all(k["doc"] for k in keys)
    # the registry's bounds are the ones the core enforces
    with pytest.raises(mrarm.ScenarioError, match="terrain.height"):
        mrarm.simulate("default", {"terrain.height": h["max"] * 1.01})


def test_outputs_are_the_registrys_and_name_the_runs_columns(cli):
    outputs = mrarm.outputs()
    assert outputs == json.loads(cli("outputs", "--json").stdout)
    robot = [o["name"] for o in outputs if o["table"] == "robot"]
    run = mrarm.simulate("default", {"sim.duration": 0.5})
    # the registry lists the run's columns in their order (one station shown, F_z1)
    stations = [c for c in run.columns if c.startswith("F_z") and c != "F_z"]
    assert [c for c in run.columns if c not in stations[1:]] == robot
    summary = {o["name"]: o["unit"] for o in outputs if o["table"] == "summary"}
    assert summary["rms_dC"] == "m" and summary["coil_power"] == "W"
    assert set(summary) - {"rms_body_acc"} <= set(run.summary)


def assert_same_run(result, csv_path, summary_path):
    expected = read_csv(csv_path)
    assert list(result.columns) == list(expected), "column names or order differ"
    for name, values in expected.items():
        got = result.columns[name]
        assert got.dtype == np.float64 and got.shape == (len(values),)
        np.testing.assert_array_equal(got, np.array(values), err_msg=name)
    assert result.summary == read_json(summary_path)


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_equals_the_command_line(preset, cli, tmp_path, installed):
    out, summary = tmp_path / "run.csv", tmp_path / "run.json"
    cli("simulate", preset, "--out", out, "--summary", summary)
    assert_same_run(mrarm.simulate(preset), out, summary)


def test_overrides_equal_set(cli, tmp_path):
    out, summary = tmp_path / "run.csv", tmp_path / "run.json"
    cli("simulate", "default", "--set", "terrain.height=0.04", "--set", "control.current1=2",
        "--set", "damper2.model=bingham", "--set", "sim.duration=3", "--out", out,
        "--summary", summary)
    r = mrarm.simulate("default", {"terrain.height": 0.04, "control.current1": 2,
                                   "damper2.model": "bingham", "sim.duration": 3.0})
    assert_same_run(r, out, summary)
    # the override changed the run
    assert r.summary["rms_dC"] != mrarm.simulate("default").summary["rms_dC"]
    assert r.columns["t"][-1] == 3.0


def test_file_and_toml_text_equal_the_preset(tmp_path):
    text = (REPO / "assets" / "presets" / "default.toml").read_text()
    path = tmp_path / "mine.toml"
    path.write_text(text)
    preset = mrarm.simulate("default")
    for scenario in (str(path), path, text):
        r = mrarm.simulate(scenario)
        assert r.summary == preset.summary
        np.testing.assert_array_equal(r.columns["dC_z"], preset.columns["dC_z"])


def test_measured_motion_file_resolves_next_to_the_scenario(tmp_path, cli):
    # a scenario file naming a data file relative to itself, as the command line resolves it
    text = (REPO / "assets" / "presets" / "measured-motion.toml").read_text()
    (tmp_path / "measured_motion.csv").write_text((REPO / "assets" / "measured_motion.csv").read_text())
    (tmp_path / "scenarios").mkdir()
    path = tmp_path / "scenarios" / "mm.toml"  # it names ../measured_motion.csv
    path.write_text(text)
    out, summary = tmp_path / "run.csv", tmp_path / "run.json"
    cli("simulate", path, "--out", out, "--summary", summary)
    assert_same_run(mrarm.simulate(path), out, summary)


def test_to_pandas_has_every_column():
    pd = pytest.importorskip("pandas")
    r = mrarm.simulate("quarter-car", {"sim.duration": 1.0})
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(r.columns)
    np.testing.assert_array_equal(df["z_s"].to_numpy(), r.columns["z_s"])


def test_modes_equal_the_command_line(cli):
    for args, kw in [(["--fixed-hull"], {"fixed_hull": True}), ([], {}),
                     (["--velocity", "0.05", "--set", "control.current1=2"],
                      {"velocity": 0.05, "overrides": {"control.current1": 2.0}})]:
        expected = json.loads(cli("modes", "default", "--json", *args).stdout)
        got = mrarm.modes("default", **kw)
        assert got["coordinates"] == expected["coordinates"]
        assert got["frequency_hz"].tolist() == [m["frequency_hz"] for m in expected["modes"]]
        assert got["damping_ratio"].tolist() == [m["damping_ratio"] for m in expected["modes"]]
        assert got["shapes"].tolist() == [m["shape"] for m in expected["modes"]]
        assert got["equivalent_damping"].tolist() == expected["equivalent_damping_N_s_per_m"]
    assert len(mrarm.modes("no-dampers", fixed_hull=True)["frequency_hz"]) == 2


@pytest.mark.parametrize("args,kw", [
    ([], {}),
    (["--input", "road", "--output", "theta", "--fmin", "1", "--fmax", "10", "--points", "9"],
     {"input": "road", "output": "theta", "fmin": 1, "fmax": 10, "points": 9}),
    (["--nonlinear", "--points", "3", "--fmin", "2", "--fmax", "6"],
     {"nonlinear": True, "points": 3, "fmin": 2, "fmax": 6}),
])
def test_frf_equals_the_command_line(args, kw, cli, tmp_path):
    out = tmp_path / "frf.csv"
    cli("frf", "default", *args, "--out", out)
    expected = read_csv(out)
    got = mrarm.frf("default", **kw)
    for k in ("f", "magnitude", "phase_deg"):
        assert got[k].tolist() == expected[k], k


@pytest.mark.parametrize("args,kw", [
    (["--model", "bouc-wen", "--voltage", "2.25"], {"model": "bouc-wen", "voltage": 2.25}),
    (["--scenario", "default", "--damper", "2", "--current", "1.5", "--cycles", "2"],
     {"scenario": "default", "damper": 2, "current": 1.5, "cycles": 2}),
    (["--model", "maxwell", "--amplitude", "0.01", "--frequency", "5"],
     {"model": "maxwell", "amplitude": 0.01, "frequency": 5}),
])
def test_damper_loop_equals_the_command_line(args, kw, cli, tmp_path):
    out = tmp_path / "loop.csv"
    cli("damper", *args, "--out", out)
    expected = read_csv(out)
    got = mrarm.damper_loop(**kw)
    for k in ("t", "x", "v", "F"):
        assert got[k].tolist() == expected[k], k
    # the work column is the integral of F dx: check it against the trapezoid rule
    work = np.concatenate([[0.0], np.cumsum(0.5 * (got["F"][1:] + got["F"][:-1]) * np.diff(got["x"]))])
    assert abs(got["work"][-1] - work[-1]) < 0.02 * abs(work[-1]) + 1e-6


def test_identify_equals_the_command_line(cli, tmp_path):
    # without dampers the arm rings on (the MR dampers hold it after a few cycles)
    out = tmp_path / "run.csv"
    cli("simulate", "no-dampers", "--out", out)
    expected = json.loads(cli("identify", out, "--column", "q1", "--from", "2", "--json",
                              "--scenario", "no-dampers").stdout)
    r = mrarm.simulate("no-dampers")
    got = mrarm.identify(r.columns["t"], r.columns["q1"], t_from=2, scenario="no-dampers")
    assert got == expected
    assert 1.0 < got["natural_frequency_hz"] < 10.0


def test_identify_finds_a_synthetic_decay():
    # an independent check: a known damped sine
    t = np.arange(0, 10, 1e-3)
    f, zeta = 2.0, 0.03
    wn = 2 * np.pi * f
    x = np.exp(-zeta * wn * t) * np.cos(wn * np.sqrt(1 - zeta**2) * t)
    got = mrarm.identify(t, x)
    assert got["natural_frequency_hz"] == pytest.approx(f, rel=2e-3)
    assert got["zeta_envelope"] == pytest.approx(zeta, rel=2e-2)
