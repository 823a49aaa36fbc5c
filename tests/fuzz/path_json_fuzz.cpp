// libFuzzer target: the path JSON reader (bench/io) on arbitrary text. An accepted path is written
// again (pathToJson) and must be read back.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "bench/io/json_output.hpp"
#include "bench/io/path_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto path = smoothbench::parsePathJson(text);
  if (path) {
    const std::string again = smoothbench::dumpCompact(smoothbench::pathToJson(*path));
    const auto reread = smoothbench::parsePathJson(again);
    if (!reread) {
      std::fprintf(stderr, "fuzz finding: a path written from an accepted one is refused: %s\n",
                   reread.error().c_str());
      std::abort();
    }
  }
  return 0;
}
