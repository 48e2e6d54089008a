#!/usr/bin/env python3
"""Hardpoint tolerance study on Dask: how much do manufacturing tolerances
move the toe and camber change in ride, and the ride comfort?

Draws N perturbed designs of paper-original (every hardpoint coordinate
moved by a uniform +-0.5 mm, seeded), runs each through the nonlinear ride
of scenarios/paper-coil-nonlinear.toml at 40 and 80 km/h on a Dask cluster
(a LocalCluster by default, --scheduler ADDRESS for a running one), and
writes into --out:

- tolerance_study.csv: a row per design and speed (task, design, speed_kmh
  and summary.csv's columns);
- tolerance_summary.csv: per speed and quantity the mean, standard
  deviation, 5 / 50 / 95 % quantiles, and the original's and the GA
  design's values;
- tolerance_study.png: the histograms of the front toe and camber change
  in ride (rms, deg) and of the Wk-weighted body acceleration (m/s^2), a
  row per speed, the original and the GA design marked.

Needs the package with Dask and matplotlib:
    pip install './python[dask,plot]'
    python examples/tolerance_study.py 200
    python examples/tolerance_study.py 1000 --scheduler tcp://10.0.0.5:8786
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import time
from pathlib import Path

import numpy as np

import ridesim

ROOT = Path(__file__).resolve().parents[1]
QUANTITIES = [
    ("rms_toe_change_front_deg", "front toe change in ride, rms (deg)"),
    ("rms_camber_change_front_deg", "front camber change in ride, rms (deg)"),
    ("wk_rms_body_accel_m_s2", "Wk-weighted body acceleration, rms (m/s²)"),
]


def perturbed_designs(design: ridesim.Design, n: int, tolerance_mm: float, seed: int):
    """`n` designs with every hardpoint coordinate moved by a uniform
    draw in [-tolerance, +tolerance] mm (one seeded stream, so the same
    seed gives the same designs)."""
    rng = np.random.default_rng(seed)
    points = design.hardpoints
    names = sorted(points)
    out = []
    for _ in range(n):
        offsets = rng.uniform(-tolerance_mm, tolerance_mm, size=(len(names), 3))
        out.append(design.with_hardpoints({k: points[k] + offsets[i] for i, k in enumerate(names)}))
    return out


def write_csv(path: Path, table) -> None:
    columns = list(table)
    rows = len(table[columns[0]])
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in range(rows):
            w.writerow([_field(table[c][r]) for c in columns])


def _field(v) -> str:
    if isinstance(v, (float, np.floating)):
        return "" if np.isnan(v) else repr(float(v))
    return str(v)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("n", type=int, help="number of perturbed designs")
    p.add_argument("--seed", type=int, default=1, help="seed of the tolerance draws (default 1)")
    p.add_argument("--tolerance-mm", type=float, default=0.5, help="+- range of each coordinate (default 0.5)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster workers (default: the cores)")
    p.add_argument("--out", type=Path, default=ROOT / "results/tolerance-study", help="output folder")
    p.add_argument("--duration-s", type=float, default=None, help="shorten the scenario's runs (default: as the file)")
    args = p.parse_args()
    if args.n < 1:
        p.error("n must be at least 1")

    import distributed
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenario = ridesim.load_scenario(ROOT / "scenarios/paper-coil-nonlinear.toml").replace(speeds_kmh=[40.0, 80.0])
    if args.duration_s is not None:
        scenario = scenario.replace(duration_s=args.duration_s)
    original = ridesim.load_design(ROOT / "scenarios/designs/paper-original.toml")
    # The study's GA design: the paper's GA setup, seed 1 (as `ridesim study`).
    ga = ridesim.optimize(original, ROOT / "scenarios/optimize-paper.toml", method="ga", seed=1).design
    tasks = [
        {"scenario": scenario, "front_design": original, "design": "original"},
        {"scenario": scenario, "front_design": ga, "design": "ga"},
    ]
    for i, d in enumerate(perturbed_designs(original, args.n, args.tolerance_mm, args.seed)):
        tasks.append({"scenario": scenario, "front_design": d, "design": f"perturbed-{i}"})

    if args.scheduler:
        client = distributed.Client(args.scheduler)
        cluster = None
    else:
        cluster = distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None)
        client = distributed.Client(cluster)
    workers = len(client.scheduler_info()["workers"])
    print(f"{len(tasks)} designs x {len(scenario.speeds_kmh)} speeds on {workers} Dask workers ({client.dashboard_link or 'no dashboard'})")
    started = time.monotonic()
    table = ridesim.sweep(client, tasks)
    elapsed = time.monotonic() - started
    client.close()
    if cluster is not None:
        cluster.close()
    print(f"sweep: {elapsed:.1f} s ({elapsed / len(tasks) * workers:.3f} s per design per worker)")

    args.out.mkdir(parents=True, exist_ok=True)
    write_csv(args.out / "tolerance_study.csv", table)
    kind = table["design"]
    speeds = sorted(set(table["speed_kmh"].tolist()))
    summary = {k: [] for k in ["speed_kmh", "quantity", "mean", "std", "p5", "p50", "p95", "original", "ga", "designs"]}
    fig, axes = plt.subplots(len(speeds), len(QUANTITIES), figsize=(16, 4.2 * len(speeds)), squeeze=False)
    for row, v in enumerate(speeds):
        at = table["speed_kmh"] == v
        pert = at & np.char.startswith(kind.astype(str), "perturbed-")
        for col, (q, label) in enumerate(QUANTITIES):
            values = table[q][pert]
            o = float(table[q][at & (kind == "original")][0])
            g = float(table[q][at & (kind == "ga")][0])
            for k, x in zip(summary, [v, q, values.mean(), values.std(ddof=1) if len(values) > 1 else 0.0,
                                      *np.quantile(values, [0.05, 0.5, 0.95]), o, g, len(values)]):
                summary[k].append(x)
            ax = axes[row][col]
            ax.hist(values, bins=min(50, max(10, len(values) // 10)), color="#4c72b0", alpha=0.8,
                    label=f"±{args.tolerance_mm} mm designs (n = {len(values)})")
            ax.axvline(o, color="#c44e52", lw=2, label=f"paper-original {o:.4g}")
            # The axis spans the perturbed designs and the original; the GA
            # design, where far outside (its toe change is ~1000x smaller),
            # is named at the edge instead of squeezing the histogram.
            lo, hi = min(values.min(), o), max(values.max(), o)
            pad = 0.08 * (hi - lo) if hi > lo else 0.01 * abs(hi) + 1e-12
            lo, hi = lo - pad, hi + pad
            if lo <= g <= hi or (g < lo and lo - g < 0.5 * (hi - lo)) or (g > hi and g - hi < 0.5 * (hi - lo)):
                lo, hi = min(lo, g - pad), max(hi, g + pad)
                ax.axvline(g, color="#55a868", lw=2, ls="--", label=f"GA design {g:.4g}")
            else:
                side = "left" if g < lo else "right"
                ax.plot([], [], color="#55a868", lw=2, ls="--", label=f"GA design {g:.4g} (off the axis, {side})")
            ax.set_xlim(lo, hi)
            ax.yaxis.get_major_locator().set_params(integer=True)
            ax.set_xlabel(label)
            ax.set_ylabel("designs")
            ax.set_title(f"{v:g} km/h")
            ax.legend(fontsize=8)
    fig.suptitle(
        f"Hardpoint tolerance ±{args.tolerance_mm} mm on every coordinate of paper-original: "
        f"nonlinear ride ({scenario.name}, {scenario.duration_s:g} s per speed, seed {args.seed})"
    )
    fig.tight_layout()
    fig.savefig(args.out / "tolerance_study.png", dpi=100)
    write_csv(args.out / "tolerance_summary.csv", {k: np.asarray(v) for k, v in summary.items()})
    for f in ("tolerance_study.csv", "tolerance_summary.csv", "tolerance_study.png"):
        print(f"wrote {args.out / f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
