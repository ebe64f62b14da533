#include <filesystem>
#include <system_error>

#include "app/commands.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::cli {

void require_output_directory(const std::string& dir, const std::vector<std::string>& outputs,
                              const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code e;
  if (dir.empty()) throw io::InputError("--out: an output directory must be named (it is empty)");
  if (fs::exists(dir, e) && !fs::is_directory(dir, e))
    throw io::input_error(dir, 0, "", "exists and is not a directory (the output directory, --out)");
  for (const std::string& in : inputs) {
    const fs::path input = fs::weakly_canonical(in, e);
    for (const std::string& out : outputs)
      if (!e && input == fs::weakly_canonical(fs::path(dir) / out, e))
        throw io::input_error(in, 0, "", "would be overwritten by the output " + out + " in " + dir);
  }
  // Made before any work, so that a directory that cannot be made is known at once (an empty
  // directory is all a refused run can leave).
  fs::create_directories(dir, e);
  if (e) throw io::input_error(dir, 0, "", "cannot be made: " + e.message() + " (--out)");
}

}  // namespace cograsp::cli
