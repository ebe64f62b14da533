// The host's file helpers: a round trip of bytes, no half-written file when a write fails, and a
// refusal that names the file for what cannot be read.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <limits>
#include <string>

#include "planner_host/io/files.hpp"
#include "planner_host/io/finite_json.hpp"
#include "planner_host/io/input_error.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::io {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = test::scratch_path("cograsp_files_test");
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

namespace cograsp::io {
namespace {

// Nothing non-finite is written: the path of the first NaN or infinity is named, null is not one.
TEST(FiniteJson, NamesTheFirstNonFiniteNumberAndPassesFiniteOnes) {
  nlohmann::json j = {{"a", 1.5}, {"b", {{"c", nullptr}, {"d", {1.0, 2.0}}}}};
  EXPECT_EQ(first_non_finite(j), "");
  EXPECT_NO_THROW(finite_dump(j, "x.json"));
  j["b"]["d"][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(first_non_finite(j), "b.d[1]");
  j["a"] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(first_non_finite(j), "a");
  try {
    (void)finite_dump(j, "x.json");
    ADD_FAILURE() << "a non-finite number was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: a is not a finite number"), std::string::npos) << e.what();
  }
}

// Text inputs must be UTF-8: the line of the first bad byte, 0 for valid text (multi-byte included).
TEST(Utf8, FindsTheLineOfTheFirstInvalidByte) {
  EXPECT_EQ(first_invalid_utf8_line("name: Müller\nθ: 1 rad\n€ 😀\n"), 0);
  EXPECT_EQ(first_invalid_utf8_line("a\nb\n\xff"), 3);
  EXPECT_EQ(first_invalid_utf8_line("a\n\xc3("), 2);          // a lead byte without its continuation
  EXPECT_EQ(first_invalid_utf8_line("\xc0\xaf"), 1);          // overlong
  EXPECT_EQ(first_invalid_utf8_line("x\n\xed\xa0\x80"), 2);   // a surrogate
  EXPECT_EQ(first_invalid_utf8_line("\xf4\x90\x80\x80"), 1);  // beyond U+10FFFF
}

// A pair whose second rename fails leaves neither (not a new table.bin beside a stale table.cpp);
// a pair that can be renamed is written whole.
TEST(Files, APairIsWrittenWholeOrNotAtAll) {
  const auto first = scratch("pair.bin"), second = scratch("pair.cpp");
  std::filesystem::remove_all(second);
  write_file_atomically(first.string(), "old");
  std::filesystem::create_directories(second / "in_the_way");  // a rename over it fails
  EXPECT_THROW(write_files_atomically({{first.string(), "new"}, {second.string(), "new source"}}), InputError);
  EXPECT_FALSE(std::filesystem::exists(first));
  EXPECT_FALSE(std::filesystem::exists(first.string() + ".tmp"));
  EXPECT_FALSE(std::filesystem::exists(second.string() + ".tmp"));
  std::filesystem::remove_all(second);
  write_files_atomically({{first.string(), "new"}, {second.string(), "new source"}});
  EXPECT_EQ(read_bytes(first.string()).size(), 3u);
  EXPECT_EQ(read_bytes(second.string()).size(), 10u);
}

// A device or a FIFO is no input (reading /dev/zero or a FIFO would not end); a regular file is.
TEST(Files, RefusesDevicesAndFifos) {
  const auto fifo = scratch("fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo.string()}) {
    try {
      (void)read_bytes(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": is not a regular file"), std::string::npos) << e.what();
    }
  }
  const auto file = scratch("regular");
  write_file_atomically(file.string(), "x");
  EXPECT_EQ(read_bytes(file.string()).size(), 1u);
}

}  // namespace
}  // namespace cograsp::io
