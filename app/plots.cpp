#include "app/plots.hpp"

#include <cstdlib>

namespace cograsp::cli {
namespace {

// The scripts are found in the source tree the program was built from (COGRASP_SCRIPTS_DIR).
bool run_plot_script(const char* script, const std::string& dir) {
  const std::string cmd = "/usr/bin/python3 '" + std::string(COGRASP_SCRIPTS_DIR) + "/" + script + "' '" + dir + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

bool write_plan_plots(const std::string& plan_dir) {
  return run_plot_script("plot_plan.py", plan_dir);
}

bool write_sil_plots(const std::string& sil_dir) {
  return run_plot_script("plot_sil.py", sil_dir);
}

bool write_sweep_plots(const std::string& sweep_dir) {
  return run_plot_script("plot_sweep.py", sweep_dir);
}

}  // namespace cograsp::cli
