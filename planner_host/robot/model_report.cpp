#include "planner_host/robot/model_report.hpp"

#include <utility>

#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/robot/any_chain.hpp"

namespace cograsp::robot {
namespace {

template <int N>
ModelState evaluate(const model::Chain<Q, N>& chain, const ModelQuery& query) {
  model::RneaInput<Q, N> in{};
  for (int i = 0; i < N; ++i) {
    in.q[i] = query.q[i];
    in.qd[i] = query.qd.empty() ? 0.0 : query.qd[i];
    in.qdd[i] = query.qdd.empty() ? 0.0 : query.qdd[i];
  }
  in.gravity = {query.gravity_m_s2[0], query.gravity_m_s2[1], query.gravity_m_s2[2]};
  in.tool_wrench = {num::Vec3<double>::zero(), num::Vec3<double>::zero()};

  model::ChainKinematics<Q, N> k{};
  model::forward_kinematics(chain, in.q, k);
  model::Jacobian<Q, N> J{};
  model::jacobian(chain, k, J);
  model::JointMatrix<double, N> M{};
  model::mass_matrix(chain, k.local, M);
  model::JointVector<double, N> tau{}, gravity{};
  model::rnea(chain, k.local, in, tau);
  model::RneaInput<Q, N> still = in;
  still.qd.fill(0.0);
  still.qdd.fill(0.0);
  model::rnea(chain, k.local, still, gravity);

  ModelState out;
  out.joints = N;
  for (int r = 0; r < 3; ++r)
    out.fk.insert(out.fk.end(),
                  {k.tool.rotation.m[r][0], k.tool.rotation.m[r][1], k.tool.rotation.m[r][2], k.tool.origin[r]});
  out.fk.insert(out.fk.end(), {0.0, 0.0, 0.0, 1.0});
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < N; ++c) out.jacobian.push_back(r < 3 ? J.linear[c][r] : J.angular[c][r - 3]);
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) out.mass_matrix.push_back(M[r][c]);
  out.gravity.assign(gravity.begin(), gravity.end());
  out.tau.assign(tau.begin(), tau.end());
  return out;
}

void check_length(const std::vector<double>& v, std::size_t n, const char* option, bool optional) {
  if ((optional && v.empty()) || v.size() == n) return;
  throw io::input_error(
      option, 0, "",
      "expected " + std::to_string(n) + " comma-separated values (one per joint), got " + std::to_string(v.size()));
}

// A row-major rows x cols block as nested JSON arrays.
nlohmann::json matrix(const std::vector<double>& m, int rows, int cols) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < rows; ++r) out.push_back(std::vector<double>(m.begin() + r * cols, m.begin() + (r + 1) * cols));
  return out;
}

}  // namespace

ModelState evaluate_model(const RobotDescription& robot, const ModelQuery& query) {
  const AnyChain chain(robot, query.drives);  // refuses a chain too long
  const std::size_t n = robot.joints.size();
  check_length(query.q, n, "--q", false);
  check_length(query.qd, n, "--qd", true);
  check_length(query.qdd, n, "--qdd", true);
  return chain.visit([&](const auto& c) { return evaluate(c, query); });
}

nlohmann::json model_report(const RobotDescription& robot, const ModelQuery& query) {
  const ModelState m = evaluate_model(robot, query);
  const int n = m.joints;
  nlohmann::json out;
  out["robot"] = robot.name;
  out["base_link"] = robot.base_link;
  out["tip_link"] = robot.tip_link;
  out["joints"] = n;
  out["drives"] = query.drives == DriveModel::with_drives;
  out["fk"] = matrix(m.fk, 4, 4);
  out["jacobian"] = matrix(m.jacobian, 6, n);
  out["mass_matrix"] = matrix(m.mass_matrix, n, n);
  out["gravity"] = m.gravity;
  out["tau"] = m.tau;
  return out;
}

}  // namespace cograsp::robot
