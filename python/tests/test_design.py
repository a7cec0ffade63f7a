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
