#include "planner_host/io/yaml_reader.hpp"

#include <cmath>
#include <utility>

#include "planner_host/io/files.hpp"

namespace cograsp::io {

YamlNode YamlNode::load_file(const std::string& file) {
  const std::string text = read_text(file);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw input_error(file, 0, "", "is empty (expected a YAML map)");
    return YamlNode(root, file, "");
  } catch (const YAML::Exception& e) {
    throw input_error(file, e.mark.is_null() ? 0 : e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
}

std::string YamlNode::key_of(const YAML::Node& key) const {
  if (!key.IsScalar()) {
    const YAML::Mark m = key.Mark();
    throw input_error(file_, m.is_null() ? line() : m.line + 1, path_, "a key must be a plain name, not a map or list");
  }
  return key.Scalar();
}

int YamlNode::line() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

InputError YamlNode::error(const std::string& message) const {
  return input_error(file_, line(), path_, message);
}

void YamlNode::expect_map() const {
  if (!node_.IsMap()) throw error("expected a map");
}

void YamlNode::expect_sequence(std::size_t min_size) const {
  if (!node_.IsSequence()) throw error("expected a list");
  if (node_.size() < min_size) throw error("expected at least " + std::to_string(min_size) + " entries");
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

YamlNode YamlNode::operator[](const std::string& key) const {
  expect_map();
  const std::string child = path_.empty() ? key : path_ + "." + key;
  YAML::Node value = node_[key];
  if (!value) throw input_error(file_, line(), child, "missing");
  return YamlNode(value, file_, child);
}

YamlNode YamlNode::at(std::size_t index) const {
  expect_sequence();
  if (index >= node_.size()) throw error("has no entry " + std::to_string(index));
  return YamlNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::size_t YamlNode::size() const {
  return node_.size();
}

std::vector<std::string> YamlNode::keys() const {
  expect_map();
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(key_of(kv.first));
  return out;
}

void YamlNode::expect_keys(std::initializer_list<const char*> allowed) const {
  expect_map();
  std::vector<std::pair<std::string, int>> seen;  // key, line
  for (const auto& kv : node_) {
    const std::string key = key_of(kv.first);
    const YAML::Mark km = kv.first.Mark();
    const int key_line = km.is_null() ? line() : km.line + 1;
    for (const auto& [k, l] : seen)
      if (k == key)
        throw input_error(file_, key_line, path_.empty() ? key : path_ + "." + key,
                          "given twice (first on line " + std::to_string(l) + ")");
    seen.emplace_back(key, key_line);
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const std::string child = path_.empty() ? key : path_ + "." + key;
      const YAML::Mark m = kv.first.Mark();
      throw input_error(file_, m.is_null() ? line() : m.line + 1, child, "unknown key (expected one of: " + list + ")");
    }
  }
}

double YamlNode::as_double() const {
  if (!node_.IsScalar()) throw error("expected a number");
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    throw error("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) throw error("expected a finite number, got '" + node_.Scalar() + "'");
  return v;
}

int YamlNode::as_int() const {
  if (!node_.IsScalar()) throw error("expected an integer");
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    throw error("expected an integer, got '" + node_.Scalar() + "'");
  }
}

bool YamlNode::as_bool() const {
  if (!node_.IsScalar()) throw error("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    throw error("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) throw error("expected a string");
  return node_.Scalar();
}

std::vector<double> YamlNode::as_doubles(std::size_t count) const {
  if (!node_.IsSequence() || node_.size() != count)
    throw error("expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(at(i).as_double());
  return out;
}

}  // namespace cograsp::io
