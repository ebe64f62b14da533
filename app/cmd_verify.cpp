#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "planner_host/io/finite_json.hpp"
#include "planner_host/planner/verify.hpp"

namespace cograsp::cli {

void add_verify_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Re-check a plan's trajectory.csv against every limit, independently of the planner");
  cmd->add_option("DIR", o->dir, "Plan directory (plan.json, trajectory.csv)")->required();
  cmd->add_flag("--json", o->json, "Print the report as JSON");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const planner::VerifyReport r = planner::verify_plan(o->dir);
      std::cout << (o->json ? io::finite_dump(planner::verify_report_json(r), "the verify report") + "\n"
                            : planner::format_verify_report(r));
      return r.passed() ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
