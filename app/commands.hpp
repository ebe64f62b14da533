// Registration of the subcommands. Each add_*_command declares its options and sets the action that
// runs after parsing.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "planner_host/io/number_text.hpp"

namespace cograsp::cli {

struct Commands {
  std::function<int()> action;
  int run() const { return action ? action() : 2; }
};

// A finite decimal number (io::parse_number) that `accept` takes, with a message a user reads at a
// glance ("-1: must be a finite number >= 0"); `want` says what is taken.
template <class Accept>
CLI::Validator finite_number(Accept accept, const std::string& want) {
  return CLI::Validator(
      [accept, want](std::string& text) -> std::string {
        io::ParsedNumber x;
        if (io::parse_number(text, x) && accept(x.value)) return {};
        return text + ": must be a finite number" + (want.empty() ? "" : " " + want);
      },
      want.empty() ? "NUMBER" : "NUMBER " + want);
}
inline CLI::Validator finite() {
  return finite_number([](double) { return true; }, "");
}
inline CLI::Validator non_negative() {
  return finite_number([](double x) { return x >= 0; }, ">= 0");
}
inline CLI::Validator positive() {
  return finite_number([](double x) { return x > 0; }, "> 0");
}

// Decimal digits only, at most 19 of them (any such number fits an int64).
inline bool is_whole_number(const std::string& text) {
  return !text.empty() && text.size() <= 19 && text.find_first_not_of("0123456789") == std::string::npos;
}

// An output directory a command may write `outputs` into: not an existing file, and none of the
// outputs one of its `inputs` (a plan must not overwrite its own scenario). Throws io::InputError.
void require_output_directory(const std::string& dir, const std::vector<std::string>& outputs,
                              const std::vector<std::string>& inputs);

void add_model_command(CLI::App& app, Commands& commands);
void add_check_command(CLI::App& app, Commands& commands);
void add_plan_command(CLI::App& app, Commands& commands);
void add_verify_command(CLI::App& app, Commands& commands);
void add_table_command(CLI::App& app, Commands& commands);
void add_sil_command(CLI::App& app, Commands& commands);
void add_sweep_command(CLI::App& app, Commands& commands);
void add_replay_command(CLI::App& app, Commands& commands);
void add_bus_budget_command(CLI::App& app, Commands& commands);
void add_can_sim_command(CLI::App& app, Commands& commands);
void add_bus_command(CLI::App& app, Commands& commands);

}  // namespace cograsp::cli
