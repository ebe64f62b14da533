// Where a SIL run begins: the plant's robots off the controller's model by their geometric errors,
// and a state with the object at the path's start and each pad touching its face.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planner_host/planner/plan_dir.hpp"
#include "sim/plant/plant.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace cograsp::sim {

// The plant's robots off the model: each base offset by exactly `error_m` in a direction and each
// joint origin by up to a tenth of it in its own, all drawn from `seed` (the same seed, the same
// robots: runs repeat bit for bit; error 0: none).
void perturb(PlantSetup& setup, double error_m, std::uint64_t seed);

// The plant state at the path's start: each robot, from the table's first q_d, moved by Newton's
// method on its own (true) kinematics until its pad touches the object's face; the object at rest.
// Throws std::runtime_error when a robot cannot touch its face.
// With elastic joints the gears start strained by the torques that hold the robots (holding_torques).
std::vector<double> initial_state(const PlantSetup& setup, const planner::PlanScenario& scenario,
                                  const tables::TableInterpolator& table);
// The joint torques that hold both robots at rest in state y against gravity, the object not touched.
std::array<std::array<double, 6>, 2> holding_torques(const Plant& plant, const double* y);

}  // namespace cograsp::sim
