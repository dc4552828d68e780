#pragma once
/// \file
/// The statistics of a campaign's runs (campaign.json, docs/campaign_format.md): pass rates with
/// their 95 % Wilson score intervals, per band, per level of each grid factor, per bin of each
/// distribution and per cell of each pair of grid factors; percentiles of every metric; the
/// worst runs with the command that repeats each.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "uvms/campaign/campaign.hpp"

namespace uvms {

/// The Wilson score interval of k successes in n trials at 95 % (z = 1.959964): [lo, hi]; [0, 1]
/// for n = 0.
std::pair<double, double> wilson_interval(long k, long n);

/// runs.csv read: its columns and its rows by index, each row's fields unquoted.
struct RunsTable {
  std::vector<std::string> columns;
  std::map<long, std::vector<std::string>> rows;
};

/// The bins a distribution factor's runs are counted in for its rates: equal widths over its
/// bounds (in log for a log-uniform), one per 25 runs, at least 1 and at most 10.
int distribution_bins(long runs);

/// campaign.json's text for the rows of `table`, `worst_count` worst runs listed (their indices
/// in `worst`, worst first, if not null). The bands are the base scenario's.
std::string campaign_statistics(const Campaign& campaign, const RunsTable& table, int worst_count,
                                std::vector<long>* worst = nullptr);

}  // namespace uvms
