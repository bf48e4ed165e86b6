"""mrarm from Python: the simulator of a tracked robot with a compliant two-link arm and
controllable MR dampers, built from the same Rust core as the ``mrarm`` command line.

Every function mirrors a command of the command line and gives the same numbers; the core runs
with the GIL released. Bad input raises :class:`ScenarioError` (a ``ValueError``) with the core's
message, which names the key, the value and what is allowed. See docs/python.md.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import ScenarioError

__all__ = [
    "ScenarioError",
    "SimulationResult",
    "simulate",
    "keys",
    "outputs",
    "presets",
    "sweep",
    "grid_points",
    "modes",
    "frf",
    "damper_loop",
    "identify",
]

Scenario = Union[str, "os.PathLike[str]"]


class SimulationResult:
    """The result of :func:`simulate`.

    Attributes:
        summary: the run's metrics, with the names of ``mrarm simulate --summary`` (``rms_dC``
            [m], ``peak_dC`` [m], ``F_zef`` [N] or ``None``, ...).
        columns: each CSV column of ``mrarm simulate --out`` (``t``, ``z_A``, ``dC_z``, ...) as a
            float64 numpy array, in the CSV's order.
    """

    __slots__ = ("summary", "columns")

    def __init__(self, summary: Dict[str, Any], columns: Dict[str, np.ndarray]):
        self.summary = summary
        self.columns = columns

    def to_pandas(self):
        """The columns as a ``pandas.DataFrame`` (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("SimulationResult.to_pandas() needs pandas: pip install pandas") from e
        return pd.DataFrame(self.columns)

    def __repr__(self) -> str:
        n = len(next(iter(self.columns.values()))) if self.columns else 0
        return (
            f"SimulationResult({self.summary.get('name', '')!r}, {n} samples, "
            f"{len(self.columns)} columns)"
        )


def _portable(scenario: Scenario):
    """``(text or name, source)``: a file is read here, so that it travels to Dask workers as
    text; its path stays the label and the place its data files resolve."""
    s = os.fspath(scenario)
    if os.path.isfile(s):
        with open(s, encoding="utf-8") as f:
            return f.read(), os.path.abspath(s)
    return s, None


def _overrides(overrides: Optional[Mapping[str, Any]]) -> Optional[Dict[str, Any]]:
    if overrides is None:
        return None
    if not isinstance(overrides, Mapping):
        raise TypeError(f"overrides must be a dict of key -> value, got {type(overrides).__name__}")
    return dict(overrides)


def _columns(names: Sequence[str], rows: int, data: bytes) -> Dict[str, np.ndarray]:
    block = np.frombuffer(data, dtype="<f8").reshape(len(names), rows).astype(np.float64)
    return {name: block[i] for i, name in enumerate(names)}


def simulate(scenario: Scenario, overrides: Optional[Mapping[str, Any]] = None) -> SimulationResult:
    """Runs a scenario, as ``mrarm simulate``.

    Args:
        scenario: a preset name (``"default"``, see :func:`presets`), a path to a TOML scenario
            file, or TOML text.
        overrides: scenario keys to set, e.g. ``{"terrain.height": 0.04, "control.current1": 2.0}``
            (as ``--set``).

    Returns:
        A :class:`SimulationResult` with ``.summary`` and ``.columns``.

    Raises:
        ScenarioError: an unknown preset or key, a value out of range, a diverging run.
    """
    text, source = _portable(scenario)
    summary, names, rows, data = _core.simulate(text, _overrides(overrides), source)
    return SimulationResult(json.loads(summary), _columns(names, rows, data))


def keys() -> List[Dict[str, Any]]:
    """Every scenario key of the parameter registry, in the order of a scenario file, as
    ``mrarm keys --json`` gives them: dicts with ``key``, ``group``, ``unit``, ``kind``
    (number, integer, choice, text, path, list), ``default``, ``min`` and ``max`` (``None`` where
    unbounded), ``min_open`` and ``max_open`` (whether the bound itself is excluded),
    ``choices``, ``models`` (the damper or plant models the key applies to), ``doc`` and ``ui``
    (the app's slider range)."""
    return json.loads(_core.keys())


def outputs() -> List[Dict[str, str]]:
    """Every output column (of the robot, ``table == "robot"``, and of the two-mass oscillator,
    ``"quarter-car"``) and every summary metric (``"summary"``), as ``mrarm outputs --json``
    gives them: dicts with ``table``, ``name``, ``unit`` and ``meaning``."""
    return json.loads(_core.outputs())


def presets() -> List[Dict[str, str]]:
    """The presets (``mrarm presets``): dicts with ``name`` and ``description``."""
    return [{"name": n, "description": d} for n, d in _core.presets()]


def _axes(grid: Mapping[Any, Sequence[Any]]) -> List[List[List[Any]]]:
    """Each axis as its list of values, each value a list of (key, value) pairs."""
    if not isinstance(grid, Mapping) or not grid:
        raise TypeError("grid must be a non-empty dict of key -> list of values")
    axes = []
    for k, values in grid.items():
        names = list(k) if isinstance(k, tuple) else [k]
        if not names or not all(isinstance(n, str) for n in names):
            raise TypeError(f"grid key {k!r}: expected a scenario key or a tuple of keys")
        if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
            raise TypeError(f"grid[{k!r}] must be a list of values")
        if len(values) == 0:
            raise ScenarioError(f"invalid value for `{k}`: [] (allowed: at least one value)")
        axis = []
        for v in values:
            vs = list(v) if isinstance(k, tuple) else [v]
            if len(vs) != len(names):
                raise ScenarioError(
                    f"invalid value for `{k}`: {v!r} (allowed: a tuple of {len(names)} values)"
                )
            axis.append([(n, x.item() if isinstance(x, np.generic) else x) for n, x in zip(names, vs)])
        axes.append(axis)
    return axes


def grid_points(grid: Mapping[Any, Sequence[Any]]) -> List[Dict[str, Any]]:
    """The full grid of ``grid`` (key -> values), the last key varying fastest, as
    ``mrarm sweep`` orders it. A tuple of keys is one linked axis whose values are tuples, e.g.
    ``{("control.current1", "control.current2"): [(0, 0), (1, 1), (2, 2)]}``."""
    return [dict(pair for part in combo for pair in part) for combo in itertools.product(*_axes(grid))]


def _probe_points(grid: Mapping[Any, Sequence[Any]]) -> List[Dict[str, Any]]:
    """One point per value of each axis (the other axes at their first value): what the client
    checks before a distributed sweep; the workers check every point."""
    axes = _axes(grid)
    probes = []
    for k, axis in enumerate(axes):
        for value in axis:
            parts = [a[0] for a in axes]
            parts[k] = value
            probes.append(dict(pair for part in parts for pair in part))
    return probes


def _metric_list(metrics: Union[str, Sequence[str]]) -> List[str]:
    if isinstance(metrics, str):
        metrics = [m.strip() for m in metrics.split(",") if m.strip()]
    metrics = list(metrics)
    if not metrics:
        raise ScenarioError("invalid value for `metrics`: [] (allowed: at least one summary name)")
    return metrics


def _run_chunk(
    scenario: str,
    source: Optional[str],
    points: List[Dict[str, Any]],
    metrics: List[str],
    overrides: Optional[Dict[str, Any]],
) -> List[List[float]]:
    """One chunk of a distributed sweep, run on a Dask worker (which imports mrarm itself).
    The worker's own threads, not the core's pool, run points side by side."""
    return _core.run_points(scenario, points, metrics, overrides, source, False)


def sweep(
    scenario: Scenario,
    grid: Mapping[Any, Sequence[Any]],
    metrics: Union[str, Sequence[str]],
    overrides: Optional[Mapping[str, Any]] = None,
    client: Any = None,
    chunk_size: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Runs a full grid over scenario keys, as ``mrarm sweep``, and returns one dict per point.

    Args:
        scenario: a preset name, a TOML file or TOML text.
        grid: key -> list of values, crossed as a full grid (the last key varying fastest); a
            tuple of keys with tuples of values is one linked axis (see :func:`grid_points`).
        metrics: summary names (``"rms_dC"``, ``"F_zef"``, ...), a list or comma-separated.
        overrides: keys set on every point before the grid's.
        client: ``None`` runs on the core's thread pool, on every core of this machine; a
            ``dask.distributed.Client`` sends the points in chunks to its workers, each of which
            imports mrarm itself (so mrarm must be installed there).
        chunk_size: points per Dask task (default: about four tasks per worker thread).

    Returns:
        Rows in grid order: each has the grid's keys with their values, then the metrics
        (``nan`` where a metric does not apply, e.g. ``F_zef`` with prescribed motion).

    Raises:
        ScenarioError: before any run, when the scenario, a point or a metric name is refused
        (on Dask the client checks each axis value, the workers every point); or when a run
        fails (it names the key, or the time it diverged).
    """
    text, source = _portable(scenario)
    points = grid_points(grid)
    metrics = _metric_list(metrics)
    overrides = _overrides(overrides)
    if client is None:
        _core.check_points(text, points, metrics, overrides, source)
        values = _core.run_points(text, points, metrics, overrides, source, True)
    else:
        _core.check_points(text, _probe_points(grid), metrics, overrides, source)
        values = _on_dask(client, text, source, points, metrics, overrides, chunk_size)
    return [dict(p, **dict(zip(metrics, v))) for p, v in zip(points, values)]


def _on_dask(client, text, source, points, metrics, overrides, chunk_size):
    if chunk_size is None:
        threads = max(1, sum(client.nthreads().values()))
        chunk_size = max(1, math.ceil(len(points) / (4 * threads)))
    if chunk_size < 1:
        raise ScenarioError(f"invalid value for `chunk_size`: {chunk_size} (allowed: >= 1)")
    chunks = [points[i : i + chunk_size] for i in range(0, len(points), chunk_size)]
    futures = [
        client.submit(_run_chunk, text, source, chunk, metrics, overrides, pure=False)
        for chunk in chunks
    ]
    try:
        parts = client.gather(futures)
    except BaseException:
        client.cancel(futures)
        raise
    values: List[List[float]] = []
    for part in parts:
        values.extend(part)
    return values


# the core's defaults of the analyses (the command line's), read once
_DEFAULTS = json.loads(_core.defaults())
_FRF = _DEFAULTS["frf"]
_STROKE = _DEFAULTS["stroke"]


def modes(
    scenario: Scenario,
    overrides: Optional[Mapping[str, Any]] = None,
    fixed_hull: bool = False,
    velocity: float = _DEFAULTS["equivalent_velocity"],
) -> Dict[str, Any]:
    """Natural frequencies, damping ratios and mode shapes of the linearised system, as
    ``mrarm modes --json``; MR dampers become equivalent viscous ones at rod-speed amplitude
    ``velocity`` [m/s].

    Returns:
        ``coordinates`` (names), ``frequency_hz`` and ``damping_ratio`` (arrays, one per mode,
        by frequency), ``shapes`` (array: modes x coordinates, largest component 1),
        ``equivalent_damping`` ([N s/m] of damper 1 and 2), ``velocity`` [m/s].
    """
    text, source = _portable(scenario)
    v = json.loads(_core.modes(text, _overrides(overrides), bool(fixed_hull), float(velocity), source))
    ms = v["modes"]
    n = len(v["coordinates"])
    return {
        "coordinates": v["coordinates"],
        "frequency_hz": np.array([m["frequency_hz"] for m in ms], dtype=np.float64),
        "damping_ratio": np.array([m["damping_ratio"] for m in ms], dtype=np.float64),
        "shapes": np.array([m["shape"] for m in ms], dtype=np.float64).reshape(len(ms), n),
        "equivalent_damping": np.array(v["equivalent_damping_N_s_per_m"], dtype=np.float64),
        "velocity": v["velocity_amplitude_m_per_s"],
    }


def frf(
    scenario: Scenario,
    input: str = _FRF["input"],
    output: str = _FRF["output"],
    fmin: float = _FRF["fmin"],
    fmax: float = _FRF["fmax"],
    points: int = _FRF["points"],
    nonlinear: bool = False,
    amplitude: float = _FRF["amplitude"],
    velocity: float = _FRF["velocity"],
    overrides: Optional[Mapping[str, Any]] = None,
) -> Dict[str, np.ndarray]:
    """Transmissibility from ``input`` (``z_A``, ``theta``, ``road``) to ``output``, as
    ``mrarm frf``: from the linearisation, or (``nonlinear``) from stepped-sine runs of the full
    model with excitation ``amplitude`` [m or rad].

    Returns:
        ``f`` [Hz] (``points`` log-spaced from ``fmin`` to ``fmax``), ``magnitude`` [output unit
        per input unit], ``phase_deg`` [deg].
    """
    text, source = _portable(scenario)
    f, mag, ph = _core.frf(
        text,
        input,
        output,
        float(fmin),
        float(fmax),
        int(points),
        bool(nonlinear),
        float(amplitude),
        float(velocity),
        _overrides(overrides),
        source,
    )
    return {
        "f": np.array(f, dtype=np.float64),
        "magnitude": np.array(mag, dtype=np.float64),
        "phase_deg": np.array(ph, dtype=np.float64),
    }


def damper_loop(
    model: Optional[str] = None,
    current: Optional[float] = None,
    voltage: Optional[float] = None,
    amplitude: float = _STROKE["amplitude"],
    frequency: float = _STROKE["frequency"],
    cycles: int = _STROKE["cycles"],
    scenario: Optional[Scenario] = None,
    damper: int = 1,
    overrides: Optional[Mapping[str, Any]] = None,
) -> Dict[str, Any]:
    """A sinusoidal stroke test of one damper, as ``mrarm damper``.

    Args:
        model: ``bingham``, ``bouc-wen``, ``maxwell``, ``viscous`` or ``none`` (default: the
            scenario's, else ``bouc-wen``: Spencer's 1997 prototype).
        current: coil current [A] (default 0).
        voltage: command voltage [V], Bouc-Wen only (instead of ``current``).
        amplitude: stroke amplitude [m]. frequency: [Hz]. cycles: number of cycles.
        scenario: take the damper's parameters from this scenario (with ``overrides``).
        damper: which damper of the scenario, 1 (at A) or 2 (at B).

    Returns:
        ``t`` [s], ``x`` [m], ``v`` [m/s], ``F`` [N, > 0 resisting extension], ``work`` [J
        absorbed since t = 0], ``temperature`` [degC] as arrays (the rig's points per cycle), and
        ``current`` [A], the current used.
    """
    text, source = (None, None) if scenario is None else _portable(scenario)
    rows, used, data = _core.damper_loop(
        model,
        None if current is None else float(current),
        None if voltage is None else float(voltage),
        float(amplitude),
        float(frequency),
        int(cycles),
        text,
        int(damper),
        _overrides(overrides),
        source,
    )
    out: Dict[str, Any] = _columns(["t", "x", "v", "F", "work", "temperature"], rows, data)
    out["current"] = used
    return out


def identify(
    t: Sequence[float],
    x: Sequence[float],
    t_from: Optional[float] = None,
    scenario: Optional[Scenario] = None,
) -> Dict[str, Any]:
    """Dominant frequency and damping ratio of a recorded oscillation, as ``mrarm identify``.

    Args:
        t: times [s], uniformly spaced. x: the signal (any unit).
        t_from: only samples at or after this time [s] (e.g. after the bump).
        scenario: also give the joint-A stiffness and resistance of this scenario's arm (elbow
            locked) that would produce the identified frequency and damping.

    Returns:
        The names of ``mrarm identify --json``: ``fft_frequency_hz``, ``damped_frequency_hz``,
        ``damped_frequency_sd_hz``, ``natural_frequency_hz``, ``zeta_log_decrement``,
        ``zeta_envelope``, ``zeta_envelope_sd``, ``peaks``, and with ``scenario``
        ``equivalent_c1_N_m_per_rad``, ``equivalent_b1_N_m_s_per_rad``, ``inertia_about_A_kg_m2``.
    """
    t = np.asarray(t, dtype=np.float64).ravel()
    x = np.asarray(x, dtype=np.float64).ravel()
    if t.shape != x.shape:
        raise ScenarioError(
            f"invalid value for `x`: {x.size} samples (allowed: as many as `t`, {t.size})"
        )
    if t_from is not None:
        keep = t >= float(t_from)
        t, x = t[keep], x[keep]
    text, source = (None, None) if scenario is None else _portable(scenario)
    return json.loads(_core.identify(t.tolist(), x.tolist(), text, source))
