#include "hal/can/sim_object_dictionary.hpp"

namespace cograsp::hal::can {
namespace {

// The data types by their sizes, for the table below.
namespace T {
constexpr EdsType u8 = EdsType::unsigned8, i8 = EdsType::integer8, u16 = EdsType::unsigned16, i16 = EdsType::integer16,
                  u32 = EdsType::unsigned32, i32 = EdsType::integer32, visible_string = EdsType::visible_string;
}  // namespace T
using A = ObjectAccess;
namespace ac = sdo::abort_code;

constexpr std::uint32_t kInvalid = 0x80000000u, kExtendedFrame = 0x20000000u;

bool is_rpdo_comm(std::uint16_t i) {
  return i >= 0x1400 && i <= 0x15FF;
}
bool is_tpdo_comm(std::uint16_t i) {
  return i >= 0x1800 && i <= 0x19FF;
}
bool is_mapping(std::uint16_t i) {
  return (i >= 0x1600 && i <= 0x17FF) || (i >= 0x1A00 && i <= 0x1BFF);
}

// A little-endian value of `size` bytes (two's complement kept in its width).
std::uint32_t load_le(const std::uint8_t* d, std::size_t size) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < size && k < 4; ++k) v |= std::uint32_t{d[k]} << (8 * k);
  return v;
}

void add_pdo(std::vector<ObjectEntry>& e, std::uint16_t comm, std::uint32_t cob_id, bool tpdo,
             const std::vector<std::uint32_t>& mapping, const std::string& what) {
  e.push_back({comm, 0, T::u8, A::constant, false, tpdo ? 5u : 2u, "Highest sub-index supported", ""});
  e.push_back({comm, 1, T::u32, A::rw, false, cob_id, "COB-ID used by " + what, ""});
  e.push_back({comm, 2, T::u8, A::rw, false, 255, "Transmission type", ""});
  if (tpdo) {
    e.push_back({comm, 3, T::u16, A::rw, false, 0, "Inhibit time", ""});
    e.push_back({comm, 5, T::u16, A::rw, false, 0, "Event timer", ""});
  }
  const std::uint16_t map = static_cast<std::uint16_t>(comm + 0x200);
  e.push_back(
      {map, 0, T::u8, A::rw, false, static_cast<std::uint32_t>(mapping.size()), "Number of mapped objects", ""});
  for (std::uint8_t k = 1; k <= 8; ++k)
    e.push_back({map, k, T::u32, A::rw, false, k <= mapping.size() ? mapping[k - 1] : 0u,
                 "Mapped object " + std::to_string(k), ""});
}

// The drive's objects as it ships: CiA 301 communication, CiA 402 drive objects.
std::vector<ObjectEntry> shipped_objects(const ObjectDictionaryIdentity& id) {
  std::vector<ObjectEntry> e = {
      {0x1000, 0, T::u32, A::ro, false, 0x00020192, "Device type", ""},
      {0x1001, 0, T::u8, A::ro, true, 0, "Error register", ""},
      {0x1005, 0, T::u32, A::rw, false, 0x80, "COB-ID SYNC", ""},
      {0x1006, 0, T::u32, A::rw, false, 0, "Communication cycle period", ""},
      {0x1008, 0, T::visible_string, A::constant, false, 0, "Manufacturer device name",
       "cograsp simulated CiA 402 drive"},
      {0x1016, 0, T::u8, A::constant, false, 1, "Highest sub-index supported", ""},
      {0x1016, 1, T::u32, A::rw, false, 0, "Consumer heartbeat time 1", ""},
      {0x1017, 0, T::u16, A::rw, false, 0, "Producer heartbeat time", ""},
      {0x1018, 0, T::u8, A::constant, false, 4, "Highest sub-index supported", ""},
      {0x1018, 1, T::u32, A::ro, false, id.vendor, "Vendor-ID", ""},
      {0x1018, 2, T::u32, A::ro, false, id.product, "Product code", ""},
      {0x1018, 3, T::u32, A::ro, false, id.revision, "Revision number", ""},
      {0x1018, 4, T::u32, A::ro, false, id.serial, "Serial number", ""},
  };
  add_pdo(e, 0x1400, 0x200u + id.node, false, {0x60400010}, "RPDO1");
  add_pdo(e, 0x1800, 0x180u + id.node, true, {0x60410010}, "TPDO1");
  add_pdo(e, 0x1801, 0x280u + id.node, true, {0x60410010, 0x60640020}, "TPDO2");
  const std::vector<ObjectEntry> drive = {
      {0x603F, 0, T::u16, A::ro, true, 0, "Error code", ""},
      {0x6040, 0, T::u16, A::rw, true, 0, "Controlword", ""},
      {0x6041, 0, T::u16, A::ro, true, 0, "Statusword", ""},
      {0x605A, 0, T::i16, A::rw, false, 2, "Quick stop option code", ""},
      {0x6060, 0, T::i8, A::rw, true, 0, "Modes of operation", ""},
      {0x6061, 0, T::i8, A::ro, true, 0, "Modes of operation display", ""},
      {0x6064, 0, T::i32, A::ro, true, 0, "Position actual value", ""},
      {0x606C, 0, T::i32, A::ro, true, 0, "Velocity actual value", ""},
      {0x6071, 0, T::i16, A::rw, true, 0, "Target torque", ""},
      {0x6072, 0, T::u16, A::rw, false, 1000, "Max torque", ""},
      {0x6076, 0, T::u32, A::ro, false, id.rated_torque_mNm, "Motor rated torque", ""},
      {0x6077, 0, T::i16, A::ro, true, 0, "Torque actual value", ""},
      {0x608F, 0, T::u8, A::constant, false, 2, "Highest sub-index supported", ""},
      {0x608F, 1, T::u32, A::ro, false, id.counts_per_rev, "Encoder increments", ""},
      {0x608F, 2, T::u32, A::ro, false, 1, "Motor revolutions", ""},
      {0x60C2, 0, T::u8, A::constant, false, 2, "Highest sub-index supported", ""},
      {0x60C2, 1, T::u8, A::rw, false, 1, "Interpolation time period value", ""},
      {0x60C2, 2, T::i8, A::rw, false, 0xFD, "Interpolation time index", ""},
      {0x6502, 0, T::u32, A::ro, false, 0x00000200, "Supported drive modes", ""},  // bit 9: cyclic sync. torque
  };
  e.insert(e.end(), drive.begin(), drive.end());
  return e;
}

}  // namespace

SimObjectDictionary::SimObjectDictionary(const ObjectDictionaryIdentity& id)
    : entries_(shipped_objects(id)), defaults_(entries_), fd_(id.fd) {}

ObjectEntry* SimObjectDictionary::find(std::uint16_t index, std::uint8_t sub) {
  for (ObjectEntry& e : entries_)
    if (e.index == index && e.subindex == sub) return &e;
  return nullptr;
}
const ObjectEntry* SimObjectDictionary::find(std::uint16_t index, std::uint8_t sub) const {
  return const_cast<SimObjectDictionary*>(this)->find(index, sub);
}
bool SimObjectDictionary::has_index(std::uint16_t index) const {
  for (const ObjectEntry& e : entries_)
    if (e.index == index) return true;
  return false;
}

std::uint32_t SimObjectDictionary::value(std::uint16_t index, std::uint8_t sub) const {
  const ObjectEntry* e = find(index, sub);
  return e ? e->value : 0;
}
void SimObjectDictionary::set(std::uint16_t index, std::uint8_t sub, std::uint32_t v) {
  if (ObjectEntry* e = find(index, sub)) e->value = v;
}

void SimObjectDictionary::reset_communication() {
  for (std::size_t k = 0; k < entries_.size(); ++k)
    if (entries_[k].index >= 0x1000 && entries_[k].index <= 0x1FFF) entries_[k] = defaults_[k];
}

std::uint32_t SimObjectDictionary::read(std::uint16_t index, std::uint8_t sub, std::uint8_t* data, std::size_t& size) {
  const ObjectEntry* e = find(index, sub);
  if (!e) return has_index(index) ? ac::no_subindex : ac::no_object;
  if (e->access == A::wo) return ac::write_only;
  if (e->type == T::visible_string) {
    size = e->text.size() < sdo::kMaxData ? e->text.size() : sdo::kMaxData;
    for (std::size_t k = 0; k < size; ++k) data[k] = static_cast<std::uint8_t>(e->text[k]);
    return 0;
  }
  size = size_of(e->type);
  for (std::size_t k = 0; k < size; ++k) data[k] = static_cast<std::uint8_t>(e->value >> (8 * k));
  return 0;
}

std::uint32_t SimObjectDictionary::write(std::uint16_t index, std::uint8_t sub, const std::uint8_t* data,
                                         std::size_t size) {
  ObjectEntry* e = find(index, sub);
  if (!e) return has_index(index) ? ac::no_subindex : ac::no_object;
  if (e->access == A::ro || e->access == A::constant) return ac::read_only;
  const std::size_t want = size_of(e->type);
  if (size != want) return size > want ? ac::length_too_high : ac::length_too_low;
  const std::uint32_t v = load_le(data, size);
  if (const std::uint32_t a = check_pdo_write(index, sub, v)) return a;
  const bool bad_value = (index == 0x6060 && v != 0 && v != 10) ||          // the modes 0x6502 lists
                         (index == 0x1005 && (v & 0x7FFFFFFFu) != 0x80) ||  // a consumer of SYNC 0x80 only
                         (index == 0x605A && static_cast<std::int16_t>(v) > 8) ||
                         (index == 0x60C2 && sub == 2 && static_cast<std::int8_t>(v) > 63);
  if (bad_value) return ac::invalid_value;
  e->value = v;
  return 0;
}

// CiA 301's rules for PDO parameters: COB-IDs, transmission types, mappings.
std::uint32_t SimObjectDictionary::check_pdo_write(std::uint16_t index, std::uint8_t sub, std::uint32_t v) const {
  if ((is_rpdo_comm(index) || is_tpdo_comm(index)) && sub == 1) {
    const std::uint32_t now = value(index, 1);
    if ((v & kExtendedFrame) || (v & 0x7FF) == 0) return ac::invalid_value;
    if (!(now & kInvalid) && !(v & kInvalid) && (v & 0x7FF) != (now & 0x7FF)) return ac::invalid_value;
    return 0;
  }
  if ((is_rpdo_comm(index) || is_tpdo_comm(index)) && sub == 2) {
    const bool ok = v <= 240 || v == 254 || v == 255 || (is_tpdo_comm(index) && (v == 252 || v == 253));
    return ok ? 0 : ac::invalid_value;
  }
  if (!is_mapping(index)) return 0;
  const std::uint16_t comm = static_cast<std::uint16_t>(index - 0x200);
  if (!(value(comm, 1) & kInvalid)) return ac::unsupported_access;  // the PDO is valid
  if (sub == 0) return v > 8 ? ac::value_too_high : check_mapping(index, v);
  if (value(index, 0) != 0) return ac::unsupported_access;  // entries only with the count at 0
  if (v == 0) return 0;
  const ObjectEntry* m = find(static_cast<std::uint16_t>(v >> 16), static_cast<std::uint8_t>(v >> 8));
  const bool tpdo = index >= 0x1A00;
  if (!m || !m->mappable) return ac::not_mappable;
  if ((tpdo && m->access == A::wo) || (!tpdo && (m->access == A::ro || m->access == A::constant)))
    return ac::not_mappable;
  if ((v & 0xFF) != 8 * size_of(m->type)) return 0x06040043;  // general parameter incompatibility
  return 0;
}

std::uint32_t SimObjectDictionary::check_mapping(std::uint16_t mapping, std::uint32_t count) const {
  std::uint32_t bits = 0;
  for (std::uint8_t k = 1; k <= count; ++k) {
    const std::uint32_t entry = value(mapping, k);
    if (entry == 0) return 0x06040043;  // a count over empty entries
    bits += entry & 0xFF;
  }
  return bits > (fd_ ? 512u : 64u) ? ac::pdo_too_long : 0;
}

SimObjectDictionary::PdoState SimObjectDictionary::tpdo(int n) const {
  const std::uint16_t c = static_cast<std::uint16_t>(0x1800 + n);
  const std::uint32_t id = value(c, 1);
  return {!(id & kInvalid) && value(static_cast<std::uint16_t>(c + 0x200), 0) > 0, id & 0x7FF,
          static_cast<std::uint8_t>(value(c, 2))};
}

SimObjectDictionary::PdoState SimObjectDictionary::rpdo(int n) const {
  const std::uint16_t c = static_cast<std::uint16_t>(0x1400 + n);
  const std::uint32_t id = value(c, 1);
  return {!(id & kInvalid), id & 0x7FF, static_cast<std::uint8_t>(value(c, 2))};
}

bool SimObjectDictionary::encode_tpdo(int n, Frame& f) const {
  const PdoState s = tpdo(n);
  if (!s.valid) return false;
  const std::uint16_t map = static_cast<std::uint16_t>(0x1A00 + n);
  f = Frame{};
  f.id = s.cob_id;
  std::uint8_t bytes = 0;
  for (std::uint8_t k = 1; k <= value(map, 0); ++k) {
    const std::uint32_t entry = value(map, k);
    const std::uint32_t v = value(static_cast<std::uint16_t>(entry >> 16), static_cast<std::uint8_t>(entry >> 8));
    for (std::uint32_t b = 0; b < (entry & 0xFF) / 8; ++b) f.data[bytes++] = static_cast<std::uint8_t>(v >> (8 * b));
  }
  f.fd = bytes > 8;
  f.length = bytes;
  if (f.fd)  // the next CAN FD length (12, 16, 20, 24, 32, 48, 64), padded with zeros
    for (std::uint8_t len : {12, 16, 20, 24, 32, 48, 64})
      if (bytes <= len) {
        f.length = len;
        break;
      }
  return true;
}

std::uint16_t SimObjectDictionary::apply_rpdo(int n, const Frame& f) {
  const std::uint16_t map = static_cast<std::uint16_t>(0x1600 + n);
  std::uint32_t bytes = 0;
  for (std::uint8_t k = 1; k <= value(map, 0); ++k) bytes += (value(map, k) & 0xFF) / 8;
  if (f.length < bytes) return 0x8210;           // PDO not processed due to length error
  if (f.length > bytes && !f.fd) return 0x8220;  // PDO length exceeded
  std::uint32_t at = 0;
  for (std::uint8_t k = 1; k <= value(map, 0); ++k) {
    const std::uint32_t entry = value(map, k);
    const std::uint32_t size = (entry & 0xFF) / 8;
    set(static_cast<std::uint16_t>(entry >> 16), static_cast<std::uint8_t>(entry >> 8), load_le(f.data + at, size));
    at += size;
  }
  return 0;
}

}  // namespace cograsp::hal::can
