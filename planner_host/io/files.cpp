#include "planner_host/io/files.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "planner_host/io/input_error.hpp"

namespace cograsp::io {

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw input_error(path, 0, "", "cannot write");
    out << bytes;
    if (!out.flush()) throw input_error(path, 0, "", "cannot write");
  }
  std::error_code e;
  std::filesystem::rename(tmp, path, e);
  if (e) {
    std::filesystem::remove(tmp, e);
    throw input_error(path, 0, "", "cannot write (rename from " + tmp + " failed)");
  }
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::error_code e;
  if (std::filesystem::is_directory(path, e)) throw input_error(path, 0, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace cograsp::io
