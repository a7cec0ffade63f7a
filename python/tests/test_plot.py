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


# ---- convergence -------------------------------------------------------------------------------

def test_convergence_line_is_the_history(baseline):
    (d,) = ftk.design(baseline("4dof"), max_evaluations=60)
    fig = ftk.plot.convergence(d)
    assert isinstance(fig, Figure)
    h = d.history
    (line,) = by_gid(fig, "best")
    assert line.get_drawstyle() == "steps-post"
    np.testing.assert_array_equal(line.get_xdata(), h.evaluation)
    np.testing.assert_array_equal(line.get_ydata(), h.best)
    (marks,) = by_gid(fig, "improvements")
    np.testing.assert_array_equal(marks.get_offsets(),
                                  np.column_stack([h.evaluation, h.best])[h.improved])
    assert len(marks.get_offsets()) == h.improved.sum() >= 1
    (values,) = by_gid(fig, "values")
    measured = np.isfinite(h.value)
    np.testing.assert_array_equal(values.get_offsets(),
                                  np.column_stack([h.evaluation, h.value])[measured])
    (optimum,) = by_gid(fig, "optimum")
    assert list(optimum.get_ydata()) == [d.optimal_size] * 2
    assert fig.axes[0].get_xlabel() == "evaluation"


def test_convergence_needs_a_history():
    robot = ftk.Robot.from_dh(figures.TEST_DATA / "planar_2link.csv")
    (d,) = ftk.design(robot, task="planar")
    with pytest.raises(ValueError, match="no history"):
        ftk.plot.convergence(d)


# ---- region --------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def region_map():
    return figures.region_map()


def test_region_image_is_the_maps_fraction(region_map):
    m = region_map
    fig = ftk.plot.region(m)
    (image,) = [a for a in fig.axes[0].images if a.get_gid() == "fraction"]
    nx, ny, nz = m.grid_shape
    assert nz == 1
    grid = m.fraction.reshape(nz, ny, nx)[0]  # [iy, ix]: location ix + NX*iy
    shown = image.get_array()
    np.testing.assert_array_equal(shown.filled(np.nan), grid)
    # Unreachable cells are masked and drawn in the "bad" colour, distinct from any fraction.
    np.testing.assert_array_equal(np.ma.getmaskarray(shown), ~m.reachable.reshape(ny, nx))
    assert (~m.reachable).any() and m.reachable.any()
    assert image.cmap.get_bad().tolist() == list(matplotlib.colors.to_rgba(ftk.plot.UNREACHABLE))
    assert image.origin == "lower"
    (lo_x, hi_x, _), (lo_y, hi_y, _), _ = m.grid
    sx, sy = (hi_x - lo_x) / (nx - 1), (hi_y - lo_y) / (ny - 1)
    np.testing.assert_allclose(image.get_extent(),
                               [lo_x - sx / 2, hi_x + sx / 2, lo_y - sy / 2, hi_y + sy / 2])


def test_region_outlines_the_fault_tolerant_cells(region_map):
    m = region_map
    nx, ny, _ = m.grid_shape
    (lo_x, hi_x, _), (lo_y, hi_y, _), _ = m.grid
    xs, ys = np.linspace(lo_x, hi_x, nx), np.linspace(lo_y, hi_y, ny)
    sx, sy = xs[1] - xs[0], ys[1] - ys[0]
    tolerant = m.fault_tolerant.reshape(ny, nx)
    assert tolerant.any() and not tolerant.all()
    fig = ftk.plot.region(m)
    (outline,) = by_gid(fig, "fault-tolerant")
    vertices = np.vstack([p.vertices for p in outline.get_paths() if len(p.vertices)])
    centres = np.array([(xs[i], ys[j]) for j in range(ny) for i in range(nx)])
    flat = tolerant.ravel()
    # Every vertex lies between a fault-tolerant cell's centre and a neighbour that is not (or
    # the border): within one step of a fault-tolerant centre...
    for v in vertices:
        d = np.abs(centres[flat] - v)
        assert np.any((d[:, 0] <= sx + 1e-9) & (d[:, 1] <= sy + 1e-9)), v
    # ...and every fault-tolerant cell with a neighbour that is not (or on the border) has one
    # within a step.
    for j in range(ny):
        for i in range(nx):
            if not tolerant[j, i]:
                continue
            inner = 0 < i < nx - 1 and 0 < j < ny - 1
            edge = not inner or not tolerant[j - 1:j + 2, i - 1:i + 2].all()
            if edge:
                d = np.abs(vertices - (xs[i], ys[j]))
                assert np.any((d[:, 0] <= sx + 1e-9) & (d[:, 1] <= sy + 1e-9)), (i, j)
    # The level is the fault-tolerance threshold: fraction >= 1 - tolerance.
    assert list(outline.levels) == [1 - m.tolerance]


def test_region_slices_a_3d_grid():
    # A 3 x 2 x 2 grid of the planar arm's plane would be refused; the 4-joint arm's is not.
    robot = ftk.Robot.from_dh(figures.BASELINES / "4dof.csv")
    m = ftk.map(robot, grid="-1:1:3,-1:1:2,0:1:2", ik_starts=4, warm_starts=2)
    cube = m.fraction.reshape(2, 2, 3)  # [iz, iy, ix]
    for plane, index, expected in [("xy", 1, cube[1]), ("xz", 0, cube[:, 0, :]),
                                   ("yz", 2, cube[:, :, 2])]:
        fig = ftk.plot.region(m, plane=plane, index=index)
        (image,) = fig.axes[0].images
        np.testing.assert_array_equal(image.get_array().filled(np.nan), expected)
        assert fig.axes[0].get_xlabel() == f"{plane[0]} [m]"
        assert fig.axes[0].get_ylabel() == f"{plane[1]} [m]"
    with pytest.raises(ValueError, match="plane"):
        ftk.plot.region(m, plane="zx")
    with pytest.raises(ValueError, match="index"):
        ftk.plot.region(m, plane="xy", index=2)


def test_region_needs_a_grid(baseline):
    with pytest.raises(ValueError, match="not of a grid"):
        ftk.plot.region(ftk.map(baseline("4dof"), sample=1))
