// The design vector p = [a; d; α] of a DH model (3n values; θ is not a design parameter,
// docs/theory.md §3), which entries may change, their bounds, and the step rules of Algorithm 1.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/measure/arc_set.hpp"

namespace ftk::design {

enum class Kind { a, d, alpha };

inline const char* to_string(Kind k) { return k == Kind::a ? "a" : k == Kind::d ? "d" : "alpha"; }

class DesignSpace {
 public:
  /// Every entry free, lengths bounded by max_length [m].
  explicit DesignSpace(int n, double max_length = 2.0) : n_(n), free_(3 * n, true) {
    if (n < 1) throw InvalidArgument("design space: a robot needs at least one joint");
    set_max_length(max_length);
  }

  int dof() const { return n_; }
  int size() const { return 3 * n_; }
  double max_length() const { return max_length_; }
  void set_max_length(double l) {
    if (!(l > 0) || !std::isfinite(l))
      throw InvalidArgument("design space: --max-length must be a positive length, got " +
                            io::format_double(l));
    max_length_ = l;
  }

  static Kind kind(int index, int n) {
    return index < n ? Kind::a : index < 2 * n ? Kind::d : Kind::alpha;
  }
  Kind kind(int index) const { return kind(index, n_); }
  int joint(int index) const { return index % n_; }  ///< 0-based
  std::string name(int index) const {
    return std::string(to_string(kind(index))) + "_" + std::to_string(joint(index) + 1);
  }

  bool is_free(int index) const { return free_[index]; }
  void set_free(int index, bool f) { free_[index] = f; }
  /// Frees exactly the kinds listed (e.g. {a, alpha}); the others are fixed.
  void set_free_kinds(bool a, bool d, bool alpha) {
    for (int i = 0; i < size(); ++i) {
      const Kind k = kind(i);
      free_[i] = (k == Kind::a && a) || (k == Kind::d && d) || (k == Kind::alpha && alpha);
    }
  }
  /// Fixes one entry by name: "alpha_1", "d_4", "a_2".
  void fix(const std::string& entry) {
    for (int i = 0; i < size(); ++i)
      if (name(i) == entry) {
        free_[i] = false;
        return;
      }
    throw InvalidArgument("design space: unknown parameter '" + entry +
                          "' (expected a_K, d_K or alpha_K with K = 1…" + std::to_string(n_) + ")");
  }
  int free_count() const { return static_cast<int>(std::count(free_.begin(), free_.end(), true)); }

  /// p of a table.
  Eigen::VectorXd to_vector(const DhTable& t) const {
    check(t);
    Eigen::VectorXd p(size());
    for (int i = 0; i < n_; ++i) {
      p[i] = t.rows[i].a;
      p[n_ + i] = t.rows[i].d;
      p[2 * n_ + i] = t.rows[i].alpha;
    }
    return p;
  }

  /// The table with p put in (after clamp()); everything else (θ, offsets, base, tool) kept.
  DhTable apply(const DhTable& t, Eigen::VectorXd p) const {
    check(t);
    clamp(p);
    DhTable out = t;
    for (int i = 0; i < n_; ++i) {
      out.rows[i].a = p[i];
      out.rows[i].d = p[n_ + i];
      out.rows[i].alpha = p[2 * n_ + i];
    }
    return out;
  }

  /// Keeps the design physical: 0 ≤ a ≤ max, |d| ≤ max, α wrapped to (−π, π] and snapped to a
  /// value a DH CSV holds exactly.
  void clamp(Eigen::VectorXd& p) const {
    for (int i = 0; i < size(); ++i) {
      switch (kind(i)) {
        case Kind::a:
          p[i] = std::clamp(p[i], 0.0, max_length_);
          break;
        case Kind::d:
          p[i] = std::clamp(p[i], -max_length_, max_length_);
          break;
        case Kind::alpha: {
          double w = wrap_angle(p[i]);
          if (w == -kPi) w = kPi;
          p[i] = io::snap_angle(w);
          break;
        }
      }
    }
  }

  /// p with its free entries on a decimal grid (io::snap_decimal): lengths a, d on multiples of
  /// `step` metres, twists α on multiples of `step` degrees, so that a written design prints
  /// short and reads back to the same doubles (docs/theory.md §5). A grid point beyond a bound
  /// gives way to the next one inside; fixed entries keep their values; step ≤ 0 changes nothing.
  Eigen::VectorXd snapped(Eigen::VectorXd p, double step) const {
    if (!(step > 0) || !std::isfinite(step)) return p;
    for (int i = 0; i < size(); ++i) {
      if (!free_[i]) continue;
      if (kind(i) == Kind::alpha) {
        p[i] = io::snap_angle_deg(p[i], step);
        continue;
      }
      const double lo = kind(i) == Kind::a ? 0.0 : -max_length_;
      const double x = io::snap_decimal(p[i], step);
      if (x >= lo && x <= max_length_) {
        p[i] = x;
        continue;
      }
      const double k = x > max_length_ ? std::floor(max_length_ / step) : std::ceil(lo / step);
      for (double inward : {0.0, 1.0}) {
        const double y = io::decimal_multiple(
            static_cast<long long>(x > max_length_ ? k - inward : k + inward), step);
        if (y >= lo && y <= max_length_) {
          p[i] = y;
          break;
        }
      }
    }
    return p;
  }

  /// Algorithm 1's step of entry i: multiplicative p_i(1 + β) where p_i ≠ 0, else additive:
  /// β times the mean non-zero length of p for a and d, β·90° for α. `beta` carries the sign.
  double stepped(const Eigen::VectorXd& p, int i, double beta) const {
    if (p[i] != 0) return p[i] + beta * p[i];
    if (kind(i) == Kind::alpha) return beta * (kPi / 2);
    double sum = 0;
    int count = 0;
    for (int k = 0; k < 2 * n_; ++k)
      if (p[k] != 0) {
        sum += std::abs(p[k]);
        ++count;
      }
    const double scale = count > 0 ? sum / count : 0.1 * max_length_;
    return beta * scale;
  }

 private:
  void check(const DhTable& t) const {
    if (t.dof() != n_)
      throw InvalidArgument("design space of " + std::to_string(n_) + " joints given a table of " +
                            std::to_string(t.dof()));
  }
  int n_;
  double max_length_ = 2.0;
  std::vector<bool> free_;
};

}  // namespace ftk::design
