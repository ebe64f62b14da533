#include "planner_host/robot/urdf_syntax.hpp"

#include <tinyxml.h>

#include <set>
#include <sstream>
#include <vector>

#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/robot/rigid_body.hpp"

namespace cograsp::robot {
namespace {

// The numeric attributes of the elements a chain is made of, with how many numbers each holds.
struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;
};
constexpr NumericAttribute kNumeric[] = {
    {"origin", "xyz", 3},        {"origin", "rpy", 3},   {"axis", "xyz", 3},       {"limit", "lower", 1},
    {"limit", "upper", 1},       {"limit", "effort", 1}, {"limit", "velocity", 1}, {"dynamics", "damping", 1},
    {"dynamics", "friction", 1}, {"mass", "value", 1},   {"inertia", "ixx", 1},    {"inertia", "ixy", 1},
    {"inertia", "ixz", 1},       {"inertia", "iyy", 1},  {"inertia", "iyz", 1},    {"inertia", "izz", 1},
};
// Children that may appear once in their parent.
const std::set<std::string> kOnce = {"origin",   "parent",   "child", "axis",   "limit",
                                     "dynamics", "inertial", "mass",  "inertia"};

// `<origin xyz="...">`, as the messages quote it (built by appending: GCC 12 warns falsely on + chains).
std::string quoted(const TiXmlElement& e, const char* attribute, const char* text) {
  std::string q = "<";
  q.append(e.Value()).append(" ").append(attribute).append("=\"").append(text).append("\">");
  return q;
}

class Checker {
 public:
  Checker(const std::string& file) : file_(file) {}

  void element(const TiXmlElement& e, const std::string& owner) {
    std::set<std::string> seen;
    for (const TiXmlElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string name = c->Value();
      if (kOnce.count(name) && !seen.insert(name).second) {
        std::string m = "<";
        m.append(name).append("> is given twice in <").append(e.Value()).append(">");
        fail(*c, owner, m);
      }
      numbers_of(*c, owner);
      if (name == "inertial") inertial(*c, owner);
      if (name != "visual" && name != "collision") element(*c, owner);
    }
  }

 private:
  [[noreturn]] void fail(const TiXmlElement& at, const std::string& owner, const std::string& what) const {
    throw io::input_error(file_, at.Row(), owner, what);
  }

  std::vector<double> numbers(const TiXmlElement& e, const std::string& owner, const char* attribute, int count) const {
    const char* text = e.Attribute(attribute);
    std::vector<double> values;
    if (text == nullptr) return values;
    std::istringstream in(text);
    for (std::string word; in >> word;) {
      io::ParsedNumber x;
      if (!io::parse_number(word, x)) {
        std::string m = quoted(e, attribute, text);
        m.append(": '").append(word).append("' is not a finite decimal number");
        fail(e, owner, m);
      }
      values.push_back(x.value);
    }
    if (static_cast<int>(values.size()) != count) {
      std::string m = quoted(e, attribute, text);
      m.append(": expected ").append(std::to_string(count)).append(count == 1 ? " number" : " numbers");
      fail(e, owner, m);
    }
    return values;
  }

  void numbers_of(const TiXmlElement& e, const std::string& owner) const {
    for (const NumericAttribute& a : kNumeric)
      if (e.Value() == std::string(a.element)) (void)numbers(e, owner, a.attribute, a.count);
  }

  void inertial(const TiXmlElement& e, const std::string& owner) {
    const TiXmlElement* mass = e.FirstChildElement("mass");
    if (mass == nullptr) fail(e, owner, "<inertial> without <mass>");
    const std::vector<double> m = numbers(*mass, owner, "value", 1);
    // Zero is a mass: the published Puma 560 set gives link 1 none (its inertia about the axis counts).
    if (m.empty() || !(m[0] >= 0)) fail(*mass, owner, "<mass value>: must be a number of kg >= 0");
    const TiXmlElement* inertia = e.FirstChildElement("inertia");
    if (inertia == nullptr) fail(e, owner, "<inertial> without <inertia>");
    double I[6];
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    for (int k = 0; k < 6; ++k) {
      const std::vector<double> v = numbers(*inertia, owner, names[k], 1);
      if (v.empty()) fail(*inertia, owner, std::string("<inertia>: ") + names[k] + " missing");
      I[k] = v[0];
    }
    const num::Mat3<double> tensor{{{I[0], I[1], I[2]}, {I[1], I[3], I[4]}, {I[2], I[4], I[5]}}};
    // Identified parameter sets often break the triangle inequality (the published Puma 560 set does,
    // links 1 and 3): that is reported, not refused; a negative principal moment is refused.
    std::string why = why_not_physical(tensor);
    if (why.find("triangle") != std::string::npos) {
      std::string w = file_;
      w.append(":").append(std::to_string(inertia->Row())).append(": ").append(owner).append(": <inertia>: ");
      w.append(why).append("; used as given");
      warnings_.push_back(w);
      why.clear();
    }
    if (!why.empty()) fail(*inertia, owner, "<inertia>: " + why);
  }

  const std::string& file_;

 public:
  std::vector<std::string> warnings_;
};

}  // namespace

std::vector<std::string> check_urdf_syntax(const std::string& file, const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) throw io::input_error(file, doc.ErrorRow(), "", std::string("not a valid URDF: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->Value() != std::string("robot"))
    throw io::input_error(file, 0, "", "not a valid URDF: the root element is not <robot>");
  Checker check(file);
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string kind = e->Value();
    if (kind != "link" && kind != "joint") continue;
    const char* name = e->Attribute("name");
    std::string owner = "<";
    owner.append(kind).append(" name=\"").append(name ? name : "").append("\">");
    check.element(*e, owner);
  }
  return check.warnings_;
}

}  // namespace cograsp::robot
