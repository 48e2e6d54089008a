"""Ctrl-C (KeyboardInterrupt) stops a long run within a second; the GIL is
released while it runs."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

import ridesim
from conftest import SCENARIOS


def _long_scenario() -> ridesim.Scenario:
    # 2 x 20000 s at 1 ms: 4e7 steps, minutes of work; no time history kept.
    return ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=20000.0)


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to self")
def test_keyboard_interrupt_stops_a_long_run_within_a_second() -> None:
    s = _long_scenario()
    sent = []

    def interrupt() -> None:
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    # Python's own Ctrl-C handler, whatever this process inherited: a
    # process started in the background of a shell ignores SIGINT, and
    # Python then installs none.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.5, interrupt)
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ridesim.run(s, time_history=False)
    finally:
        signal.signal(signal.SIGINT, previous)
    stopped = time.monotonic()
    timer.join()
    assert sent, "the run ended before the interrupt was sent"
    assert stopped - sent[0] < 1.0, f"{stopped - sent[0]:.3f} s from Ctrl-C to KeyboardInterrupt"
    assert sent[0] - started >= 0.45


def test_the_gil_is_released_during_a_run() -> None:
    """A Python thread keeps counting while the run computes (2 x 3000 s
    at 1 ms: about 1 s here, 0.1 s for 300 s was too short to count on)."""
    s = ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=3000.0)
    ticks = []
    stop = threading.Event()

    def count() -> None:
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    t = threading.Thread(target=count)
    t.start()
    started = time.monotonic()
    ridesim.run(s, time_history=False)
    elapsed = time.monotonic() - started
    stop.set()
    t.join()
    during = [x for x in ticks if started <= x <= started + elapsed]
    # The counter ticks every 10 ms; holding the GIL would starve it.
    assert elapsed > 0.2, elapsed
    assert len(during) >= 0.3 * elapsed / 0.01, (len(during), elapsed)
