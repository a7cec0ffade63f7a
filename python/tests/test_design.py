"""design() as ftk_design: the same designs for the same options and seed."""

import math

import numpy as np
import pytest

import ftk
from conftest import BASELINES, TEST_DATA, read_csv, run_tool


def test_4dof_design_is_optimal_and_measures_as_it_says(baseline):
    designs = ftk.design(baseline("4dof"))
    assert len(designs) == 1
    d = designs[0]
    assert d.design == 1 and d.seed == 1 and d.backend == "coordinate"
    assert d.status == "optimal" and d.measured
    # docs/theory.md §3.7: optimal within the tolerance 1e-3 of n*2*pi.
    assert d.optimal_size == pytest.approx(4 * 2 * math.pi, rel=1e-15)
    assert d.size >= (1 - 1e-3) * d.optimal_size
    assert d.fraction == pytest.approx(d.size / d.optimal_size, rel=1e-15)
    assert isinstance(d.robot, ftk.Robot) and d.robot.dof == 4
    # The design re-measured at the configuration it stands at gives the size it reports.
    again = ftk.measure(d.robot, ik_starts=16)
    assert again.size == d.size
    assert d.report.size == d.size
    np.testing.assert_array_equal(d.report.ranges, again.ranges)
    np.testing.assert_array_equal(d.report.q, d.robot.configuration)
    assert d.evaluations > 0 and d.seconds >= 0 and d.sweeps >= 0


def test_same_designs_as_ftk_design(baseline):
    out = run_tool("ftk_design", "--dh", BASELINES / "4dof.csv", "--restarts", 2, "--seed", 3,
                   "--backend", "coordinate")
    rows = read_csv(out)
    designs = ftk.design(baseline("4dof"), restarts=2, seed=3, backend="coordinate")
    assert len(rows) == len(designs)
    for row, d in zip(rows, designs):
        assert int(row["design"]) == d.design and int(row["seed"]) == d.seed
        assert row["status"] == d.status
        assert float(row["size_rad"]) == d.size
        assert int(row["evaluations"]) == d.evaluations
        for i in range(4):
            assert float(row[f"range_{i + 1}_rad"]) == d.report.ranges[i]
            assert math.radians(float(row[f"alpha_{i + 1}_deg"])) == pytest.approx(
                d.robot.alpha[i], abs=1e-15)
            assert float(row[f"a_{i + 1}_m"]) == d.robot.a[i]
            assert float(row[f"d_{i + 1}_m"]) == d.robot.d[i]


def test_restart_k_is_design_k_of_the_batch(baseline):
    robot = baseline("4dof")
    batch = ftk.design(robot, restarts=2, seed=5)
    second = ftk.design(robot, restarts=2, restart=2, seed=5)
    assert [d.design for d in second] == [2]
    assert second[0].size == batch[-1].size
    np.testing.assert_array_equal(second[0].robot.a, batch[-1].robot.a)


def test_threads_do_not_change_the_designs(baseline):
    robot = baseline("4dof")
    one = ftk.design(robot, restarts=2, seed=2, threads=1)
    two = ftk.design(robot, restarts=2, seed=2, threads=2)
    assert [(d.design, d.size) for d in one] == [(d.design, d.size) for d in two]


def test_not_redundant():
    robot = ftk.Robot.from_dh(TEST_DATA / "planar_2link.csv")
    (d,) = ftk.design(robot, task="planar")
    assert d.status == "not-redundant"
    assert d.robot is None and d.size is None and d.report is None and not d.measured


# ---- the history (docs/theory.md §3.7, "History") --------------------------------------------

def check_history(d):
    """What a history must be, whatever the run: one entry per evaluation, numbered 1..k; best
    non-decreasing, NaN only before the first measured evaluation; every best is a value some
    evaluation up to there measured, and no value measured exceeds the best after it by more
    than the designer's min_gain (1e-6 rad: smaller gains count as none); improved marks where
    best rose."""
    h = d.history
    k = len(h)
    assert k == d.evaluations
    assert h.evaluation.dtype == np.int64 and h.value.dtype == np.float64
    assert h.best.dtype == np.float64 and h.improved.dtype == np.bool_
    assert h.evaluation.shape == h.value.shape == h.best.shape == h.improved.shape == (k,)
    np.testing.assert_array_equal(h.evaluation, np.arange(1, k + 1))
    known = np.isfinite(h.best)
    if known.any():
        first = int(np.argmax(known))
        assert known[first:].all() and not known[:first].any()
        assert np.all(np.diff(h.best[first:]) >= 0)
        for i in range(first, k):
            assert h.best[i] in h.value[: i + 1]
    measured = np.isfinite(h.value)
    assert np.all(h.value[measured] <= h.best[measured] + 1e-6)
    rose = known & ~np.concatenate([[False], known[:-1]])
    rose[1:] |= known[1:] & known[:-1] & (h.best[1:] > h.best[:-1])
    np.testing.assert_array_equal(h.improved, rose)
    return h


def test_history_of_an_optimal_design(baseline):
    (d,) = ftk.design(baseline("4dof"), snap=0)
    h = check_history(d)
    # Restart 1 starts at the table's configuration, which reaches a singularity: the first
    # evaluation is the baseline, the run's first best.
    assert h.value[0] == h.best[0] and h.improved[0]
    # Without snap the best at the end is the design's objective (redundancy 1: the size).
    assert h.best[-1] == d.objective == d.size
    assert h.best[-1] >= (1 - 1e-3) * d.optimal_size
    assert h.improved.sum() >= 2


def test_history_with_random_starts_and_budget(baseline):
    designs = ftk.design(baseline("4dof"), restarts=3, seed=4, max_evaluations=40)
    assert len(designs) >= 2
    for d in designs:
        check_history(d)


def test_history_is_ftk_design_history(baseline, tmp_path):
    path = tmp_path / "h.csv"
    run_tool("ftk_design", "--dh", BASELINES / "4dof.csv", "--restarts", 2, "--seed", 3,
             "--max-evaluations", 60, "--history", path)
    rows = read_csv(path.read_text())
    designs = ftk.design(baseline("4dof"), restarts=2, seed=3, max_evaluations=60)
    expected = [(d.design, d.history) for d in designs]
    assert len(rows) == sum(len(h) for _, h in expected)
    cell = lambda text: float(text) if text else math.nan  # noqa: E731
    k = 0
    for design, h in expected:
        for i in range(len(h)):
            row = rows[k]
            k += 1
            assert int(row["design"]) == design and int(row["evaluation"]) == h.evaluation[i]
            np.testing.assert_array_equal([cell(row["size_rad"]), cell(row["best_size_rad"])],
                                          [h.value[i], h.best[i]])


def test_history_of_not_redundant_is_empty():
    robot = ftk.Robot.from_dh(TEST_DATA / "planar_2link.csv")
    (d,) = ftk.design(robot, task="planar")
    assert len(d.history) == 0 and d.history.value.shape == (0,)
