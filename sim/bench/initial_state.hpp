// Where a SIL run begins: the plant's robots off the controller's model by their geometric errors,
// and a state with the object at the path's start and each pad touching its face.
#pragma once

#include <vector>

#include "planner_host/planner/plan_dir.hpp"
#include "sim/plant/plant.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace cograsp::sim {

// The plant's robots off the model: each base offset by `error_m` in a pseudo-random direction and
// each joint origin by up to a tenth of it, from a fixed seed so that runs repeat (0: none).
void perturb(PlantSetup& setup, double error_m);

// The plant state at the path's start: each robot, from the table's first q_d, moved by Newton's
// method on its own (true) kinematics until its pad touches the object's face; the object at rest.
// Throws std::runtime_error when a robot cannot touch its face.
std::vector<double> initial_state(const PlantSetup& setup, const planner::PlanScenario& scenario,
                                  const tables::TableInterpolator& table);

}  // namespace cograsp::sim
