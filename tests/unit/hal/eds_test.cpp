// The EDS reader (CiA 306) on the simulated drive's own EDS, which must describe its object
// dictionary object by object, and on malformed files, each refused with its file and line.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hal/can/eds.hpp"
#include "hal/can/sim_drive_node.hpp"

namespace cograsp::hal::can {
namespace {

const std::string kEds = COGRASP_SOURCE_DIR "/examples/bus/cograsp_sim_drive.eds";

const char* eds_access(ObjectAccess a) {
  switch (a) {
    case ObjectAccess::ro:
      return "ro";
    case ObjectAccess::wo:
      return "wo";
    case ObjectAccess::rw:
      return "rw";
    case ObjectAccess::constant:
      return "const";
  }
  return "";
}

TEST(Eds, TheSimulatedDrivesEdsDescribesItsObjectDictionaryObjectByObject) {
  const Eds eds = read_eds(kEds);
  EXPECT_EQ(eds.product_name, "cograsp simulated CiA 402 drive");
  for (std::uint8_t node : {1, 42, 127}) {
    SimDriveParams p;
    p.node = node;
    const SimDriveNode drive(p);
    std::set<std::pair<std::uint16_t, std::uint8_t>> seen;
    for (const ObjectEntry& o : drive.objects().shipped()) {
      char where[16];
      std::snprintf(where, sizeof where, "0x%04X:%02X", o.index, o.subindex);
      SCOPED_TRACE(where);
      const EdsEntry* e = eds.find(o.index, o.subindex);
      ASSERT_NE(e, nullptr) << "not in the EDS";
      seen.insert({o.index, o.subindex});
      EXPECT_EQ(e->type, o.type);
      EXPECT_EQ(e->access, eds_access(o.access));
      EXPECT_EQ(e->pdo_mapping, o.mappable);
      EXPECT_EQ(e->name, o.name);
      if (o.type == EdsType::visible_string) {
        EXPECT_EQ(e->default_value, o.text);
        continue;
      }
      std::uint32_t v = 0;
      ASSERT_TRUE(e->default_for(node, v)) << e->default_value;
      const std::size_t bits = 8 * size_of(o.type);
      const std::uint32_t mask = bits == 32 ? 0xFFFFFFFFu : (1u << bits) - 1;
      EXPECT_EQ(v & mask, o.value & mask) << e->default_value;
    }
    EXPECT_EQ(seen.size(), eds.entries.size()) << "the EDS has objects the drive has not";
  }
}

void expect_refused(const std::string& text, const std::string& message) {
  try {
    parse_eds(text, "bad.eds");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const CanConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
  }
}

TEST(Eds, MalformedFilesAreRefusedWithFileAndLine) {
  const std::string var = "[1000]\nParameterName=Device type\nObjectType=0x7\nDataType=0x0007\nAccessType=ro\n";
  EXPECT_EQ(parse_eds(var, "good.eds").find(0x1000, 0)->type, EdsType::unsigned32);
  expect_refused("DataType=0x0007\n", "bad.eds:1: a key before the first [section]");
  expect_refused("[1000]\nParameterName\n", "bad.eds:2: expected [section], key=value or a ;comment");
  expect_refused("[1000\n", "bad.eds:1: a section header is [name]");
  expect_refused(var + "[1000]\n", "bad.eds:6: section [1000] again (first at line 1)");
  expect_refused("[1000]\nParameterName=x\nDataType=0x0008\nAccessType=ro\n", "bad.eds:3: DataType 0x0008");
  expect_refused("[1000]\nParameterName=x\nDataType=0x0007\nAccessType=rx\n", "bad.eds:4: AccessType 'rx'");
  expect_refused("[1000]\nParameterName=x\nDataType=0x0007\n", "bad.eds:1: [1000] has no accesstype");
  expect_refused(var + "PDOMapping=2\n", "bad.eds:6: PDOMapping must be 0 or 1");
  expect_refused(
      "[1018]\nParameterName=Identity\nObjectType=0x9\nSubNumber=2\n[1018sub0]\nParameterName=n\n"
      "DataType=0x0005\nAccessType=const\n",
      "bad.eds:4: SubNumber 2 but 1 [1018subN] sections");
  expect_refused("[1018sub1]\nParameterName=v\nDataType=0x0007\nAccessType=ro\n",
                 "bad.eds:1: [1018sub1] without its object [1018]");
  expect_refused(var + "[OptionalObjects]\nSupportedObjects=1\n1=0x1017\n",
                 "bad.eds:8: [OptionalObjects] lists 0x1017, which has no section");
  expect_refused(var + "Key=1\nkey=2\n", "bad.eds:7: key key again in [1000]");
  EXPECT_THROW(read_eds("/no/such/file.eds"), CanConfigError);
}

TEST(Eds, NodeIdDefaults) {
  EdsEntry e;
  e.default_value = "$NODEID+0x180";
  std::uint32_t v = 0;
  ASSERT_TRUE(e.default_for(5, v));
  EXPECT_EQ(v, 0x185u);
  e.default_value = "0x200 + $NODEID";
  ASSERT_TRUE(e.default_for(5, v));
  EXPECT_EQ(v, 0x205u);
  e.default_value = "-3";
  ASSERT_TRUE(e.default_for(5, v));
  EXPECT_EQ(v & 0xFF, 0xFDu);
  e.default_value = "twelve";
  EXPECT_FALSE(e.default_for(5, v));
}

}  // namespace
}  // namespace cograsp::hal::can
