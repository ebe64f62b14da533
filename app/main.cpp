// cograsp: the host command line. Each subcommand is a thin layer over a library function; no
// algorithm lives here. Exit codes: 0 success, 1 a check failed, 2 bad input or usage, 3 no feasible
// motion (plan), 70 an internal error (error_boundary.hpp).
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/commands.hpp"
#include "app/error_boundary.hpp"
#include "planner_host/planner/freed_memory.hpp"

int main(int argc, char** argv) {
  cograsp::planner::keep_freed_memory();
  CLI::App app{"cograsp: time-optimal cooperative grasping with two robots (planner, tables, SIL bench)"};
  app.set_version_flag("--version", std::string("cograsp ") + COGRASP_VERSION);
  app.require_subcommand(1);
  cograsp::cli::Commands commands;
  cograsp::cli::add_model_command(app, commands);
  cograsp::cli::add_check_command(app, commands);
  cograsp::cli::add_plan_command(app, commands);
  cograsp::cli::add_verify_command(app, commands);
  cograsp::cli::add_table_command(app, commands);
  cograsp::cli::add_sil_command(app, commands);
  cograsp::cli::add_sweep_command(app, commands);
  cograsp::cli::add_replay_command(app, commands);
  cograsp::cli::add_bus_budget_command(app, commands);
  cograsp::cli::add_can_sim_command(app, commands);
  cograsp::cli::add_bus_command(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return cograsp::cli::run_guarded([&] { return commands.run(); });
}
