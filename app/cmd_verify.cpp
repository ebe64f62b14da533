#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "planner_host/planner/verify.hpp"

namespace cograsp::cli {

void add_verify_command(CLI::App& app, Commands& commands) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Re-check a plan's trajectory.csv against every limit, independently of the planner");
  cmd->add_option("DIR", *dir, "Plan directory (plan.json, trajectory.csv)")->required();
  cmd->callback([&commands, dir] {
    commands.action = [dir] {
      const planner::VerifyReport r = planner::verify_plan(*dir);
      std::cout << planner::format_verify_report(r);
      return r.passed() ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
