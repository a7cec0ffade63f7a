// Both measures at exactly singular configurations of structured arms (tests/measure/
// structured_robots.hpp): the traced size and the locked-joint size, each on its own, agree per
// joint; and where the axes' geometry gives the answer in closed form both measures find it.
// The campaign runs kCampaignCases 4-joint cases (60; 12 under AddressSanitizer, which runs the
// unit tests in CI; FTK_STRUCTURED_CASES in the environment overrides it) and a tenth as many
// 7-joint ones; tests/bench/structured_campaign.cpp is the long run (500 + 100 cases).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "ftk/kinematics/jacobian_derivatives.hpp"
#include "measure/structured_robots.hpp"

namespace ftk_test {

constexpr double kAgree = 0.05;  // rad per joint (issue 10's criterion)

#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's spelling
#define FTK_STRUCTURED_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(FTK_STRUCTURED_UNDER_ASAN)
constexpr std::uint64_t kCampaignCases = 12;
#else
constexpr std::uint64_t kCampaignCases = 60;
#endif

ftk::DhTable table_of(std::initializer_list<std::array<double, 4>> rows) {
  ftk::DhTable t;
  for (const auto& r : rows) {
    ftk::DhRow row;
    row.alpha = ftk::deg_to_rad(r[0]);
    row.a = r[1];
    row.d = r[2];
    row.theta = ftk::deg_to_rad(r[3]);
    t.rows.push_back(row);
  }
  return t;
}

// Joint 3 has α = a = d = 0, so axes 3 and 4 are one line at every configuration: turning 3 by t
// and 4 by −t is a self-motion, and both take every angle. The table configuration is exactly
// singular.
TEST(StructuredSingular, CoaxialPairTakesEveryAngle) {
  const ftk::DhTable t =
      table_of({{180, 0.5, 1, 90}, {90, 0.5, 0, 0}, {0, 0, 0, 0}, {-90, 0.5, 0, 270}});
  const ftk_test::CaseComparison c = ftk_test::compare_measures<ftk::Task::position, 4>(t);
  for (int i : {2, 3}) {
    EXPECT_NEAR(c.traced[i], ftk::kTwoPi, 1e-9) << "traced, joint " << i + 1;
    EXPECT_NEAR(c.locked[i], ftk::kTwoPi, 1e-9) << "locked, joint " << i + 1;
  }
}

// The last joint (a = 0, d = 1) turns about a line through the tool point: it takes every angle.
TEST(StructuredSingular, LastAxisThroughThePointTakesEveryAngle) {
  const ftk::DhTable t =
      table_of({{0, 1, 0.4, 90}, {90, 0.5, 1, 180}, {-90, 0, 0, 180}, {90, 0, 1, 60}});
  const ftk_test::CaseComparison c = ftk_test::compare_measures<ftk::Task::position, 4>(t);
  EXPECT_NEAR(c.traced[3], ftk::kTwoPi, 1e-9);
  EXPECT_NEAR(c.locked[3], ftk::kTwoPi, 1e-9);
}

// Joint 1 has α = a = 0, so axes 1 and 2 are one line at every configuration (the d-offset runs
// along it): q + t(e_1 − e_2) is a self-motion of the pose task for every t, and both joints take
// every angle. The table configuration (campaign case 60 of seed 1) is exactly singular.
TEST(StructuredSingular, CoaxialBaseJointsTakeEveryAngleForThePose) {
  const ftk::DhTable t = table_of({{0, 0, 0, 0},
                                   {90, 1, 0.4, 270},
                                   {90, 0.5, 0, 0},
                                   {-90, 1, 0, 0},
                                   {90, 0, 0, 180},
                                   {-90, 0, 1, 180},
                                   {-90, 0, 0.4, 90}});
  const ftk_test::CaseComparison c = ftk_test::compare_measures<ftk::Task::pose, 7>(t);
  for (int i : {0, 1}) {
    EXPECT_NEAR(c.traced[i], ftk::kTwoPi, 1e-9) << "traced, joint " << i + 1;
    EXPECT_NEAR(c.locked[i], ftk::kTwoPi, 1e-9) << "locked, joint " << i + 1;
  }
}

// Axes 2, 3 and 4 meet at o_2 (a_2 = a_3 = d_3 = 0: a spherical wrist) and the tool point lies
// 0.5 from it on x_4, perpendicular to axis 4. The wrist centre o_2 moves with θ_1 only, so θ_1
// is fixed by |x_d − o_2(θ_1)| = 0.5; at the table configuration that θ_1 is a double root (the
// column of joint 1 lies in the wrist's plane, normal to w = x_d − o_2: the configuration is
// singular everywhere on the manifold) and A_1 is one angle. Axis 2 is normal to w there, so for
// every θ_3 (angle β between axes 2 and 4) θ_2 turns axis 4 onto the great circle normal to w
// and θ_4 points x_4 along w: A_2, A_3 and A_4 are whole circles. Campaign case 142 of seed 1.
TEST(StructuredSingular, SphericalWristAtAFoldTakesEveryAngle) {
  const ftk::DhTable t =
      table_of({{-90, 0.5, 0, 270}, {90, 0, 1, 240}, {-90, 0, 0, 0}, {180, 0.5, 0, 210}});
  const ftk_test::CaseComparison c = ftk_test::compare_measures<ftk::Task::position, 4>(t);
  EXPECT_TRUE(c.traced_complete);
  // At a fold both measures accept a task error of 1e-9 (TraceOptions::fold_tolerance,
  // LockedJointOptions::rank_loss_ik_tolerance), which the quadratic fold turns into ~3e-5 rad
  // of θ_1; 1e-4 is the locked sweep's boundary tolerance.
  EXPECT_NEAR(c.traced[0], 0, 1e-4);
  EXPECT_NEAR(c.locked[0], 0, 1e-4);
  for (int i : {1, 2, 3}) {
    EXPECT_NEAR(c.traced[i], ftk::kTwoPi, 1e-6) << "traced, joint " << i + 1;
    EXPECT_NEAR(c.locked[i], ftk::kTwoPi, 1e-6) << "locked, joint " << i + 1;
  }
}

// The optimal design that `ftk_design --dh data/baselines/pa10.csv --seed 1` writes (every range
// 2π, size 7·2π = 43.98, the upper bound: A_i lies on the circle), moved by Newton on σ_6 to an
// exactly singular configuration next to its own (σ_6/σ_1 ≤ 1e-14; the design's θ is singular
// to 8e-11 already). Both measures of that location, each on its own, are complete and reach
// the bound, so the tracer's probes at the singular point find every branch.
TEST(StructuredSingular, OptimalSevenJointDesignAtASingularConfiguration) {
  ftk::DhTable t = table_of({{-108, 0.44144787455999995, 0, -154.0984013801253},
                             {90, 0.09787033648621093, 0.1307323281309696, -151.74938390452846},
                             {-90, 0.032144519309388296, 0.45, -109.24256386754305},
                             {90, 0.09848729385717013, 0, 151.33288472797338},
                             {-108, 0.02645275738693044, 0.5, -43.475883770489034},
                             {90, 0.09006581248000001, 0, 35.793632001013606},
                             {0, 0, 0.54, -78.68494337183685}});
  const ftk::Model<7> model(t);
  Eigen::Matrix<double, 7, 1> q = t.configuration();
  ftk::Data<7> data(model);
  ftk::JacobianSvd<ftk::Task::pose, 7> svd(7);
  double ratio = 1;
  for (int it = 0; it < 60 && ratio > 1e-14; ++it) {
    ftk::compute_kinematics(model, data, q);
    svd.compute(data);
    ratio = svd.sigma()[5] / svd.sigma()[0];
    Eigen::Matrix<double, 7, 1> g = Eigen::Matrix<double, 7, 1>::Zero();
    ftk::singular_value_gradient<ftk::Task::pose>(model, data, svd.U().col(5), svd.V().col(5), g);
    if (ratio > 1e-14) q -= svd.sigma()[5] * g / g.squaredNorm();
  }
  ASSERT_LE(ratio, 1e-14);
  for (int i = 0; i < 7; ++i) t.rows[i].theta = q[i];
  const ftk::SizeResult traced = ftk::measure_size<ftk::Task::pose, 7>(model, q, {});
  EXPECT_TRUE(traced.complete) << "a budget cut the trace short";
  EXPECT_FALSE(traced.traced.singular_points.empty());
  const ftk::LockedJointResult<7> locked = ftk::locked_joint_measure<ftk::Task::pose, 7>(model, q);
  EXPECT_TRUE(locked.complete());
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(traced.ranges[i], ftk::kTwoPi, 1e-9) << "traced, joint " << i + 1;
    EXPECT_NEAR(locked.ranges[i], ftk::kTwoPi, 1e-9) << "locked, joint " << i + 1;
  }
}

// The generator keeps only exactly singular configurations of arms that are regular somewhere.
TEST(StructuredSingular, GeneratorGivesExactlySingularConfigurations) {
  for (std::uint64_t k = 0; k < 20; ++k) {
    const ftk_test::StructuredCase s = ftk_test::structured_case<ftk::Task::position, 4>(1, k);
    const ftk::Model<4> model(s.table);
    const Eigen::Vector4d q = s.table.configuration();
    EXPECT_LE((ftk_test::detail::sigma_ratio<ftk::Task::position, 4>(model, q)),
              ftk_test::kExactlySingular)
        << s.label();
  }
}

// Issue 10's criterion: at least 99 % of the cases agree within kAgree per joint.
template <ftk::Task T, int N>
void campaign(const char* name, std::uint64_t count) {
  std::uint64_t agree = 0;
  for (std::uint64_t k = 0; k < count; ++k) {
    const ftk_test::StructuredCase s = ftk_test::structured_case<T, N>(1, k);
    const ftk_test::CaseComparison c = ftk_test::compare_measures<T, N>(s.table);
    if (c.worst <= kAgree)
      ++agree;
    else
      std::printf("disagreement, %s %s\n", name, ftk_test::describe(s, c).c_str());
  }
  std::printf("%s: %llu of %llu agree within %g rad per joint\n", name,
              static_cast<unsigned long long>(agree), static_cast<unsigned long long>(count),
              kAgree);
  EXPECT_GE(agree, static_cast<std::uint64_t>(std::floor(0.99 * static_cast<double>(count))))
      << name;
}

std::uint64_t case_count() {
  const char* env = std::getenv("FTK_STRUCTURED_CASES");
  return env ? std::strtoull(env, nullptr, 10) : kCampaignCases;
}

TEST(StructuredSingular, FourJointMeasuresAgree) {
  campaign<ftk::Task::position, 4>("position4", case_count());
}

TEST(StructuredSingular, SevenJointMeasuresAgree) {
  campaign<ftk::Task::pose, 7>("pose7", std::max<std::uint64_t>(1, case_count() / 10));
}

}  // namespace ftk_test
