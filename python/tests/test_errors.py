"""Bad input raises mrarm.ScenarioError (a ValueError) with the core's message naming the key,
the value and what is allowed, before any long work starts."""

import numpy as np
import pytest

import mrarm
from mrarm import ScenarioError


def test_scenario_error_is_a_value_error():
    assert issubclass(ScenarioError, ValueError)
    assert ScenarioError.__module__ == "mrarm"


@pytest.mark.parametrize("call,words", [
    (lambda: mrarm.simulate("no-such-preset"), ["no-such-preset", "presets: default"]),
    (lambda: mrarm.simulate("default", {"terrain.height": -0.01}),
     ["terrain.height", "-0.01", "0 < value <= 0.5 m"]),
    (lambda: mrarm.simulate("default", {"terrain.nope": 1}), ["terrain.nope", "unknown field `nope`"]),
    (lambda: mrarm.simulate("default", {"damper1.model": "magic"}), ["damper1.model=\"magic\""]),
    (lambda: mrarm.simulate("name = 'x'\n[sim]\nduration = -1\n"), ["sim.duration", "-1"]),
    (lambda: mrarm.simulate("[sim\nduration = 1\n"), ["scenario text", "line 1"]),
    (lambda: mrarm.sweep("default", {"terrain.height": [0.02, 0.9]}, "rms_dC"),
     ["terrain.height", "0.9"]),
    (lambda: mrarm.sweep("default", {"terrain.height": [0.02]}, ["rms_dC", "speed"]),
     ["--metric", "speed", "rms_dC"]),
    (lambda: mrarm.modes("default", velocity=0.0), ["--velocity", "0 < value <= 10 m/s"]),
    (lambda: mrarm.frf("default", input="x"), ["--input", "z_A, theta or road"]),
    (lambda: mrarm.frf("default", output="nope"), ["--output", "dC_z"]),
    (lambda: mrarm.frf("default", fmin=5, fmax=1), ["--fmin/--fmax"]),
    (lambda: mrarm.frf("default", nonlinear=True, amplitude=1.0), ["--amplitude", "0.1"]),
    (lambda: mrarm.damper_loop(model="magic"), ["`model`", "magic", "bouc-wen"]),
    (lambda: mrarm.damper_loop(model="bingham", voltage=2.0), ["--voltage", "only with"]),
    (lambda: mrarm.damper_loop(current=-1.0), ["--current", "-1"]),
    (lambda: mrarm.damper_loop(cycles=0), ["--cycles", "0"]),
    (lambda: mrarm.damper_loop(scenario="default", damper=3), ["damper", "3", "1 (at A) or 2 (at B)"]),
    (lambda: mrarm.identify([0.0, 1.0], [0.0, 1.0]), ["at least 16 samples"]),
    (lambda: mrarm.identify(np.arange(20.0), np.zeros(19)), ["`x`", "19"]),
])
def test_bad_input_names_what_is_wrong(call, words):
    with pytest.raises(ScenarioError) as e:
        call()
    msg = str(e.value)
    for w in words:
        assert w in msg, f"{w!r} not in {msg!r}"


def test_matches_the_command_lines_message(cli):
    p = cli("simulate", "default", "--set", "terrain.height=-0.01", check=False)
    assert p.returncode == 2
    with pytest.raises(ScenarioError) as e:
        mrarm.simulate("default", {"terrain.height": -0.01})
    assert p.stderr.strip() == f"error: {e.value}"


def test_wrong_python_types_are_type_errors():
    with pytest.raises(TypeError, match="terrain.height"):
        mrarm.simulate("default", {"terrain.height": object()})
    with pytest.raises(TypeError):
        mrarm.simulate("default", ["terrain.height=0.04"])
    with pytest.raises(TypeError):
        mrarm.sweep("default", {"terrain.height": 0.04}, "rms_dC")


def test_a_bad_point_stops_the_sweep_before_any_run(monkeypatch):
    calls = []
    real = mrarm._core.run_points
    monkeypatch.setattr(mrarm._core, "run_points", lambda *a: calls.append(a) or real(*a))
    with pytest.raises(ScenarioError, match="control.current1"):
        mrarm.sweep("default", {"control.current1": [0.0, 1.0, -5.0]}, "rms_dC")
    assert calls == []
