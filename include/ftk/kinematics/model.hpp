// Model: the immutable, validated robot description the algorithms run on (Pinocchio-style
// Model/Data split; the per-call scratch state is Data in data.hpp). Templated on the number of
// joints N (fixed-size Eigen types for N = 1…10) with Eigen::Dynamic as the runtime-sized
// fallback. Conventions: dh_table.hpp and docs/theory.md §2; the layout: docs/architecture.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/kinematics/dh_table.hpp"

namespace ftk {

template <int N = Eigen::Dynamic, typename Scalar = double>
class Model {
 public:
  static constexpr int kDof = N;
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Transform = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

  /// Validates the table: N matches, every number finite, limits ordered.
  explicit Model(const DhTable& table)
      : n_(checked_dof(table)),
        alpha_(n_),
        cos_alpha_(n_),
        sin_alpha_(n_),
        a_(n_),
        d_(n_),
        offset_(n_),
        lower_(n_),
        upper_(n_),
        types_(table.dof()),
        convention_(table.convention),
        base_(table.base.template cast<Scalar>()),
        tool_(table.tool.template cast<Scalar>()) {
    for (int i = 0; i < n_; ++i) {
      const DhRow& r = table.rows[i];
      const std::string joint = "joint " + std::to_string(i + 1);
      for (double v : {r.alpha, r.a, r.d, r.theta, r.offset})
        if (!std::isfinite(v))
          throw InvalidArgument("ftk::Model: " + joint + " has a non-finite DH value");
      if (std::isnan(r.lower) || std::isnan(r.upper) || !(r.lower <= r.upper))
        throw InvalidArgument("ftk::Model: " + joint + " has limits that are NaN or min > max");
      alpha_[i] = Scalar(r.alpha);
      a_[i] = Scalar(r.a);
      d_[i] = Scalar(r.d);
      offset_[i] = Scalar(r.offset);
      lower_[i] = Scalar(r.lower);
      upper_[i] = Scalar(r.upper);
      types_[i] = r.type;
    }
    // alpha is constant per joint, so its cos/sin are paid once here and forward kinematics
    // computes one sincos (of theta) per joint instead of two. The unqualified calls let
    // Scalar types with their own cos/sin (autodiff) be found by ADL.
    using std::cos;
    using std::sin;
    for (int i = 0; i < n_; ++i) {
      cos_alpha_[i] = cos(alpha_[i]);
      sin_alpha_[i] = sin(alpha_[i]);
    }
    if (!base_.matrix().allFinite() || !tool_.matrix().allFinite())
      throw InvalidArgument("ftk::Model: base or tool transform is not finite");
  }

  /// Converts between fixed and dynamic sizes (throws if the sizes disagree).
  template <int M>
  explicit Model(const Model<M, Scalar>& other) : Model(other.table()) {}

  int dof() const { return n_; }
  const Vector& alpha() const { return alpha_; }
  const Vector& cos_alpha() const { return cos_alpha_; }  ///< cos(alpha_i), element-wise
  const Vector& sin_alpha() const { return sin_alpha_; }  ///< sin(alpha_i), element-wise
  const Vector& a() const { return a_; }
  const Vector& d() const { return d_; }
  const Vector& offset() const { return offset_; }
  const Vector& lower() const { return lower_; }
  const Vector& upper() const { return upper_; }
  JointType type(int i) const { return types_[i]; }
  bool all_revolute() const {
    for (JointType t : types_)
      if (t != JointType::revolute) return false;
    return true;
  }
  Convention convention() const { return convention_; }
  const Transform& base() const { return base_; }
  const Transform& tool() const { return tool_; }

  /// The description back as a table; `q` fills the theta column (default: zeros).
  DhTable table(const Eigen::VectorXd& q = Eigen::VectorXd()) const {
    DhTable t;
    t.convention = convention_;
    t.base = base_.template cast<double>();
    t.tool = tool_.template cast<double>();
    t.rows.resize(n_);
    for (int i = 0; i < n_; ++i) {
      DhRow& r = t.rows[i];
      r.alpha = double(alpha_[i]);
      r.a = double(a_[i]);
      r.d = double(d_[i]);
      r.offset = double(offset_[i]);
      r.lower = double(lower_[i]);
      r.upper = double(upper_[i]);
      r.type = types_[i];
      r.theta = q.size() == n_ ? q[i] : 0.0;
    }
    return t;
  }

 private:
  static int checked_dof(const DhTable& table) {
    const int n = table.dof();
    if (n < 1) throw InvalidArgument("ftk::Model: a robot needs at least one joint");
    if (N != Eigen::Dynamic && n != N)
      throw InvalidArgument("ftk::Model<" + std::to_string(N) + ">: the table has " +
                            std::to_string(n) + " joints");
    return n;
  }

  int n_;
  Vector alpha_, cos_alpha_, sin_alpha_, a_, d_, offset_, lower_, upper_;
  std::vector<JointType> types_;
  Convention convention_;
  Transform base_, tool_;
};

using ModelX = Model<Eigen::Dynamic>;

}  // namespace ftk
