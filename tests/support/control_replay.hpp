// A plan, its table and both instantiations of the controller, with recorded-style inputs: the
// drives report the fixed-point controller's own compliant motion (an ideal position loop) with a
// small deterministic ripple, the F/T sensors the planned contact forces plus a bias that the tare
// removes. Both controllers see exactly the same inputs (the double ones converted from fixed).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "firmware/control/fixed_controller.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/control/controller_setup.hpp"
#include "planner_host/io/files.hpp"
#include "tables/compiler/table_compiler.hpp"

namespace cograsp::test {

using DoubleReference = tables::RobotReferenceT<model::DoubleQuantities>;

// The table's fixed-point samples in double, for the double controller.
class DoubleReferences {
 public:
  explicit DoubleReferences(const tables::TableInterpolator& t) : t_(&t) {}
  std::uint32_t sample_count() const { return t_->sample_count(); }
  void at(std::uint32_t sample, DoubleReference* out) const {
    tables::RobotReference f[2];
    t_->at(sample, f);
    for (int r = 0; r < 2; ++r) {
      DoubleReference& d = out[r];
      for (int j = 0; j < 6; ++j)
        d.q[j] = num::to_double(f[r].q[j]), d.dq[j] = num::to_double(f[r].dq[j]),
        d.ddq[j] = num::to_double(f[r].ddq[j]);
      for (int i = 0; i < 3; ++i) {
        d.position[i] = num::to_double(f[r].position[i]);
        d.velocity[i] = num::to_double(f[r].velocity[i]);
        d.acceleration[i] = num::to_double(f[r].acceleration[i]);
        d.angular_velocity[i] = num::to_double(f[r].angular_velocity[i]);
        d.angular_acceleration[i] = num::to_double(f[r].angular_acceleration[i]);
        for (int k = 0; k < 3; ++k) d.rotation.m[i][k] = num::to_double(f[r].rotation.m[i][k]);
      }
      d.normal_force = num::to_double(f[r].normal_force);
      for (int i = 0; i < 3; ++i) {
        d.inverse_root_mass[i] = num::to_double(f[r].inverse_root_mass[i]);
        d.inverse_root_inertia[i] = num::to_double(f[r].inverse_root_inertia[i]);
      }
      d.penetration_offset = num::to_double(f[r].penetration_offset);
      for (int j = 0; j < 6; ++j) {
        d.gear_deflection[j] = num::to_double(f[r].gear_deflection[j]);
        d.gear_deflection_rate[j] = num::to_double(f[r].gear_deflection_rate[j]);
      }
    }
  }

 private:
  const tables::TableInterpolator* t_;
};

using DoubleController = control::Controller<control::DoubleControl, DoubleReferences>;

inline control::CycleInputs<control::DoubleControl> to_double(const control::FixedCycleInputs& f) {
  control::CycleInputs<control::DoubleControl> d{};
  d.timing = f.timing;
  for (int r = 0; r < 2; ++r) {
    for (int j = 0; j < 6; ++j) {
      const auto& a = f.drives[r][j];
      d.drives[r][j] = {num::to_double(a.position), num::to_double(a.velocity), a.status, a.fresh, a.error_code};
    }
    const auto& s = f.ft[r];
    d.ft[r].force = {num::to_double(s.force.x), num::to_double(s.force.y), num::to_double(s.force.z)};
    d.ft[r].moment = {num::to_double(s.moment.x), num::to_double(s.moment.y), num::to_double(s.moment.z)};
    d.ft[r].counter = s.counter, d.ft[r].saturated = s.saturated, d.ft[r].error = s.error;
  }
  return d;
}

// A plan directory with table.bin (`cograsp table compile`), its configurations and controllers.
struct ControlReplay {
  planner::PlanDirectory plan;
  planner::PlanScenario scenario;
  control::ControllerConfig<control::DoubleControl> double_config;
  control::FixedControllerConfig fixed_config;
  std::vector<std::uint8_t> table;
  tables::TableView view;
  tables::TableError table_status = tables::TableError::ok;
  std::unique_ptr<tables::TableInterpolator> interpolator;
  std::unique_ptr<DoubleReferences> double_references;
  std::vector<double> planned_fN[2], planned_fT[2];

  explicit ControlReplay(const std::string& dir)
      : plan(planner::read_plan_directory(dir)),
        scenario(plan.scenario_file()),
        double_config(control_setup::double_config(scenario)),
        fixed_config(control_setup::fixed_config(double_config)),
        table(io::read_bytes(dir + "/table.bin")) {
    table_status = control::open_table(fixed_config, table.data(), table.size(), view);
    if (table_status == tables::TableError::ok) {
      interpolator = std::make_unique<tables::TableInterpolator>(view);
      double_references = std::make_unique<DoubleReferences>(*interpolator);
    }
    for (int r = 0; r < 2; ++r) {
      // Appended piece by piece: GCC 12 reports a false -Wrestrict for chained string operator+.
      std::string name = "r";
      name.append(std::to_string(r + 1));
      planned_fN[r] = plan.trajectory.column(std::string(name).append("_fN"));
      planned_fT[r] = plan.trajectory.column(std::string(name).append("_fT"));
    }
  }

  // The inputs of one cycle: an ideal position loop (the drives are where q_c was) with a ripple,
  // and the planned contact wrench at the controller's sample (zero before pressing) plus a bias.
  control::FixedCycleInputs inputs(const control::FixedController& c) const {
    using H = hal::FixedFormats;
    control::FixedCycleInputs in{};
    const std::uint32_t n = c.cycle();
    in.timing = {n, false};
    const bool pressing = c.mode() != control::Mode::enabling && c.mode() != control::Mode::tare;
    const std::size_t i = std::min<std::size_t>(c.sample(), planned_fN[0].size() - 1);
    tables::RobotReference start[2];
    interpolator->at_with_joints(0, start);  // the robots start at the first sample's q_d
    for (int r = 0; r < 2; ++r) {
      const auto& rc = double_config.robots[r];
      const auto& s = c.robot(r);
      for (int j = 0; j < 6; ++j) {
        const double G = 1 / rc.inverse_gear[j];
        const double ripple = 2e-5 * std::sin(0.01 * n + j + 3 * r);
        const double q = n == 0 ? num::to_double(start[r].q[j]) : num::to_double(s.admittance.q_c[j]);
        const double dq = num::to_double(s.admittance.dq_c[j]);
        in.drives[r][j] = {num::to_fixed_as<H::MotorAngle>((q + ripple) * G),
                           num::to_fixed_as<H::MotorVelocity>((dq + 50 * ripple) * G), hal::DriveStatus::enabled, true,
                           0};
      }
      const double fN = pressing ? planned_fN[r][i] : 0.0, fT = pressing ? planned_fT[r][i] : 0.0;
      in.ft[r].force = {num::to_fixed_as<H::Force>(fN + 1.5), num::to_fixed_as<H::Force>(0.8 * fT - 0.7),
                        num::to_fixed_as<H::Force>(0.6 * fT + 0.4)};
      in.ft[r].moment = {num::to_fixed_as<H::Torque>(0.05 * std::sin(0.003 * n)),
                         num::to_fixed_as<H::Torque>(0.02 + 0.03 * std::cos(0.002 * n)),
                         num::to_fixed_as<H::Torque>(-0.01)};
      in.ft[r].counter = n;
    }
    return in;
  }
};

}  // namespace cograsp::test
