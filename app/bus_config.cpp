#include "app/bus_config.hpp"

#include "planner_host/io/yaml_reader.hpp"

namespace cograsp::cli {

BusConfig read_bus_config(const std::string& file) {
  const io::YamlNode root = io::YamlNode::load_file(file);
  root.expect_keys({"cycle_us", "margin", "buses"});
  BusConfig c;
  c.cycle_s = root["cycle_us"].as_double() * 1e-6;
  if (!(c.cycle_s > 0)) throw root["cycle_us"].error("must be a positive number of microseconds");
  if (root.has("margin")) {
    c.margin = root["margin"].as_double();
    if (!(c.margin >= 0 && c.margin < 1)) throw root["margin"].error("must be a fraction in [0, 1)");
  }
  const io::YamlNode buses = root["buses"];
  buses.expect_sequence(1);
  for (std::size_t i = 0; i < buses.size(); ++i) {
    const io::YamlNode b = buses.at(i);
    b.expect_keys({"name", "kind", "bit_rate", "data_bit_rate", "drives", "ft_sensors"});
    hal::can::BusAssignment bus;
    bus.name = b["name"].as_string();
    for (const hal::can::BusAssignment& earlier : c.buses)
      if (earlier.name == bus.name) throw b["name"].error("bus '" + bus.name + "' is named twice");
    const std::string kind = b["kind"].as_string();
    if (kind != "classic" && kind != "fd") throw b["kind"].error("must be classic or fd, not '" + kind + "'");
    bus.spec.kind = kind == "fd" ? hal::can::BusKind::fd : hal::can::BusKind::classic;
    const double rate = b["bit_rate"].as_double();
    if (!(rate > 0 && rate <= 1e6)) throw b["bit_rate"].error("must be a bit rate in (0, 1000000] bit/s");
    double data_rate = rate;
    if (b.has("data_bit_rate")) {
      if (bus.spec.kind != hal::can::BusKind::fd)
        throw b["data_bit_rate"].error("only a CAN FD bus has a data bit rate");
      data_rate = b["data_bit_rate"].as_double();
      if (!(data_rate >= rate && data_rate <= 8e6))
        throw b["data_bit_rate"].error("must be between the bit rate and 8000000 bit/s");
    }
    bus.spec.nominal_bit_rate = static_cast<std::uint32_t>(rate);
    bus.spec.data_bit_rate = static_cast<std::uint32_t>(data_rate);
    if (bus.spec.nominal_bit_rate != rate || bus.spec.data_bit_rate != data_rate)
      throw b.error("bit rates must be whole bits per second");
    bus.spec.drives = b.has("drives") ? b["drives"].as_int() : 0;
    bus.spec.ft_sensors = b.has("ft_sensors") ? b["ft_sensors"].as_int() : 0;
    if (bus.spec.drives < 0 || bus.spec.ft_sensors < 0) throw b.error("device counts cannot be negative");
    // Each count first: their sum of two large ints would overflow.
    if (bus.spec.drives > 127 || bus.spec.ft_sensors > 127 || bus.spec.drives + bus.spec.ft_sensors > 127)
      throw b.error("a CANopen bus has at most 127 nodes");
    c.buses.push_back(bus);
  }
  return c;
}

}  // namespace cograsp::cli
