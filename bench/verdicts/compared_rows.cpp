#include "bench/verdicts/compared_rows.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace smoothbench {

std::string configurationLabel(const Configuration& configuration) {
  return configuration.params.empty() ? configuration.solver
                                      : configuration.solver + " " + configuration.params;
}

std::string instanceLabel(const ProblemInstance& instance) {
  return instance.trial ? instance.scenario + " trial " + std::to_string(*instance.trial)
                        : instance.scenario;
}

std::set<std::string> derivedSettingLabels(const std::vector<TableDefinition>& tables) {
  std::set<std::string> labels;
  for (const auto& table : tables) {
    for (const auto& row : table.rows) {
      if (!row.derived.empty() || !row.series.empty()) labels.insert(table.id + ":" + row.label);
    }
  }
  return labels;
}

std::optional<std::size_t> ComparedRows::indexOf(const Configuration& configuration) const {
  const auto it = std::find(configurations.begin(), configurations.end(), configuration);
  if (it == configurations.end()) return std::nullopt;
  return static_cast<std::size_t>(it - configurations.begin());
}

ComparedRows comparedRows(const std::vector<ResultRow>& rows,
                          const std::set<std::string>& derived_settings) {
  ComparedRows out;
  std::map<ProblemInstance, std::vector<const ResultRow*>> by_instance;
  for (const auto& row : rows) {
    if (derived_settings.count(row.setting) != 0) {
      ++out.derived_rows_left_out;
      continue;
    }
    const Configuration configuration{row.solver, row.params};
    std::size_t c = out.configurations.size();
    if (const auto found = out.indexOf(configuration)) {
      c = *found;
    } else {
      out.configurations.push_back(configuration);
    }
    auto& slots = by_instance[ProblemInstance{row.scenario, row.trial}];
    if (slots.size() <= c) slots.resize(c + 1, nullptr);
    if (slots[c] == nullptr) slots[c] = &row;
  }
  for (auto& [instance, slots] : by_instance) {
    slots.resize(out.configurations.size(), nullptr);
    out.instances.push_back(instance);
    out.rows.push_back(std::move(slots));
  }
  return out;
}

std::vector<std::size_t> mainConfigurations(const ComparedRows& compared) {
  const std::size_t count = compared.configurations.size();
  std::vector<std::size_t> ran(count, 0);
  for (const auto& slots : compared.rows) {
    for (std::size_t c = 0; c < count; ++c) {
      if (slots[c] && slots[c]->status != "unsupported") ++ran[c];
    }
  }
  std::vector<std::size_t> main;
  for (std::size_t c = 0; c < count; ++c) {
    if (4 * ran[c] >= compared.instances.size() && ran[c] > 0) main.push_back(c);
  }
  if (main.size() >= 2 || count < 2) return main;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ran[a] > ran[b]; });
  order.resize(2);
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace smoothbench
