#include "planner_host/io/files.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "planner_host/io/input_error.hpp"

namespace cograsp::io {

namespace {

void write_temporary(const std::string& path, const std::string& bytes) {
  std::ofstream out(path + ".tmp", std::ios::binary);
  if (!out) throw input_error(path, 0, "", "cannot write");
  out << bytes;
  if (!out.flush()) {
    out.close();
    std::error_code e;
    std::filesystem::remove(path + ".tmp", e);
    throw input_error(path, 0, "", "cannot write");
  }
}

void rename_temporary(const std::string& path) {
  std::error_code e;
  std::filesystem::rename(path + ".tmp", path, e);
  if (e) {
    std::filesystem::remove(path + ".tmp", e);
    throw input_error(path, 0, "", "cannot write (rename from " + path + ".tmp failed)");
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_temporary(path, bytes);
  rename_temporary(path);
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::size_t written = 0;
  try {
    for (; written < files.size(); ++written) write_temporary(files[written].first, files[written].second);
  } catch (...) {
    std::error_code e;
    for (std::size_t k = 0; k < written; ++k) std::filesystem::remove(files[k].first + ".tmp", e);
    throw;
  }
  for (const auto& [path, bytes] : files) rename_temporary(path);
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::error_code e;
  if (std::filesystem::is_directory(path, e)) throw input_error(path, 0, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace cograsp::io
