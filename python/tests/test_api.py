"""The documented shapes, dtypes and units of the bindings, checked against computations made
here independently (DH products in numpy, finite differences)."""

import importlib.metadata
import math
import threading
import time

import numpy as np
import pytest

import ftk
from conftest import BASELINES, REPO, TEST_DATA


def dh_fk(alpha, a, d, theta):
    """Standard DH (docs/theory.md (2.1)) composed here: Rz(θ) Tz(d) Tx(a) Rx(α) per row."""
    T = np.eye(4)
    frames = [T.copy()]
    for al, aa, dd, th in zip(alpha, a, d, theta):
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(al), math.sin(al)
        Rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
        Tz = np.eye(4)
        Tz[2, 3] = dd
        Tx = np.eye(4)
        Tx[0, 3] = aa
        Rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]])
        T = T @ Rz @ Tz @ Tx @ Rx
        frames.append(T.copy())
    return T, frames


def test_version_matches_the_package_metadata():
    assert ftk.__version__ == importlib.metadata.version("ftk")


def test_robot_from_dh(baseline):
    r = baseline("4dof")
    assert r.dof == 4 and r.task == "position" and r.convention == "standard"
    for column in (r.configuration, r.alpha, r.a, r.d, r.offset, r.lower, r.upper):
        assert column.shape == (4,) and column.dtype == np.float64
    # data/baselines/4dof.csv in radians and metres.
    np.testing.assert_allclose(r.configuration, np.radians([0, 180, 180, 145]), rtol=1e-15)
    np.testing.assert_allclose(r.alpha, np.radians([90, -90, 90, 0]), rtol=1e-15)
    np.testing.assert_array_equal(r.a, [1.41, 1.41, 1.41, 1.22])
    np.testing.assert_array_equal(r.d, [0, 1, -1, 0.5])
    assert np.all(np.isinf(r.lower)) and not r.has_limits
    np.testing.assert_array_equal(r.base, np.eye(4))
    assert "dof=4" in repr(r)


def test_from_table_matches_the_file(baseline):
    r = ftk.Robot.from_table([90, -90, 90, 0], [1.41, 1.41, 1.41, 1.22], [0, 1, -1, 0.5],
                             [0, 180, 180, 145], task="position")
    f = baseline("4dof")
    np.testing.assert_array_equal(r.fk(), f.fk())
    assert r.to_dh_csv() == f.to_dh_csv()


def test_from_table_options():
    base = np.eye(4)
    base[:3, 3] = [0.1, 0.2, 0.3]
    r = ftk.Robot.from_table((0, 0), (1, 1), (0, 0), offset_deg=[10, 0], min_deg=[-90, np.nan],
                             max_deg=[90, np.nan], base=base, task="planar")
    assert r.has_limits and r.task == "planar"
    np.testing.assert_allclose(r.lower, [-math.pi / 2, -math.inf])
    np.testing.assert_allclose(r.offset, [math.radians(10), 0])
    # q = 0 with a 10° offset on joint 1: the planar two-link tool at 2 (cos 10°, sin 10°).
    np.testing.assert_allclose(r.fk()[:3, 3],
                               [0.1 + 2 * math.cos(math.radians(10)),
                                0.2 + 2 * math.sin(math.radians(10)), 0.3], atol=1e-15)
    with pytest.raises(ftk.InvalidArgument, match="given together"):
        ftk.Robot.from_table([0], [1], [0], min_deg=[0])
    with pytest.raises(ftk.InvalidArgument, match="rigid"):
        ftk.Robot.from_table([0], [1], [0], base=np.ones((4, 4)))
    with pytest.raises(ftk.InvalidArgument, match="entries"):
        ftk.Robot.from_table([0, 0], [1], [0, 0])


@pytest.mark.parametrize("name", ["4dof", "pa10", "8dof"])
def test_fk_and_frames_against_dh_products(name, baseline):
    r = baseline(name)
    q = np.random.default_rng(3).uniform(-math.pi, math.pi, r.dof)
    T, frames = dh_fk(r.alpha, r.a, r.d, q + r.offset)
    fk = r.fk(q)
    assert fk.shape == (4, 4) and fk.dtype == np.float64
    np.testing.assert_allclose(fk, T, atol=1e-12)
    F = r.frames(q)
    assert F.shape == (r.dof + 1, 4, 4) and F.dtype == np.float64
    np.testing.assert_allclose(F, np.array(frames), atol=1e-12)
    axes, origins = r.joint_axes(q)
    assert axes.shape == origins.shape == (r.dof, 3)
    # Standard DH: joint i turns about z of frame i-1, through its origin.
    np.testing.assert_allclose(axes, np.array(frames)[:-1, :3, 2], atol=1e-12)
    np.testing.assert_allclose(origins, np.array(frames)[:-1, :3, 3], atol=1e-12)
    # The default configuration is the table's; lists work as well as arrays.
    np.testing.assert_array_equal(r.fk(), r.fk(r.configuration))
    np.testing.assert_array_equal(r.fk(list(q)), fk)


@pytest.mark.parametrize("task,rows", [("position", 3), ("pose", 6), ("orientation", 3),
                                       ("planar", 2)])
def test_jacobian_against_finite_differences(task, rows, baseline):
    r = baseline("pa10")
    q = np.random.default_rng(5).uniform(-math.pi, math.pi, r.dof)
    J = r.jacobian(q, task)
    assert J.shape == (rows, r.dof) and J.dtype == np.float64
    h = 1e-6
    lin = np.empty((3, r.dof))
    ang = np.empty((3, r.dof))
    for k in range(r.dof):
        e = np.zeros(r.dof)
        e[k] = h
        Tp, Tm = r.fk(q + e), r.fk(q - e)
        lin[:, k] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ r.fk(q)[:3, :3].T  # skew(ω)
        ang[:, k] = [W[2, 1], W[0, 2], W[1, 0]]
    expected = {"position": lin, "pose": np.vstack([lin, ang]), "orientation": ang,
                "planar": lin[:2]}[task]
    np.testing.assert_allclose(J, expected, atol=1e-8)


def test_jacobian_default_task(baseline):
    assert baseline("4dof").jacobian().shape == (3, 4)  # the file's '# task: position'
    assert baseline("pa10").jacobian().shape == (6, 7)  # no task line: pose


def test_dh_round_trip(baseline, tmp_path):
    r = baseline("8dof")
    back = ftk.Robot.from_dh_text(r.to_dh_csv("written by a test"))
    for name in ("configuration", "alpha", "a", "d", "offset"):
        np.testing.assert_array_equal(getattr(back, name), getattr(r, name))
    path = tmp_path / "robot.csv"
    r.write_dh(path, "x")
    assert ftk.Robot.from_dh(path).to_dh_csv() == r.to_dh_csv()
    moved = r.with_configuration(np.zeros(8))
    np.testing.assert_array_equal(moved.configuration, np.zeros(8))
    np.testing.assert_array_equal(r.configuration, back.configuration)  # r is unchanged


def test_report_shapes(baseline):
    rep = ftk.measure(baseline("4dof"))
    assert rep.task == "position" and rep.dof == 4 and rep.redundancy == 1 and rep.measured
    assert rep.q.shape == (4,) and rep.q.dtype == np.float64
    assert rep.tool.shape == (4, 4)
    assert rep.sigma.shape == (3,) and np.all(np.diff(rep.sigma) <= 0)
    assert rep.ranges.shape == (4,) and rep.ranges.dtype == np.float64
    assert isinstance(rep.size, float) and isinstance(rep.manifolds, int)
    assert rep.complete and not rep.interrupted and not rep.limits
    assert rep.min_cond_theta.shape == (4,)
    assert rep.singular_configurations.shape == (rep.singular_points, 4)
    assert rep.size_locked is None and rep.ranges_locked is None and rep.size_eq7 is None
    assert "size=" in repr(rep)


@pytest.mark.parametrize("name", ["4dof", "pa10", "8dof"])
def test_arcs_make_up_the_ranges(name, baseline):
    rep = ftk.measure(baseline(name))
    assert len(rep.arcs) == rep.dof
    for i, arcs in enumerate(rep.arcs):
        lengths = [hi - lo for lo, hi in arcs]
        assert sum(lengths) == pytest.approx(rep.ranges[i], abs=1e-9 * (len(arcs) + 1))
        for lo, hi in arcs:
            assert -math.pi <= lo < math.pi and lo < hi <= lo + 2 * math.pi
        # Sorted and disjoint on the circle.
        for (lo1, hi1), (lo2, hi2) in zip(arcs, arcs[1:]):
            assert hi1 < lo2
        if len(arcs) >= 2:
            assert arcs[-1][1] < arcs[0][0] + 2 * math.pi


def test_arcs_contain_the_measured_angles(baseline):
    # Every angle a joint takes at the configuration measured lies on its arcs.
    rep = ftk.measure(baseline("4dof"))
    for i, arcs in enumerate(rep.arcs):
        x = math.remainder(rep.q[i], 2 * math.pi)
        inside = any(lo - 1e-9 <= x <= hi + 1e-9 or lo - 1e-9 <= x + 2 * math.pi <= hi + 1e-9
                     for lo, hi in arcs)
        assert inside, (i, x, arcs)


def test_trace_samples_reach_the_location(baseline):
    robot = baseline("4dof")
    t = ftk.trace(robot)
    k = len(t)
    assert k > 100
    assert t.theta.shape == (k, 4) and t.theta.dtype == np.float64
    for a, dtype in ((t.manifold, np.int32), (t.branch, np.int32), (t.joint, np.int32),
                     (t.s, np.float64), (t.cond, np.float64)):
        assert a.shape == (k,) and a.dtype == dtype
    assert t.source.shape == (k,) and set(t.source) == {"traced"}
    assert set(t.manifold) == set(range(1, t.report.manifolds + 1))
    assert np.all(t.branch >= 1) and np.all(t.s >= 0)
    assert np.all(np.abs(t.theta) <= math.pi)
    # Independent check: every sample is a configuration that reaches the measured location.
    target = t.report.tool[:3, 3]
    for theta in t.theta[:: max(1, k // 200)]:
        np.testing.assert_allclose(robot.fk(theta)[:3, 3], target, atol=1e-9)
    # The samples cover exactly the traced ranges: joint 1 turns all the way round.
    assert np.ptp(t.theta[:, 0]) > 2 * math.pi - 0.1


def test_trace_at_redundancy_2_has_the_visits(baseline):
    t = ftk.trace(baseline("8dof"))
    assert set(t.source) == {"locked", "eq7"}
    locked = t.source == "locked"
    assert np.all((t.joint[locked] >= 1) & (t.joint[locked] <= 8))
    assert np.all(t.manifold == 0) and np.all(np.isnan(t.s))


def test_trace_matches_ftk_analyze_trace(baseline, tmp_path):
    from conftest import read_csv, run_tool

    path = tmp_path / "trace.csv"
    run_tool("ftk_analyze", "--dh", BASELINES / "4dof.csv", "--trace", path)
    rows = read_csv(path.read_text())
    t = ftk.trace(baseline("4dof"))
    assert len(rows) == len(t)
    theta = np.radians([[float(row[f"theta_{i + 1}_deg"]) for i in range(4)] for row in rows])
    np.testing.assert_allclose(t.theta, theta, rtol=0, atol=1e-14)
    assert [int(row["manifold"]) for row in rows] == list(t.manifold)
    assert [int(row["branch"]) for row in rows] == list(t.branch)
    assert [float(row["s_rad"]) for row in rows] == list(t.s)


def test_find_singularity(baseline):
    robot = baseline("4dof")
    q0 = np.radians([10, 20, 30, 40])
    s = ftk.find_singularity(robot, q0)
    assert s.converged and s.status == "converged" and s.rank_deficiency >= 1
    assert s.q.shape == (4,) and np.all(np.abs(s.q) <= math.pi)
    sigma = np.linalg.svd(robot.jacobian(s.q), compute_uv=False)  # numpy's SVD, not ftk's
    assert sigma[-1] / sigma[0] < 1e-9
    assert s.sigma_ratio == pytest.approx(sigma[-1] / sigma[0], abs=1e-9)


def test_urdf():
    if not ftk.HAVE_URDF:
        pytest.skip("built without urdfdom")
    path = REPO / "data" / "robots" / "kuka_iiwa7.urdf"
    r = ftk.Robot.from_urdf(path)
    assert r.dof == 7 and r.has_limits
    # At the URDF zero the iiwa stands straight up, every origin on z with rpy 0 up to the
    # tcp: the tool at the sum of the joint origins' z from world to tcp (read here from the
    # XML), and ftk_analyze --urdf gives the same pose and size, bit for bit.
    import xml.etree.ElementTree as ET

    from conftest import analyze_json

    joints = {j.get("name"): j for j in ET.parse(path).getroot().findall("joint")}
    chain = ["world_joint", *(f"iiwa_joint_{k}" for k in range(1, 8)), "iiwa_joint_ee",
             "gripper_mount", "tcp_joint"]
    z = sum(float(joints[name].find("origin").get("xyz").split()[2]) for name in chain)
    rep = ftk.measure(r)
    np.testing.assert_allclose(rep.tool[:3, 3], [0, 0, z], atol=1e-12)
    cli = analyze_json("--urdf", path)
    assert cli["size_rad"] == rep.size and cli["z_m"] == rep.tool[2, 3]
    with pytest.raises(ftk.ParseError) as e:
        ftk.Robot.from_urdf(TEST_DATA / "urdf" / "malformed.urdf")
    assert e.value.file.endswith("malformed.urdf") and e.value.line > 0


def test_calls_release_the_gil(baseline):
    # While a measure runs on another thread, this thread keeps running Python code.
    robot = baseline("8dof")
    ticks = []
    done = threading.Event()

    def work():
        for _ in range(5):
            ftk.measure(robot)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    assert len(ticks) > 100


def test_type_stubs_are_installed():
    import importlib.resources

    files = importlib.resources.files("ftk")
    assert (files / "py.typed").is_file()
    stub = (files / "_ftk.pyi").read_text()
    assert "def measure(" in stub and "class Report" in stub
    assert "def map(" in stub and "class Map" in stub and "class RegionSummary" in stub
    assert "class History" in stub and "def history(self) -> History" in stub
    assert "numpy.typing.ArrayLike" in stub  # array-like arguments are typed as such


def test_robot_pickles(baseline):
    import pickle

    r = ftk.Robot.from_dh(TEST_DATA / "4dof_limits.csv")
    back = pickle.loads(pickle.dumps(r))
    assert back.to_dh_csv() == r.to_dh_csv()
    np.testing.assert_array_equal(back.lower, r.lower)
    assert ftk.measure(back).optimal == ftk.measure(r).optimal_size
