// Shipped files with some of their text replaced, written to temporary files: a scenario (the robot
// files it names made absolute, so the copy loads from anywhere) or a robot file. Each replacement
// must match once.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::test {

using Replacements = std::vector<std::pair<std::string, std::string>>;

// `text` with each replacement's first match replaced, written to the temporary file `file_name`.
inline std::string write_replaced(std::string text, const std::string& what, const std::string& file_name,
                                  const Replacements& replacements) {
  for (const auto& [from, to] : replacements) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << what << " has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::string file = test::scratch_path(file_name).string();
  std::ofstream(file) << text;
  return file;
}

inline std::string source_text(const std::string& relative) {
  std::ifstream in(source_path(relative));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A shipped file (a URDF, a drive file) edited, as the temporary file `file_name`.
inline std::string edited_file(const std::string& relative, const std::string& file_name,
                               const Replacements& replacements) {
  return write_replaced(source_text(relative), relative, file_name, replacements);
}

// A shipped scenario edited, as the temporary file cograsp_<name>.yaml.
inline std::string edited_scenario(const std::string& relative, const std::string& name,
                                   const Replacements& replacements) {
  std::string text = source_text(relative);
  const std::string robots = source_path("examples/robots/");
  for (std::size_t pos; (pos = text.find(" robots/")) != std::string::npos;) text.replace(pos, 8, " " + robots);
  return write_replaced(text, relative, "cograsp_" + name + ".yaml", replacements);
}

}  // namespace cograsp::test
