#include "planner_host/planner/plan_dir.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/plan_admittance.hpp"
#include "planner_host/robot/fixed_chain.hpp"

namespace cograsp::planner {

int Trajectory::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw io::input_error(file, 1, name, "column missing");
}

std::vector<double> Trajectory::column(const std::string& name) const {
  const int c = column_index(name);
  std::vector<double> v(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) v[i] = rows[i][c];
  return v;
}

std::vector<std::string> TrajectoryLayout::header() const {
  std::vector<std::string> h{"t", "s", "sdot", "sddot"};
  const auto column = [](int robot, const char* what, int joint) {
    std::string c = "r";
    c.append(std::to_string(robot)).append("_").append(what);
    if (joint > 0) c.append(std::to_string(joint));
    return c;
  };
  for (int r = 1; r <= robots; ++r)
    for (const char* q : {"q", "qd", "qdd", "qddd", "tau"})
      for (int j = 1; j <= joints; ++j) h.push_back(column(r, q, j));
  h.push_back("power");
  if (contacts)
    for (int r = 1; r <= robots; ++r)
      for (const char* f : {"fN", "fT"}) h.push_back(column(r, f, 0));
  return h;
}

namespace {

// The joints per robot by the highest joint number in robot 1's columns, whether there is a second
// robot and contacts: a header with a column missing or renamed still finds its layout.
TrajectoryLayout guess_layout(const std::vector<std::string>& header) {
  TrajectoryLayout l;
  l.joints = 1;
  for (const std::string& h : header) {
    if (h.rfind("r1_", 0) != 0) continue;
    const std::size_t d = h.find_last_not_of("0123456789");
    if (d + 1 < h.size() && h.size() - d <= 3) l.joints = std::max(l.joints, std::stoi(h.substr(d + 1)));
  }
  l.robots = std::find(header.begin(), header.end(), "r2_q1") != header.end() ? 2 : 1;
  l.contacts = std::find(header.begin(), header.end(), "r1_fN") != header.end();
  return l;
}

}  // namespace

// The header against the writer's of the layout it comes closest to: the first column that
// differs is named.
TrajectoryLayout TrajectoryLayout::of_header(const std::string& file, const std::vector<std::string>& header) {
  const TrajectoryLayout layout = guess_layout(header);
  const std::vector<std::string> expected = layout.header();
  for (std::size_t i = 0; i < std::max(header.size(), expected.size()); ++i) {
    if (i < header.size() && i < expected.size() && header[i] == expected[i]) continue;
    std::string m = "column " + std::to_string(i + 1) + " is ";
    if (i < header.size())
      m.append("'").append(header[i]).append("'");
    else
      m.append("nothing");
    m.append(" where ");
    if (i < expected.size())
      m.append("'").append(expected[i]).append("'");
    else
      m.append("the end of the line");
    m.append(" was expected (the header of cograsp plan)");
    throw io::input_error(file, 1, "", m);
  }
  return layout;
}

namespace {}  // namespace

Trajectory read_trajectory(const std::string& file) {
  std::istringstream in(io::read_text(file));
  Trajectory c;
  c.file = file;
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) c.header.push_back(h);
  c.layout = TrajectoryLayout::of_header(file, c.header);
  c.rounding.assign(c.header.size(), 0.0);
  std::vector<int> digits(c.header.size(), 0);
  std::vector<double> largest(c.header.size(), 0.0);
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) {
      io::ParsedNumber x;
      const std::size_t col = row.size();
      if (!io::parse_number(v, x))
        throw io::input_error(file, n, col < c.header.size() ? c.header[col] : "",
                              "not a finite decimal number: '" + v + "'");
      row.push_back(x.value);
      if (col < c.rounding.size()) {
        digits[col] = std::max(digits[col], x.digits);
        largest[col] = std::max(largest[col], std::abs(x.value));
      }
    }
    if (row.size() != c.header.size())
      throw io::input_error(file, n, "", "expected " + std::to_string(c.header.size()) + " values");
    c.rows.push_back(row);
  }
  if (c.rows.size() < 5) throw io::input_error(file, 0, "", "too few samples (at least 5 expected)");
  // A column written with every bit carries only the double's own rounding; one written to P
  // significant digits (trailing zeros dropped) half a unit of the P-th digit of its largest value.
  for (std::size_t k = 0; k < c.rounding.size(); ++k)
    c.rounding[k] = digits[k] >= io::kFullPrecisionDigits || largest[k] == 0
                        ? largest[k] * 0x1p-53
                        : 0.5 * std::pow(10.0, std::floor(std::log10(largest[k])) - digits[k] + 1);
  return c;
}

PlanScenario::PlanScenario(const PlanDirectory& plan) : PlanScenario(plan.scenario_file(), &plan) {}

PlanScenario::PlanScenario(const std::string& scenario_file, const PlanDirectory* plan) : file_(scenario_file) {
  if (scenario::scenario_mode(scenario_file) == "joint_space") {
    joint_space_ = std::make_unique<scenario::JointScenario>(scenario::load_joint_scenario(scenario_file));
    if (joint_space_->robot.joints() == 6) single_ = std::make_unique<task::RobotKinematics>(joint_space_->robot);
  } else {
    grasp_ = std::make_unique<scenario::Scenario>(scenario::load_scenario(scenario_file));
    if (plan && grasp_->admittance.automatic)
      grasp_->admittance = recorded_admittance(plan->plan, plan->dir + "/plan.json", grasp_->admittance);
    model_ = std::make_unique<task::TaskModel>(*grasp_);
  }
  for (int r = 0; r < robots(); ++r) chains_.emplace_back(setup(r).with_contact_tool(), robot::DriveModel::with_drives);
}

PlanScenario::~PlanScenario() = default;

int PlanScenario::robots() const {
  return grasp_ ? 2 : 1;
}

const scenario::RobotSetup& PlanScenario::setup(int r) const {
  return grasp_ ? grasp_->robots[r] : joint_space_->robot;
}

const task::RobotKinematics& PlanScenario::robot(int r) const {
  if (grasp_) return model_->robot(r);
  if (!single_)
    throw io::input_error(file_, 0, "robot",
                          "has " + std::to_string(joint_space_->robot.joints()) +
                              " joints; the controller and its tables take robots of 6 (the firmware is 2 x 6)");
  return *single_;
}

const scenario::Vec3& PlanScenario::gravity_m_s2() const {
  return grasp_ ? grasp_->gravity_m_s2 : joint_space_->gravity_m_s2;
}

std::uint64_t PlanScenario::model_hash() const {
  std::vector<robot::PlacedChain> placed;
  for (int r = 0; r < robots(); ++r) {
    const task::RobotKinematics& k = robot(r);
    placed.push_back({k.chain(), num::transpose_times(k.setup().base_in_world.rotation, gravity_m_s2())});
  }
  return robot::fixed_model_hash(placed);
}

namespace {

// Row i is at t = i T: a row missing, repeated or moved shows here.
void require_uniform_time(const Trajectory& c, double period_s) {
  const int t = c.column_index("t");
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double expected = static_cast<double>(i) * period_s;
    if (std::abs(c.rows[i][t] - expected) > 1e-9 * std::max(1.0, expected)) {
      std::string m = io::shortest_text(c.rows[i][t]);
      m.append(" s where sample ").append(std::to_string(i)).append(" belongs at ");
      m.append(io::shortest_text(expected)).append(" s (period ").append(io::shortest_text(period_s));
      m.append(" s; a row missing, repeated or out of order?)");
      throw io::input_error(c.file, static_cast<int>(i) + 2, "t", m);
    }
  }
}

}  // namespace

PlanDirectory read_plan_directory(const std::string& dir) {
  PlanDirectory d;
  d.dir = dir;
  const std::string plan_file = dir + "/plan.json";
  std::error_code absent;
  if (!std::filesystem::exists(plan_file, absent))
    throw io::input_error(plan_file, 0, "", "cannot open (not a plan directory?)");
  const std::string plan_text = io::read_text(plan_file);
  try {
    d.plan = nlohmann::json::parse(plan_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw io::input_error(plan_file, 0, "", std::string("not valid JSON: ") + e.what());
  }
  const auto field = [&](const char* key, bool (nlohmann::json::*is)() const noexcept, const char* kind) {
    if (!d.plan.is_object() || !d.plan.contains(key))
      throw io::input_error(plan_file, 0, key, "missing (not a plan.json of cograsp plan?)");
    if (!(d.plan[key].*is)()) throw io::input_error(plan_file, 0, key, std::string("must be ") + kind);
    return d.plan[key];
  };
  d.period_s = field("period_s", &nlohmann::json::is_number, "a number of seconds").get<double>();
  if (!(d.period_s >= 1e-5 && d.period_s <= 1))
    throw io::input_error(plan_file, 0, "period_s", "must be between 1e-5 and 1 s");
  (void)field("scenario_file", &nlohmann::json::is_string, "the scenario's file name");
  d.trajectory = read_trajectory(dir + "/trajectory.csv");
  require_uniform_time(d.trajectory, d.period_s);
  return d;
}

void require_plan_scenario(const std::string& scenario_file, const PlanDirectory& plan) {
  if (io::read_bytes(scenario_file) != io::read_bytes(plan.scenario_file()))
    throw io::input_error(
        scenario_file, 0, "",
        "is not the scenario the plan was made for (" + plan.dir + "/plan.json names " + plan.scenario_file() + ")");
}

}  // namespace cograsp::planner
