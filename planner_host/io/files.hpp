// Whole-file reading and writing for every host tool: outputs go to a temporary name and are renamed,
// so that a failed run leaves no half-written file; errors name the file (io::InputError).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cograsp::io {

// Writes `bytes` to path through path + ".tmp" and a rename.
void write_file_atomically(const std::string& path, const std::string& bytes);

// Files that belong together (a table and its source): every one written to its temporary name
// first, then all renamed in order; when a write fails none is replaced, and when a rename fails
// none of them is left (rather than a new file beside a stale partner).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// Inputs larger than this are refused before they are read (a table of 2^20 knots is below 1 GB).
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t{1} << 30;

// The file's bytes; throws io::InputError when it is missing, cannot be opened, is not a regular
// file (a directory, a FIFO, a device: reading /dev/zero or a FIFO would not end) or is larger than
// max_bytes.
std::vector<std::uint8_t> read_bytes(const std::string& path, std::uint64_t max_bytes = kMaxInputBytes);

// A text file as read_bytes reads it, refused unless it is valid UTF-8 (the error names the line).
std::string read_text(const std::string& path, std::uint64_t max_bytes = kMaxInputBytes);

// The 1-based line of the first byte that is not valid UTF-8, or 0 when the text is valid.
int first_invalid_utf8_line(const std::string& text);

}  // namespace cograsp::io
