#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "planner_host/io/finite_json.hpp"
#include "planner_host/planner/joint_check_report.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/check_report.hpp"
#include "sim/campaign/uncertainties.hpp"

namespace cograsp::cli {

void add_check_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string scenario;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a scenario and summarise what its path asks of the robots");
  cmd->add_option("SCENARIO", o->scenario, "Scenario file (YAML, docs/scenario.md)")->required();
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const auto warn = [](const robot::RobotDescription& r) {
        for (const std::string& w : r.warnings) std::cerr << "check: warning: " << w << '\n';
      };
      if (scenario::scenario_mode(o->scenario) == "joint_space") {
        const scenario::JointScenario js = scenario::load_joint_scenario(o->scenario);
        warn(js.robot.robot);
        const nlohmann::json report = planner::joint_check_report(js);
        std::cout << (o->json ? io::finite_dump(report, "the check report")
                              : planner::format_joint_check_report(report));
        return report["ok"].get<bool>() ? 0 : 1;
      }
      const scenario::Scenario s = scenario::load_scenario(o->scenario);
      (void)campaign::read_uncertainties(io::YamlNode::load_file(o->scenario), s);  // its sweep block too
      for (const scenario::RobotSetup& r : s.robots) warn(r.robot);
      const task::TaskModel model(s);
      const nlohmann::json report = task::check_report(model);
      std::cout << (o->json ? io::finite_dump(report, "the check report") : task::format_check_report(report));
      return 0;
    };
  });
}

}  // namespace cograsp::cli
