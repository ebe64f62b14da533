#include "sim/campaign/campaign_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "sim/campaign/campaign_summary.hpp"

namespace cograsp::campaign {
namespace {

const char* const kOutcomes[] = {"held",
                                 "in_band",
                                 "fault",
                                 "final_mode",
                                 "r1_fN_min",
                                 "r1_fN_max",
                                 "r2_fN_min",
                                 "r2_fN_max",
                                 "fN_out_of_band_s",
                                 "slip_max_m",
                                 "object_pose_error_max_m"};

std::string cell(double x) {
  return std::isnan(x) ? "" : io::shortest_text(x);
}

std::string text_cell(std::string s) {  // a fault's words, without the CSV's separators
  std::replace(s.begin(), s.end(), ',', ';');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string runs_csv(const Campaign& c, const std::vector<std::string>& parameters) {
  std::string csv = "run,error_seed,noise_seed";
  for (const std::string& p : parameters) csv.append(",").append(p);
  for (const char* o : kOutcomes) csv.append(",").append(o);
  csv.append("\n");
  for (const RunRow& r : c.rows) {
    csv.append(std::to_string(r.draw.run)).append(",").append(std::to_string(r.draw.error_seed));
    csv.append(",").append(std::to_string(r.draw.noise_seed));
    for (double v : r.draw.values) csv.append(",").append(cell(v));
    csv.append(r.held ? ",1" : ",0").append(r.in_band ? ",1," : ",0,").append(text_cell(r.fault));
    csv.append(",").append(text_cell(r.final_mode));
    for (double v :
         {r.fN_min[0], r.fN_max[0], r.fN_min[1], r.fN_max[1], r.out_of_band_s, r.slip_max_m, r.object_pose_error_max_m})
      csv.append(",").append(cell(v));
    csv.append("\n");
  }
  return csv;
}

std::string envelope_csv(const Envelope& e) {
  std::string csv = "t,r1_fN_min,r1_fN_max,r2_fN_min,r2_fN_max\n";
  for (std::size_t k = 0; k < e.bins.size(); ++k) {
    csv.append(io::shortest_text(static_cast<double>(k) * kEnvelopeBin_s));
    for (double v : e.bins[k]) csv.append(",").append(cell(v));
    csv.append("\n");
  }
  return csv;
}

// The rows of a CSV file after its header, each with `columns` cells; header checked by `expect`.
std::vector<std::vector<std::string>> csv_rows(const std::string& file, std::vector<std::string>& header) {
  std::istringstream in(io::read_text(file));
  std::string line;
  if (!std::getline(in, line)) throw io::input_error(file, 1, "", "is empty");
  header = split(line);
  std::vector<std::vector<std::string>> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    rows.push_back(split(line));
    if (rows.back().size() != header.size())
      throw io::input_error(
          file, n, "", std::to_string(rows.back().size()) + " cells, the header has " + std::to_string(header.size()));
  }
  return rows;
}

double number(const std::string& file, int line, const std::string& column, const std::string& text) {
  if (text.empty()) return NAN;
  io::ParsedNumber x;
  if (!io::parse_number(text, x)) throw io::input_error(file, line, column, "'" + text + "' is not a number");
  return x.value;
}

std::uint64_t integer(const std::string& file, int line, const std::string& column, const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw io::input_error(file, line, column, "'" + text + "' is not a whole number");
  return std::stoull(text);
}

RunRow parse_row(const std::string& file, int line, const std::vector<std::string>& h,
                 const std::vector<std::string>& cells, std::size_t parameters) {
  RunRow r;
  r.draw.run = integer(file, line, h[0], cells[0]);
  r.draw.error_seed = integer(file, line, h[1], cells[1]);
  r.draw.noise_seed = integer(file, line, h[2], cells[2]);
  std::size_t k = 3;
  for (std::size_t p = 0; p < parameters; ++p, ++k) r.draw.values.push_back(number(file, line, h[k], cells[k]));
  r.held = cells[k++] == "1";
  r.in_band = cells[k++] == "1";
  r.fault = cells[k++];
  r.final_mode = cells[k++];
  double* out[] = {&r.fN_min[0],
                   &r.fN_max[0],
                   &r.fN_min[1],
                   &r.fN_max[1],
                   &r.out_of_band_s,
                   &r.slip_max_m,
                   &r.object_pose_error_max_m};
  for (double* o : out) *o = number(file, line, h[k], cells[k]), ++k;
  return r;
}

}  // namespace

void write_campaign(const std::string& dir, const Campaign& c) {
  std::error_code e;
  std::filesystem::create_directories(dir, e);  // a failure shows as the first file that cannot be written
  std::string timing = "run,wall_s,realtime_factor\n";
  for (const auto& t : c.timing)
    timing.append(std::to_string(static_cast<std::uint64_t>(t[0])))
        .append(",")
        .append(cell(t[1]))
        .append(",")
        .append(cell(t[2]))
        .append("\n");
  io::write_files_atomically({{dir + "/campaign.json", c.identity.dump(2) + "\n"},
                              {dir + "/runs.csv", runs_csv(c, c.uncertainties.columns())},
                              {dir + "/envelope.csv", envelope_csv(c.envelope)},
                              {dir + "/timing.csv", timing},
                              {dir + "/summary.json", campaign_summary(c).dump(2) + "\n"}});
}

Campaign read_campaign(const std::string& dir) {
  Campaign c;
  const std::string id_file = dir + "/campaign.json";
  try {
    c.identity = nlohmann::json::parse(io::read_text(id_file));
  } catch (const nlohmann::json::exception& e) {
    throw io::input_error(id_file, 0, "", std::string("is not JSON: ") + e.what());
  }
  std::vector<std::string> h;
  const std::string runs = dir + "/runs.csv";
  const auto rows = csv_rows(runs, h);
  const std::size_t fixed = 3 + std::size(kOutcomes);
  if (h.size() < fixed || h[0] != "run" || h[h.size() - std::size(kOutcomes)] != "held")
    throw io::input_error(runs, 1, "", "is not the runs.csv of cograsp sweep");
  const std::size_t parameters = h.size() - fixed;
  for (std::size_t p = 0; p < parameters; ++p) c.uncertainties.quantities.push_back({h[3 + p], {}});
  for (std::size_t i = 0; i < rows.size(); ++i)
    c.rows.push_back(parse_row(runs, static_cast<int>(i) + 2, h, rows[i], parameters));
  const std::string env = dir + "/envelope.csv";
  const auto bins = csv_rows(env, h);
  for (std::size_t i = 0; i < bins.size(); ++i) {
    std::array<double, 4> b{};
    for (int k = 0; k < 4; ++k) b[k] = number(env, static_cast<int>(i) + 2, h[k + 1], bins[i][k + 1]);
    c.envelope.bins.push_back(b);
  }
  const std::string timing = dir + "/timing.csv";
  for (const auto& t : csv_rows(timing, h))
    c.timing.push_back({number(timing, 0, "run", t[0]), number(timing, 0, "wall_s", t[1]),
                        number(timing, 0, "realtime_factor", t[2])});
  return c;
}

Campaign merge_campaigns(const std::vector<std::string>& dirs, const std::vector<Campaign>& shards) {
  Campaign m;
  m.identity = shards.at(0).identity;
  m.uncertainties = shards[0].uncertainties;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    if (shards[s].identity != m.identity)
      throw io::input_error(dirs[s] + "/campaign.json", 0, "",
                            "is another campaign than " + dirs[0] + "'s (scenario, plan, seed, runs or uncertainties)");
    m.rows.insert(m.rows.end(), shards[s].rows.begin(), shards[s].rows.end());
    m.timing.insert(m.timing.end(), shards[s].timing.begin(), shards[s].timing.end());
    m.envelope.add(shards[s].envelope);
  }
  std::sort(m.rows.begin(), m.rows.end(), [](const RunRow& a, const RunRow& b) { return a.draw.run < b.draw.run; });
  std::sort(m.timing.begin(), m.timing.end());
  const auto runs = m.identity.at("runs").get<std::uint64_t>();
  for (std::size_t i = 1; i < m.rows.size(); ++i)
    if (m.rows[i].draw.run == m.rows[i - 1].draw.run)
      throw io::InputError("sweep merge: run " + std::to_string(m.rows[i].draw.run) + " is in two shards");
  for (std::uint64_t i = 0; i < m.rows.size(); ++i)
    if (m.rows[i].draw.run != i) throw io::InputError("sweep merge: run " + std::to_string(i) + " is in no shard");
  if (m.rows.size() != runs)
    throw io::InputError("sweep merge: " + std::to_string(m.rows.size()) + " of the campaign's " +
                         std::to_string(runs) + " runs (a shard is missing)");
  return m;
}

}  // namespace cograsp::campaign
