#include <unistd.h>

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
  // Before any work: the nearest existing ancestor must be a directory the outputs can be made in.
  fs::path existing = fs::absolute(dir, e);
  while (!existing.empty() && !fs::exists(existing, e) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, e))
    throw io::input_error(dir, 0, "", "cannot be made: " + existing.string() + " is not a directory (--out)");
  if (access(existing.c_str(), W_OK) != 0 && !fs::exists(dir, e))
    throw io::input_error(dir, 0, "", "cannot be made: " + existing.string() + " is not writable (--out)");
  for (const std::string& in : inputs) {
    const fs::path input = fs::weakly_canonical(in, e);
    for (const std::string& out : outputs)
      if (!e && input == fs::weakly_canonical(fs::path(dir) / out, e))
        throw io::input_error(in, 0, "", "would be overwritten by the output " + out + " in " + dir);
  }
}

}  // namespace cograsp::cli
