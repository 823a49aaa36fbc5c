// libFuzzer target: the results.json reader used by compare, merge and report (bench/results)
// on arbitrary text. A set it accepts is written again by the matching writer and must be read
// back: the writer never produces what its own reader refuses.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "bench/results/results_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto results = smoothbench::parseResultsJson(text, "fuzz/results.json");
  if (results) {
    const std::string again = smoothbench::formatResultsJson(*results);
    const auto reread = smoothbench::parseResultsJson(again, "fuzz/rewritten.json");
    if (!reread) {
      std::fprintf(stderr, "fuzz finding: results.json written from an accepted set is refused: %s\n", reread.error().c_str());
      std::abort();
    }
  } else if (results.error().empty()) {
    std::fprintf(stderr, "fuzz finding: a refusal without a message\n");
    std::abort();
  }
  return 0;
}
