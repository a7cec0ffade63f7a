"""Shared paths and the C++ tools the bindings are compared with."""

import csv
import io
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BASELINES = REPO / "data" / "baselines"
TEST_DATA = REPO / "tests" / "data"
APPS_DATA = REPO / "tests" / "apps" / "data"


def _tool(name):
    """The C++ tool `name`: $FTK_BIN_DIR/name, else the README's CI build (build/ci/apps),
    else a release build; None when none was built (the comparisons are then skipped, or
    fail with FTK_REQUIRE_TOOLS=1; the checks against docs/theory.md's figures still run)."""
    candidates = []
    if os.environ.get("FTK_BIN_DIR"):
        candidates.append(pathlib.Path(os.environ["FTK_BIN_DIR"]) / name)
    candidates += [REPO / "build" / "ci" / "apps" / name, REPO / "build" / "release" / "apps" / name]
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    return None


def run_tool(name, *args):
    """Runs a C++ tool; returns its stdout (text). Skips the test when the tool is missing."""
    tool = _tool(name)
    if tool is None:
        message = f"{name} is not built (set FTK_BIN_DIR, or build the ci preset)"
        if os.environ.get("FTK_REQUIRE_TOOLS"):  # CI: the comparisons must run
            pytest.fail(message)
        pytest.skip(message)
    done = subprocess.run([str(tool), *map(str, args), "--quiet"], capture_output=True,
                          text=True, check=True, timeout=120)
    return done.stdout


def analyze_json(*args):
    """ftk_analyze's row as a dict (JSON: numbers with round-trip precision)."""
    return json.loads(run_tool("ftk_analyze", *args, "--format", "json"))


def read_csv(text):
    """The rows of a tool's CSV; an --out file's '#' metadata lines skipped."""
    return list(csv.DictReader(line for line in io.StringIO(text) if not line.startswith("#")))


@pytest.fixture(scope="session")
def baseline():
    import ftk

    return lambda name: ftk.Robot.from_dh(BASELINES / f"{name}.csv")
