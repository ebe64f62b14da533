// The benchmarks' plan: COGRASP_PLAN_DIR when set, else the moderate paper plan made and compiled
// into a temporary directory of the given name (DP3 and the table, about a second).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "planner_host/planner/plan.hpp"
#include "tables/compiler/table_compiler.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::test {

inline std::string bench_plan_dir(const std::string& name) {
  if (const char* d = std::getenv("COGRASP_PLAN_DIR")) return d;
  const std::string dir = test::scratch_path(name).string();
  auto task = planner::load_plan_task(source_path("examples/paper_moderate.yaml"));
  planner::PlanOptions o;
  const planner::PlanResult p = planner::make_plan(*task, o);
  planner::write_plan(dir, *task, p, o);
  tables::compile_plan_directory(dir, {}, nullptr);
  return dir;
}

}  // namespace cograsp::test
