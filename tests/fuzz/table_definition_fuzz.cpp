// libFuzzer target: the table-definition loader (bench/tables) on arbitrary text, and the
// validation of an accepted definition against the built-in solvers and a fixed scenario list.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/tables/table_definition.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto table = smoothbench::parseTableDefinition(text, "fuzz.json");
  if (!table) {
    if (table.error().empty()) {
      std::fprintf(stderr, "fuzz finding: a refusal without a message\n");
      std::abort();
    }
    return 0;
  }
  static const std::vector<std::string> scenario_names{"paper-table1", "paper-table3",
                                                       "paper-fig9", "random-2d-0001"};
  const smoothbench::Status valid =
      smoothbench::validateTableDefinition(*table, smoothbench::builtinSolvers(), scenario_names);
  if (!valid && valid.error().empty()) {
    std::fprintf(stderr, "fuzz finding: a refusal without a message\n");
    std::abort();
  }
  return 0;
}
