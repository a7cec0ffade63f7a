// Two independent measures of the same quantity must agree: the redundancy-1 tracer (with
// branches, over all manifolds found) and the locked-joint sweep (docs/theory.md §3), per joint to
// 0.05 rad, on the baselines and on seeded random robots at random singular locations.
#include <gtest/gtest.h>

#include <cmath>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/random.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

template <ftk::Task T, int N>
void expect_agreement(const ftk::DhTable& table, const Eigen::Matrix<double, N, 1>& q,
                      const std::string& what) {
  const ftk::Model<N> model(table);
  ftk::SizeOptions options;
  options.verify_locked = true;
  options.manifolds.ik_starts = 32;
  const ftk::SizeResult r = ftk::measure_size<T, N>(model, q, options);
  ASSERT_TRUE(r.size_locked.has_value());
  for (int i = 0; i < model.dof(); ++i)
    EXPECT_NEAR(r.ranges[i], r.ranges_locked[i], 0.05) << what << ", joint " << i + 1;
  EXPECT_NEAR(r.size, *r.size_locked, 0.05 * model.dof()) << what;
  // The arc sets kept beside the ranges are the ones measured (SizeResult::sets).
  ASSERT_EQ(static_cast<int>(r.sets.size()), model.dof()) << what;
  for (int i = 0; i < model.dof(); ++i)
    EXPECT_NEAR(r.sets[i].measure(), r.ranges[i], 1e-9) << what << ", joint " << i + 1;
}

TEST(MeasureAgreement, FourJointBaseline) {
  const ftk::DhTable t = baseline("4dof.csv");
  expect_agreement<ftk::Task::position, 4>(t, t.configuration(), "4dof table");
}

TEST(MeasureAgreement, Pa10Baseline) {
  const ftk::DhTable t = baseline("pa10.csv");
  expect_agreement<ftk::Task::pose, 7>(t, t.configuration(), "pa10 table");
}

TEST(MeasureAgreement, RandomSpatialPositioningArms) {
  ftk::Random rng(11);
  int checked = 0;
  for (int k = 0; k < 6; ++k) {
    ftk::DhTable t;
    t.rows.resize(4);
    for (ftk::DhRow& r : t.rows) {
      r.a = rng.uniform(0.2, 1.5);
      r.d = rng.uniform(-1.0, 1.0);
      r.alpha = ftk::deg_to_rad(90.0 * std::floor(rng.uniform(-2.0, 2.0)) + rng.uniform(-20, 20));
    }
    const ftk::Model<4> model(t);
    ftk::SingularityFinder<ftk::Task::position, 4> finder(model);
    Eigen::Vector4d q = rng.configuration<4>(4);
    if (!finder.drive(q).converged()) continue;
    expect_agreement<ftk::Task::position, 4>(t, q, "random arm " + std::to_string(k));
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace ftk_test
