"""map() as ftk_map: the same rows and region figures for the same options and seed, arrays of
the documented shapes, and a closed form (tests/apps/data/planar3.csv)."""

import math

import numpy as np
import pytest

import ftk
from conftest import APPS_DATA, BASELINES, read_csv, run_tool

GRID = "-2:2:3,-2:2:3,0.5:0.5:1"  # 9 locations of the 4-joint arm


def cell(text):
    return float(text) if text else math.nan


def test_same_rows_and_summary_as_ftk_map(baseline, tmp_path):
    summary_path = tmp_path / "summary.csv"
    out = run_tool("ftk_map", "--dh", BASELINES / "4dof.csv", f"--grid={GRID}", "--seed", 2,
                   "--summary", summary_path)
    rows = read_csv(out)
    m = ftk.map(baseline("4dof"), grid=GRID, seed=2)
    assert len(rows) == len(m) == 9
    for k, row in enumerate(rows):
        assert int(row["index"]) == k
        np.testing.assert_array_equal([cell(row[c]) for c in ("x_m", "y_m", "z_m")],
                                      m.positions[k])
        assert bool(int(row["reachable"])) == m.reachable[k]
        assert bool(int(row["fault_tolerant"])) == m.fault_tolerant[k]
        assert float(row["optimal_size_rad"]) == m.optimal_size
        np.testing.assert_array_equal([cell(row["size_rad"]), cell(row["fraction"]),
                                       cell(row["min_cond"])],
                                      [m.size[k], m.fraction[k], m.min_cond[k]])
        np.testing.assert_array_equal([cell(row[f"range_{i + 1}_rad"]) for i in range(4)],
                                      m.ranges[k])
        if m.reachable[k]:
            assert int(row["manifolds"]) == m.manifolds[k]
            assert bool(int(row["complete"])) == m.complete[k]
            # Degrees with round-trip precision (io::format_angle_deg): the same angle.
            np.testing.assert_allclose([math.radians(cell(row[f"theta_{i + 1}_deg"]))
                                        for i in range(4)], m.q[k], rtol=0, atol=1e-15)
    (s,) = read_csv(summary_path.read_text())
    got = m.summary
    assert int(s["locations"]) == got.locations == 9
    assert int(s["measured"]) == got.measured
    assert int(s["reachable"]) == got.reachable
    assert int(s["fault_tolerant"]) == got.fault_tolerant
    assert cell(s["reachability"]) == got.reachability
    assert cell(s["mean_fraction"]) == got.mean_fraction
    assert cell(s["fault_tolerant_fraction"]) == got.fault_tolerant_fraction
    np.testing.assert_array_equal([cell(s[f"joint_{i + 1}_fraction"]) for i in range(4)],
                                  got.joint_fractions)
    assert int(s["worst_index"]) == got.worst
    assert cell(s["worst_fraction"]) == m.fraction[got.worst]
    assert cell(s["fault_tolerant_area_m2"]) == got.fault_tolerant_measure
    assert got.cell_dimension == 2


def test_arrays_have_the_documented_shapes(baseline):
    m = ftk.map(baseline("4dof"), locations=APPS_DATA / "far_locations.csv")
    k, n = 2, 4
    for name, shape, dtype in [("positions", (k, 3), np.float64), ("quaternions", (k, 4),
                                np.float64), ("size", (k,), np.float64),
                               ("fraction", (k,), np.float64), ("ranges", (k, n), np.float64),
                               ("q", (k, n), np.float64), ("min_cond", (k,), np.float64),
                               ("reachable", (k,), np.bool_), ("fault_tolerant", (k,), np.bool_),
                               ("joint_fault_tolerant", (k, n), np.bool_),
                               ("complete", (k,), np.bool_), ("warm", (k,), np.bool_),
                               ("manifolds", (k,), np.int32)]:
        a = getattr(m, name)
        assert a.shape == shape and a.dtype == dtype, name
    # The first location is beyond the arm's reach (the file says why): no figures, NaN.
    assert list(m.reachable) == [False, True]
    assert np.isnan(m.size[0]) and np.isnan(m.fraction[0]) and np.isnan(m.ranges[0]).all()
    assert np.isnan(m.q[0]).all() and m.manifolds[0] == 0 and not m.fault_tolerant[0]
    # The second is the tool location at the table's configuration: measure() there.
    rep = ftk.measure(baseline("4dof"))
    assert m.size[1] == rep.size and m.manifolds[1] == rep.manifolds
    np.testing.assert_array_equal(m.ranges[1], rep.ranges)
    assert m.grid is None and m.grid_shape is None and m.summary.fault_tolerant_measure is None
    assert m.summary.reachability == 0.5 and m.summary.worst == 1


def test_locations_as_an_array_are_the_file(baseline):
    robot = baseline("4dof")
    rows = np.array([[10, 0, 0], [0.41063450596742984, -0.4999999999999999, 0.30023674765172403]])
    a = ftk.map(robot, locations=rows)
    b = ftk.map(robot, locations=str(APPS_DATA / "far_locations.csv"))
    np.testing.assert_array_equal(a.size, b.size)
    np.testing.assert_array_equal(a.positions, rows)


def test_planar_grid_closed_form():
    # tests/apps/data/planar3.csv: joint 1 is fault tolerant exactly where |p| <= 0.3 m, so
    # at all 9 points of the ±0.2 m grid; joints 2 and 3 nowhere, nor the whole arm.
    robot = ftk.Robot.from_dh(APPS_DATA / "planar3.csv")
    m = ftk.map(robot, grid=[(-0.2, 0.2, 3), (-0.2, 0.2, 3)])
    assert m.task == "planar" and m.grid_shape == [3, 3]
    assert m.reachable.all() and not m.fault_tolerant.any()
    np.testing.assert_array_equal(m.ranges[:, 0], np.full(9, 2 * math.pi))
    assert m.joint_fault_tolerant[:, 0].all() and not m.joint_fault_tolerant[:, 1:].any()
    np.testing.assert_array_equal(m.summary.joint_fractions, [1, 0, 0])
    # Location ix + NX*iy: x fastest.
    np.testing.assert_allclose(m.positions[:3, 0], [-0.2, 0, 0.2], atol=1e-15)
    np.testing.assert_allclose(m.positions[::3, 1], [-0.2, 0, 0.2], atol=1e-15)
    assert m.summary.fault_tolerant_measure == 0 and m.summary.cell_dimension == 2


def test_threads_do_not_change_the_map(baseline):
    robot = baseline("4dof")
    one = ftk.map(robot, around=6, radius=0.05, seed=3, threads=1)
    two = ftk.map(robot, around=6, radius=0.05, seed=3, threads=2)
    np.testing.assert_array_equal(one.size, two.size)
    np.testing.assert_array_equal(one.ranges, two.ranges)


def test_sample_locations_are_reachable(baseline):
    m = ftk.map(baseline("4dof"), sample=3)
    assert m.reachable.all() and len(m) == 3


@pytest.mark.parametrize("kwargs,match", [
    ({}, "exactly one of"),
    ({"grid": GRID, "sample": 2}, "exactly one of"),
    ({"grid": "0:1:3,0:1"}, "grid: axis y"),
    ({"grid": [(0, 1, 3), (0, 1)]}, r"\(lo, hi, count\)"),
    ({"locations": np.zeros((2, 4))}, "3 .* or 7"),
    ({"sample": 2, "radius": 1.0}, "go with around"),
    ({"around": 2, "radius": 0.1, "orientation_deg": [1, 2]}, "3 finite angles"),
    ({"grid": GRID, "tolerance": 0.7}, "tolerance"),
])
def test_bad_arguments(baseline, kwargs, match):
    with pytest.raises(ftk.InvalidArgument, match=match):
        ftk.map(baseline("4dof"), **kwargs)


def test_bad_locations_file_raises_parse_error(baseline, tmp_path):
    path = tmp_path / "loc.csv"
    path.write_text("x,y,z\n1,2,3\n1,two,3\n")
    with pytest.raises(ftk.ParseError) as e:
        ftk.map(baseline("4dof"), locations=path)
    assert e.value.line == 3
