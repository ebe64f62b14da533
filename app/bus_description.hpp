// The bus file of `cograsp bus up` (YAML, in the spirit of ros2_canopen's bus.yml): the master's
// cycle and bus, and per node its id, its EDS or DCF, extra SDO writes, its torque settings,
// polarity and scaling (increments per turn, rated torque, when the drive does not say); read,
// and every node's configuration (the master's own steps, hal/can/drive_configuration.hpp) checked
// against its EDS before anything is sent. Errors name the file and line (a missing object: the
// node, index, sub-index and EDS; a wrong access type or size: the EDS file and line as well).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can/cia402_master.hpp"
#include "hal/can/eds.hpp"

namespace cograsp::cli {

struct BusNode {
  std::string name;
  int line = 0;  // in the bus file
  hal::can::NodeSetup setup;
  hal::can::Eds eds;
};

struct BusFtSensor {
  std::string name;
  std::uint8_t node = 0;
};

struct BusDescription {
  std::string file;
  hal::can::MasterConfig master;
  std::uint8_t master_node = 0x7F;
  std::vector<BusNode> drives;
  std::vector<BusFtSensor> ft_sensors;
};

// Throws io::InputError (the bus file) or hal::can::CanConfigError (an EDS).
BusDescription read_bus_description(const std::string& file);

// Every step of every drive's configuration against its EDS: the object is there, readable for a
// read, writable for a write, and of the size written. Throws io::InputError.
void check_against_eds(const BusDescription& bus);

}  // namespace cograsp::cli
