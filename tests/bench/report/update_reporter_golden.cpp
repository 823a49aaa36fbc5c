// Rewrites tests/bench/report/golden/report/ from the reporter test's fixture (reporter_fixture.hpp):
// the deliberate, separate step when a change of the report is intended. Run it through
//   cmake --build --preset release --target update-golden
// and review the diff by eye before committing. The test itself only ever compares.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/report/reporter.hpp"
#include "reporter_fixture.hpp"

int main() {
  namespace fs = std::filesystem;
  using namespace smoothbench;
  const fs::path scratch = fs::temp_directory_path() / "smoothbench-update-golden";
  fs::remove_all(scratch);
  if (auto status = writeReport(testing::testResults(), testing::testTables(), scratch); !status) {
    std::fprintf(stderr, "update_reporter_golden: %s\n", status.error().c_str());
    return 1;
  }
  fs::create_directories(testing::kGoldenDir);
  for (const auto& name : testing::kGoldenFiles) {
    std::ifstream in(scratch / name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::ofstream(testing::kGoldenDir / name, std::ios::binary) << text.str();
    std::printf("wrote %s\n", (testing::kGoldenDir / name).string().c_str());
  }
  fs::remove_all(scratch);
  return 0;
}
