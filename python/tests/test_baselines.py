"""The three baselines: the figures of docs/theory.md §4, and the same numbers as ftk_analyze
(bit for bit: the same compiled measure runs)."""

import math

import numpy as np
import pytest

import ftk
from conftest import BASELINES, analyze_json

TWO_PI = 2 * math.pi

# docs/theory.md §4, "The figures ftk must meet": size, per-joint ranges [rad], and the
# tolerances of the C++ tests that check the same rows. The redundancy-1 figures are met to
# their two decimals (the tracer's, tests/measure/manifold_tracer_test.cpp); the 8-joint
# row's were re-measured by an independent locked-joint sweep whose grid and bisection differ
# from ftk's, so they hold to 0.05 rad per joint and 0.1 rad in all (locked_joint_test.cpp).
FIGURES = {
    "4dof": (14.67, [TWO_PI, 2.34, 2.22, 3.82], 0.01, 0.01),
    "pa10": (35.90, [TWO_PI, TWO_PI, TWO_PI, 0, TWO_PI, 4.48, TWO_PI], 0.01, 0.01),
    "8dof": (41.85, [TWO_PI, 3.93, TWO_PI, 4.15, 4.15, TWO_PI, 4.49, TWO_PI], 0.1, 0.05),
}


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_reference_figures(name, baseline):
    size, ranges, size_tol, range_tol = FIGURES[name]
    r = ftk.measure(baseline(name))
    assert r.size == pytest.approx(size, abs=size_tol)
    np.testing.assert_allclose(r.ranges, ranges, atol=range_tol)
    # The optimum n*2*pi: 25.13, 43.98, 50.27 (docs/theory.md (1.3)).
    assert r.optimal_size == pytest.approx(len(ranges) * TWO_PI, rel=1e-15)
    assert r.fraction == pytest.approx(r.size / r.optimal_size, rel=1e-15)


def test_4dof_single_manifold(baseline):
    # §4: the manifold through the table θ alone (no IK starts for further manifolds).
    r = ftk.measure(baseline("4dof"), ik_starts=0)
    assert r.size == pytest.approx(11.96, abs=0.01)
    np.testing.assert_allclose(r.ranges, [TWO_PI, 1.37, 2.22, 2.09], atol=0.01)
    assert r.manifolds == 1


def test_8dof_elbow_closed_form(baseline):
    # §4 (4.1): the elbow triangle forces sin θ4 · sin θ5 = −0.506, so joints 4 and 5 have the
    # range 2(π − 2 asin 0.506) (0.506 is itself rounded to 3 digits).
    r = ftk.measure(baseline("8dof"))
    expected = 2 * (math.pi - 2 * math.asin(0.506))
    assert r.ranges[3] == pytest.approx(expected, abs=5e-3)
    assert r.ranges[4] == pytest.approx(expected, abs=5e-3)
    assert r.redundancy == 2
    assert r.size_locked == pytest.approx(41.85, abs=0.1)
    assert r.size_eq7 is not None and r.size_eq7 <= r.size + 1e-12


def test_pa10_singular_torus(baseline):
    # §4: at the table θ the PA-10 is singular with σ5 = σ6 = 0 (a 2-D torus of rank-2 singular
    # configurations); the elbow's range is 0.
    r = ftk.measure(baseline("pa10"), kinematics_only=True)
    assert r.sigma.shape == (6,)
    assert r.sigma[4] / r.sigma[0] < 1e-12 and r.sigma[5] / r.sigma[0] < 1e-12
    assert r.size is None and r.ranges is None and not r.measured


@pytest.mark.parametrize("name", ["4dof", "pa10", "8dof"])
def test_same_numbers_as_ftk_analyze(name, baseline):
    path = BASELINES / f"{name}.csv"
    cli = analyze_json("--dh", path)
    r = ftk.measure(baseline(name))
    n = r.dof
    assert (cli["dof"], cli["task"]) == (n, r.task)
    assert [cli["x_m"], cli["y_m"], cli["z_m"]] == list(r.tool[:3, 3])
    assert [cli[f"sigma_{j + 1}"] for j in range(len(r.sigma))] == list(r.sigma)
    assert cli["size_rad"] == r.size
    assert cli["optimal_size_rad"] == r.optimal_size
    assert cli["fraction"] == r.fraction
    assert [cli[f"range_{i + 1}_rad"] for i in range(n)] == list(r.ranges)
    assert cli["manifolds"] == r.manifolds
    assert cli["singular_points"] == r.singular_points
    assert cli["min_cond"] == r.min_cond
    assert cli["frac_cond_below"] == r.frac_cond_below
    assert cli.get("size_locked_rad") == r.size_locked
    assert cli.get("size_eq7_rad") == r.size_eq7
    assert [math.radians(cli[f"theta_{i + 1}_deg"]) for i in range(n)] == pytest.approx(
        list(r.q), abs=1e-15)


def test_options_reach_the_measure(baseline):
    # The same options as ftk_analyze's flags give the same row (seed, IK starts, locked step,
    # verify_locked): compared with the tool where it is built.
    robot = baseline("4dof")
    r = ftk.measure(robot, seed=7, ik_starts=5, verify_locked=True, locked_step_deg=2.0,
                    cond_threshold=3.0)
    cli = analyze_json("--dh", BASELINES / "4dof.csv", "--seed", 7, "--ik-starts", 5,
                       "--verify-locked", "--locked-step", 2.0, "--cond-threshold", 3.0)
    assert cli["size_rad"] == r.size
    assert cli["size_locked_rad"] == r.size_locked
    assert cli["frac_cond_below"] == r.frac_cond_below
    assert cli["manifolds"] == r.manifolds


def test_q_and_task_override(baseline):
    robot = baseline("pa10")
    q = np.radians([10, -30, 20, 60, -45, 15, 5])
    r = ftk.measure(robot, q, task="position")
    cli = analyze_json("--dh", BASELINES / "pa10.csv", "--q", "10,-30,20,60,-45,15,5",
                       "--task", "position")
    assert r.task == "position" and r.redundancy == 4
    assert cli["size_rad"] == r.size
    assert [cli[f"range_{i + 1}_rad"] for i in range(7)] == list(r.ranges)


def test_limits(baseline):
    # tests/data/4dof_limits.csv: with limits the optimum is 300° + 360° + 360° + 280°
    # = 22.6893 rad (docs/theory.md (3.4)), and every arc lies inside its joint's limits.
    from conftest import TEST_DATA

    path = TEST_DATA / "4dof_limits.csv"
    robot = ftk.Robot.from_dh(path)
    np.testing.assert_allclose(np.degrees(robot.lower), [-150, -np.inf, -np.inf, -120])
    r = ftk.measure(robot, limits=True)
    assert r.limits
    assert r.optimal_size == pytest.approx(math.radians(300 + 360 + 360 + 280), rel=1e-15)
    for i in (0, 3):
        for lo, hi in r.arcs[i]:
            assert robot.lower[i] - 1e-9 <= lo and hi <= robot.upper[i] + 1e-9
    cli = analyze_json("--dh", path, "--limits")
    assert cli["size_rad"] == r.size and cli["optimal_size_rad"] == r.optimal_size
    assert [cli[f"range_{i + 1}_rad"] for i in range(4)] == list(r.ranges)


def test_modified_convention_is_another_robot(baseline):
    standard = baseline("4dof")
    modified = ftk.Robot.from_dh(BASELINES / "4dof.csv", convention="modified")
    assert modified.convention == "modified"
    assert not np.allclose(standard.fk(), modified.fk())
    cli = analyze_json("--dh", BASELINES / "4dof.csv", "--convention", "modified",
                       "--kinematics-only")
    r = ftk.measure(modified, kinematics_only=True)
    assert [cli["x_m"], cli["y_m"], cli["z_m"]] == list(r.tool[:3, 3])
    np.testing.assert_allclose(modified.fk(), r.tool, atol=1e-15)
