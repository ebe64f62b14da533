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
  for (std::size_t k = 0; k < files.size(); ++k) {
    try {
      rename_temporary(files[k].first);
    } catch (...) {
      // A new file beside a stale partner would be read as a pair: neither is left.
      std::error_code e;
      for (std::size_t i = 0; i < k; ++i) std::filesystem::remove(files[i].first, e);
      for (std::size_t i = k + 1; i < files.size(); ++i) std::filesystem::remove(files[i].first + ".tmp", e);
      throw;
    }
  }
}

std::vector<std::uint8_t> read_bytes(const std::string& path, std::uint64_t max_bytes) {
  std::error_code e;
  const auto status = std::filesystem::status(path, e);
  if (e || !std::filesystem::exists(status)) throw input_error(path, 0, "", "cannot open file (no such file)");
  if (std::filesystem::is_directory(status)) throw input_error(path, 0, "", "is a directory, not a file");
  if (!std::filesystem::is_regular_file(status))
    throw input_error(path, 0, "", "is not a regular file (a FIFO or a device is no input)");
  const std::uintmax_t size = std::filesystem::file_size(path, e);
  if (!e && size > max_bytes)
    throw input_error(
        path, 0, "",
        "is " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) + " an input may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int first_invalid_utf8_line(const std::string& text) {
  int line = 1;
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const auto* end = p + text.size();
  while (p < end) {
    const unsigned char c = *p;
    // The sequence length from the lead byte; overlong forms, surrogates and > U+10FFFF are invalid.
    int n = c < 0x80                   ? 1
            : (c >= 0xC2 && c <= 0xDF) ? 2
            : (c >= 0xE0 && c <= 0xEF) ? 3
            : (c >= 0xF0 && c <= 0xF4) ? 4
                                       : 0;
    if (n == 0 || end - p < n) return line;
    for (int k = 1; k < n; ++k)
      if ((p[k] & 0xC0) != 0x80) return line;
    if ((c == 0xE0 && p[1] < 0xA0) || (c == 0xED && p[1] > 0x9F) || (c == 0xF0 && p[1] < 0x90) ||
        (c == 0xF4 && p[1] > 0x8F))
      return line;
    if (c == '\n') ++line;
    p += n;
  }
  return 0;
}

std::string read_text(const std::string& path, std::uint64_t max_bytes) {
  const std::vector<std::uint8_t> bytes = read_bytes(path, max_bytes);
  std::string text(bytes.begin(), bytes.end());
  if (const int line = first_invalid_utf8_line(text); line != 0)
    throw input_error(path, line, "", "is not valid UTF-8 text");
  return text;
}

}  // namespace cograsp::io
