"""Shared helpers: the ridesim binary (RIDESIM_BIN, set by tests/python.rs)
and CSV files read as the API's tables are built (a column of numbers as
float64, an empty field NaN, any other column str)."""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path
from typing import Dict, List

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
DESIGNS = SCENARIOS / "designs"


def _binary() -> str:
    b = os.environ.get("RIDESIM_BIN")
    if b:
        return b
    for p in (ROOT / "target/release/ridesim", ROOT / "target/debug/ridesim"):
        if p.exists():
            return str(p)
    pytest.skip("no ridesim binary: set RIDESIM_BIN (tests/python.rs does)")
    raise AssertionError


@pytest.fixture(autouse=True)
def _at_root(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every test runs in the repository's root, as the CLI examples do."""
    monkeypatch.chdir(ROOT)


def cli(*args: str, ok: bool = True) -> subprocess.CompletedProcess:
    """Runs the ridesim binary in the repository's root."""
    p = subprocess.run(
        [_binary(), *map(str, args)], cwd=ROOT, capture_output=True, text=True
    )
    if ok and p.returncode != 0:
        raise AssertionError(f"ridesim {' '.join(map(str, args))} failed:\n{p.stderr}")
    return p


def cli_error(*args: str) -> str:
    """The one-line message of a failing command (its `error: ` removed)."""
    p = cli(*args, ok=False)
    assert p.returncode != 0, p.stdout
    lines = [l for l in p.stderr.splitlines() if l.startswith("error: ")]
    assert len(lines) == 1, p.stderr
    return lines[0][len("error: "):]


def _column(fields: List[str]) -> np.ndarray:
    try:
        return np.array([float(f) if f != "" else np.nan for f in fields], dtype=np.float64)
    except ValueError:
        return np.asarray(fields, dtype=str)


def read_csv(path: Path) -> Dict[str, np.ndarray]:
    """A CSV file as a table."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {h: _column([r[i] for r in body]) for i, h in enumerate(header)}


def assert_tables_equal(api: Dict[str, np.ndarray], file: Dict[str, np.ndarray], skip=()) -> None:
    """The same columns in the same order, and every value equal to the
    digit (NaN where the CSV field is empty)."""
    assert list(api) == list(file), (list(api), list(file))
    for k in api:
        if k in skip:
            continue
        a, b = api[k], file[k]
        assert a.shape == b.shape, (k, a.shape, b.shape)
        if a.dtype.kind == "f":
            assert b.dtype.kind == "f", k
            assert np.array_equal(a, b, equal_nan=True), (k, a[:5], b[:5])
        else:
            assert list(a) == list(b), (k, a[:5], b[:5])
