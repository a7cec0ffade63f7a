// Decimal grids (io/number_format.hpp, docs/theory.md §5): a value snapped to k·step prints as
// the decimal k·step and reads back bit for bit, lengths as they are and twists in degrees.
// The expected texts are the decimals themselves, written out by integer formatting here.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "ftk/io/number_format.hpp"
#include "ftk/math.hpp"

namespace ftk_test {

using ftk::io::format_angle_deg;
using ftk::io::format_double;
using ftk::io::snap_angle_deg;
using ftk::io::snap_decimal;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// k·10⁻⁹ as a fixed-point decimal text: k's digits with a point nine places from the right,
/// trailing zeros (and a bare point) dropped.
std::string nano_decimal(long long k) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%lld", k < 0 ? -k : k);
  std::string d(digits);
  if (d.size() < 10) d.insert(0, 10 - d.size(), '0');
  std::string text = d.substr(0, d.size() - 9) + "." + d.substr(d.size() - 9);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return (k < 0 && text != "0" ? "-" : "") + text;
}

// The designer's values from the issue: what the product of doubles gave, and what it prints as
// on the grid of 1e-9.
TEST(SnapDecimal, TheIssuesValuesPrintShortAndReadBackExactly) {
  EXPECT_EQ(format_double(snap_decimal(108.89999999999999, 1e-9)), "108.9");
  EXPECT_EQ(snap_decimal(108.89999999999999, 1e-9), std::strtod("108.9", nullptr));
  EXPECT_EQ(format_double(snap_decimal(1.2100000000000002, 1e-9)), "1.21");
  EXPECT_EQ(format_double(snap_decimal(0.5650000000000001, 1e-9)), "0.565");
  // -89.99999999971945° is 0.28e-9° from −90° and 0.72e-9° from −89.999999999°.
  const double alpha = ftk::deg_to_rad(-89.99999999971945);
  EXPECT_EQ(format_angle_deg(snap_angle_deg(alpha, 1e-9)), "-90");
  EXPECT_EQ(format_angle_deg(snap_angle_deg(alpha, 1e-10)), "-89.9999999997");
  EXPECT_EQ(bits(snap_angle_deg(alpha, 1e-10)),
            bits(ftk::deg_to_rad(std::strtod("-89.9999999997", nullptr))));
}

TEST(SnapDecimal, RandomLengthsAreTheNearestNanometreAsText) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int t = 0; t < 20000; ++t) {
    const double x = u(rng);
    const double s = snap_decimal(x, 1e-9);
    const std::string text = format_double(s);
    // The nearest multiple of 1e-9 (x·1e9 is exact enough here: |x| ≤ 2).
    const long long k = std::llround(x * 1e9);
    const std::string decimal = nano_decimal(k);
    ASSERT_EQ(bits(std::strtod(decimal.c_str(), nullptr)), bits(s)) << decimal;
    ASSERT_LE(text.size(), decimal.size()) << text;  // or shorter, as 4.9741e-05
    ASSERT_EQ(bits(std::strtod(text.c_str(), nullptr)), bits(s)) << text;
    ASSERT_LE(std::abs(s - x), 0.5e-9 + 1e-15) << format_double(x);
  }
}

TEST(SnapDecimal, RandomTwistsPrintAsTheirNanodegreeAndReadBackBitIdentical) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-ftk::kPi, ftk::kPi);
  for (int t = 0; t < 20000; ++t) {
    const double rad = u(rng);
    const double s = snap_angle_deg(rad, 1e-9);
    const std::string text = format_angle_deg(s);
    // The nanodegree nearest to the angle (|deg| ≤ 180, so deg·1e9 < 2⁵³ keeps 1e-5 of a unit).
    const long long k = std::llround(ftk::rad_to_deg(rad) * 1e9);
    const std::string decimal = nano_decimal(k);
    ASSERT_EQ(bits(ftk::deg_to_rad(std::strtod(decimal.c_str(), nullptr))), bits(s)) << decimal;
    ASSERT_LE(text.size(), decimal.size()) << text;
    ASSERT_EQ(bits(ftk::deg_to_rad(std::strtod(text.c_str(), nullptr))), bits(s)) << text;
  }
}

TEST(SnapDecimal, OtherStepsAndNoStep) {
  EXPECT_EQ(snap_decimal(0.37, 0.25), 0.25);
  EXPECT_EQ(snap_decimal(-7.3, 2.5), -7.5);
  EXPECT_EQ(format_double(snap_decimal(1.23456, 1.5e-3)), "1.2345");  // 823 · 0.0015
  EXPECT_EQ(format_double(snap_decimal(-1e-12, 1e-9)), "0");          // never "-0"
  EXPECT_EQ(snap_decimal(108.89999999999999, 0), 108.89999999999999);
  EXPECT_EQ(snap_angle_deg(1.2345, 0), 1.2345);
  // A step of many digits: 123456789012 · 1.2345678901234e-9 = 152.4157875319545924440808,
  // whose nearest double prints as 152.4157875319546 (Python's Decimal and float).
  EXPECT_EQ(format_double(ftk::io::decimal_multiple(123456789012LL, 1.2345678901234e-9)),
            "152.4157875319546");
}

}  // namespace ftk_test
