#include "tables/compiler/table_compiler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "firmware/num/fixed_host.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "tables/compiler/knot_choice.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace cograsp::tables {
namespace {

const char* const kOrderNames[kSignalsPerRobot][3] = {
    {"position", "velocity", "acceleration"},
    {"position", "velocity", "acceleration"},
    {"entries", "", ""},
    {"velocity", "acceleration", ""},
    {"force", "", ""},
    {"value", "", ""},
    {"value", "", ""},
    {"value", "", ""},
    {"deflection", "rate", ""},
};
const char* const kUnits[kSignalsPerRobot][3] = {
    {"rad", "rad/s", "rad/s2"}, {"m", "m/s", "m/s2"},   {"", "", ""},  {"rad/s", "rad/s2", ""}, {"N", "", ""},
    {"kg^-.5", "", ""},         {"(kgm2)^-.5", "", ""}, {"m", "", ""}, {"rad", "rad/s", ""}};

// The interpolated reference as [signal][order][component] doubles, like RobotSample.
RobotSample to_sample(const RobotReference& r) {
  RobotSample x{};
  for (int j = 0; j < 6; ++j)
    x[0][0][j] = num::to_double(r.q[j]), x[0][1][j] = num::to_double(r.dq[j]), x[0][2][j] = num::to_double(r.ddq[j]);
  for (int c = 0; c < 3; ++c) {
    x[1][0][c] = num::to_double(r.position[c]);
    x[1][1][c] = num::to_double(r.velocity[c]);
    x[1][2][c] = num::to_double(r.acceleration[c]);
    x[3][0][c] = num::to_double(r.angular_velocity[c]);
    x[3][1][c] = num::to_double(r.angular_acceleration[c]);
    for (int d = 0; d < 3; ++d) x[2][0][3 * c + d] = num::to_double(r.rotation.m[c][d]);
  }
  x[4][0][0] = num::to_double(r.normal_force);
  for (int c = 0; c < 3; ++c) {
    x[5][0][c] = num::to_double(r.inverse_root_mass[c]);
    x[6][0][c] = num::to_double(r.inverse_root_inertia[c]);
  }
  x[7][0][0] = num::to_double(r.penetration_offset);
  for (int j = 0; j < 6; ++j)
    x[8][0][j] = num::to_double(r.gear_deflection[j]), x[8][1][j] = num::to_double(r.gear_deflection_rate[j]);
  return x;
}

std::string hex64(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string format_errors(const InterpolationError& e, const Tolerances& t, bool contact) {
  std::string out;
  char line[200];
  for (int s = 0; s < signals_per_robot(contact); ++s)
    for (int o = 0; o < kSignalSpecs[s].outputs; ++o) {
      std::snprintf(line, sizeof line, "  %-22s %-13s worst %.3e %-6s (tolerance %.0e, t = %.4f s)\n",
                    signal_name(kSignalSpecs[s].kind), kOrderNames[s][o], e.worst[s][o], kUnits[s][o], t.limit[s][o],
                    e.at_t[s][o]);
      out += line;
    }
  return out;
}

}  // namespace

bool InterpolationError::within(const Tolerances& t, bool contact) const {
  return worst_ratio(t, contact) <= 1.0;
}

double InterpolationError::worst_ratio(const Tolerances& t, bool contact) const {
  double r = 0;
  for (int s = 0; s < signals_per_robot(contact); ++s)
    for (int o = 0; o < kSignalSpecs[s].outputs; ++o) r = std::max(r, worst[s][o] / t.limit[s][o]);
  return r;
}

InterpolationError measure_interpolation(const std::vector<std::uint8_t>& table, const PlanSignals& sig,
                                         std::uint64_t model_hash) {
  TableView view;
  const TableError e = view.open(table.data(), table.size(), {sig.robots, sig.contact, sig.period_us, model_hash});
  if (e != TableError::ok) throw std::runtime_error(std::string("the reader refuses the table: ") + describe(e));
  const TableInterpolator interp(view);
  InterpolationError err;
  std::array<RobotReference, kMaxRobots> ref{};
  const std::size_t n = std::min<std::size_t>(sig.samples.size(), view.header().sample_count);
  for (std::size_t i = 0; i < n; ++i) {
    interp.at_with_joints(static_cast<std::uint32_t>(i), ref.data());
    for (int r = 0; r < sig.robots; ++r) {
      const RobotSample got = to_sample(ref[r]);
      for (int s = 0; s < signals_per_robot(sig.contact); ++s)
        for (int o = 0; o < kSignalSpecs[s].outputs; ++o)
          for (int c = 0; c < kSignalSpecs[s].components; ++c) {
            const double d = std::abs(got[s][o][c] - sig.samples[i][r][s][o][c]);
            if (d > err.worst[s][o]) err.worst[s][o] = d, err.at_t[s][o] = i * sig.period_us * 1e-6;
          }
    }
  }
  return err;
}

CompileResult compile_table(const PlanSignals& signals, const TableIdentity& id, const Tolerances& tol,
                            std::uint32_t max_gap) {
  if (max_gap < 1 || max_gap > kMaxKnotGap)
    throw std::invalid_argument("the largest knot gap must be 1.." + std::to_string(kMaxKnotGap) + " samples, not " +
                                std::to_string(max_gap));
  // A plan of one sample still needs two knots: a copy at rest (only then: a long plan's signals
  // are hundreds of megabytes).
  PlanSignals copy;
  if (signals.plan_samples < 2) {
    copy = signals;
    copy.extend_at_rest(2);
    copy.plan_samples = 2;
  }
  const PlanSignals& padded = signals.plan_samples < 2 ? copy : signals;
  // A knot at every sample, read in place (the cheapest cycle), and knots where the motion needs
  // them with either degree: the smallest whose firmware interpolation meets the tolerances. Knots
  // chosen on the model that the firmware's rounding then spoils are chosen again, twice as careful.
  struct Candidate {
    TableLayout layout;
    double margin;  // of the tolerances the knots were chosen for; 0: a knot at every sample
    std::size_t bytes;
  };
  std::vector<Candidate> candidates;
  const auto add = [&](TableLayout l, double margin) {
    const std::size_t bytes = table_size(signals.robots, signals.contact, l.knots.size(), l.extra_orders);
    candidates.push_back({std::move(l), margin, bytes});
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.bytes > b.bytes; });  // smallest last
  };
  add(uniform_layout(padded.plan_samples, 1, 0), 0);
  if (max_gap > 1)
    for (int extra : {0, 1}) add(choose_knots(padded, extra, tol, 0.9, max_gap), 0.9);
  CompileResult best;
  double best_ratio = INFINITY;
  InterpolationError best_error;
  TableLayout best_layout;
  while (!candidates.empty()) {
    Candidate c = std::move(candidates.back());
    candidates.pop_back();
    ++best.candidates_tried;
    std::vector<std::uint8_t> table = build_table(padded, c.layout, id);
    const InterpolationError e = measure_interpolation(table, padded, id.model_hash);
    const double ratio = e.worst_ratio(tol, signals.contact);
    if (ratio < best_ratio) best_ratio = ratio, best_error = e, best_layout = c.layout;
    if (ratio <= 1.0) {
      best.table = std::move(table), best.layout = std::move(c.layout), best.error = e;
      break;
    }
    if (c.margin == 0.9) add(choose_knots(padded, c.layout.extra_orders, tol, 0.5, max_gap), 0.5);
  }
  if (best.table.empty()) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "no choice of knots 1..%u samples apart reproduces the plan within the tolerances; the closest "
                  "(%zu knots, %d extra orders) reaches %.2f times a tolerance:\n",
                  max_gap, best_layout.knots.size(), best_layout.extra_orders, best_ratio);
    throw std::runtime_error(what + format_errors(best_error, tol, signals.contact));
  }
  const std::size_t knots = best.layout.knots.size();
  const double seconds = std::max<double>(best.layout.knots.back(), 1) * signals.period_us * 1e-6;
  char head[320];
  std::snprintf(head, sizeof head,
                "table: %zu bytes (%.1f kB per second of motion), %zu knots 1..%u samples apart (mean %.1f), "
                "Hermite of degree %d for positions (extra orders E = %d), layouts tried: %zu\n",
                best.table.size(), best.table.size() * 1e-3 / seconds, knots, best.layout.largest_gap(),
                static_cast<double>(best.layout.knots.back()) / static_cast<double>(knots - 1),
                2 * (3 + best.layout.extra_orders) - 1, best.layout.extra_orders, best.candidates_tried);
  best.report = head + format_errors(best.error, tol, signals.contact);
  return best;
}

std::string table_source(const std::vector<std::uint8_t>& t, const std::string& origin) {
  std::ostringstream o;
  o << "// An interpolation table (docs/table-format.md) as const data for the controller image.\n"
    << "// Generated from " << origin << ": do not edit.\n"
    << "#include \"tables/format/linked_table.hpp\"\n\n"
    << "namespace cograsp::tables {\n\n"
    << "// clang-format off\n"
    << "alignas(4) const std::uint8_t kLinkedTable[" << t.size() << "] = {";
  char b[8];
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(b, sizeof b, "0x%02x,", t[i]);
    o << (i % 16 == 0 ? "\n    " : " ") << b;
  }
  o << "\n};\n// clang-format on\nconst std::size_t kLinkedTableSize = sizeof kLinkedTable;\n\n}  // namespace "
       "cograsp::tables\n";
  return o.str();
}

CompileResult compile_plan_directory(const std::string& dir, const Tolerances& tol,
                                     const std::function<void(const std::string&)>& progress, std::uint32_t max_gap) {
  const planner::PlanDirectory plan = planner::read_plan_directory(dir);
  if (progress) progress("loading the scenario " + plan.scenario_file());
  const planner::PlanScenario scenario(plan);
  if (progress) progress("tool motion at " + std::to_string(plan.trajectory.samples()) + " samples");
  const PlanSignals signals = plan_signals(plan, scenario);
  const TableIdentity id{scenario.model_hash(), file_hash(plan.scenario_file())};
  if (progress) progress("choosing the knots and the degree");
  CompileResult r = compile_table(signals, id, tol, max_gap);
  const std::string bin(r.table.begin(), r.table.end());
  // table.cpp first: the table itself is the newer of the two, and both or neither are replaced.
  io::write_files_atomically(
      {{dir + "/table.cpp", table_source(r.table, plan.scenario_file())}, {dir + "/table.bin", bin}});
  r.report += "model hash " + hex64(id.model_hash) + ", scenario hash " + hex64(id.scenario_hash) + "\n";
  return r;
}

namespace {

nlohmann::json header_json(const TableHeader& h) {
  return {{"format_version", kVersion},
          {"bytes", h.total_size},
          {"robots", h.robots},
          {"contact_signals", h.contact},
          {"period_us", h.period_us},
          {"knots", h.knot_count},
          {"largest_knot_gap", h.largest_gap},
          {"samples", h.sample_count},
          {"extra_orders", h.extra_orders},
          {"model_hash", hex64(h.model_hash)},
          {"scenario_hash", hex64(h.scenario_hash)}};
}

std::string describe_header(const TableHeader& h) {
  std::ostringstream o;
  char b[200];
  std::snprintf(b, sizeof b,
                "format CGTB v%u, %u bytes\nrobots %d, joints 6, contact signals %s, controller period %u us\n"
                "knots %u, at most %u samples (%.2f ms) apart, %u samples = %.4f s, extra orders %d\n",
                kVersion, h.total_size, h.robots, h.contact ? "yes" : "no", h.period_us, h.knot_count, h.largest_gap,
                h.largest_gap * h.period_us * 1e-3, h.sample_count, (h.sample_count - 1) * h.period_us * 1e-6,
                h.extra_orders);
  o << b << "model hash " << hex64(h.model_hash) << ", scenario hash " << hex64(h.scenario_hash) << "\n";
  return o.str();
}

}  // namespace

Tolerances motion_tolerances(double position, double velocity, double acceleration) {
  Tolerances t;
  for (int s : {0, 1}) t.limit[s] = {position, velocity, acceleration};
  t.limit[2][0] = position;
  t.limit[3][0] = velocity, t.limit[3][1] = acceleration;
  return t;
}

TableCheck inspect_table(const std::string& file) {
  const std::vector<std::uint8_t> t = io::read_bytes(file);
  TableHeader h;
  const TableError e = parse_table(t.data(), t.size(), h);
  TableCheck c;
  c.json = {{"file", file}, {"passed", false}};
  if (e != TableError::ok) {
    c.report = file + ": refused: " + describe(e) + "\n";
    c.json["refused"] = describe(e);
    return c;
  }
  c.passed = true;
  c.report = file + ":\n" + describe_header(h);
  c.json["passed"] = true;
  c.json["header"] = header_json(h);
  c.json["signals"] = nlohmann::json::array();
  // The directory with the range of every stored order over the knots.
  TableView v;
  (void)v.open(t.data(), t.size(), {h.robots, h.contact, h.period_us, h.model_hash});
  char line[220];
  // Where the knots sit: their samples, and how many gaps of 1, 2-3, 4-7, ... 32-64 samples.
  nlohmann::json knot_samples = nlohmann::json::array();
  int octave_count[7] = {};
  for (std::uint32_t k = 0; k < h.knot_count; ++k) {
    knot_samples.push_back(v.knot_sample(k));
    if (k > 0) ++octave_count[std::bit_width(v.knot_sample(k) - v.knot_sample(k - 1)) - 1];
  }
  c.json["knot_samples"] = std::move(knot_samples);
  c.json["knot_gaps"] = nlohmann::json::object();
  c.report += "knot gaps (samples):";
  for (int o = 0; o < 7; ++o) {
    const int lo = 1 << o, hi = std::min(2 * lo - 1, static_cast<int>(kMaxKnotGap));
    const std::string range = lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
    c.json["knot_gaps"][range] = octave_count[o];
    c.report += " " + range + ": " + std::to_string(octave_count[o]) + (o < 6 ? "," : "\n");
  }
  c.report += "signals (robot, name, components, stored orders: Q format [min, max]):\n";
  for (int r = 0; r < h.robots; ++r)
    for (int s = 0; s < signals_per_robot(h.contact); ++s) {
      const SignalSpec& sp = kSignalSpecs[s];
      std::snprintf(line, sizeof line, "  %d  %-22s %d", r + 1, signal_name(sp.kind), sp.components);
      c.report += line;
      nlohmann::json orders = nlohmann::json::array();
      for (int o = 0; o < stored_orders(sp, h.extra_orders); ++o) {
        double lo = INFINITY, hi = -INFINITY;
        for (std::uint32_t k = 0; k < h.knot_count; ++k)
          for (int comp = 0; comp < sp.components; ++comp) {
            const double x = std::ldexp(v.raw(k, r, s, o, comp), -sp.frac_bits[o]);
            lo = std::min(lo, x), hi = std::max(hi, x);
          }
        std::snprintf(line, sizeof line, "  d%d: Q%d.%d [%.4g, %.4g]", o, 31 - sp.frac_bits[o], sp.frac_bits[o], lo,
                      hi);
        c.report += line;
        char q[16];
        std::snprintf(q, sizeof q, "Q%d.%d", 31 - sp.frac_bits[o], sp.frac_bits[o]);
        orders.push_back({{"order", o}, {"q_format", q}, {"min", lo}, {"max", hi}});
      }
      c.report += "\n";
      c.json["signals"].push_back(
          {{"robot", r + 1}, {"name", signal_name(sp.kind)}, {"components", sp.components}, {"orders", orders}});
    }
  return c;
}

TableCheck verify_table(const std::string& file, const std::string& plan_dir, const Tolerances& tol) {
  const std::vector<std::uint8_t> t = io::read_bytes(file);
  TableHeader h;
  TableCheck c;
  c.json = {{"file", file}, {"passed", false}};
  const TableError e = parse_table(t.data(), t.size(), h);
  if (e != TableError::ok) {
    c.report = file + ": FAIL: " + describe(e) + "\n";
    c.json["integrity"] = describe(e);
    return c;
  }
  c.report = file + ": integrity ok (magic, version, sizes, CRC-32, directory, knots, rest at both ends)\n";
  c.json["integrity"] = "ok";
  c.json["header"] = header_json(h);
  if (plan_dir.empty()) {
    c.passed = true;
    c.json["passed"] = true;
    return c;
  }
  c.json["plan"] = plan_dir;
  const auto fail = [&](const std::string& why) {
    c.report += "FAIL: " + why + "\n";
    c.json["failure"] = why;
    return c;
  };
  const planner::PlanDirectory plan = planner::read_plan_directory(plan_dir);
  const planner::PlanScenario scenario(plan);
  const std::uint64_t model = scenario.model_hash();
  if (model != h.model_hash)
    return fail(std::string(describe(TableError::model_mismatch)) + ": table " + hex64(h.model_hash) + ", scenario " +
                plan.scenario_file() + " " + hex64(model));
  const std::uint64_t scen = file_hash(plan.scenario_file());
  if (scen != h.scenario_hash)
    return fail("the scenario file " + plan.scenario_file() + " changed since the table was made (hash " + hex64(scen) +
                ", table " + hex64(h.scenario_hash) + ")");
  PlanSignals sig = plan_signals(plan, scenario);
  if (sig.robots != h.robots || sig.contact != h.contact || sig.period_us != h.period_us ||
      h.sample_count < sig.plan_samples)
    return fail("the table does not cover the plan (robots, contact signals, period or duration differ)");
  sig.extend_at_rest(h.sample_count);
  const InterpolationError err = measure_interpolation(t, sig, model);
  c.passed = err.within(tol, sig.contact);
  c.report += "interpolation against " + plan_dir + " at every controller sample:\n" +
              format_errors(err, tol, sig.contact) + (c.passed ? "PASS\n" : "FAIL: a tolerance is exceeded\n");
  c.json["passed"] = c.passed;
  c.json["interpolation"] = {{"worst_error_of_tolerance", err.worst_ratio(tol, sig.contact)},
                             {"within_tolerances", c.passed}};
  return c;
}

}  // namespace cograsp::tables
