"""ridesim.sweep: run over a list of tasks on a Dask cluster.

Each task is one ``run`` on a worker (its scenario, with its own seed, and
its designs travel pickled: a design as its TOML text, a scenario with the
files it names), with one thread per task (Dask gives the parallelism).
Results stream back as they finish; the table is assembled by task index,
so it does not depend on the number of workers or the order they finish
in. A worker that dies mid-task (the nanny restarts it) has its tasks
rerun elsewhere by Dask; as every task is a pure function of its inputs,
the rerun gives the identical row.
"""

from __future__ import annotations

import sys
import time
from typing import Any, Dict, List, Mapping, Optional, Sequence

import numpy as np

_RESERVED = ("scenario", "front_design", "rear_design")


def _run_task(index: int, scenario: Any, front_design: Any, rear_design: Any) -> Dict[str, np.ndarray]:
    """One task on a worker: its summary table (time histories not kept)."""
    import ridesim

    result = ridesim.run(scenario, front_design, rear_design, time_history=False, threads=1)
    return result.summary


class _Progress:
    """A one-line progress display on stderr: tasks done of all, rate, ETA."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total = total
        self.enabled = enabled and total > 0
        self.start = time.monotonic()
        self.last = 0.0

    def update(self, done: int) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if done < self.total and now - self.last < 0.2:
            return
        self.last = now
        elapsed = now - self.start
        rate = done / elapsed if elapsed > 0 else 0.0
        eta = f"{(self.total - done) / rate:.0f} s" if rate > 0 else "?"
        width = 30
        filled = int(width * done / self.total)
        bar = "=" * filled + " " * (width - filled)
        sys.stderr.write(
            f"\rridesim.sweep [{bar}] {done}/{self.total} tasks, {rate:.2f}/s, ETA {eta} "
        )
        if done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _labels(tasks: Sequence[Mapping[str, Any]]) -> List[str]:
    """The label keys of the tasks, in first-seen order."""
    keys: List[str] = []
    for t in tasks:
        for k in t:
            if k not in _RESERVED and k not in keys:
                keys.append(k)
    for k in keys:
        if k in ("task", "speed_kmh"):
            raise ValueError(f"sweep: task label {k!r} is a column of the result; rename it")
    return keys


def assemble(tasks: Sequence[Mapping[str, Any]], summaries: Sequence[Mapping[str, np.ndarray]]) -> Dict[str, np.ndarray]:
    """One table from each task's summary (by task index): ``task``, the
    label keys, then the summary columns (``speed_kmh`` first)."""
    labels = _labels(tasks)
    columns: List[str] = []
    for s in summaries:
        for c in s:
            if c not in columns:
                columns.append(c)
    out: Dict[str, List[Any]] = {"task": []}
    for k in labels:
        out[k] = []
    for c in columns:
        out[c] = []
    for i, (t, s) in enumerate(zip(tasks, summaries)):
        rows = len(next(iter(s.values()))) if s else 0
        for r in range(rows):
            out["task"].append(i)
            for k in labels:
                out[k].append(t.get(k))
            for c in columns:
                col = s.get(c)
                out[c].append(col[r] if col is not None else np.nan)
    table: Dict[str, np.ndarray] = {}
    for k, v in out.items():
        table[k] = np.asarray(v)
    return table


def sweep(client: Any, tasks: Sequence[Mapping[str, Any]], *, progress: bool = True) -> Dict[str, np.ndarray]:
    """See :func:`ridesim.sweep`."""
    try:
        from distributed import as_completed
    except ImportError as e:  # pragma: no cover - the message is the point
        raise ImportError("ridesim.sweep needs Dask: pip install './python[dask]'") from e
    tasks = list(tasks)
    for i, t in enumerate(tasks):
        if "scenario" not in t:
            raise ValueError(f"sweep: task {i} has no 'scenario'")
    _labels(tasks)
    futures = [
        client.submit(
            _run_task,
            i,
            t["scenario"],
            t.get("front_design"),
            t.get("rear_design"),
            key=f"ridesim-run-{i}-{_token(t)}",
            pure=False,
        )
        for i, t in enumerate(tasks)
    ]
    index = {f.key: i for i, f in enumerate(futures)}
    summaries: List[Optional[Mapping[str, np.ndarray]]] = [None] * len(tasks)
    display = _Progress(len(tasks), progress)
    done = 0
    display.update(0)
    try:
        for future, summary in as_completed(futures, with_results=True):
            summaries[index[future.key]] = summary
            done += 1
            display.update(done)
    except BaseException:
        client.cancel(futures)
        raise
    return assemble(tasks, [s for s in summaries if s is not None])


def _token(task: Mapping[str, Any]) -> str:
    """A short unique suffix for a task's Dask key (tasks may repeat)."""
    import uuid

    return uuid.uuid4().hex[:12]
