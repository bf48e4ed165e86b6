"""Type hints of the mrarm Python package (see docs/python.md)."""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Scenario = Union[str, "os.PathLike[str]"]
"""A preset name (``"default"``), a path to a TOML scenario file, or TOML text."""

Value = Union[bool, int, float, str, Sequence[Union[bool, int, float, str]]]
"""A scenario value: TOML's types (a float is written with its shortest exact digits)."""

__all__: List[str]

class ScenarioError(ValueError):
    """The mrarm core refused a scenario, an override or an argument, or a run diverged; the
    message is the core's and names the key, the value and what is allowed."""

class SimulationResult:
    """The result of :func:`simulate`."""

    summary: Dict[str, Any]
    """The run's metrics with the names of ``mrarm simulate --summary``: ``rms_dB``, ``peak_dB``,
    ``rms_dC``, ``peak_dC``, ``rms_dC_z``, ``peak_dC_z`` [m], ``settling_time_C`` [s], ``F_zef``
    [N] (``None`` with prescribed motion), ``F_z_ref`` [N], ``peak_R1``, ``peak_R2``, ``rms_R1``,
    ``rms_R2`` [N], ``energy_1``, ``energy_2`` [J], ``coil_power`` [W], ``temperature_end``
    [degC], ``duration`` [s], ``samples``, ``dt`` [s]; the quarter car adds ``rms_body_acc``
    [m/s^2]."""
    columns: Dict[str, npt.NDArray[np.float64]]
    """Each CSV column of ``mrarm simulate --out`` (SI units, temperatures in degC), in order."""

    def __init__(self, summary: Dict[str, Any], columns: Dict[str, npt.NDArray[np.float64]]) -> None: ...
    def to_pandas(self) -> Any:
        """The columns as a ``pandas.DataFrame``; raises ImportError without pandas."""

def simulate(scenario: Scenario, overrides: Optional[Mapping[str, Value]] = None) -> SimulationResult:
    """Runs a scenario, as ``mrarm simulate``; ``overrides`` sets keys as ``--set`` does.

    Raises ScenarioError for an unknown preset or key, a refused value, or a diverging run."""

def keys() -> List[Dict[str, Any]]:
    """Every scenario key of the parameter registry, as ``mrarm keys --json``: dicts with
    ``key``, ``group``, ``unit``, ``kind``, ``default``, ``min``, ``max`` (``None`` where
    unbounded), ``min_open``, ``max_open``, ``choices``, ``models``, ``doc`` and ``ui``."""

def outputs() -> List[Dict[str, str]]:
    """Every output column and summary metric, as ``mrarm outputs --json``: dicts with
    ``table`` (robot, quarter-car, summary), ``name``, ``unit`` and ``meaning``."""

def presets() -> List[Dict[str, str]]:
    """The presets, as ``mrarm presets``: dicts with ``name`` and ``description``."""

Grid = Mapping[Union[str, Tuple[str, ...]], Sequence[Any]]
"""key -> values; a tuple of keys with tuples of values is one linked axis."""

def grid_points(grid: Grid) -> List[Dict[str, Value]]:
    """The full grid (key -> values) as one dict per point, the last key varying fastest; a
    tuple of keys, e.g. ``("control.current1", "control.current2")``, with tuples of values
    is one linked axis."""

def sweep(
    scenario: Scenario,
    grid: Grid,
    metrics: Union[str, Sequence[str]],
    overrides: Optional[Mapping[str, Value]] = None,
    client: Any = None,
    chunk_size: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """A full grid over scenario keys, as ``mrarm sweep``: one dict per point in grid order with
    the grid's keys and the ``metrics`` (summary names; ``nan`` where one does not apply).

    ``client=None`` runs on the core's thread pool; a ``dask.distributed.Client`` sends chunks of
    ``chunk_size`` points (default: about four tasks per worker thread) to its workers, each of
    which imports mrarm. The numbers are the same either way, and the same as the command line's.
    Every point and metric name is checked before the first run (ScenarioError)."""

def modes(
    scenario: Scenario,
    overrides: Optional[Mapping[str, Value]] = None,
    fixed_hull: bool = False,
    velocity: float = ...,
) -> Dict[str, Any]:
    """The linearised system's modes, as ``mrarm modes --json``: ``coordinates`` (list of names),
    ``frequency_hz`` [Hz] and ``damping_ratio`` [-] (arrays, by frequency), ``shapes`` (array,
    modes x coordinates, largest component 1), ``equivalent_damping`` [N s/m] of the two dampers
    at rod-speed amplitude ``velocity`` [m/s], and ``velocity``. ``fixed_hull``: the arm alone."""

def frf(
    scenario: Scenario,
    input: str = ...,
    output: str = ...,
    fmin: float = ...,
    fmax: float = ...,
    points: int = ...,
    nonlinear: bool = False,
    amplitude: float = ...,
    velocity: float = ...,
    overrides: Optional[Mapping[str, Value]] = None,
) -> Dict[str, npt.NDArray[np.float64]]:
    """Transmissibility, as ``mrarm frf``: ``input`` is ``z_A``, ``theta`` or ``road``;
    ``output`` one of ``dC_z, dC_x, dB_z, dB_x, q1, q2, z, theta`` (robot) or ``z_s, z_u``
    (quarter car). Linear (dampers equivalent at ``velocity`` [m/s]) or, with ``nonlinear``,
    stepped sines of ``amplitude`` [m or rad]. Returns ``f`` [Hz], ``magnitude``, ``phase_deg``."""

def damper_loop(
    model: Optional[str] = None,
    current: Optional[float] = None,
    voltage: Optional[float] = None,
    amplitude: float = ...,
    frequency: float = ...,
    cycles: int = ...,
    scenario: Optional[Scenario] = None,
    damper: int = ...,
    overrides: Optional[Mapping[str, Value]] = None,
) -> Dict[str, Any]:
    """A sinusoidal stroke test of one damper, as ``mrarm damper``: ``model`` (bingham,
    bouc-wen, maxwell, viscous, none), ``current`` [A] or ``voltage`` [V, Bouc-Wen], stroke
    ``amplitude`` [m] at ``frequency`` [Hz] for ``cycles``; the damper of ``scenario`` (1 at A, 2
    at B) or Spencer's prototype. Returns arrays ``t`` [s], ``x`` [m], ``v`` [m/s], ``F`` [N],
    ``work`` [J], ``temperature`` [degC] and ``current`` [A]."""

def identify(
    t: Sequence[float] | npt.ArrayLike,
    x: Sequence[float] | npt.ArrayLike,
    t_from: Optional[float] = None,
    scenario: Optional[Scenario] = None,
) -> Dict[str, Any]:
    """Dominant frequency and damping ratio of a uniformly sampled oscillation, as
    ``mrarm identify --json`` (from ``t_from`` [s] on); with ``scenario`` also the joint-A
    stiffness [N m/rad] and resistance [N m s/rad] of its arm that would give them."""
