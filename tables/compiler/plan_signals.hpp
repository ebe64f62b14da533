// The values a table stores, at every controller sample of a plan, in double: per robot and signal
// (table_format.hpp) the orders 0..3 of every component. Joint values come from trajectory.csv; the
// tool's motion in the base frame from the generic forward kinematics on Taylor series in time; the
// planned normal force f_N* and the penetration offset Δx − Δx0 from the grasp-force profile
// (planner/plan_grasp_force.hpp); the admittance's task inertia 1/√diag Λ_E from the generic model
// at q_d. Samples past the plan's end hold its final state at rest.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planner_host/planner/plan_dir.hpp"
#include "tables/format/table_format.hpp"

namespace cograsp::tables {

using SignalValues = std::array<std::array<double, 9>, kMaxOrders>;  // [order][component]
using RobotSample = std::array<SignalValues, kSignalsPerRobot>;      // [signal]

struct PlanSignals {
  int robots = 0;
  bool contact = false;
  std::uint32_t period_us = 0;
  std::vector<std::vector<RobotSample>> samples;  // [sample][robot]
  std::size_t plan_samples = 0;                   // the plan's own; more may be appended at rest
  void extend_at_rest(std::size_t count);
};

PlanSignals plan_signals(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario);

// FNV-1a of the scenario file's bytes.
std::uint64_t file_hash(const std::string& file);

}  // namespace cograsp::tables
