"""Shared helpers: the reference values come from the C++ program (build/punchkit --format json), an independent
path to the library's results; it prints numbers with 17 significant digits, so they round-trip exactly."""
import json
import math
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PUNCHKIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def cli_path():
    p = os.environ.get("PUNCHKIT_CLI")
    if p:
        return p
    for c in (SOURCE_DIR / "build" / "punchkit",):
        if c.exists():
            return str(c)
    pytest.skip("the punchkit program is not built (set PUNCHKIT_CLI)")


def cli(*args, expect_rc=(0,)):
    """Runs the punchkit program with an argument list (no shell) and returns its parsed JSON output."""
    r = subprocess.run([cli_path(), *map(str, args), "--format", "json"], capture_output=True, text=True, timeout=300)
    assert r.returncode in expect_rc, f"punchkit {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}"
    return json.loads(r.stdout)


def same(a, b):
    """Exact equality of two floats, NaN equal to NaN (the CLI prints NaN as null)."""
    if b is None:
        return a is None or math.isnan(a)
    if isinstance(a, float) and math.isnan(a):
        return False
    return a == b


def assert_same(actual, expected, what=""):
    assert same(actual, expected), f"{what}: {actual!r} (Python) != {expected!r} (CLI)"
