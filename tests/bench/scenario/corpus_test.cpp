// The corpus: bad files are reported by name and skipped, duplicate names are refused, the
// version is a SHA-256 of names and contents (checked against an independent sha256Hex of the
// documented encoding) and changes whenever a file changes.
#include "bench/scenario/corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench/io/sha256.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

std::string scenarioText(const std::string& name, double goal_x = 4.0) {
  return "{\"name\": \"" + name +
         "\", \"degree\": 6, \"start\": {\"position\": [0, 0], \"yaw_deg\": 0}, "
         "\"goal\": {\"position\": [" +
         std::to_string(goal_x) + ", 1], \"yaw_deg\": 30}}\n";
}

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

class CorpusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_ = std::make_unique<testing::ScopedTempDir>("corpus");
    dir_ = temp_->path();
    fs::remove_all(dir_);
    writeText(dir_ / "b.json", scenarioText("beta"));
    writeText(dir_ / "a.json", scenarioText("alpha"));
    writeText(dir_ / "sub" / "c.json", scenarioText("gamma"));
    writeText(dir_ / "notes.txt", "not a scenario");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<testing::ScopedTempDir> temp_;
  fs::path dir_;
};

TEST_F(CorpusTest, LoadsDirectoriesRecursivelySortedByScenarioName) {
  const Corpus corpus = loadCorpus({dir_});
  EXPECT_TRUE(corpus.bad_files.empty());
  ASSERT_EQ(corpus.scenarios.size(), 3u);
  EXPECT_EQ(corpus.scenarios[0].name, "alpha");
  EXPECT_EQ(corpus.scenarios[1].name, "beta");
  EXPECT_EQ(corpus.scenarios[2].name, "gamma");
  EXPECT_EQ(corpus.version.rfind("sha256:", 0), 0u);
  EXPECT_EQ(corpus.version.size(), 7u + 16u);
}

TEST_F(CorpusTest, CollectsJsonFilesRecursivelySortedByRelativeName) {
  fs::create_directories(dir_ / "dir.json");     // a directory, not a file
  writeText(dir_ / ".hidden" / "d.json", "{}");  // hidden folders are skipped
  writeText(dir_ / "sub" / "deeper" / "e.json", "{}");
  std::vector<std::string> bad;
  const auto files = collectCorpusFiles({dir_, dir_ / "absent"}, bad);
  std::vector<std::string> names;
  for (const auto& file : files) names.push_back(file.relative_name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"a.json", "b.json", "sub/c.json", "sub/deeper/e.json"}));
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("absent: no such file or directory"), std::string::npos) << bad[0];
}

TEST_F(CorpusTest, VersionIsSha256OfTheDocumentedEncoding) {
  const std::string a = scenarioText("alpha"), b = scenarioText("beta"), c = scenarioText("gamma");
  std::string encoded;
  for (const auto& [name, content] :
       {std::pair{std::string("a.json"), a}, {"b.json", b}, {"sub/c.json", c}}) {
    encoded += name + std::string(1, '\0') + std::to_string(content.size()) + std::string(1, '\0') +
               content;
  }
  EXPECT_EQ(loadCorpus({dir_}).version, "sha256:" + sha256Hex(encoded).substr(0, 16));
}

TEST_F(CorpusTest, BadFileIsReportedByNameAndSkipped) {
  const std::string good_version = loadCorpus({dir_}).version;
  writeText(dir_ / "broken.json", "{\"name\": \"broken\", \"degree\": ");
  std::string invalid = scenarioText("invalid");
  invalid.replace(invalid.find("\"degree\": 6"), 11, "\"degree\": 2");
  writeText(dir_ / "invalid.json", invalid);
  const Corpus corpus = loadCorpus({dir_, dir_ / "missing.json"});
  ASSERT_EQ(corpus.bad_files.size(), 3u);
  const std::string all =
      corpus.bad_files[0] + "\n" + corpus.bad_files[1] + "\n" + corpus.bad_files[2];
  EXPECT_NE(all.find("broken.json"), std::string::npos) << all;
  EXPECT_NE(all.find("invalid.json"), std::string::npos) << all;
  EXPECT_NE(all.find("degree"), std::string::npos) << all;
  EXPECT_NE(all.find("missing.json: no such file or directory"), std::string::npos) << all;
  EXPECT_EQ(corpus.scenarios.size(), 3u);
  // The version covers the files that loaded only.
  EXPECT_EQ(corpus.version, good_version);
}

// Issue 23 item 4.5: one message per duplicated name, naming every file that holds it.
TEST_F(CorpusTest, DuplicateScenarioNameNamesBothFiles) {
  writeText(dir_ / "z.json", scenarioText("alpha", 5.0));
  const Corpus corpus = loadCorpus({dir_});
  EXPECT_TRUE(corpus.bad_files.empty());
  ASSERT_EQ(corpus.duplicate_names.size(), 1u);
  const std::string& message = corpus.duplicate_names[0];
  EXPECT_NE(message.find("'alpha'"), std::string::npos) << message;
  EXPECT_NE(message.find((dir_ / "a.json").string()), std::string::npos) << message;
  EXPECT_NE(message.find((dir_ / "z.json").string()), std::string::npos) << message;
  EXPECT_NE(message.find("must be unique"), std::string::npos) << message;
  EXPECT_EQ(corpus.scenarios.size(), 3u);
  writeText(dir_ / "z.json", scenarioText("zeta"));
  EXPECT_TRUE(loadCorpus({dir_}).duplicate_names.empty());
}

TEST_F(CorpusTest, VersionChangesWhenAFileChangesIsAddedOrRenamed) {
  const std::string original = loadCorpus({dir_}).version;
  EXPECT_EQ(loadCorpus({dir_}).version, original);  // stable
  writeText(dir_ / "a.json", scenarioText("alpha", 4.5));
  const std::string edited = loadCorpus({dir_}).version;
  EXPECT_NE(edited, original);
  writeText(dir_ / "a.json", scenarioText("alpha"));
  EXPECT_EQ(loadCorpus({dir_}).version, original);  // back to the same content
  fs::rename(dir_ / "a.json", dir_ / "a2.json");
  EXPECT_NE(loadCorpus({dir_}).version, original);
  fs::rename(dir_ / "a2.json", dir_ / "a.json");
  writeText(dir_ / "d.json", scenarioText("delta"));
  EXPECT_NE(loadCorpus({dir_}).version, original);
}

TEST_F(CorpusTest, FilesGivenDirectlyAreTakenAsGiven) {
  std::vector<std::string> bad;
  const auto files = collectCorpusFiles({dir_ / "notes.txt", dir_ / "b.json"}, bad);
  EXPECT_TRUE(bad.empty());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].relative_name, "b.json");
  EXPECT_EQ(files[1].relative_name, "notes.txt");
}

}  // namespace
}  // namespace smoothbench
