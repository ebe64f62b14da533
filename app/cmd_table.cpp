#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "planner_host/io/finite_json.hpp"
#include "planner_host/io/input_error.hpp"
#include "tables/compiler/table_compiler.hpp"

namespace cograsp::cli {
namespace {

struct TableOptions {
  std::string path;
  std::string plan;
  double position = 1e-6, velocity = 1e-4, acceleration = 1e-2;
  std::uint32_t max_gap = tables::kMaxKnotGap;
  bool json = false;
  tables::Tolerances tolerances() const { return tables::motion_tolerances(position, velocity, acceleration); }
};

void add_tolerances(CLI::App* cmd, TableOptions& o) {
  cmd->add_option("--position-tol", o.position, "Largest position error, rad and m (also rotation entries)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_option("--velocity-tol", o.velocity, "Largest velocity error, rad/s and m/s")
      ->capture_default_str()
      ->check(positive());
  cmd->add_option("--acceleration-tol", o.acceleration, "Largest acceleration error, rad/s² and m/s²")
      ->capture_default_str()
      ->check(positive());
}

// Errors of the table tools that are not input errors (no layout meets the tolerances, a value does
// not fit its format): a failed check, exit 1.
int guarded(const std::string& what, const std::function<int()>& f) {
  try {
    return f();
  } catch (const io::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::cerr << "cograsp " << what << ": error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace

void add_table_command(CLI::App& app, Commands& commands) {
  CLI::App* table = app.add_subcommand("table", "Compile a plan into the controller's interpolation table, check one");
  table->require_subcommand(1);
  auto o = std::make_shared<TableOptions>();

  CLI::App* compile = table->add_subcommand("compile", "Plan directory -> DIR/table.bin and DIR/table.cpp");
  compile->add_option("DIR", o->path, "Plan directory (plan.json, trajectory.csv)")->required();
  add_tolerances(compile, *o);
  compile
      ->add_option("--max-gap", o->max_gap,
                   "Most controller samples between two knots; 1 puts a knot at every sample, which the controller "
                   "reads in place (the cheapest cycle, the largest table)")
      ->capture_default_str()
      ->check(CLI::Range(1u, tables::kMaxKnotGap));
  compile->callback([&commands, o] {
    commands.action = [o] {
      return guarded("table compile", [o] {
        const auto r = tables::compile_plan_directory(
            o->path, o->tolerances(), [](const std::string& m) { std::cerr << "table: " << m << '\n'; }, o->max_gap);
        std::cout << r.report << "-> " << o->path << "/table.bin, " << o->path << "/table.cpp\n";
        return 0;
      });
    };
  });

  CLI::App* inspect = table->add_subcommand("inspect", "Print a table's header, signals and value ranges");
  inspect->add_option("FILE", o->path, "table.bin")->required();
  inspect->add_flag("--json", o->json, "Print the report as JSON");
  inspect->callback([&commands, o] {
    commands.action = [o] {
      const tables::TableCheck c = tables::inspect_table(o->path);
      if (o->json)
        std::cout << io::finite_dump(c.json, "the table report") << '\n';
      else
        (c.passed ? std::cout : std::cerr) << c.report;
      return c.passed ? 0 : 1;
    };
  });

  CLI::App* verify = table->add_subcommand(
      "verify", "Check a table's integrity and, with --plan, its models and interpolation error against the plan");
  verify->add_option("FILE", o->path, "table.bin")->required();
  verify->add_option("--plan", o->plan, "Plan directory the table was compiled from");
  add_tolerances(verify, *o);
  verify->add_flag("--json", o->json, "Print the report as JSON");
  verify->callback([&commands, o] {
    commands.action = [o] {
      return guarded("table verify", [o] {
        const tables::TableCheck c = tables::verify_table(o->path, o->plan, o->tolerances());
        std::cout << (o->json ? io::finite_dump(c.json, "the table report") + "\n" : c.report);
        return c.passed ? 0 : 1;
      });
    };
  });
}

}  // namespace cograsp::cli
