"""ftk.plot: the figures show what the results say (patches, points and lines checked against
the report, the trace and the kinematics), they are returned and never shown, and each
figure type matches a committed PNG (scripts/make_test_images.py) within a tolerance."""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Wedge  # noqa: E402
from matplotlib.testing.compare import compare_images  # noqa: E402

import figures  # noqa: E402
import ftk  # noqa: E402
import ftk.plot  # noqa: E402


def by_gid(fig, prefix, kind=None):
    """The artists of `fig` whose gid starts with prefix (of type `kind`)."""
    found = []
    for ax in fig.axes:
        for a in [*ax.patches, *ax.lines, *ax.collections, *ax.texts]:
            gid = a.get_gid()
            if gid and gid.startswith(prefix) and (kind is None or isinstance(a, kind)):
                found.append(a)
    return found


@pytest.mark.parametrize("name", ["4dof", "pa10", "8dof"])
def test_coverage_draws_the_reported_arcs(name, baseline):
    rep = ftk.measure(baseline(name))
    fig = ftk.plot.coverage(rep)
    assert isinstance(fig, Figure)
    assert len(by_gid(fig, "ring-", Wedge)) == rep.dof
    arcs = by_gid(fig, "arc-", Wedge)
    assert len(arcs) == sum(len(a) for a in rep.arcs)
    for i, joint_arcs in enumerate(rep.arcs):
        for k, (lo, hi) in enumerate(joint_arcs):
            (w,) = by_gid(fig, f"arc-{i}-{k}")
            assert (w.theta1, w.theta2) == pytest.approx((math.degrees(lo), math.degrees(hi)),
                                                         abs=1e-12)
        (text,) = by_gid(fig, f"percent-{i}")
        assert text.get_text() == f"{100 * rep.ranges[i] / (2 * math.pi):.0f} %"
        # The red tick points at the joint's angle in the configuration measured.
        (tick,) = by_gid(fig, f"q-{i}")
        x, y = tick.get_xdata()[-1], tick.get_ydata()[-1]
        assert math.atan2(y, x) == pytest.approx(math.remainder(rep.q[i], 2 * math.pi),
                                                 abs=1e-9)
    assert f"{rep.size:.2f}" in fig._suptitle.get_text()


def test_coverage_of_a_zero_range(baseline):
    # The PA-10's elbow (joint 4) has range 0 (docs/theory.md §4): a ring with no arc.
    rep = ftk.measure(baseline("pa10"))
    fig = ftk.plot.coverage(rep)
    assert rep.ranges[3] == 0 and not by_gid(fig, "arc-3-")
    (text,) = by_gid(fig, "percent-3")
    assert text.get_text() == "0 %"


def test_coverage_of_a_design(baseline):
    (d,) = ftk.design(baseline("4dof"))
    fig = ftk.plot.coverage(d.report)
    assert len(by_gid(fig, "arc-", Wedge)) == sum(len(a) for a in d.report.arcs)


def test_coverage_needs_a_measure(baseline):
    with pytest.raises(ValueError, match="no measure"):
        ftk.plot.coverage(ftk.measure(baseline("4dof"), kinematics_only=True))


@pytest.mark.parametrize("name,joints", [("4dof", (0, 1)), ("pa10", (4, 5)), ("8dof", (1, 6))])
def test_manifold_points_are_the_trace_samples(name, joints, baseline):
    t = ftk.trace(baseline(name))
    fig = ftk.plot.manifold(t, joints=joints)
    i, j = joints
    expected = np.degrees(t.theta[:, [i, j]])
    regular = np.isfinite(t.cond)
    (samples,) = by_gid(fig, "samples")
    np.testing.assert_array_equal(samples.get_offsets(), expected[regular])
    np.testing.assert_array_equal(samples.get_array(), t.cond[regular])
    singular = by_gid(fig, "singular-samples")
    if (~regular).any():
        np.testing.assert_array_equal(singular[0].get_offsets(), expected[~regular])
    else:
        assert not singular
    sp = t.report.singular_configurations
    marks = by_gid(fig, "singular-points")
    assert len(marks) == (1 if len(sp) else 0)
    if len(sp):
        np.testing.assert_array_equal(marks[0].get_offsets(), np.degrees(sp[:, [i, j]]))
    ax = fig.axes[0]
    assert ax.get_xlim() == (-180, 180) and ax.get_ylim() == (-180, 180)
    assert ax.get_xlabel() == f"θ{i + 1} [deg]" and ax.get_ylabel() == f"θ{j + 1} [deg]"


def test_manifold_of_the_pa10_marks_its_singular_points(baseline):
    t = ftk.trace(baseline("pa10"))
    assert t.report.singular_points == 8  # ftk_analyze's figure for the table θ
    (marks,) = by_gid(ftk.plot.manifold(t, joints=(4, 5)), "singular-points")
    assert len(marks.get_offsets()) == 8


def test_manifold_joint_check(baseline):
    t = ftk.trace(baseline("4dof"))
    with pytest.raises(ValueError, match="two different"):
        ftk.plot.manifold(t, joints=(1, 1))
    with pytest.raises(ValueError, match="two different"):
        ftk.plot.manifold(t, joints=(0, 4))


@pytest.mark.parametrize("name", ["4dof", "pa10"])
def test_arm_draws_the_frames_and_axes(name, baseline):
    robot = baseline(name)
    q = np.random.default_rng(1).uniform(-math.pi, math.pi, robot.dof)
    fig = ftk.plot.arm(robot, q, axis_length=0.3)
    (links,) = by_gid(fig, "links")
    x, y, z = links.get_data_3d()
    expected = np.vstack([robot.frames(q)[:, :3, 3], robot.fk(q)[:3, 3]])
    np.testing.assert_allclose(np.column_stack([x, y, z]), expected, atol=1e-15)
    axes, origins = robot.joint_axes(q)
    for k in range(robot.dof):
        (segment,) = by_gid(fig, f"axis-{k}")
        p = np.column_stack(segment.get_data_3d())
        np.testing.assert_allclose(p.mean(axis=0), origins[k], atol=1e-12)
        np.testing.assert_allclose(p[1] - p[0], 0.3 * axes[k], atol=1e-12)


def test_figures_are_returned_not_shown(baseline):
    before = plt.get_fignums()
    robot = baseline("4dof")
    for fig in (ftk.plot.coverage(ftk.measure(robot)), ftk.plot.manifold(ftk.trace(robot)),
                ftk.plot.arm(robot)):
        assert isinstance(fig, Figure)
    assert plt.get_fignums() == before  # no pyplot figure was opened


def test_plots_draw_into_a_given_axes(baseline):
    fig, ax = plt.subplots()
    try:
        assert ftk.plot.manifold(ftk.trace(baseline("4dof")), ax=ax) is fig
    finally:
        plt.close(fig)


@pytest.mark.parametrize("name", sorted(figures.FIGURES))
def test_image_matches_the_committed_png(name, tmp_path):
    expected = figures.IMAGES / f"{name}.png"
    actual = tmp_path / f"{name}.png"
    figures.render(name, actual)
    result = compare_images(str(expected), str(actual), tol=figures.TOLERANCE)
    assert result is None, result
