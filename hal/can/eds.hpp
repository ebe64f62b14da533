// A reader of CANopen electronic data sheets (EDS) and device configuration files (DCF), CiA 306:
// INI sections, one per object ([1018]) and sub-object ([1018sub1]), with ParameterName, ObjectType,
// DataType, AccessType, DefaultValue (also $NODEID+...), PDOMapping, SubNumber. Errors name the file
// and the line. Host side (cograsp bus up, the tests).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace cograsp::hal::can {

// Bad input in an EDS or bus file: the message starts with file:line.
class CanConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// CiA 301 data types (the DataType entry) an EDS of a drive uses.
enum class EdsType : std::uint16_t {
  boolean = 0x0001,
  integer8 = 0x0002,
  integer16 = 0x0003,
  integer32 = 0x0004,
  unsigned8 = 0x0005,
  unsigned16 = 0x0006,
  unsigned32 = 0x0007,
  visible_string = 0x0009,
};
std::size_t size_of(EdsType t);  // bytes; 0 for a string

struct EdsEntry {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::string name;
  EdsType type{};
  std::string access;  // ro, wo, rw, rwr, rww, const
  bool pdo_mapping = false;
  std::string default_value;  // as written
  int line = 0;               // of its section header
  bool readable() const { return access != "wo"; }
  bool writable() const { return access == "rw" || access == "wo" || access == "rwr" || access == "rww"; }
  // The default for a node: $NODEID+x evaluated; false when there is none or it is not a number.
  bool default_for(std::uint8_t node, std::uint32_t& value) const;
};

struct Eds {
  std::string file;
  std::string product_name;
  std::map<std::pair<std::uint16_t, std::uint8_t>, EdsEntry> entries;  // VAR objects and sub-objects
  const EdsEntry* find(std::uint16_t index, std::uint8_t sub) const;
};

// Throws CanConfigError naming the file and line.
Eds read_eds(const std::string& file);
Eds parse_eds(const std::string& text, const std::string& file);

}  // namespace cograsp::hal::can
