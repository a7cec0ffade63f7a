// Forward kinematics and the geometric Jacobian (kinematics.hpp), checked against an independent
// composition of elementary motions (support/reference_kinematics.hpp), hand-computed arms, and
// central finite differences.
#include "ftk/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/eigen_near.hpp"
#include "support/expect_throw.hpp"
#include "support/numeric_diff.hpp"
#include "support/random_robot.hpp"
#include "support/reference_kinematics.hpp"
#include "support/robot_sweep.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::Convention;
using ftk::JointType;

// ---- hand-computed arms -------------------------------------------------------------------

TEST(ForwardKinematics, PlanarTwoLinkByHand) {
  const double l1 = 0.7, l2 = 0.4;
  const ftk::ModelX model(planar_two_link(l1, l2));
  ftk::DataX data(model);
  for (const auto& [t1, t2] :
       {std::pair{0.0, 0.0}, std::pair{0.3, -1.2}, std::pair{2.5, 2.9}, std::pair{-3.0, 0.5}}) {
    SCOPED_TRACE("theta = " + std::to_string(t1) + ", " + std::to_string(t2));
    ftk::compute_kinematics(model, data, Eigen::Vector2d(t1, t2));
    const Eigen::Vector3d p(l1 * std::cos(t1) + l2 * std::cos(t1 + t2),
                            l1 * std::sin(t1) + l2 * std::sin(t1 + t2), 0);
    EXPECT_EIGEN_NEAR(data.tool.translation(), p, 1e-14);
    const double c = std::cos(t1 + t2), s = std::sin(t1 + t2);
    Eigen::Matrix3d R;
    R << c, -s, 0, s, c, 0, 0, 0, 1;
    EXPECT_EIGEN_NEAR(data.tool.linear(), R, 1e-14);
    // Elbow frame.
    EXPECT_EIGEN_NEAR(data.frames[1].translation(),
                      Eigen::Vector3d(l1 * std::cos(t1), l1 * std::sin(t1), 0), 1e-14);
    Eigen::Matrix<double, 6, 2> J;
    J << -l1 * std::sin(t1) - l2 * s, -l2 * s,  //
        l1 * std::cos(t1) + l2 * c, l2 * c,     //
        0, 0,                                   //
        0, 0,                                   //
        0, 0,                                   //
        1, 1;
    EXPECT_EIGEN_NEAR(data.J, J, 1e-14);
  }
}

// Craig's convention: row i carries α_{i−1}, a_{i−1}, so the second link's length sits in row 2
// and the last link is a tool transform.
TEST(ForwardKinematics, PlanarTwoLinkModifiedWithToolByHand) {
  const double l1 = 0.7, l2 = 0.4, t1 = 0.9, t2 = -2.1;
  ftk::DhTable t;
  t.convention = Convention::modified;
  t.rows.resize(2);
  t.rows[1].a = l1;
  t.tool.translation() << l2, 0, 0;
  const ftk::ModelX model(t);
  ftk::DataX data(model);
  ftk::compute_kinematics(model, data, Eigen::Vector2d(t1, t2));
  EXPECT_EIGEN_NEAR(data.tool.translation(),
                    Eigen::Vector3d(l1 * std::cos(t1) + l2 * std::cos(t1 + t2),
                                    l1 * std::sin(t1) + l2 * std::sin(t1 + t2), 0),
                    1e-14);
  // Modified DH: joint i turns about z of frame i, whose origin is the joint.
  EXPECT_EIGEN_NEAR(data.origins.col(1), Eigen::Vector3d(l1 * std::cos(t1), l1 * std::sin(t1), 0),
                    1e-14);
  EXPECT_EIGEN_NEAR(data.J.col(1).head<2>(),
                    Eigen::Vector2d(-l2 * std::sin(t1 + t2), l2 * std::cos(t1 + t2)), 1e-14);
}

TEST(ForwardKinematics, OffsetsShiftTheJointAngle) {
  ftk::DhTable t = planar_two_link(1.0, 0.5);
  t.rows[0].offset = 0.25;
  t.rows[1].offset = -1.0;
  const ftk::ModelX model(t);
  ftk::DataX data(model);
  ftk::forward_kinematics(model, data, Eigen::Vector2d(0.5, 0.75));
  const double t1 = 0.75, t12 = 0.5;
  EXPECT_EIGEN_NEAR(
      data.tool.translation(),
      Eigen::Vector3d(std::cos(t1) + 0.5 * std::cos(t12), std::sin(t1) + 0.5 * std::sin(t12), 0),
      1e-14);
}

// A prismatic joint slides d along its axis; θ is the constant offset.
TEST(ForwardKinematics, PrismaticJointByHand) {
  ftk::DhTable t;
  t.rows.resize(2);
  t.rows[0].alpha = ftk::kPi / 2;  // revolute; tilts the slide's axis into the x-y plane
  t.rows[1].type = JointType::prismatic;
  t.rows[1].d = 0.2;
  t.rows[1].a = 0.3;
  const ftk::ModelX model(t);
  ftk::DataX data(model);
  const double t1 = 0.4, q2 = 0.35;
  ftk::compute_kinematics(model, data, Eigen::Vector2d(t1, q2));
  // Frame 1: rotation Rz(t1)·Rx(90°), origin 0; its z axis is (sin t1, −cos t1, 0).
  const Eigen::Vector3d z1(std::sin(t1), -std::cos(t1), 0);
  const Eigen::Vector3d x1(std::cos(t1), std::sin(t1), 0);
  EXPECT_EIGEN_NEAR(data.tool.translation(), (0.2 + q2) * z1 + 0.3 * x1, 1e-14);
  Eigen::Matrix<double, 6, 1> J2;
  J2 << z1, Eigen::Vector3d::Zero();
  EXPECT_EIGEN_NEAR(data.J.col(1), J2, 1e-14);
}

// ---- against the independent composition -------------------------------------------------

void expect_matches_reference(const ftk::DhTable& table, const Eigen::VectorXd& q) {
  const ftk::ModelX model(table);
  ftk::DataX data(model);
  ftk::forward_kinematics(model, data, q);
  const ReferenceKinematics ref = reference_fk(table, q);
  ASSERT_EQ(data.frames.size(), ref.frames.size());
  for (std::size_t i = 0; i < ref.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EIGEN_NEAR(data.frames[i].matrix(), ref.frames[i], 1e-12);
  }
  EXPECT_EIGEN_NEAR(data.tool.matrix(), ref.tool, 1e-12);
  for (int i = 0; i < table.dof(); ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_EIGEN_NEAR(data.axes.col(i), ref.axes[i], 1e-12);
    // Data promises a point on the axis, not a particular one.
    EXPECT_EIGEN_NEAR((data.origins.col(i) - ref.points[i]).cross(ref.axes[i]),
                      Eigen::Vector3d::Zero(), 1e-12);
  }
}

TEST(ForwardKinematics, MatchesElementaryCompositionOnRandomRobots) {
  Rng rng(20240611);
  RobotSweep sweep;
  sweep.first_dof = 1;
  sweep.last_dof = 10;
  sweep.prismatic = {0.0, 0.3};
  sweep.trials = 5;
  sweep.adjust = [](RandomRobotOptions& o, const RobotCase& c) {
    o.base_and_tool = c.trial % 2 == 0;
  };
  for_each_random_robot(rng, sweep, [](const ftk::DhTable& table, const RobotCase&) {
    expect_matches_reference(table, table.configuration());
  });
}

TEST(ForwardKinematics, FixedSizeModelMatchesReference) {
  Rng rng(7);
  const ftk::DhTable table = random_dh_table(rng, random_robot_options(7));
  const ftk::Model<7> model(table);
  ftk::Data<7> data(model);
  const Eigen::Matrix<double, 7, 1> q = table.configuration();
  ftk::forward_kinematics(model, data, q);
  EXPECT_EIGEN_NEAR(data.tool.matrix(), reference_tool(table, q), 1e-12);
}

// Forward kinematics composes each frame column by column from the model's precomputed cos/sin
// alpha, without forming the link transform: it must agree with the plain product of the
// per-link transforms dh_transform (which takes alpha itself) to rounding, for both conventions,
// prismatic joints, bases and tools, at every frame.
TEST(ForwardKinematics, ColumnwiseCompositionAgreesWithThePerLinkProduct) {
  Rng rng(31);
  RobotSweep sweep;
  sweep.first_dof = 1;
  sweep.last_dof = 10;
  sweep.trials = 3;
  sweep.adjust = [](RandomRobotOptions& o, const RobotCase& c) {
    o.base_and_tool = c.trial % 2 == 0;
    o.prismatic_probability = c.trial == 2 ? 0.3 : 0.0;
  };
  for_each_random_robot(rng, sweep, [](const ftk::DhTable& table, const RobotCase&) {
    const ftk::ModelX model(table);
    ftk::DataX data(model);
    const Eigen::VectorXd q = table.configuration();
    ftk::forward_kinematics(model, data, q);
    Eigen::Isometry3d T = table.base;
    for (int i = 0; i < table.dof(); ++i) {
      const ftk::DhRow& r = table.rows[i];
      const bool revolute = r.type == JointType::revolute;
      T = T * ftk::dh_transform(table.convention, r.alpha, r.a, revolute ? r.d : r.d + q[i],
                                revolute ? q[i] + r.offset : r.offset);
      EXPECT_EIGEN_NEAR(data.frames[i + 1].matrix(), T.matrix(),
                        1e-14 * (1 + T.translation().norm()));
      EXPECT_EQ(data.frames[i + 1].matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
    }
    EXPECT_EIGEN_NEAR(data.tool.matrix(), (T * table.tool).matrix(),
                      1e-14 * (1 + T.translation().norm()));
  });
}

// Model and the kinematics are generic in Scalar; float runs agree with double to float
// precision.
TEST(ForwardKinematics, FloatModelAgreesWithDouble) {
  Rng rng(8);
  RandomRobotOptions opt = random_robot_options(6);
  opt.convention = Convention::modified;
  opt.prismatic_probability = 0.3;
  const ftk::DhTable table = random_dh_table(rng, opt);
  const ftk::Model<6, float> model(table);
  ftk::Data<6, float> data(model);
  const Eigen::Matrix<double, 6, 1> q = table.configuration();
  ftk::compute_kinematics(model, data, q.cast<float>());
  EXPECT_EIGEN_NEAR(data.tool.matrix().cast<double>(), reference_tool(table, q), 1e-5);
  EXPECT_EIGEN_NEAR(data.J.cast<double>(), fd_geometric_jacobian(table, q), 1e-5);
}

// ---- the geometric Jacobian against finite differences -------------------------------------

TEST(Jacobian, MatchesFiniteDifferencesOfTheToolPose) {
  Rng rng(99);
  RobotSweep sweep;  // n = 2…9, prismatic chance 0 and 0.35
  sweep.trials = 4;
  for_each_random_robot(rng, sweep, [](const ftk::DhTable& table, const RobotCase&) {
    const KinematicRobot robot(table);
    EXPECT_EIGEN_NEAR(robot.data.J, fd_geometric_jacobian(table, table.configuration()), 1e-9);
  });
}

// Second-order differences on the PA-10-like special geometry (all a = 0), as a cross-check
// that the 4th-order helper is not hiding anything.
TEST(Jacobian, MatchesSecondOrderDifferences) {
  Rng rng(5);
  RandomRobotOptions opt = random_robot_options(7);
  opt.special_probability = 1.0;
  const KinematicRobot robot(rng, opt);
  EXPECT_EIGEN_NEAR(
      robot.data.J,
      fd_geometric_jacobian(robot.table, robot.table.configuration(), 1e-6, FdOrder::second), 1e-7);
}

TEST(Jacobian, TaskJacobianTakesTheDocumentedRows) {
  Rng rng(3);
  const KinematicRobot robot(rng, random_robot_options(5));
  const ftk::DataX& data = robot.data;
  EXPECT_EIGEN_NEAR(ftk::task_jacobian<ftk::Task::position>(data), data.J.topRows(3), 0);
  EXPECT_EIGEN_NEAR(ftk::task_jacobian<ftk::Task::pose>(data), data.J, 0);
  EXPECT_EIGEN_NEAR(ftk::task_jacobian<ftk::Task::orientation>(data), data.J.bottomRows(3), 0);
  EXPECT_EIGEN_NEAR(ftk::task_jacobian<ftk::Task::planar>(data), data.J.topRows(2), 0);
}

// The pose task error is consistent with the geometric Jacobian: e(f(q + δ), f(q)) ≈ J δ.
TEST(Jacobian, TaskErrorIsConsistentWithTheJacobian) {
  Rng rng(11);
  const ftk::DhTable table = random_dh_table(rng, random_robot_options(6));
  const ftk::ModelX model(table);
  ftk::DataX data(model), moved(model);
  const Eigen::VectorXd q = table.configuration();
  ftk::compute_kinematics(model, data, q);
  Eigen::VectorXd dq(6);
  for (int i = 0; i < 6; ++i) dq[i] = uniform(rng, -1e-6, 1e-6);
  ftk::forward_kinematics(model, moved, q + dq);
  const Eigen::Matrix<double, 6, 1> e = ftk::task_error<ftk::Task::pose>(moved.tool, data.tool);
  EXPECT_EIGEN_NEAR(e, data.J * dq, 1e-11);
  EXPECT_EIGEN_NEAR((ftk::task_error<ftk::Task::planar>(moved.tool, data.tool)),
                    (data.J.topRows(2) * dq), 1e-11);
}

// ---- Model validation -----------------------------------------------------------------------

TEST(Model, RejectsInvalidTables) {
  ftk::DhTable t = planar_two_link(1, 1);
  EXPECT_THROW_MSG(ftk::Model<3>{t}, ftk::InvalidArgument, "2 joints");
  EXPECT_THROW(ftk::ModelX{ftk::DhTable{}}, ftk::InvalidArgument);
  ftk::DhTable nan = t;
  nan.rows[1].d = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ftk::ModelX{nan}, ftk::InvalidArgument);
  ftk::DhTable limits = t;
  limits.rows[0].lower = 1;
  limits.rows[0].upper = 0;
  EXPECT_THROW(ftk::ModelX{limits}, ftk::InvalidArgument);
  ftk::DhTable tool = t;
  tool.tool.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ftk::ModelX{tool}, ftk::InvalidArgument);
}

TEST(Model, ConvertsBetweenFixedAndDynamic) {
  Rng rng(1);
  RandomRobotOptions opt = random_robot_options(4);
  opt.prismatic_probability = 0.5;
  const ftk::DhTable table = random_dh_table(rng, opt);
  const ftk::ModelX dyn(table);
  const ftk::Model<4> fixed(dyn);
  EXPECT_EQ(fixed.dof(), 4);
  EXPECT_EIGEN_NEAR(fixed.alpha(), dyn.alpha(), 0);
  EXPECT_EIGEN_NEAR(fixed.d(), dyn.d(), 0);
  EXPECT_EIGEN_NEAR(fixed.base().matrix(), table.base.matrix(), 0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(fixed.type(i), table.rows[i].type);
  EXPECT_THROW(ftk::Model<5>{dyn}, ftk::InvalidArgument);
  const ftk::DhTable back = fixed.table(table.configuration());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(back.rows[i].a, table.rows[i].a);
    EXPECT_EQ(back.rows[i].offset, table.rows[i].offset);
    EXPECT_EQ(back.rows[i].theta, table.rows[i].theta);
  }
}

}  // namespace ftk_test
