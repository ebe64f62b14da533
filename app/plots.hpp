// The PNG plots of a plan or SIL directory, drawn by the Python scripts in scripts/ (matplotlib):
// the program's business, not the libraries', since they run another program.
#pragma once

#include <string>

namespace cograsp::cli {

// plan.png and speed.png by scripts/plot_plan.py; false when the script fails (matplotlib missing).
bool write_plan_plots(const std::string& plan_dir);

// sil.png by scripts/plot_sil.py; false when the script fails.
bool write_sil_plots(const std::string& sil_dir);

// sweep.png by scripts/plot_sweep.py; false when the script fails.
bool write_sweep_plots(const std::string& sweep_dir);

}  // namespace cograsp::cli
