"""Bad input raises Python exceptions carrying the C++ message: ParseError with the file, line
and column for a malformed file (the same as ftk_analyze prints), InvalidArgument for an
argument that can never be valid."""

import pytest

import ftk
from conftest import BASELINES, TEST_DATA


def test_malformed_file_raises_parse_error_with_the_line():
    path = TEST_DATA / "bad_row.csv"
    with pytest.raises(ftk.ParseError) as e:
        ftk.Robot.from_dh(path)
    # tests/data/bad_row.csv: row 3 (line 5) has 'x' in column a_m, at column 6.
    assert (e.value.file, e.value.line, e.value.column) == (str(path), 5, 6)
    assert "a_m" in e.value.reason and "'x'" in e.value.reason
    assert str(e.value) == f"{path}:5:6: error: {e.value.reason}"
    assert isinstance(e.value, ValueError)


def test_parse_error_from_text():
    with pytest.raises(ftk.ParseError) as e:
        ftk.Robot.from_dh_text("alpha_deg,a_m,d_m,theta_deg\n0, 1, 0\n", "arm.csv")
    assert (e.value.file, e.value.line) == ("arm.csv", 2)
    assert "expected 4 columns, got 3" in str(e.value)


def test_missing_file():
    with pytest.raises(ftk.ParseError) as e:
        ftk.Robot.from_dh(TEST_DATA / "no_such_file.csv")
    assert e.value.line == 0 and e.value.file.endswith("no_such_file.csv")


def test_invalid_arguments(baseline):
    robot = baseline("4dof")
    with pytest.raises(ftk.InvalidArgument, match="q has 3 angles for 4 joints"):
        robot.fk([0, 0, 0])
    with pytest.raises(ftk.InvalidArgument, match="q has 3 angles for 4 joints"):
        ftk.measure(robot, [0, 0, 0])
    with pytest.raises(ftk.InvalidArgument, match="unknown task 'poze'"):
        ftk.measure(robot, task="poze")
    with pytest.raises(ftk.InvalidArgument, match="non-finite"):
        robot.fk([0, 0, float("nan"), 0])
    with pytest.raises(ftk.InvalidArgument, match="1-D"):
        robot.fk([[0, 0], [0, 0]])
    with pytest.raises(ftk.InvalidArgument, match="unknown backend"):
        ftk.design(robot, backend="simplex")
    with pytest.raises(ftk.InvalidArgument, match="unknown parameter 'alpha_9'"):
        ftk.design(robot, fix=["alpha_9"])
    with pytest.raises(ValueError):  # InvalidArgument is a ValueError
        ftk.measure(robot, ik_starts=-1)
    with pytest.raises(TypeError):
        ftk.measure(robot, [0, 0, 0, 0], "position")  # task is keyword-only
