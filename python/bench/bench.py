#!/usr/bin/env python3
"""The Python package's speed (a benchmark script, not a timed test).

1. A call's overhead: ``kinematics`` of 61 points (bump -30..30 mm, its
   tables converted to numpy) against the Rust criterion benches:
   ``cargo bench --bench kinematics -- "bump sweep"`` (the sweep alone) and
   ``-- "kinematics as the Python API computes it"`` (the same work as the
   call, ``report::kinematics_tables``: the linkage from the design, the
   sweep, its anti columns and static values as tables of numbers; the
   summary and roll sweep, computed on first use, are not in either).
   Their estimates are read from target/criterion when present. The
   call is also alternated with the library's same work timed inside the
   extension (``_ridesim._time_kinematics_tables``), in one process, which
   a drifting machine's speed cancels out of.
2. ``run(paper.toml, out=DIR)`` against the CLI's wall time
   (``ridesim run scenarios/paper.toml --out DIR --quiet``), the median of
   several runs each.
3. The sweep's scaling: the throughput of a LocalCluster of 2 worker
   processes against 1, on tasks of >= 0.2 s (paper.toml at one speed, its
   road lengthened until a task takes that long).

Run from the repository's root in the package's environment, after
``cargo build --release`` (and the benches, for item 1):

    python python/bench/bench.py [--repeat 7]

Numbers are noisy on a shared machine: re-run if in doubt.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import ridesim

ROOT = Path(__file__).resolve().parents[2]


def criterion_estimate_s(bench: str) -> float | None:
    """The median estimate (s) of a criterion bench, if it has run."""
    folder = ROOT / "target/criterion" / bench.replace("/", "_").replace(" ", "_") / "new/estimates.json"
    candidates = [folder] + list((ROOT / "target/criterion").glob("*/new/estimates.json"))
    for f in candidates:
        if not f.exists():
            continue
        bench_json = f.parent / "benchmark.json"
        if bench_json.exists() and json.loads(bench_json.read_text()).get("title") == bench:
            return json.loads(f.read_text())["median"]["point_estimate"] * 1e-9
    return None


def kinematics_overhead(repeat: int) -> None:
    d = ridesim.load_design(ROOT / "scenarios/designs/paper-original.toml")
    ridesim.kinematics(d)
    n = 2000
    # The call and the library's same work without Python, alternated in
    # this process (this machine's speed drifts by 15 % or more between
    # runs): the ratio of each round, and its median over the rounds.
    py_t, rust_t = [], []
    for _ in range(repeat):
        rust_t.append(ridesim._ridesim._time_kinematics_tables(d, n))
        py_t.append(timeit.timeit(lambda: ridesim.kinematics(d), number=n) / n)
    ratios = sorted(p / r for p, r in zip(py_t, rust_t))
    py_med, rust_med = statistics.median(py_t), statistics.median(rust_t)
    print(f"kinematics(61 points), Python call with numpy tables: {py_med * 1e6:.1f} us median "
          f"({min(py_t) * 1e6:.1f} best) of {repeat} x {n} calls")
    print(f"  the same work in Rust, alternated with it in this process: {rust_med * 1e6:.1f} us median "
          f"-> Python / Rust = {statistics.median(ratios):.2f}x median of the rounds "
          f"({ratios[0]:.2f}-{ratios[-1]:.2f})")
    # The summary and roll tables, on a result's first `.summary`.
    with_summary = min(timeit.repeat(lambda: ridesim.kinematics(d).summary, number=n // 4, repeat=5)) / (n // 4)
    first_summary = with_summary - min(py_t)
    rust = criterion_estimate_s("kinematics summary tables as the Python API computes them")
    print(f"  a result's first .summary (and .roll): {first_summary * 1e6:.1f} us"
          + ("" if rust is None else f"; its Rust bench: {rust * 1e6:.1f} us -> {first_summary / rust:.2f}x"))
    for bench in ("bump sweep -30..30 step 1 (61 points)", "kinematics as the Python API computes it"):
        rust = criterion_estimate_s(bench)
        if rust is None:
            print(f"  Rust bench {bench!r}: not run (cargo bench --bench kinematics)")
        else:
            print(f"  Rust bench {bench!r} (criterion's median): {rust * 1e6:.1f} us -> Python / Rust = "
                  f"{py_med / rust:.2f}x")


def run_against_cli(repeat: int) -> None:
    exe = ROOT / "target/release/ridesim"
    if not exe.exists():
        print("run: no target/release/ridesim (cargo build --release)")
        return
    s = ridesim.load_scenario(ROOT / "scenarios/paper.toml")
    tmp = Path(tempfile.mkdtemp())
    cli_t, api_t = [], []
    try:
        for i in range(repeat):
            t = time.perf_counter()
            subprocess.run([str(exe), "run", "scenarios/paper.toml", "--out", str(tmp / "cli"), "--quiet"],
                           cwd=ROOT, check=True, capture_output=True)
            cli_t.append(time.perf_counter() - t)
            t = time.perf_counter()
            ridesim.run(s, out=tmp / "api")
            api_t.append(time.perf_counter() - t)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    c, a = statistics.median(cli_t), statistics.median(api_t)
    print(f"run(paper.toml, out=DIR): {a * 1e3:.0f} ms; CLI `ridesim run ... --out DIR`: {c * 1e3:.0f} ms "
          f"-> API / CLI = {a / c:.3f}")
    s0 = time.perf_counter()
    ridesim.run(s)
    print(f"run(paper.toml) in memory (no file, no PNG): {(time.perf_counter() - s0) * 1e3:.0f} ms")


def sweep_scaling(tasks_n: int, rounds: int) -> None:
    try:
        import distributed
    except ImportError:
        print("sweep: dask.distributed not installed (pip install './python[dask]')")
        return
    # The run long enough for a task of >= 0.2 s here (120 s of road, or
    # a multiple): a faster machine gets a longer road, not shorter tasks.
    s = ridesim.load_scenario(ROOT / "scenarios/paper.toml").replace(speeds_kmh=[60.0])
    t0 = time.perf_counter()
    ridesim.run(s, time_history=False, threads=1)
    task_s = time.perf_counter() - t0
    if task_s < 0.25:
        s = s.replace(duration_s=s.duration_s * math.ceil(0.25 / task_s))
        t0 = time.perf_counter()
        ridesim.run(s, time_history=False, threads=1)
        task_s = time.perf_counter() - t0
    print(f"sweep: one task (paper.toml at 60 km/h, {s.duration_s:.0f} s, one thread) takes {task_s:.3f} s")
    # 1 and 2 workers alternated, `rounds` times (this machine's speed
    # drifts between runs): each round's ratio, and the median.
    ratios = []
    for r in range(rounds):
        throughput = {}
        for workers in (1, 2):
            with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None,
                                          silence_logs=40) as cluster, distributed.Client(cluster) as client:
                tasks = [{"scenario": s.replace(seed=i + 1)} for i in range(4)]
                ridesim.sweep(client, tasks, progress=False)  # warm the workers up
                tasks = [{"scenario": s.replace(seed=i + 1)} for i in range(tasks_n)]
                t = time.perf_counter()
                ridesim.sweep(client, tasks, progress=False)
                throughput[workers] = tasks_n / (time.perf_counter() - t)
        ratios.append(throughput[2] / throughput[1])
        print(f"  round {r + 1}: 1 worker {throughput[1]:.2f} tasks/s, 2 workers {throughput[2]:.2f} tasks/s "
              f"-> {ratios[-1]:.2f}x")
    print(f"  2 workers / 1 worker = {statistics.median(ratios):.2f}x median of {rounds} rounds "
          f"({min(ratios):.2f}-{max(ratios):.2f})")


def main() -> int:
    p = argparse.ArgumentParser(description="ridesim Python package benchmarks")
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--tasks", type=int, default=24, help="sweep tasks per cluster size")
    p.add_argument("--rounds", type=int, default=3, help="sweep rounds of 1 then 2 workers")
    args = p.parse_args()
    os.chdir(ROOT)
    kinematics_overhead(args.repeat)
    run_against_cli(args.repeat)
    sweep_scaling(args.tasks, args.rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
