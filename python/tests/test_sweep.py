"""ridesim.sweep on a LocalCluster of 2 worker processes: equal to the
serial loop exactly, whatever the finishing order, also when a worker is
killed mid-sweep."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import ridesim
from ridesim._sweep import assemble
from conftest import DESIGNS, SCENARIOS, assert_tables_equal


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
        silence_logs=40,
    )
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _tasks(duration_s: float, n: int):
    base = ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=duration_s)
    coil = ridesim.load_scenario(SCENARIOS / "paper-coil.toml").replace(duration_s=duration_s)
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    tasks = []
    for i in range(n):
        if i % 3 == 2:
            moved = d.with_hardpoints({"tie_rod_outer": d.hardpoints["tie_rod_outer"] + [0.0, 0.0, 0.5 * i]})
            tasks.append({"scenario": coil.replace(seed=i + 1), "front_design": moved, "label": f"coil-{i}", "z_mm": 0.5 * i})
        else:
            tasks.append({"scenario": base.replace(seed=i + 1), "label": f"paper-{i}", "z_mm": 0.0})
    return tasks


def _serial(tasks):
    return assemble(
        tasks,
        [ridesim.run(t["scenario"], t.get("front_design"), t.get("rear_design"), time_history=False).summary for t in tasks],
    )


def test_sweep_equals_the_serial_loop(client) -> None:
    tasks = _tasks(20.0, 9)
    table = ridesim.sweep(client, tasks, progress=False)
    serial = _serial(tasks)
    assert_tables_equal(table, serial)
    # A row per task and speed, by task then speed; labels carried.
    assert list(table["task"]) == [i for i in range(9) for _ in (0, 1)]
    assert list(table["speed_kmh"]) == [40.0, 80.0] * 9
    assert list(table["label"][:2]) == ["paper-0", "paper-0"]
    assert list(table)[:4] == ["task", "label", "z_mm", "speed_kmh"]
    # Each task carries its own seed: different roads, different ride.
    assert table["rms_body_accel_m_s2"][0] != table["rms_body_accel_m_s2"][2]


def test_a_worker_killed_mid_sweep_gives_the_identical_table(client) -> None:
    # Tasks of a few tenths of a second each, so that one is in flight.
    tasks = _tasks(60.0, 8)
    pids = list(client.run(os.getpid).values())
    killed = []

    def kill() -> None:
        # Once the first results are in, kill one worker's process outright.
        time.sleep(1.0)
        os.kill(pids[0], signal.SIGKILL)
        killed.append(pids[0])

    t = threading.Thread(target=kill)
    t.start()
    table = ridesim.sweep(client, tasks, progress=False)
    t.join()
    assert killed
    assert_tables_equal(table, _serial(tasks))
    # The nanny restarted the killed worker: a new process took its place.
    client.wait_for_workers(2, timeout=60)
    assert pids[0] not in client.run(os.getpid).values()
