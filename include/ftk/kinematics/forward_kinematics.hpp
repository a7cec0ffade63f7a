// Forward kinematics and the geometric Jacobian (docs/theory.md §2, eqs. (2.1)–(2.5)).
//   Standard DH:  T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i turns about z_{i-1}.
//   Modified DH:  T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i); joint i turns about z_i.
//   Revolute joint i:  theta_i = q_i + offset_i.   Prismatic joint i: theta_i = offset_i,
//   d_i ← d_i + q_i.
//   Jacobian column i: revolute [z_i × (p_e − o_i); z_i], prismatic [z_i; 0], with z_i, o_i the
//   axis and a point of joint i, p_e the tool point, everything in the base frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"

namespace ftk {

/// The link transform of one DH row from ca = cos(alpha), sa = sin(alpha) (closed form of the four
/// elementary motions). Model precomputes cos/sin alpha, so forward kinematics pays only for the
/// sincos of theta.
template <typename Scalar>
Eigen::Transform<Scalar, 3, Eigen::Isometry> dh_transform_cs(Convention convention, Scalar ca,
                                                             Scalar sa, Scalar a, Scalar d,
                                                             Scalar theta) {
  using std::cos;
  using std::sin;
  const Scalar ct = cos(theta), st = sin(theta);
  Eigen::Transform<Scalar, 3, Eigen::Isometry> T;
  T.matrix().row(3) << 0, 0, 0, 1;
  if (convention == Convention::standard) {
    T.matrix().template topRows<3>() << ct, -st * ca, st * sa, a * ct,  //
        st, ct * ca, -ct * sa, a * st,                                  //
        0, sa, ca, d;
  } else {
    T.matrix().template topRows<3>() << ct, -st, 0, a,  //
        st * ca, ct * ca, -sa, -d * sa,                 //
        st * sa, ct * sa, ca, d * ca;
  }
  return T;
}

/// The link transform of one DH row.
template <typename Scalar>
Eigen::Transform<Scalar, 3, Eigen::Isometry> dh_transform(Convention convention, Scalar alpha,
                                                          Scalar a, Scalar d, Scalar theta) {
  using std::cos;
  using std::sin;
  return dh_transform_cs(convention, Scalar(cos(alpha)), Scalar(sin(alpha)), a, d, theta);
}

/// Fills data.frames, data.tool, data.axes and data.origins for configuration q.
template <int N, typename Scalar, typename Derived>
void forward_kinematics(const Model<N, Scalar>& model, Data<N, Scalar>& data,
                        const Eigen::MatrixBase<Derived>& q) {
  eigen_assert(q.size() == model.dof());
  const int n = model.dof();
  const bool standard = model.convention() == Convention::standard;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using std::cos;
  using std::sin;
  data.frames[0] = model.base();
  for (int i = 0; i < n; ++i) {
    const bool revolute = model.type(i) == JointType::revolute;
    const Scalar theta = revolute ? Scalar(q[i]) + model.offset()[i] : model.offset()[i];
    const Scalar d = revolute ? model.d()[i] : model.d()[i] + Scalar(q[i]);
    const Scalar ct = cos(theta), st = sin(theta);
    const Scalar ca = model.cos_alpha()[i], sa = model.sin_alpha()[i], a = model.a()[i];
    // frames[i] · T_i column by column, without forming T_i (dh_transform_cs is its matrix):
    // the rotations about z (θ) and x (α) mix two columns each, the offsets move the origin along
    // the new x and z axes.
    const auto R = data.frames[i].linear();
    const Vector3 p = data.frames[i].translation();
    auto R1 = data.frames[i + 1].linear();
    auto p1 = data.frames[i + 1].translation();
    if (standard) {  // Rz(θ) Tz(d) Tx(a) Rx(α)
      const Vector3 x = ct * R.col(0) + st * R.col(1);
      const Vector3 y = ct * R.col(1) - st * R.col(0);
      const Vector3 z = R.col(2);
      R1.col(0) = x;
      R1.col(1) = ca * y + sa * z;
      R1.col(2) = ca * z - sa * y;
      p1 = p + a * x + d * z;
    } else {  // Rx(α) Tx(a) Rz(θ) Tz(d)
      const Vector3 x = R.col(0);
      const Vector3 y = ca * R.col(1) + sa * R.col(2);
      const Vector3 z = ca * R.col(2) - sa * R.col(1);
      R1.col(0) = ct * x + st * y;
      R1.col(1) = ct * y - st * x;
      R1.col(2) = z;
      p1 = p + a * x + d * z;
    }
    const auto& joint_frame = standard ? data.frames[i] : data.frames[i + 1];
    data.axes.col(i) = joint_frame.linear().col(2);
    data.origins.col(i) = joint_frame.translation();
  }
  data.tool = data.frames[n] * model.tool();
}

/// Fills data.J from the state left by forward_kinematics.
template <int N, typename Scalar>
void compute_jacobian(const Model<N, Scalar>& model, Data<N, Scalar>& data) {
  const auto p_e = data.tool.translation();
  for (int i = 0; i < model.dof(); ++i) {
    const auto z = data.axes.col(i);
    if (model.type(i) == JointType::revolute) {
      data.J.col(i).template head<3>() = z.cross(p_e - data.origins.col(i));
      data.J.col(i).template tail<3>() = z;
    } else {
      data.J.col(i).template head<3>() = z;
      data.J.col(i).template tail<3>().setZero();
    }
  }
}

/// forward_kinematics followed by compute_jacobian.
template <int N, typename Scalar, typename Derived>
void compute_kinematics(const Model<N, Scalar>& model, Data<N, Scalar>& data,
                        const Eigen::MatrixBase<Derived>& q) {
  forward_kinematics(model, data, q);
  compute_jacobian(model, data);
}

/// The rows of the geometric Jacobian that task T uses (m × N).
template <Task T, int N, typename Scalar>
auto task_jacobian(const Data<N, Scalar>& data) {
  return data.J.template middleRows<TaskTraits<T>::m>(TaskTraits<T>::first_row);
}

/// J = task_jacobian(data) with the columns of the joints where `locked` is true set to zero:
/// the Jacobian of the arm whose locked joints are held (a step from it leaves them alone).
template <Task T, int N, typename Scalar, typename DL, typename DJ>
void task_jacobian(const Data<N, Scalar>& data, const Eigen::DenseBase<DL>& locked,
                   Eigen::MatrixBase<DJ>& J) {
  J = task_jacobian<T>(data);
  for (int i = 0; i < J.cols(); ++i)
    if (locked[i]) J.col(i).setZero();
}

}  // namespace ftk
