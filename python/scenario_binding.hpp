// cograsp.Scenario: a scenario file or dict, validated as `cograsp check` and `cograsp plan` read
// it, with the planning task built from it once.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/planner/plan_task.hpp"

namespace cograsp::python {

struct Scenario {
  std::string file;  // the file it was read from; empty for one built in memory
  std::string text;  // in memory: its YAML document, written beside a plan as scenario.yaml
  std::string mode;  // cooperative_grasp | joint_space
  std::shared_ptr<planner::PlanTask> task;
  std::shared_ptr<std::mutex> task_mutex = std::make_shared<std::mutex>();  // PlanTask::at is stateful
};

// A scenario built in memory from a YAML document: relative file names inside are taken from
// `base_dir` (absolute in the document kept), errors name `origin`.
std::shared_ptr<Scenario> scenario_from_document(YAML::Node document, const std::string& origin,
                                                 const std::string& base_dir);

void bind_scenario(pybind11::module_& m);

}  // namespace cograsp::python
