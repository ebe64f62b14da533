// A campaign's directory: campaign.json (its identity), runs.csv (one row per run: seeds, every
// drawn value, the verdict and what the run measured), envelope.csv (f_N's range over all runs in
// time), summary.json (campaign_summary.hpp), timing.csv (wall time and realtime factor per run: the
// one file that differs from one machine to the next), sweep.png. Read back for merging shards.
#pragma once

#include <string>
#include <vector>

#include "sim/campaign/campaign.hpp"

namespace cograsp::campaign {

// Every file but the plot, atomically (all or none replaced), the directory made if need be.
void write_campaign(const std::string& dir, const Campaign& c);

// campaign.json, runs.csv, envelope.csv and timing.csv of `dir`; throws io::InputError naming the
// file, line and column.
Campaign read_campaign(const std::string& dir);

// The shards of one campaign as one: every run once, in order, the envelopes joined. Throws
// io::InputError naming the directory whose campaign differs, a run twice or the runs missing.
Campaign merge_campaigns(const std::vector<std::string>& dirs, const std::vector<Campaign>& shards);

}  // namespace cograsp::campaign
