// What a campaign says (summary.json): how often the grasp held and stayed in its force band, with
// 95 % Wilson intervals; the worst run by each measure, with its index and seeds to re-run it; the
// faults; and which drawn quantities the failures go with (their correlation with "did not hold").
// A function of the runs' rows alone, so that merged shards give the single run's bytes.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <utility>

#include "sim/campaign/campaign.hpp"

namespace cograsp::campaign {

// The 95 % Wilson score interval of k successes in n trials.
std::pair<double, double> wilson_interval(std::uint64_t k, std::uint64_t n);

nlohmann::json campaign_summary(const Campaign& c);

}  // namespace cograsp::campaign
