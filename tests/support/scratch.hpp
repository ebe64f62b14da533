// Temporary files of one test process. ctest runs the cases of one binary as parallel processes, so
// a fixed name under /tmp would be written by two of them at once; each process gets its own
// directory, removed when the process ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace cograsp::test {

class ScratchDirectory {
 public:
  ScratchDirectory() : path_(std::filesystem::temp_directory_path() / ("cograsp_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// `name` inside this process's own temporary directory.
inline std::filesystem::path scratch_path(const std::string& name) {
  static const ScratchDirectory directory;
  return directory.path() / name;
}

}  // namespace cograsp::test
