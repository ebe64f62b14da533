// The pieces of a robustness campaign that need no SIL run: run i's draw depends on (seed, i)
// alone and follows its distribution; the sweep block's refusals; the Wilson interval against
// worked values; the summary's correlations and worst runs; the merge's refusals and order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "planner_host/io/input_error.hpp"
#include "sim/campaign/campaign_files.hpp"
#include "sim/campaign/campaign_summary.hpp"
#include "tests/support/scenario_edit.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::campaign {
namespace {

const scenario::Scenario& moderate() {
  static const scenario::Scenario s = scenario::load_scenario(test::source_path("examples/paper_moderate.yaml"));
  return s;
}

// paper_moderate.yaml with `block` as its sweep section.
io::YamlNode with_sweep(const std::string& block) {
  const std::string file = test::scratch_path("cograsp_sweep_block.yaml").string();
  std::ofstream(file) << test::source_text("examples/paper_moderate.yaml") << "\nsweep:\n" << block;
  return io::YamlNode::load_file(file);
}

TEST(RunRandom, ASeedAndARunGiveOneSequenceAndNeighboursOthers) {
  RunRandom a(7, 3), b(7, 3), c(7, 4), d(8, 3);
  for (int k = 0; k < 100; ++k) {
    const std::uint64_t x = a.bits();
    EXPECT_EQ(x, b.bits());
    EXPECT_NE(x, c.bits());
    EXPECT_NE(x, d.bits());
  }
}

TEST(RunRandom, UniformAndNormalDrawsHaveTheirMoments) {
  RunRandom r(1, 0);
  const int n = 200000;
  double su = 0, sn = 0, snn = 0, lo = 1, hi = 0;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform01(), x = r.normal();
    su += u, sn += x, snn += x * x, lo = std::min(lo, u), hi = std::max(hi, u);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(su / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sn / n, 0.0, 4 / std::sqrt(n));
  EXPECT_NEAR(snn / n, 1.0, 4 * std::sqrt(2.0 / n));
}

TEST(Uncertainties, RunIDrawsTheSameValuesWhicheverRunsCameBefore) {
  const Uncertainties u = read_uncertainties(with_sweep("  friction_coefficient: 0.4\n"), moderate());
  const RunDraw alone = draw_run(u, 11, 5);
  for (std::uint64_t i = 0; i < 5; ++i) (void)draw_run(u, 11, i);
  EXPECT_EQ(draw_run(u, 11, 5).values, alone.values);
  EXPECT_EQ(draw_run(u, 11, 5).error_seed, alone.error_seed);
  EXPECT_NE(draw_run(u, 12, 5).values, alone.values);
  ASSERT_EQ(alone.values.size(), u.columns().size());
  EXPECT_EQ(alone.values[1], 0.4);  // a fixed value is that value
  const sim::SilOptions o = sil_options(u, alone);
  EXPECT_EQ(*o.friction_coefficient, 0.4);
  EXPECT_EQ(o.geometric_error_m, alone.values[0]);
  EXPECT_EQ(o.torque_scale_error[1][5], alone.values[9 + 11]);  // robot 2, joint 6
}

TEST(Uncertainties, TheCentreOfMassAndLostFramesAreOffUnlessTheBlockDrawsThem) {
  const Uncertainties none = read_uncertainties(with_sweep("  ft_bias_N: 0\n"), moderate());
  const sim::SilOptions o0 = sil_options(none, draw_run(none, 1, 0));
  EXPECT_EQ(o0.com_offset_m.x, 0.0);
  EXPECT_EQ(o0.lost_frame_every, 0u);
  const Uncertainties on = read_uncertainties(
      with_sweep("  com_offset_m: {uniform: [0.001, 0.002]}\n  lost_frame_every_cycles: 99.6\n"), moderate());
  const RunDraw d = draw_run(on, 1, 0);
  const sim::SilOptions o = sil_options(on, d);
  EXPECT_GE(o.com_offset_m.x, 0.001);
  EXPECT_LE(o.com_offset_m.z, 0.002);
  EXPECT_NE(o.com_offset_m.x, o.com_offset_m.y);  // one draw per axis
  EXPECT_EQ(o.lost_frame_every, 100u);            // a whole number of cycles
  const std::vector<std::string> c = on.columns();
  EXPECT_NE(std::find(c.begin(), c.end(), "com_offset_m_z"), c.end());
  EXPECT_EQ(c.size(), d.values.size());
}

TEST(Uncertainties, DrawsFollowTheirDistributionAndStopAtThePhysicalBound) {
  const Uncertainties u = read_uncertainties(with_sweep("  geometric_error_m: {uniform: [0.001, 0.003]}\n"
                                                        "  friction_coefficient: {normal: [0.05, 0.1]}\n"),
                                             moderate());
  double mean = 0, lowest = 1;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const RunDraw d = draw_run(u, 3, static_cast<std::uint64_t>(i));
    EXPECT_GE(d.values[0], 0.001);
    EXPECT_LE(d.values[0], 0.003);
    mean += d.values[0] / n;
    lowest = std::min(lowest, d.values[1]);
  }
  EXPECT_NEAR(mean, 0.002, 4 * 0.002 / std::sqrt(12.0 * n));
  EXPECT_EQ(lowest, 0.0);  // a friction coefficient below 0 is drawn as 0
}

TEST(Uncertainties, ABadSweepBlockIsRefusedNamingTheKey) {
  EXPECT_NO_THROW(read_uncertainties(with_sweep("  ft_bias_N: {uniform: [-1, 1]}\n"), moderate()));
  const std::pair<const char*, const char*> bad[] = {
      {"  frictoin: 0.4\n", "frictoin"},
      {"  friction_coefficient: {lognormal: [0, 1]}\n", "lognormal"},
      {"  friction_coefficient: {normal: [0.5, -0.1]}\n", "a standard deviation must be >= 0"},
      {"  geometric_error_m: {uniform: [0.003, 0.001]}\n", "lo <= hi"},
      {"  object_mass_kg: -1\n", "must be >= "},
      {"  geometric_error_m: {uniform: [-0.001, 0.001]}\n", "must be >= 0 (its physical bound)"},
  };
  for (const auto& [block, message] : bad) {
    try {
      (void)read_uncertainties(with_sweep(block), moderate());
      ADD_FAILURE() << "taken: " << block;
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cograsp_sweep_block.yaml:"), std::string::npos) << e.what();
    }
  }
}

TEST(WilsonInterval, MatchesWorkedValues) {
  const auto [a0, b0] = wilson_interval(0, 10);
  EXPECT_EQ(a0, 0.0);
  EXPECT_NEAR(b0, 0.277533, 1e-6);
  const auto [a5, b5] = wilson_interval(5, 10);
  EXPECT_NEAR(a5, 0.236593, 1e-6);
  EXPECT_NEAR(b5, 0.763407, 1e-6);
  const auto [a, b] = wilson_interval(990, 1000);
  EXPECT_NEAR(a, 0.981691, 1e-6);  // (p + z²/2n ± z √(p(1-p)/n + z²/4n²)) / (1 + z²/n) by hand
  EXPECT_NEAR(b, 0.994559, 1e-6);
}

// Rows whose first quantity decides failure: it correlates with failure fully, the others do not.
Campaign synthetic(std::uint64_t runs, std::uint64_t seed) {
  Campaign c;
  c.identity = {{"runs", runs}, {"seed", seed}};
  c.uncertainties.quantities = {{"decides", {}}, {"constant", {}}};
  for (std::uint64_t i = 0; i < runs; ++i) {
    RunRow r;
    r.draw.run = i;
    r.draw.values = {static_cast<double>(i % 2), 1.0};
    r.held = i % 2 == 0;
    r.fault = r.held ? "none" : "slip";
    r.fN_min = {90.0 - static_cast<double>(i), 95};
    r.fN_max = {110, 100};
    c.rows.push_back(r);
  }
  return c;
}

TEST(CampaignSummary, NamesWhatTheFailuresGoWithAndTheWorstRun) {
  const nlohmann::json s = campaign_summary(synthetic(10, 1));
  EXPECT_EQ(s["held"]["count"], 5);
  EXPECT_EQ(s["failures_correlate_with"][0]["parameter"], "decides");
  EXPECT_NEAR(s["failures_correlate_with"][0]["correlation"].get<double>(), 1.0, 1e-12);
  EXPECT_TRUE(s["failures_correlate_with"][1]["correlation"].is_null());  // it does not vary
  EXPECT_EQ(s["worst"]["fN_min_N"]["run"], 9);
  EXPECT_EQ(s["not_held_by_reason"]["slip ()"], 5);
}

TEST(CampaignMerge, JoinsShardsInOrderAndRefusesOthers) {
  Campaign all = synthetic(6, 1), odd = all, even = all;
  odd.rows.clear(), even.rows.clear();
  for (const RunRow& r : all.rows) (r.draw.run % 2 ? odd : even).rows.push_back(r);
  const Campaign m = merge_campaigns({"odd", "even"}, {odd, even});
  ASSERT_EQ(m.rows.size(), 6u);
  for (std::uint64_t i = 0; i < 6; ++i) EXPECT_EQ(m.rows[i].draw.run, i);
  EXPECT_EQ(campaign_summary(m).dump(), campaign_summary(all).dump());
  const auto refused = [](const std::vector<Campaign>& shards, const std::string& message) {
    try {
      (void)merge_campaigns({"a", "b"}, shards);
      ADD_FAILURE() << "merged: " << message;
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused({odd, synthetic(6, 2)}, "b/campaign.json: is another campaign");
  refused({odd, odd}, "is in two shards");
  refused({odd, Campaign{odd.identity, {}, {}, {}, {}}}, "is in no shard");
}

}  // namespace
}  // namespace cograsp::campaign
