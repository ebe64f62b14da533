// A shipped scenario with some of its text replaced, written to a temporary file: the robot files it
// names are made absolute, so the copy loads from anywhere. Each replacement must match once.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/robots.hpp"

namespace cograsp::test {

inline std::string edited_scenario(const std::string& relative, const std::string& name,
                                   const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::ifstream in(source_path(relative));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string robots = source_path("examples/robots/");
  for (std::size_t pos; (pos = text.find(" robots/")) != std::string::npos;) text.replace(pos, 8, " " + robots);
  for (const auto& [from, to] : replacements) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << relative << " has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::string file = (std::filesystem::temp_directory_path() / ("cograsp_" + name + ".yaml")).string();
  std::ofstream(file) << text;
  return file;
}

}  // namespace cograsp::test
