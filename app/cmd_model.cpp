#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "planner_host/io/finite_json.hpp"
#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/robot/model_report.hpp"

namespace cograsp::cli {

void add_model_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string urdf, base, tip, drives;
    robot::ModelQuery query;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("model", "Kinematics and dynamics of a URDF chain at one state, as JSON");
  cmd->add_option("URDF", o->urdf, "Robot description")->required();
  cmd->add_option("--base", o->base, "Base link of the chain")->required();
  cmd->add_option("--tip", o->tip, "Tip link (tool frame) of the chain")->required();
  cmd->add_option("--q", o->query.q, "Joint positions [rad], comma-separated")
      ->required()
      ->delimiter(',')
      ->check(finite());
  cmd->add_option("--qd", o->query.qd, "Joint velocities [rad/s] (default 0)")->delimiter(',')->check(finite());
  cmd->add_option("--qdd", o->query.qdd, "Joint accelerations [rad/s^2] (default 0)")->delimiter(',')->check(finite());
  cmd->add_option("--drives", o->drives, "Drive file: rotor inertia and friction (default: rigid bodies only)");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const robot::RobotDescription r = robot::load_robot(o->urdf, o->base, o->tip, o->drives);
      for (const std::string& w : r.warnings) std::cerr << "model: warning: " << w << '\n';
      o->query.drives = o->drives.empty() ? robot::DriveModel::rigid_bodies : robot::DriveModel::with_drives;
      std::cout << io::finite_dump(robot::model_report(r, o->query), "the model");
      return 0;
    };
  });
}

}  // namespace cograsp::cli
