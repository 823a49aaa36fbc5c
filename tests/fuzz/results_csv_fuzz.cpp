// libFuzzer target: the results.csv reader used by compare, merge and report (bench/results)
// on arbitrary text. A set it accepts is written again by the matching writer and must be read
// back: the writer never produces what its own reader refuses.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "bench/results/results_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto results = smoothbench::parseResultsCsv(text, "fuzz/results.csv");
  if (results) {
    const std::string again = smoothbench::formatResultsCsv(results->rows);
    const auto reread = smoothbench::parseResultsCsv(again, "fuzz/rewritten.csv");
    if (!reread) {
      std::fprintf(stderr, "fuzz finding: results.csv written from accepted rows is refused: %s\n", reread.error().c_str());
      std::abort();
    }
  } else if (results.error().empty()) {
    std::fprintf(stderr, "fuzz finding: a refusal without a message\n");
    std::abort();
  }
  return 0;
}
