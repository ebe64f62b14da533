// Strict reading of YAML files: every error names the file, the line and the key path, unknown keys
// are errors, and numbers must be numbers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "planner_host/io/input_error.hpp"

namespace cograsp::io {

// A node together with where it came from, so that errors can say so.
class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  // Parses a whole file (throws InputError when it cannot be read or is not YAML).
  static YamlNode load_file(const std::string& file);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;  // 1-based, 0 when unknown
  const YAML::Node& raw() const { return node_; }

  bool has(const std::string& key) const;
  YamlNode operator[](const std::string& key) const;  // required key of a map
  YamlNode at(std::size_t index) const;               // element of a sequence
  std::size_t size() const;

  // Keys of a map, in file order; throws if this is not a map.
  std::vector<std::string> keys() const;
  // Throws for a key not in `allowed`.
  void expect_keys(std::initializer_list<const char*> allowed) const;
  void expect_map() const;
  void expect_sequence(std::size_t min_size = 0) const;

  double as_double() const;
  std::string as_string() const;
  int as_int() const;
  bool as_bool() const;
  std::vector<double> as_doubles(std::size_t count) const;  // a sequence of exactly `count` numbers

  // An error located at this node.
  InputError error(const std::string& message) const;

 private:
  std::string key_of(const YAML::Node& key) const;  // a map's key: a scalar, else an error here
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace cograsp::io
