#include "bench/results/result_merge.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "bench/results/shard.hpp"

namespace smoothbench {

Expected<ResultSet> mergeShards(const std::vector<ResultSet>& shards,
                                const std::string& command_line) {
  if (shards.empty()) return Error{"no shard to merge"};
  const std::string& version = shards.front().header.corpus_version;
  int count = 0;
  std::set<int> indices;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const RunHeader& header = shards[i].header;
    if (header.corpus_version != version) {
      return Error{"shard " + std::to_string(i + 1) + " has corpus_version '" +
                   header.corpus_version + "', the first has '" + version +
                   "': shards must come from the same corpus"};
    }
    if (header.shard.empty()) {
      if (shards.size() > 1) {
        return Error{"input " + std::to_string(i + 1) +
                     " is not a shard (its header has no 'shard'): merge joins the outputs of "
                     "run --shard K/N"};
      }
      continue;
    }
    int k = 0, n = 0;
    if (auto status = parseShard(header.shard, k, n); !status) return Error{status.error()};
    if (count != 0 && n != count) {
      return Error{"shard '" + header.shard + "' is of " + std::to_string(n) +
                   " shards, another of " + std::to_string(count)};
    }
    count = n;
    if (!indices.insert(k).second) return Error{"shard '" + header.shard + "' is given twice"};
  }
  for (int k = 1; k <= count; ++k) {
    if (!indices.count(k)) {
      return Error{"shard " + std::to_string(k) + "/" + std::to_string(count) +
                   " is missing: the merge would not equal the unsharded run"};
    }
  }
  ResultSet merged;
  merged.header = shards.front().header;
  merged.header.shard = "";
  merged.header.command_line = command_line;
  // A problem instance (a scenario, or one trial of a planned scenario) is in one shard only.
  std::map<std::pair<std::string, std::optional<int>>, std::size_t> shard_of_instance;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    for (const auto& row : shards[i].rows) {
      const auto [it, inserted] = shard_of_instance.emplace(std::pair(row.scenario, row.trial), i);
      if (!inserted && it->second != i) {
        const std::string trial = row.trial ? " trial " + std::to_string(*row.trial) : "";
        return Error{"scenario '" + row.scenario + "'" + trial + " is in shard " +
                     shards[it->second].header.shard + " and in shard " + shards[i].header.shard +
                     ": the shards overlap (different corpora or runner versions?)"};
      }
      merged.rows.push_back(row);
    }
  }
  // The unsharded order: instances by scenario name, then trial; rows of an instance as run.
  std::stable_sort(merged.rows.begin(), merged.rows.end(),
                   [](const ResultRow& a, const ResultRow& b) {
                     return std::tie(a.scenario, a.trial) < std::tie(b.scenario, b.trial);
                   });
  return merged;
}

}  // namespace smoothbench
