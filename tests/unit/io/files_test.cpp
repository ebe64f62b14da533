// The host's file helpers: a round trip of bytes, no half-written file when a write fails, and a
// refusal that names the file for what cannot be read.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::io {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "cograsp_files_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(Files, BytesWrittenAtomicallyReadBackUnchanged) {
  const std::string path = scratch("round_trip.bin").string();
  std::string bytes("plan\0table\xff\n", 12);
  write_file_atomically(path, bytes);
  const std::vector<std::uint8_t> back = read_bytes(path);
  EXPECT_EQ(std::string(back.begin(), back.end()), bytes);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  write_file_atomically(path, "shorter");  // replaces the whole file
  const std::vector<std::uint8_t> again = read_bytes(path);
  EXPECT_EQ(std::string(again.begin(), again.end()), "shorter");
}

TEST(Files, AWriteThatCannotHappenLeavesNothingAndNamesTheFile) {
  const std::string path = (scratch("no_such_dir") / "out.json").string();
  try {
    write_file_atomically(path, "{}");
    FAIL() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Files, AMissingFileOrADirectoryIsRefusedByName) {
  const std::string missing = scratch("missing.bin").string();
  std::filesystem::remove(missing);
  EXPECT_THROW(read_bytes(missing), InputError);
  const std::string dir = scratch("a_directory").string();
  std::filesystem::create_directories(dir);
  try {
    read_bytes(dir);
    FAIL() << "read a directory as a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cograsp::io
