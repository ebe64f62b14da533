#include "app/bus_description.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "hal/can/drive_configuration.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/yaml_reader.hpp"

namespace cograsp::cli {
namespace {

using io::YamlNode;

// An unsigned integer, decimal or 0x hexadecimal (as object indices are written), at most `max`.
std::uint32_t unsigned_value(const YamlNode& n, std::uint64_t max) {
  const std::string text = n.as_string();
  char* end = nullptr;
  const std::uint64_t v = std::strtoull(text.c_str(), &end, 0);
  if (text.empty() || text[0] == '-' || !end || *end != '\0' || v > max)
    throw n.error("expected an integer from 0 to " + std::to_string(max) + ", got '" + text + "'");
  return static_cast<std::uint32_t>(v);
}

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, v);
  return b;
}

void read_master(const YamlNode& m, BusDescription& bus) {
  m.expect_keys({"node_id", "sync_period", "fd", "bit_rate", "data_bit_rate", "heartbeat_ms"});
  if (m.has("node_id")) bus.master_node = static_cast<std::uint8_t>(unsigned_value(m["node_id"], 127));
  if (bus.master_node == 0) throw m["node_id"].error("a node id is 1 to 127");
  bus.master.cycle_us = unsigned_value(m["sync_period"], 100000);
  if (bus.master.cycle_us < 100) throw m["sync_period"].error("at least 100 µs");
  if (!hal::can::interpolation_period(bus.master.cycle_us).exact)
    throw m["sync_period"].error("has no interpolation time period 0x60C2 (value x 10^index s, value at most 255)");
  if (m.has("fd")) bus.master.fd = m["fd"].as_bool();
  if (m.has("bit_rate")) bus.master.nominal_bit_rate = unsigned_value(m["bit_rate"], 1000000);
  if (m.has("data_bit_rate")) bus.master.data_bit_rate = unsigned_value(m["data_bit_rate"], 8000000);
  if (m.has("heartbeat_ms"))
    bus.master.heartbeat_ms = static_cast<std::uint16_t>(unsigned_value(m["heartbeat_ms"], 10000));
  if (bus.master.nominal_bit_rate == 0) throw m["bit_rate"].error("must be > 0");
}

// One drive: its entry, over the defaults.
BusNode read_drive(const YamlNode& n, const YamlNode* defaults, const std::string& eds_dir) {
  BusNode d;
  d.line = n.line();
  const auto pick = [&](const char* key) -> std::optional<YamlNode> {
    if (n.has(key)) return n[key];
    if (defaults && defaults->has(key)) return (*defaults)[key];
    return std::nullopt;
  };
  n.expect_keys({"node_id", "dcf", "max_torque_permille", "quick_stop_option", "polarity", "counts_per_rev",
                 "rated_torque_mNm", "sdo"});
  d.setup.node = static_cast<std::uint8_t>(unsigned_value(n["node_id"], 127));
  if (d.setup.node == 0) throw n["node_id"].error("a node id is 1 to 127");
  const std::optional<YamlNode> dcf = pick("dcf");
  if (!dcf) throw n.error("no dcf (the node's EDS or DCF file), here or in defaults");
  const std::filesystem::path p(dcf->as_string());
  d.eds = hal::can::read_eds(p.is_absolute() ? p.string() : (std::filesystem::path(eds_dir) / p).string());
  if (const auto t = pick("max_torque_permille"))
    d.setup.max_torque_permille = static_cast<std::uint16_t>(unsigned_value(*t, 65535));
  if (const auto q = pick("quick_stop_option")) {
    const std::uint32_t v = unsigned_value(*q, 8);
    d.setup.quick_stop_option = static_cast<std::int16_t>(v);
  }
  if (const auto pol = pick("polarity")) {
    const std::string v = pol->as_string();
    if (v != "1" && v != "-1") throw pol->error("must be 1 or -1, got '" + v + "'");
    d.setup.polarity = static_cast<std::int8_t>(v == "1" ? 1 : -1);
  }
  if (const auto c = pick("counts_per_rev")) {
    d.setup.counts_per_rev = unsigned_value(*c, 0x7FFFFFFF);
    if (d.setup.counts_per_rev == 0) throw c->error("must be > 0 (or left out: the drive's 0x608F:1)");
  }
  if (const auto r = pick("rated_torque_mNm")) {
    d.setup.rated_torque_mNm = unsigned_value(*r, 0x7FFFFFFF);
    if (d.setup.rated_torque_mNm == 0) throw r->error("must be > 0 (or left out: the drive's 0x6076)");
  }
  if (const auto sdo = pick("sdo")) {
    const YamlNode list = *sdo;
    list.expect_sequence();
    if (list.size() > static_cast<std::size_t>(hal::can::NodeSetup::kMaxExtraWrites))
      throw list.error("at most " + std::to_string(hal::can::NodeSetup::kMaxExtraWrites) + " writes per node");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const YamlNode w = list.at(k);
      w.expect_keys({"index", "sub_index", "value"});
      hal::can::SdoStep& s = d.setup.extra[d.setup.extra_count++];
      s.index = static_cast<std::uint16_t>(unsigned_value(w["index"], 0xFFFF));
      s.subindex = static_cast<std::uint8_t>(w.has("sub_index") ? unsigned_value(w["sub_index"], 0xFF) : 0);
      s.value = unsigned_value(w["value"], 0xFFFFFFFFu);
      const hal::can::EdsEntry* e = d.eds.find(s.index, s.subindex);
      if (!e) throw w.error(hex(s.index, 4) + ":" + hex(s.subindex, 2) + " is not in " + d.eds.file);
      s.size = static_cast<std::uint8_t>(hal::can::size_of(e->type));  // the size the EDS gives it
      if (s.size == 0) throw w.error(hex(s.index, 4) + " is a string in " + d.eds.file + "; only numbers are written");
    }
  }
  return d;
}

}  // namespace

BusDescription read_bus_description(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_keys({"options", "master", "defaults", "nodes", "ft_sensors"});
  BusDescription bus;
  bus.file = file;
  std::string eds_dir = std::filesystem::path(file).parent_path().string();
  if (root.has("options")) {
    const YamlNode o = root["options"];
    o.expect_keys({"dcf_path"});
    const std::filesystem::path p(o["dcf_path"].as_string());
    eds_dir = p.is_absolute() ? p.string() : (std::filesystem::path(eds_dir) / p).string();
  }
  read_master(root["master"], bus);
  std::optional<YamlNode> defaults;
  if (root.has("defaults")) defaults = root["defaults"];
  if (defaults)
    defaults->expect_keys(
        {"dcf", "max_torque_permille", "quick_stop_option", "polarity", "counts_per_rev", "rated_torque_mNm", "sdo"});
  bool used[128] = {};
  const auto claim = [&](const YamlNode& at, std::uint8_t node) {
    if (node == bus.master_node) throw at.error("node id " + std::to_string(node) + " is the master's");
    if (used[node]) throw at.error("node id " + std::to_string(node) + " is given twice (one node per id)");
    used[node] = true;
  };
  const YamlNode nodes = root["nodes"];
  for (const std::string& name : nodes.keys()) {
    BusNode d = read_drive(nodes[name], defaults ? &*defaults : nullptr, eds_dir);
    d.name = name;
    claim(nodes[name]["node_id"], d.setup.node);
    bus.drives.push_back(std::move(d));
  }
  if (bus.drives.size() > static_cast<std::size_t>(hal::can::Cia402Master::kMaxDrives))
    throw nodes.error("at most " + std::to_string(hal::can::Cia402Master::kMaxDrives) + " drives on a bus");
  if (root.has("ft_sensors")) {
    const YamlNode ft = root["ft_sensors"];
    for (const std::string& name : ft.keys()) {
      const YamlNode s = ft[name];
      s.expect_keys({"node_id"});
      BusFtSensor f{name, static_cast<std::uint8_t>(unsigned_value(s["node_id"], 127))};
      claim(s["node_id"], f.node);
      bus.ft_sensors.push_back(f);
    }
  }
  return bus;
}

void check_against_eds(const BusDescription& bus) {
  for (const BusNode& d : bus.drives) {
    const hal::can::DriveConfiguration c = hal::can::drive_configuration(
        d.setup.node, bus.master.cycle_us, bus.master.fd, bus.master.heartbeat_ms, bus.master_node, d.setup);
    const std::string who = "node " + d.name + " (id " + std::to_string(d.setup.node) + ")";
    for (int k = 0; k < c.count; ++k) {
      const hal::can::SdoStep& s = c.steps[k];
      const std::string object = hex(s.index, 4) + ":" + hex(s.subindex, 2);
      const hal::can::EdsEntry* e = d.eds.find(s.index, s.subindex);
      const std::string verb = s.size ? "writes" : "reads";
      if (!e)
        throw io::input_error(bus.file, d.line, who,
                              "the configuration " + verb + " " + object + ", which is not in " + d.eds.file);
      const std::string at = d.eds.file + ":" + std::to_string(e->line);
      if (s.size && !e->writable())
        throw io::input_error(bus.file, d.line, who,
                              "the configuration writes " + object + ", which is " + e->access + " in " + at);
      if (!s.size && !e->readable())
        throw io::input_error(bus.file, d.line, who,
                              "the configuration reads " + object + ", which is " + e->access + " in " + at);
      if (s.size && s.size != hal::can::size_of(e->type))
        throw io::input_error(bus.file, d.line, who,
                              "the configuration writes " + std::to_string(s.size) + " bytes to " + object +
                                  ", which has " + std::to_string(hal::can::size_of(e->type)) + " in " + at);
    }
  }
}

}  // namespace cograsp::cli
