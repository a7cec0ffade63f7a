// Both measures at exactly singular configurations of structured arms (tests/measure/
// structured_robots.hpp): the traced size and the locked-joint size, each on its own, agree per
// joint; and where the axes' geometry gives the answer in closed form both measures find it.
// FTK_STRUCTURED_CASES sets the number of 4-joint cases (default 60; the 7-joint cases are a
// tenth of it); tests/bench/structured_campaign.cpp is the long run.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>

#include "measure/structured_robots.hpp"

namespace {

constexpr double kAgree = 0.05;  // rad per joint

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

template <ftk::Task T, int N>
void campaign(const char* name, std::uint64_t count, double min_fraction) {
  int agree = 0;
  for (std::uint64_t k = 0; k < count; ++k) {
    const ftk_test::StructuredCase s = ftk_test::structured_case<T, N>(1, k);
    const ftk_test::CaseComparison c = ftk_test::compare_measures<T, N>(s.table);
    if (c.worst <= kAgree)
      ++agree;
    else
      std::printf("disagreement, %s %s\n", name, ftk_test::describe(s, c).c_str());
  }
  std::printf("%s: %d of %llu agree within %g rad per joint\n", name, agree,
              static_cast<unsigned long long>(count), kAgree);
  EXPECT_GE(agree, min_fraction * static_cast<double>(count)) << name;
}

std::uint64_t case_count() {
  const char* env = std::getenv("FTK_STRUCTURED_CASES");
  return env ? std::strtoull(env, nullptr, 10) : 60;
}

// The campaign's present rate (tests/bench/structured_campaign.cpp, 500 + 40 cases) is 98 % for
// the 4-joint and 95 % for the 7-joint arms; the remaining classes are named there.
TEST(StructuredSingular, FourJointMeasuresAgree) {
  campaign<ftk::Task::position, 4>("position4", case_count(), 0.95);
}

TEST(StructuredSingular, SevenJointMeasuresAgree) {
  campaign<ftk::Task::pose, 7>("pose7", std::max<std::uint64_t>(1, case_count() / 10), 0.8);
}

}  // namespace
