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
// first, then all renamed in order; when a write fails none is replaced.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// The file's bytes; throws io::InputError when it cannot be opened or is not a regular file.
std::vector<std::uint8_t> read_bytes(const std::string& path);

}  // namespace cograsp::io
