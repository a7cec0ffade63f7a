// The multi-start search for every manifold of a location: dropping the IK starts that land on
// a traced manifold after a loose solve (ManifoldsOptions::reject_early) finds the same
// manifolds and the same size, bit for bit, as solving every start in full.
#include "ftk/measure/all_manifolds.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/random.hpp"
#include "support/baselines.hpp"

namespace ftk_test {
namespace {

using ftk::Task;
using Vec4 = Eigen::Vector4d;

Eigen::Isometry3d location(const ftk::Model<4>& model, const Vec4& q) {
  ftk::Data<4> data(model);
  ftk::forward_kinematics(model, data, q);
  return data.tool;
}

void expect_same_with_and_without(const ftk::Model<4>& model, const Vec4& q,
                                  const std::string& what) {
  const Eigen::Isometry3d x_d = location(model, q);
  ftk::ManifoldsOptions full, early;
  full.reject_early = false;
  early.reject_early = true;
  const ftk::TraceResult a = ftk::trace_manifolds<Task::position, 4>(model, x_d, q, full);
  const ftk::TraceResult b = ftk::trace_manifolds<Task::position, 4>(model, x_d, q, early);
  EXPECT_EQ(a.manifolds, b.manifolds) << what;
  EXPECT_EQ(a.branches, b.branches) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.size(), b.size()) << what;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.range(i), b.range(i)) << what << ", joint " << i + 1;
}

ftk::DhTable random_positioning_arm(ftk::Random& rng) {
  ftk::DhTable t;
  t.rows.resize(4);
  for (ftk::DhRow& r : t.rows) {
    r.a = rng.uniform(0.2, 1.5);
    r.d = rng.uniform(-1.0, 1.0);
    r.alpha = ftk::deg_to_rad(90.0 * std::floor(rng.uniform(-2.0, 2.0)) + rng.uniform(-20, 20));
  }
  return t;
}

}  // namespace

TEST(RejectEarly, SameManifoldsAndSizeOnTheFourJointBaseline) {
  const ftk::DhTable t = baseline("4dof.csv");
  const ftk::Model<4> model(t);
  expect_same_with_and_without(model, t.configuration(), "4dof table");
}

TEST(RejectEarly, SameManifoldsAndSizeOnRandomArms) {
  ftk::Random rng(11);
  for (int k = 0; k < 4; ++k) {
    const ftk::DhTable t = random_positioning_arm(rng);
    const ftk::Model<4> model(t);
    Vec4 q = rng.configuration<4>(4);
    expect_same_with_and_without(model, q, "random arm " + std::to_string(k) + ", regular");
    ftk::SingularityFinder<Task::position, 4> finder(model);
    if (finder.drive(q).converged())
      expect_same_with_and_without(model, q, "random arm " + std::to_string(k) + ", singular");
  }
}

// The test itself: a loose solution next to a traced sample is dropped, one far from every
// traced polyline or too far from f(q) = x_d is not.
TEST(RejectEarly, DropsOnlyLooseSolutionsNextToATracedManifold) {
  const ftk::DhTable t = baseline("4dof.csv");
  const ftk::Model<4> model(t);
  const Vec4 q = t.configuration();
  const Eigen::Isometry3d x_d = location(model, q);
  ftk::TraceOptions options;
  options.record_samples = true;
  ftk::ManifoldTracer<Task::position, 4> tracer(model, options);
  tracer.reset(x_d);
  ASSERT_TRUE(tracer.trace_manifold(q));
  ASSERT_GT(tracer.result().samples.size(), 100u);
  ftk::Data<4> data(model);
  const double scale = ftk::tracer::arm_scale(model);
  const Vec4 on = tracer.result().samples[50].theta;
  // 1e-6 rad off the manifold: a task error of about 1e-6 times the arm's size.
  const Vec4 nudged = on + Vec4::Constant(1e-6);
  EXPECT_TRUE(ftk::detail::on_traced_early(tracer, model, data, x_d, nudged, scale));
  // 0.05 rad off: a task error far above the loose tolerance, and too far from the samples.
  EXPECT_FALSE(ftk::detail::on_traced_early(tracer, model, data, x_d,
                                            Vec4(on + Vec4::Constant(0.05)), scale));
  // A solution of x_d on another manifold (the 4-joint baseline has two): far from the traced.
  ftk::IkSolver<Task::position, 4> ik(model);
  ftk::Random rng(3);
  bool other = false;
  for (int k = 0; k < 64 && !other; ++k) {
    Vec4 s = rng.configuration<4>(4);
    if (!ik.solve(x_d, s).converged() || tracer.distance_to_traced(s) < 0.1) continue;
    EXPECT_FALSE(ftk::detail::on_traced_early(tracer, model, data, x_d, s, scale));
    other = true;
  }
  EXPECT_TRUE(other);
}

}  // namespace ftk_test
