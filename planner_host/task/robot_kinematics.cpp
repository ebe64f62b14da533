#include "planner_host/task/robot_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/model/kinematics.hpp"
#include "firmware/model/task_space.hpp"
#include "planner_host/math/jet.hpp"
#include "planner_host/math/so3.hpp"

namespace cograsp::task {
namespace {

constexpr int kJetOrder = 3;  // q''' is the highest derivative the constraints need (33)
using J3 = math::Jet<kJetOrder>;

struct JetQuantities {
  using Real = J3;
  using Angle = J3;
  using AngularVelocity = J3;
  using AngularAcceleration = J3;
  using Length = J3;
  using LinearVelocity = J3;
  using LinearAcceleration = J3;
  using Mass = J3;
  using MassMoment = J3;
  using Inertia = J3;
  using AngularMomentum = J3;
  using Force = J3;
  using Torque = J3;
  using Damping = J3;
  using Ratio = J3;
};

template <class T>
num::Vec3<J3> constant(const num::Vec3<T>& v) {
  return {J3::constant(v.x), J3::constant(v.y), J3::constant(v.z)};
}

num::Mat3<J3> constant(const num::Mat3<double>& m) {
  num::Mat3<J3> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = J3::constant(m.m[i][j]);
  return r;
}

model::Chain<JetQuantities, 6> jet_chain(const Chain6& c) {
  model::Chain<JetQuantities, 6> j{};
  for (int i = 0; i < 6; ++i)
    j.joints[i] = {constant(c.joints[i].rotation), constant(c.joints[i].origin), constant(c.joints[i].axis),
                   c.joints[i].principal};
  j.tool = {constant(c.tool.rotation), constant(c.tool.origin)};
  return j;
}

Eigen::Matrix<double, 6, 1> pose_error(const scenario::Pose& target, const scenario::Pose& actual) {
  const math::Vec3 dp = target.origin - actual.origin;
  const math::Vec3 dr = math::log_so3(num::mul<double>(target.rotation, num::transpose(actual.rotation)));
  Eigen::Matrix<double, 6, 1> e;
  e << dp.x, dp.y, dp.z, dr.x, dr.y, dr.z;
  return e;
}

}  // namespace

RobotKinematics::RobotKinematics(const scenario::RobotSetup& setup) : setup_(&setup) {
  chain_ = robot::make_chain<6>(setup.with_contact_tool(), robot::DriveModel::with_drives);
}

Vec6d RobotKinematics::initial_q() const {
  Vec6d q{};
  std::copy_n(setup_->initial_q_rad.begin(), 6, q.begin());  // a grasping arm has 6 joints
  return q;
}

scenario::Pose RobotKinematics::tool_in_world(const Vec6d& q) const {
  model::ChainKinematics<Q, 6> k{};
  model::forward_kinematics(chain_, q, k);
  return model::compose(setup_->base_in_world, k.tool);
}

Mat66 RobotKinematics::jacobian_world(const Vec6d& q) const {
  model::ChainKinematics<Q, 6> k{};
  model::forward_kinematics(chain_, q, k);
  model::Jacobian<Q, 6> J{};
  model::jacobian(chain_, k, J);
  const auto& R = setup_->base_in_world.rotation;
  Mat66 out;
  for (int j = 0; j < 6; ++j) {
    const auto v = R * J.linear[j];
    const auto w = R * J.angular[j];
    out.col(j) << v.x, v.y, v.z, w.x, w.y, w.z;
  }
  return out;
}

double RobotKinematics::condition_number(const Vec6d& q) const {
  const auto sigma = Eigen::JacobiSVD<Mat66>(jacobian_world(q)).singularValues();
  return sigma(5) > 0 ? sigma(0) / sigma(5) : INFINITY;
}

IkResult RobotKinematics::solve(const scenario::Pose& target, const Vec6d& q_start, double tolerance,
                                int max_iterations) const {
  IkResult r;
  r.q = q_start;
  for (r.iterations = 0; r.iterations <= max_iterations; ++r.iterations) {
    const Eigen::Matrix<double, 6, 1> e = pose_error(target, tool_in_world(r.q));
    r.residual = std::max(e.head<3>().norm(), e.tail<3>().norm());
    if (r.residual <= tolerance) {
      r.converged = true;
      return r;
    }
    Eigen::Matrix<double, 6, 1> dq = jacobian_world(r.q).fullPivLu().solve(e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > 0.3) dq *= 0.3 / step;  // far from the solution: keep Newton on its branch
    for (int j = 0; j < 6; ++j) r.q[j] += dq(j);
  }
  return r;
}

ToolMotion RobotKinematics::tool_motion(const Vec6d& q, const Vec6d& dq, const Vec6d& ddq, const Vec6d& dddq) const {
  // The joints as Taylor series in time, through the generic forward kinematics.
  model::JointVector<J3, 6> qj{};
  for (int j = 0; j < 6; ++j) qj[j].c = {q[j], dq[j], ddq[j] / 2, dddq[j] / 6};
  model::ChainKinematics<JetQuantities, 6> k{};
  model::forward_kinematics(jet_chain(chain_), qj, k);
  ToolMotion m;
  for (int d = 0; d <= kJetOrder; ++d)
    for (int i = 0; i < 3; ++i) m.position[d][i] = k.tool.origin[i].derivative(d);
  // R_k: the rotation's Taylor coefficients; Ω = R' Rᵀ = [ω]x with R' = Σ (k+1) R_{k+1} t^k.
  std::array<num::Mat3<double>, kJetOrder + 1> Rk{};
  for (int d = 0; d <= kJetOrder; ++d)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Rk[d].m[i][j] = k.tool.rotation.m[i][j].c[d];
  m.rotation[0] = Rk[0];
  m.rotation[1] = Rk[1];
  for (int order = 0; order < kJetOrder; ++order) {
    num::Mat3<double> W{};
    for (int a = 0; a <= order; ++a) {
      const num::Mat3<double> P = num::mul<double>(Rk[a + 1], num::transpose(Rk[order - a]));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) W.m[i][j] += (a + 1) * P.m[i][j];
    }
    const double factorial = order == 2 ? 2.0 : 1.0;  // the order-th derivative is order! W
    m.angular_velocity[order] = num::scale(factorial, math::vee(W));
  }
  return m;
}

template <int N>
JointPathPoint RobotKinematics::derivatives(const path::PoseExpansion<N>& target, const Vec6d& q0) const {
  static_assert(N >= kJetOrder, "the tool path must be expanded to at least third order");
  // The target in the base frame: p_b = R_Bᵀ (p_w - o_B), R_b = R_Bᵀ R_w, as series.
  const auto& B = setup_->base_in_world;
  num::Vec3<J3> p_t{};
  num::Mat3<J3> R_t{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k <= kJetOrder; ++k) {
      double p = 0;
      for (int a = 0; a < 3; ++a) p += B.rotation.m[a][i] * (target.position[a].c[k] - (k == 0 ? B.origin[a] : 0.0));
      p_t[i].c[k] = p;
      for (int j = 0; j < 3; ++j) {
        double r = 0;
        for (int a = 0; a < 3; ++a) r += B.rotation.m[a][i] * target.rotation.m[a][j].c[k];
        R_t.m[i][j].c[k] = r;
      }
    }
  }
  const auto jchain = jet_chain(chain_);
  // J in the base frame at q0.
  model::ChainKinematics<Q, 6> k0{};
  model::forward_kinematics(chain_, q0, k0);
  model::Jacobian<Q, 6> J{};
  model::jacobian(chain_, k0, J);
  num::Matrix<double, 6, 6> A = model::jacobian_matrix<double>(J);

  model::JointVector<J3, 6> q{};
  for (int j = 0; j < 6; ++j) q[j] = J3::constant(q0[j]);
  for (int order = 1; order <= kJetOrder; ++order) {
    model::ChainKinematics<JetQuantities, 6> kj{};
    model::forward_kinematics(jchain, q, kj);
    num::Matrix<double, 6, 1> rhs{};
    num::Mat3<double> dR{};
    for (int i = 0; i < 3; ++i) {
      rhs(i, 0) = p_t[i].c[order] - kj.tool.origin[i].c[order];
      for (int j = 0; j < 3; ++j) dR.m[i][j] = R_t.m[i][j].c[order] - kj.tool.rotation.m[i][j].c[order];
    }
    // The order-k rotation coefficient depends on q_k as [J_ω q_k]x R_0.
    const math::Vec3 w = math::vee(num::mul<double>(dR, num::transpose(k0.tool.rotation)));
    rhs(3, 0) = w.x, rhs(4, 0) = w.y, rhs(5, 0) = w.z;
    num::lu_solve(A, rhs);
    for (int j = 0; j < 6; ++j) q[j].c[order] = rhs(j, 0);
  }
  JointPathPoint out;
  for (int j = 0; j < 6; ++j) {
    out.q[j] = q0[j];
    out.dq[j] = q[j].derivative(1);
    out.ddq[j] = q[j].derivative(2);
    out.dddq[j] = q[j].derivative(3);
  }
  return out;
}

template JointPathPoint RobotKinematics::derivatives<path::ObjectPath::kOrder>(
    const path::PoseExpansion<path::ObjectPath::kOrder>&, const Vec6d&) const;

}  // namespace cograsp::task
