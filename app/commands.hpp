// Registration of the subcommands. Each add_*_command declares its options and sets the action that
// runs after parsing.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace cograsp::cli {

struct Commands {
  std::function<int()> action;
  int run() const { return action ? action() : 2; }
};

// Finite numbers in a range, with a message a user reads at a glance ("-1: must be a number >= 0").
inline CLI::Validator finite_at_least(double lo, bool inclusive, double hi = 1e300) {
  const std::string want = std::string(inclusive ? ">= " : "> ") + CLI::detail::to_string(lo);
  return CLI::Validator(
      [lo, hi, inclusive, want](std::string& text) -> std::string {
        double x = 0;
        std::size_t used = 0;
        try {
          x = std::stod(text, &used);
        } catch (...) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(x) || x > hi || (inclusive ? !(x >= lo) : !(x > lo)))
          return text + ": must be a finite number " + want;
        return {};
      },
      "NUMBER " + want);
}
inline CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t used = 0;
        double x = 0;
        try {
          x = std::stod(text, &used);
        } catch (...) {
          used = 0;
        }
        return used == text.size() && std::isfinite(x) ? std::string() : text + ": must be a finite number";
      },
      "NUMBER");
}
inline CLI::Validator non_negative() {
  return finite_at_least(0, true);
}
inline CLI::Validator positive() {
  return finite_at_least(0, false);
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
void add_replay_command(CLI::App& app, Commands& commands);
void add_bus_budget_command(CLI::App& app, Commands& commands);
void add_can_sim_command(CLI::App& app, Commands& commands);

}  // namespace cograsp::cli
