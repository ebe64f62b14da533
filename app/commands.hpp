// Registration of the subcommands. Each add_*_command declares its options and sets the action that
// runs after parsing.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace cograsp::cli {

struct Commands {
  std::function<int()> action;
  int run() const { return action ? action() : 2; }
};

void add_model_command(CLI::App& app, Commands& commands);
void add_check_command(CLI::App& app, Commands& commands);
void add_plan_command(CLI::App& app, Commands& commands);
void add_verify_command(CLI::App& app, Commands& commands);
void add_table_command(CLI::App& app, Commands& commands);
void add_sil_command(CLI::App& app, Commands& commands);
void add_replay_command(CLI::App& app, Commands& commands);
void add_bus_budget_command(CLI::App& app, Commands& commands);
void add_can_sim_command(CLI::App& app, Commands& commands);

}  // namespace cograsp::cli
