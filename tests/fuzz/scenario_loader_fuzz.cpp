// libFuzzer target: the scenario loader and validator (bench/scenario) on arbitrary text. A
// scenario it accepts must also pass validateProblem on its own (the loader checks the format's
// rules, then the problem's): an accepted problem that breaks a rule is a finding.
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "bench/scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto problem = smoothbench::parseScenario(text, "fuzz.json");
  if (problem) {
    const smoothbench::Status valid = smoothbench::validateProblem(*problem);
    if (!valid) {
      std::fprintf(stderr, "fuzz finding: loader accepted an invalid problem: %s\n",
                   valid.error().c_str());
      std::abort();
    }
  } else if (problem.error().empty()) {
    std::fprintf(stderr, "fuzz finding: a refusal without a message\n");
    std::abort();
  }
  return 0;
}
