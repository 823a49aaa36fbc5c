// A new user's corpus through the smoothbench binary (issue 10): two scenario files of one's own
// give a report with their numbers and figures and none of the paper's tables; a mistyped
// --corpus leaves an existing output directory untouched; a new run replaces exactly the files the
// last one wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "bench/io/atomic_write.hpp"
#include "bench/io/output_directory.hpp"
#include "bench/results/results_io.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

class UserCorpusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_ = std::make_unique<testing::ScopedTempDir>("user-corpus");
    dir_ = temp_->path();
    // Straight flights along +x: every solver's answer is the segment, 10 m long, κ = 0.
    write("my-scenarios/level.json",
          R"({"name": "my-level", "degree": 6, "start": {"position": [0, 0], "yaw_deg": 0},
              "goal": {"position": [10, 0], "yaw_deg": 0}})");
    write("my-scenarios/climb.json",
          R"({"name": "my-climb", "degree": 6,
              "start": {"position": [0, 0, 0], "yaw_deg": 0, "pitch_deg": 0},
              "goal": {"position": [10, 0, 0], "yaw_deg": 0, "pitch_deg": 0}})");
  }
  void TearDown() override { temp_.reset(); }

  void write(const std::string& relative, const std::string& text) {
    ASSERT_TRUE(writeFileAtomically(dir_ / relative, text).ok());
  }
  std::string read(const fs::path& file) {
    auto text = readWholeFile(file);
    return text ? *text : std::string();
  }
  // Exit code of `smoothbench <arguments>`; stdout and stderr go to out.txt.
  int smoothbench(const std::string& arguments) {
    const std::string command = std::string(SMOOTHBENCH_CLI) + " " + arguments + " > " +
                                (dir_ / "out.txt").string() + " 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
  }
  std::string output() { return read(dir_ / "out.txt"); }
  // Every regular file under `root` with its content.
  std::map<std::string, std::string> files(const fs::path& root) {
    std::map<std::string, std::string> out;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.is_regular_file()) out[fs::relative(entry.path(), root).string()] = read(entry);
    }
    return out;
  }

  std::unique_ptr<testing::ScopedTempDir> temp_;
  fs::path dir_;
};

const std::string kQuick = " --solvers composite,dubins --repetitions 0";

TEST_F(UserCorpusTest, TwoScenariosGiveTheirNumbersAndFiguresAndNoPaperTables) {
  write("my-scenarios/typo.json", R"({"name": "my-typo", "degree": 6, "strat": {}})");
  const fs::path out = dir_ / "out";
  // The default table definitions are loaded, but none of their scenarios is in this corpus.
  EXPECT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick + " --out " +
                        out.string()),
            1)  // the skipped file makes the exit code non-zero, after everything is written
      << output();
  const std::string md = read(out / "report.md");
  ASSERT_FALSE(md.empty()) << output();

  // Index and sections of both scenarios.
  EXPECT_NE(md.find("  - [my-climb](#scenario-my-climb): 3D, degree 6, 2 of 2 rows feasible"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("  - [my-level](#scenario-my-level): 2D, degree 6, 2 of 2 rows feasible"),
            std::string::npos);
  EXPECT_NE(md.find("### `my-level`"), std::string::npos);
  // Their numbers: a straight path of 10 m (feasible, length, κmax, discrete κmax — the Dubins
  // path is one line: a polyline —, ∫κ²ds, jumps, then the pose errors).
  EXPECT_NE(md.find("| composite | scenario[0] | w1=0;w2=1 | ok | yes | 10 | 0 | — | 0 | 0 | "),
            std::string::npos)
      << md;
  // (3D: the Dubins airplane leaves the end pitch free, so its row is marked †.)
  EXPECT_NE(
      md.find("| dubins | scenario[0] | end_pitch=path;max_climb_deg=15;radius=1 | ok † | yes "
              "| 10 | 0 | 0 | 0 | "),
      std::string::npos)
      << md;
  // The numbers in the report are results.csv's, to 4 digits.
  const auto results = readResultSet(out);
  ASSERT_TRUE(results.ok()) << results.error();
  ASSERT_EQ(results->rows.size(), 4u);
  for (const auto& row : results->rows) {
    ASSERT_TRUE(row.metrics.has_value()) << row.solver;
    EXPECT_NEAR(row.metrics->length, 10.0, 1e-12) << row.solver;
  }

  // Figures: paths and curvature of both, the xz projection of the 3D one, linked.
  for (const char* figure :
       {"figures/scenario-my-level-paths.svg", "figures/scenario-my-level-curvature.svg",
        "figures/scenario-my-climb-paths.svg", "figures/scenario-my-climb-paths-xz.svg",
        "figures/scenario-my-climb-curvature.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out / figure)) << figure;
    EXPECT_NE(md.find(std::string("(") + figure + ")"), std::string::npos) << figure;
  }
  EXPECT_NE(read(out / "figures/scenario-my-climb-paths-xz.svg").find("z (m)"), std::string::npos);

  // No paper table, no sweep, one line saying why; no table CSV.
  EXPECT_EQ(md.find("Tables 1–4"), std::string::npos);
  EXPECT_EQ(md.find("## Weight sweep"), std::string::npos);
  EXPECT_NE(md.find("Paper tables and sweeps left out: fig14 (its scenarios paper-fig14-deg7, "
                    "paper-fig14-deg8 not in the results); table1 (its scenario paper-ex4 not in "
                    "the results); "),
            std::string::npos)
      << md;
  EXPECT_FALSE(fs::exists(out / "table1.csv"));
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));

  // The skipped file, in the report and in results.json.
  EXPECT_NE(md.find("Skipped corpus files (1; not in the results):"), std::string::npos);
  EXPECT_NE(md.find("typo.json"), std::string::npos);
  ASSERT_EQ(results->header.skipped_files.size(), 1u);
  EXPECT_NE(results->header.skipped_files[0].find("typo.json"), std::string::npos);
  EXPECT_NE(results->header.skipped_files[0].find("strat"), std::string::npos)
      << results->header.skipped_files[0];

  // The solvers as recorded, with what each minimizes (from their capabilities).
  ASSERT_EQ(results->header.solvers.size(), 2u);
  EXPECT_EQ(results->header.solvers[0].name, "composite");
  EXPECT_EQ(results->header.solvers[1].name, "dubins");
  EXPECT_NE(md.find("- **dubins**: " + results->header.solvers[1].minimizes), std::string::npos);

  // --figures none: the same tables of numbers, no figure.
  const fs::path bare = dir_ / "bare";
  smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick +
              " --figures none --out " + bare.string());
  EXPECT_FALSE(fs::exists(bare / "figures"));
  EXPECT_NE(
      read(bare / "report.md").find("| composite | scenario[0] | w1=0;w2=1 | ok | yes | 10 | "),
      std::string::npos);
  EXPECT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick +
                        " --figures some --out " + bare.string()),
            1);
  EXPECT_NE(output().find("--figures 'some': must be all, tables, none or a number"),
            std::string::npos)
      << output();
}

TEST_F(UserCorpusTest, AMistypedCorpusLeavesTheOutputDirectoryUntouched) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick + " --out " +
                        out.string()),
            0)
      << output();
  const auto before = files(out);
  ASSERT_TRUE(before.count("report.md") && before.count("results.json"));
  EXPECT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarois").string() + kQuick + " --out " +
                        out.string()),
            1);
  EXPECT_NE(output().find("no scenario could be loaded from the corpus; nothing was run or "
                          "written"),
            std::string::npos)
      << output();
  EXPECT_EQ(files(out), before);
  // Nor is a directory created where there was none.
  EXPECT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarois").string() + kQuick + " --out " +
                        (dir_ / "fresh").string()),
            1);
  EXPECT_FALSE(fs::exists(dir_ / "fresh"));
}

TEST_F(UserCorpusTest, ANewRunRemovesExactlyTheFilesTheLastOneWrote) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick + " --out " +
                        out.string()),
            0)
      << output();
  ASSERT_TRUE(fs::exists(out / "figures/scenario-my-level-paths.svg"));
  // Files of the user's own in the same folders.
  write("out/notes.txt", "mine");
  write("out/figures/mine.svg", "<svg/>");
  const auto manifest = readOutputManifest(out);
  EXPECT_NE(std::find(manifest.begin(), manifest.end(), "figures/scenario-my-level-paths.svg"),
            manifest.end());
  EXPECT_EQ(std::find(manifest.begin(), manifest.end(), "notes.txt"), manifest.end());

  // One scenario, no figures: the other scenario's figures and every figure of the last run go.
  fs::remove(dir_ / "my-scenarios/climb.json");
  ASSERT_EQ(smoothbench("run --corpus " + (dir_ / "my-scenarios").string() + kQuick +
                        " --figures none --out " + out.string()),
            0)
      << output();
  const auto after = files(out);
  for (const auto& [name, content] : after) {
    EXPECT_EQ(name.find("scenario-"), std::string::npos) << name << " was left behind";
  }
  EXPECT_EQ(after.at("notes.txt"), "mine");
  EXPECT_EQ(after.at("figures/mine.svg"), "<svg/>");
  EXPECT_TRUE(after.count("report.md") && after.count("results.csv"));
  EXPECT_EQ(read(out / "report.md").find("my-climb"), std::string::npos);
  const auto now_listed = readOutputManifest(out);
  EXPECT_EQ(std::find(now_listed.begin(), now_listed.end(), "figures/scenario-my-level-paths.svg"),
            now_listed.end());

  // `report` rewrites the report files and keeps the run's results files.
  ASSERT_EQ(smoothbench("report --in " + out.string() + " --figures all"), 0) << output();
  EXPECT_TRUE(fs::exists(out / "figures/scenario-my-level-paths.svg"));
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  ASSERT_EQ(smoothbench("report --in " + out.string() + " --figures none"), 0) << output();
  EXPECT_FALSE(fs::exists(out / "figures/scenario-my-level-paths.svg"));
  EXPECT_TRUE(fs::exists(out / "results.json"));
  EXPECT_TRUE(fs::exists(out / "figures/mine.svg"));
}

}  // namespace
}  // namespace smoothbench
