"""ridesim from Python: double-wishbone kinematics, hardpoint optimization,
quarter/half-car ride with the front-to-rear delay tau = (a + b) / v, and
road roughness, with numpy arrays in and out.

A thin, typed layer over the Rust library the ``ridesim`` command uses: the
same names, units and columns as the command's CSV files. A *table* is a
dict from column name to a numpy array (float64 for numbers, str for text),
with the columns of the CSV file the command writes.

Long calls release the GIL and stop on Ctrl-C (KeyboardInterrupt); bad
input raises :class:`InputError` (a ``ValueError``) with the command's
one-line message. Designs, scenarios and results pickle, so they travel to
workers; :func:`sweep` maps :func:`run` over tasks on a Dask cluster
(``pip install ./python[dask]``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _ridesim
from ._ridesim import Design, InputError, Scenario

__all__ = [
    "Design",
    "InputError",
    "KinematicsResult",
    "OptimizeResult",
    "RunResult",
    "Scenario",
    "Table",
    "kinematics",
    "load_design",
    "load_scenario",
    "optimize",
    "road_roughness",
    "run",
    "sweep",
]

__version__ = "0.1.0"

#: A table: column name -> numpy array (the columns of the CSV file).
Table = Dict[str, np.ndarray]

PathLike = Union[str, "os.PathLike[str]"]


def _restore_design(text: str, origin: Optional[str]) -> Design:
    """Unpickles a design (pickled as its TOML text and origin)."""
    return Design.from_toml(text, origin)


def _restore_scenario(text: str, path: str, files: Dict[str, bytes]) -> Scenario:
    """Unpickles a scenario: its text, its path and the files it read,
    served from memory under their paths."""
    return _ridesim._scenario_from_state(text, path, files)


def load_design(path: PathLike) -> Design:
    """Reads, parses and validates a design file (TOML, mm)."""
    return _ridesim.load_design(os.fspath(path))


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a ride scenario file (TOML, SI), and the design
    and road files it names (held in memory, so that the scenario pickles
    with them)."""
    return _ridesim.load_scenario(os.fspath(path))


#: A design's bump and steer sweeps (``ridesim kinematics``): ``.bump``
#: (bump.csv, with the anti-percentages the design's ``[vehicle]`` inputs
#: allow), ``.steer`` (steer.csv, or None without a steer range),
#: ``.static`` (each bump.csv quantity at the design position), and
#: ``.summary`` (summary.csv) and ``.roll`` (roll.csv, -3 to 3 deg by 0.5),
#: computed on first use. Immutable; pickles as its tables and design.
KinematicsResult = _ridesim.KinematicsResult

#: ``kinematics(design, bump=(-30, 30, 1), steer=None)``: the bump sweep
#: over ``bump`` = (min, max, step) mm of wheel travel (+ bump) and, if
#: ``steer`` = (min, max, step) mm of rack travel is given, the steer sweep
#: (front designs only), as a :class:`KinematicsResult`. The extension's
#: function itself: the call adds nothing in Python.
kinematics = _ridesim.kinematics


def _speed_index(speeds_kmh: Sequence[float], speed_kmh: float) -> int:
    for i, v in enumerate(speeds_kmh):
        if abs(v - speed_kmh) <= 1e-9 * max(1.0, abs(v)):
            return i
    raise KeyError(f"speed {speed_kmh} km/h: the run's speeds are {list(speeds_kmh)} km/h")


@dataclass(frozen=True)
class RunResult:
    """A scenario's ride at each of its speeds (``ridesim run``)."""

    #: The speeds run, in the scenario's order (km/h).
    speeds_kmh: List[float]
    #: summary.csv: a row per speed.
    summary: Table
    _frf: List[Table] = field(repr=False)
    _time_history: List[Optional[Table]] = field(repr=False)
    #: A run with ``out``: each speed's time_history.csv, read on first use.
    _time_history_files: List[Optional[str]] = field(default_factory=list, repr=False)

    def frf(self, speed_kmh: float) -> Table:
        """frf.csv of one speed."""
        return self._frf[_speed_index(self.speeds_kmh, speed_kmh)]

    def time_history(self, speed_kmh: float) -> Table:
        """time_history.csv of one speed (t_s, road inputs, outputs)."""
        i = _speed_index(self.speeds_kmh, speed_kmh)
        h = self._time_history[i]
        if h is None and i < len(self._time_history_files) and self._time_history_files[i]:
            # A run with `out`: the file it wrote, read once.
            h = _ridesim.read_csv_table(self._time_history_files[i])
            self._time_history[i] = h
        if h is None:
            raise ValueError("this run kept no time history (run(..., time_history=False))")
        return h


def run(
    scenario: Scenario,
    front_design: Optional[Design] = None,
    rear_design: Optional[Design] = None,
    out: Optional[PathLike] = None,
    *,
    time_history: bool = True,
    threads: Optional[int] = None,
) -> RunResult:
    """Runs ``scenario`` at each of its speeds (in parallel, each from the
    scenario's seed). ``front_design`` / ``rear_design`` replace the design
    of a design-coupled axle (as ``--front-design`` / ``--rear-design``).
    With ``out`` it also writes exactly the files ``ridesim run --out`` writes
    (and ``time_history`` reads the time_history.csv written, on first use).
    ``time_history=False`` keeps no time history (a sweep's runs);
    ``threads`` caps the threads the run uses (default: all cores)."""
    r = _ridesim.run(
        scenario,
        front_design,
        rear_design,
        None if out is None else os.fspath(out),
        time_history,
        threads,
    )
    return RunResult(
        speeds_kmh=list(r["speeds_kmh"]),
        summary=r["summary"],
        _frf=list(r["frf"]),
        _time_history=list(r["time_history"]),
        _time_history_files=list(r.get("time_history_files", [])),
    )


@dataclass(frozen=True)
class OptimizeResult:
    """An optimization's outcome (``ridesim optimize``)."""

    #: The optimized design (optimized.toml).
    design: Design
    #: convergence.csv: a row per generation.
    history: Table
    #: pareto.csv (NSGA-II's front), or None for the GA.
    front: Optional[Table]


def optimize(
    design: Design,
    config_path: Optional[PathLike] = None,
    method: str = "ga",
    seed: int = 1,
    population: Optional[int] = None,
    generations: Optional[int] = None,
) -> OptimizeResult:
    """Optimizes the hardpoints of ``design`` with the study configuration
    at ``config_path`` (default: the paper's setup), by ``method`` "ga" (the
    paper's) or "nsga2", seeded; population and generations override the
    configuration's."""
    r = _ridesim.optimize(
        design,
        None if config_path is None else os.fspath(config_path),
        method,
        int(seed),
        population,
        generations,
    )
    return OptimizeResult(design=r["design"], history=r["history"], front=r["front"])


def road_roughness(
    path: Optional[PathLike] = None,
    lateral_offset_m: Optional[float] = None,
    *,
    distance_m: Optional[Any] = None,
    elevation_m: Optional[Any] = None,
) -> Table:
    """roughness.csv (IRI, rms, G_d(n0), ISO 8608 class per track) of a road
    file (OpenCRG .crg, profile .csv, or a scenario .toml), or of a profile
    given as arrays ``distance_m`` (increasing) and ``elevation_m`` (m)."""
    if path is not None:
        if distance_m is not None or elevation_m is not None:
            raise InputError("road_roughness: give a path or distance_m and elevation_m, not both")
        return _ridesim.road_roughness(os.fspath(path), lateral_offset_m)
    if distance_m is None or elevation_m is None:
        raise InputError("road_roughness: give a path, or both distance_m and elevation_m")
    if lateral_offset_m is not None:
        raise InputError("road_roughness: lateral_offset_m applies to an OpenCRG (.crg) file only")
    d = np.ascontiguousarray(distance_m, dtype=np.float64).ravel()
    z = np.ascontiguousarray(elevation_m, dtype=np.float64).ravel()
    return _ridesim.road_roughness_arrays(d, z)


def sweep(client: Any, tasks: Sequence[Mapping[str, Any]], *, progress: bool = True) -> Table:
    """Maps :func:`run` over ``tasks`` on the Dask cluster of ``client`` (a
    ``dask.distributed.Client``). A task is a dict with ``scenario`` and
    optional ``front_design`` / ``rear_design``; any other key is a label
    carried into the result. Returns one table, a row per task and speed:
    ``task`` (the task's index), the label keys, ``speed_kmh`` and the
    summary columns, ordered by task and speed whatever the number of
    workers or the order they finish in. Needs ``pip install ./python[dask]``."""
    from ._sweep import sweep as _sweep

    return _sweep(client, tasks, progress=progress)
