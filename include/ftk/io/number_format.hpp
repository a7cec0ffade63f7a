// Locale-independent number text with round-trip precision: what ftk writes reads back to the
// same doubles (docs/theory.md §5).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "ftk/kinematics/dh_table.hpp"

namespace ftk::io {

/// Shortest text that parses back to exactly x ("nan"/"inf" are never produced by callers that
/// check finiteness first).
inline std::string format_double(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

inline std::optional<double> parse_double(std::string_view s);

/// Degrees for an angle held in radians, chosen so that deg_to_rad(parse(text)) == rad
/// exactly whenever some double has that property (the nearest one is tried first).
inline std::string format_angle_deg(double rad) {
  const double deg = rad_to_deg(rad);
  double best = deg;
  if (deg_to_rad(deg) != rad) {
    double lo = deg, hi = deg;
    for (int k = 0; k < 64; ++k) {
      lo = std::nextafter(lo, -kInf);
      hi = std::nextafter(hi, kInf);
      if (deg_to_rad(lo) == rad) {
        best = lo;
        break;
      }
      if (deg_to_rad(hi) == rad) {
        best = hi;
        break;
      }
    }
  }
  if (deg_to_rad(best) == rad) {
    // Prefer the shortest text that still reads back to rad: "30", not "29.999999999999996".
    for (int digits = 1; digits < 17; ++digits) {
      char buf[64];
      const auto res =
          std::to_chars(buf, buf + sizeof buf, best, std::chars_format::general, digits);
      const std::string text(buf, res.ptr);
      const std::optional<double> back = parse_double(text);
      if (back && deg_to_rad(*back) == rad) return format_double(*back);
    }
  }
  return format_double(best);
}

/// Parses the whole of s (surrounding blanks allowed) as a finite or infinite double.
inline std::optional<double> parse_double(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;  // "+-1"
  }
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace ftk::io

namespace ftk::io {

/// The nearest angle that a DH CSV can hold exactly: deg_to_rad of a double. Designs snap
/// their twists to it so that a written design reads back bit for bit.
inline double snap_angle(double rad) {
  const std::optional<double> deg = parse_double(format_angle_deg(rad));
  return deg ? deg_to_rad(*deg) : rad;
}

}  // namespace ftk::io

namespace ftk::io {

namespace detail {

/// The decimal digits of a·b, a and b non-negative integers in decimal digits.
inline std::string multiply_decimal(const std::string& a, const std::string& b) {
  std::vector<int> r(a.size() + b.size(), 0);
  for (std::size_t i = a.size(); i-- > 0;)
    for (std::size_t j = b.size(); j-- > 0;) r[i + j + 1] += (a[i] - '0') * (b[j] - '0');
  for (std::size_t k = r.size(); k-- > 1;) {
    r[k - 1] += r[k] / 10;
    r[k] %= 10;
  }
  std::string out;
  for (int d : r)
    if (!out.empty() || d != 0) out += static_cast<char>('0' + d);
  return out.empty() ? "0" : out;
}

}  // namespace detail

/// The double nearest to the decimal k·step, step taken as its shortest text (format_double):
/// computed as that decimal's text and parsed, so that the result's shortest text is the decimal
/// itself — 1089·0.1 is 108.9, not 108.90000000000001 as the product of the doubles would be.
inline double decimal_multiple(long long k, double step) {
  const std::string text = format_double(std::abs(step));
  const std::size_t e = text.find_first_of("eE");
  std::string mantissa = text.substr(0, e);
  long exponent = e == std::string::npos ? 0 : std::strtol(text.c_str() + e + 1, nullptr, 10);
  const std::size_t point = mantissa.find('.');
  if (point != std::string::npos) {
    exponent -= static_cast<long>(mantissa.size() - point - 1);
    mantissa.erase(point, 1);
  }
  const unsigned long long magnitude =
      k < 0 ? 0ULL - static_cast<unsigned long long>(k) : static_cast<unsigned long long>(k);
  const std::string digits = detail::multiply_decimal(std::to_string(magnitude), mantissa);
  const bool negative = (k < 0) != (step < 0) && digits != "0";
  const std::optional<double> x =
      parse_double((negative ? "-" : "") + digits + "e" + std::to_string(exponent));
  return x ? *x : static_cast<double>(k) * step;
}

/// x on the grid of `step`: the multiple k·step nearest to x, as decimal_multiple makes it, so
/// that it prints as the short decimal k·step (108.89999999999999 on a 1e-9 grid: 108.9) and
/// reads back to the same double. step ≤ 0, a non-finite x, or a grid too fine for x to have a
/// multiple of step nearer than a rounding error of x (|x/step| ≥ 2⁵³) leave x as it is.
inline double snap_decimal(double x, double step) {
  if (!(step > 0) || !std::isfinite(step) || !std::isfinite(x)) return x;
  const double k = std::round(x / step);
  if (!(std::abs(k) < 9007199254740992.0)) return x;
  return decimal_multiple(static_cast<long long>(k), step);
}

/// An angle [rad] whose degrees lie on the grid of step_deg: deg_to_rad of snap_decimal of its
/// degrees, so that format_angle_deg writes the short decimal and it reads back bit for bit.
inline double snap_angle_deg(double rad, double step_deg) {
  if (!(step_deg > 0) || !std::isfinite(rad)) return rad;
  return deg_to_rad(snap_decimal(rad_to_deg(rad), step_deg));
}

}  // namespace ftk::io
