#include "hal/can/eds.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace cograsp::hal::can {
namespace {

struct Value {
  std::string text;
  int line;
};
struct Section {
  std::string name;  // as written
  int line;
  std::map<std::string, Value> keys;  // lower case
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// file:line: and the message's parts, appended one by one (GCC 12 warns falsely on chained +).
template <class... Parts>
[[noreturn]] void fail(const std::string& file, int line, const Parts&... parts) {
  std::string m = file;
  m.append(":").append(std::to_string(line)).append(": ");
  (m.append(parts), ...);
  throw CanConfigError(m);
}

// An unsigned integer as CiA 306 writes them: decimal, 0x hexadecimal or 0 octal.
bool parse_unsigned(const std::string& text, std::uint64_t& v) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  char* end = nullptr;
  v = std::strtoull(text.c_str(), &end, 0);
  return end && *end == '\0';
}

std::vector<Section> read_sections(const std::string& text, const std::string& file) {
  std::vector<Section> sections;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string s = trim(raw);
    if (s.empty() || s[0] == ';') continue;
    if (s.front() == '[') {
      if (s.back() != ']' || s.size() < 3) fail(file, line, "a section header is [name], got '", s, "'");
      const std::string name = trim(s.substr(1, s.size() - 2));
      for (const Section& x : sections)
        if (lower(x.name) == lower(name))
          fail(file, line, "section [", name, "] again (first at line ", std::to_string(x.line), ")");
      sections.push_back({name, line, {}});
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos) fail(file, line, "expected [section], key=value or a ;comment, got '", s, "'");
    if (sections.empty()) fail(file, line, "a key before the first [section]");
    const std::string key = lower(trim(s.substr(0, eq)));
    if (key.empty()) fail(file, line, "a key=value without a key");
    if (sections.back().keys.count(key)) fail(file, line, "key ", key, " again in [", sections.back().name, "]");
    sections.back().keys[key] = {trim(s.substr(eq + 1)), line};
  }
  return sections;
}

// [1018] -> index 0x1018; [1018sub2] -> 0x1018 and sub-index 2 (hexadecimal, CiA 306).
bool object_section(const std::string& name, std::uint16_t& index, int& sub) {
  const std::string n = lower(name);
  if (n.size() < 4 || !std::all_of(n.begin(), n.begin() + 4, [](char c) { return std::isxdigit(c); })) return false;
  index = static_cast<std::uint16_t>(std::strtoul(n.substr(0, 4).c_str(), nullptr, 16));
  if (n.size() == 4) return sub = -1, true;
  if (n.compare(4, 3, "sub") != 0 || n.size() == 7) return false;
  const std::string s = n.substr(7);
  if (!std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(c); }) || s.size() > 2) return false;
  sub = static_cast<int>(std::strtoul(s.c_str(), nullptr, 16));
  return true;
}

const Value& required(const Section& s, const char* key, const std::string& file) {
  const auto it = s.keys.find(key);
  if (it == s.keys.end()) fail(file, s.line, "[", s.name, "] has no ", key);
  return it->second;
}

// A variable: an object of type VAR or one sub-object of an ARRAY or RECORD.
EdsEntry variable(const Section& s, std::uint16_t index, std::uint8_t sub, const std::string& file) {
  EdsEntry e;
  e.index = index, e.subindex = sub, e.line = s.line;
  e.name = required(s, "parametername", file).text;
  const Value& t = required(s, "datatype", file);
  std::uint64_t type = 0;
  if (!parse_unsigned(t.text, type)) fail(file, t.line, "DataType '", t.text, "' is not a number");
  const bool known = type == 0x1 || (type >= 0x2 && type <= 0x7) || type == 0x9;
  if (!known)
    fail(file, t.line, "DataType ", t.text, " is not one a drive's objects here may have (0x0001-0x0007, 0x0009)");
  e.type = static_cast<EdsType>(type);
  const Value& a = required(s, "accesstype", file);
  e.access = lower(a.text);
  const char* access[] = {"ro", "wo", "rw", "rwr", "rww", "const"};
  if (std::none_of(std::begin(access), std::end(access), [&](const char* x) { return e.access == x; }))
    fail(file, a.line, "AccessType '", a.text, "': expected ro, wo, rw, rwr, rww or const");
  if (const auto m = s.keys.find("pdomapping"); m != s.keys.end()) {
    if (m->second.text != "0" && m->second.text != "1") fail(file, m->second.line, "PDOMapping must be 0 or 1");
    e.pdo_mapping = m->second.text == "1";
  }
  if (const auto d = s.keys.find("defaultvalue"); d != s.keys.end()) e.default_value = d->second.text;
  return e;
}

}  // namespace

std::size_t size_of(EdsType t) {
  switch (t) {
    case EdsType::boolean:
    case EdsType::integer8:
    case EdsType::unsigned8:
      return 1;
    case EdsType::integer16:
    case EdsType::unsigned16:
      return 2;
    case EdsType::integer32:
    case EdsType::unsigned32:
      return 4;
    case EdsType::visible_string:
      return 0;
  }
  return 0;
}

bool EdsEntry::default_for(std::uint8_t node, std::uint32_t& value) const {
  std::string t;
  for (const char c : lower(default_value))
    if (c != ' ') t.push_back(c);
  // $NODEID+x or x+$NODEID: the node id added to the number beside it.
  std::string_view number(t);
  const auto p = number.find("$nodeid");
  const bool with_node = p != std::string_view::npos;
  if (with_node) {
    number = p == 0 ? number.substr(7) : number.substr(0, p);
    if (!number.empty() && (number.front() == '+')) number.remove_prefix(1);
    if (!number.empty() && (number.back() == '+')) number.remove_suffix(1);
  }
  const bool negative = !number.empty() && number.front() == '-' && !with_node;
  if (negative) number.remove_prefix(1);
  std::uint64_t offset = 0;
  if (!number.empty() && !parse_unsigned(std::string(number), offset)) return false;
  if (number.empty() && !with_node) return false;
  value = static_cast<std::uint32_t>(negative ? (0 - offset) : offset + (with_node ? node : 0));
  return true;
}

const EdsEntry* Eds::find(std::uint16_t index, std::uint8_t sub) const {
  const auto it = entries.find({index, sub});
  return it == entries.end() ? nullptr : &it->second;
}

Eds parse_eds(const std::string& text, const std::string& file) {
  const std::vector<Section> sections = read_sections(text, file);
  Eds eds;
  eds.file = file;
  std::map<std::uint16_t, const Section*> objects;
  for (const Section& s : sections) {
    std::uint16_t index = 0;
    int sub = 0;
    if (lower(s.name) == "deviceinfo" && s.keys.count("productname")) eds.product_name = s.keys.at("productname").text;
    if (!object_section(s.name, index, sub) || sub >= 0) continue;
    objects[index] = &s;
    std::uint64_t type = 7;  // VAR, when not given
    if (const auto t = s.keys.find("objecttype"); t != s.keys.end() && !parse_unsigned(t->second.text, type))
      fail(file, t->second.line, "ObjectType '", t->second.text, "' is not a number");
    if (type == 7) {
      eds.entries[{index, 0}] = variable(s, index, 0, file);
      continue;
    }
    if (type != 8 && type != 9) continue;  // DOMAIN, DEFTYPE, DEFSTRUCT: nothing to configure
    const Value& n = required(s, "subnumber", file);
    std::uint64_t count = 0;
    if (!parse_unsigned(n.text, count)) fail(file, n.line, "SubNumber '", n.text, "' is not a number");
    int found = 0;
    for (const Section& x : sections) {
      std::uint16_t i = 0;
      int k = 0;
      if (object_section(x.name, i, k) && i == index && k >= 0)
        ++found,
            eds.entries[{index, static_cast<std::uint8_t>(k)}] = variable(x, index, static_cast<std::uint8_t>(k), file);
    }
    if (static_cast<std::uint64_t>(found) != count)
      fail(file, n.line, "SubNumber ", n.text, " but ", std::to_string(found), " [", s.name, "subN] sections");
  }
  for (const Section& s : sections) {
    std::uint16_t index = 0;
    int sub = 0;
    const bool object = object_section(s.name, index, sub);
    if (object && sub >= 0 && !objects.count(index))
      fail(file, s.line, "[", s.name, "] without its object [", s.name.substr(0, 4), "]");
    const std::string n = lower(s.name);
    if (n != "mandatoryobjects" && n != "optionalobjects" && n != "manufacturerobjects") continue;
    for (const auto& [key, v] : s.keys) {
      if (key == "supportedobjects") continue;
      std::uint64_t listed = 0;
      if (!parse_unsigned(v.text, listed) || !objects.count(static_cast<std::uint16_t>(listed)))
        fail(file, v.line, "[", s.name, "] lists ", v.text, ", which has no section");
    }
  }
  return eds;
}

Eds read_eds(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CanConfigError(std::string(file).append(": cannot be read"));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_eds(text.str(), file);
}

}  // namespace cograsp::hal::can
