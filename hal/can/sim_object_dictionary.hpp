// The object dictionary of the simulated CiA 402 drive, kept as a conformant device keeps it and
// strict where the standard is: SDO access by type, length and access right (read-only, write-only,
// constant); PDOs whose mapping can only be written while the PDO is invalid (bit 31 of its COB-ID
// set) and with its count at 0, mapping only mappable objects of the right length and no more than
// the frame holds, a COB-ID that cannot change while valid; transmission types as CiA 301 numbers
// them. It ships as drives do: event-driven TPDOs (type 255) with a manufacturer's mapping. TPDOs
// are encoded from their mapping and RPDOs decoded into the objects they map, byte for byte.
// examples/bus/cograsp_sim_drive.eds describes the same objects (a test holds them together).
// Host side (the simulated drive node).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can/eds.hpp"
#include "hal/can/frame.hpp"
#include "hal/can/sdo.hpp"

namespace cograsp::hal::can {

enum class ObjectAccess : std::uint8_t { ro, wo, rw, constant };

struct ObjectEntry {
  std::uint16_t index;
  std::uint8_t subindex;
  EdsType type;  // CiA 301's data types, as an EDS names them
  ObjectAccess access;
  bool mappable;
  std::uint32_t value;  // two's complement in the type's width; strings in `text`
  std::string name;
  std::string text;
};

struct ObjectDictionaryIdentity {
  std::uint8_t node = 1;
  bool fd = false;  // the PDOs may be CAN FD frames (64 bytes), else 8
  std::uint32_t rated_torque_mNm = 2000, counts_per_rev = 1 << 17;
  std::uint32_t vendor = 0, product = 402, revision = 0x00010000, serial = 1;
};

class SimObjectDictionary final : public sdo::ObjectDictionary {
 public:
  explicit SimObjectDictionary(const ObjectDictionaryIdentity& id);
  virtual ~SimObjectDictionary() = default;

  // SDO access with the standard's rules: 0 or the abort code.
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint8_t* data, std::size_t& size) override;
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::uint8_t* data, std::size_t size) override;

  // The device's own access to its objects (no access rights): live values and settings.
  std::uint32_t value(std::uint16_t index, std::uint8_t sub) const;
  void set(std::uint16_t index, std::uint8_t sub, std::uint32_t v);

  // NMT reset communication: the communication objects (0x1000-0x1FFF) back to their defaults.
  void reset_communication();

  // PDO n (0-based) of the device: whether it is valid, its COB-ID and transmission type.
  struct PdoState {
    bool valid;
    std::uint32_t cob_id;
    std::uint8_t transmission;
  };
  PdoState tpdo(int n) const;
  PdoState rpdo(int n) const;
  // The TPDO's frame from its mapping (false: invalid or nothing mapped).
  bool encode_tpdo(int n, Frame& f) const;
  // An RPDO's payload into the objects it maps: 0, or the EMCY code of a length error (0x8210).
  std::uint16_t apply_rpdo(int n, const Frame& f);

  const std::vector<ObjectEntry>& entries() const { return entries_; }
  const std::vector<ObjectEntry>& shipped() const { return defaults_; }  // as the device left the factory

 private:
  ObjectEntry* find(std::uint16_t index, std::uint8_t sub);
  const ObjectEntry* find(std::uint16_t index, std::uint8_t sub) const;
  bool has_index(std::uint16_t index) const;
  std::uint32_t check_pdo_write(std::uint16_t index, std::uint8_t sub, std::uint32_t v) const;
  std::uint32_t check_mapping(std::uint16_t mapping, std::uint32_t count) const;
  std::vector<ObjectEntry> entries_, defaults_;
  bool fd_;
};

}  // namespace cograsp::hal::can
