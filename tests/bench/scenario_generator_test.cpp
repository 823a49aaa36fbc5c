// Generated families: same seed ⇒ byte-identical files, every scenario loads and validates with the
// scenario loader, values lie in the documented ranges, unknown families list the known ones.
#include "bench/scenario/scenario_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "bench/io/atomic_write.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioGenerator, SameSeedGivesIdenticalFiles) {
  const testing::ScopedTempDir temp("generator");
  const fs::path& dir = temp.path();
  const auto first = writeScenarioFamily("random-2d", 20, 7, dir / "first");
  const auto second = writeScenarioFamily("random-2d", 20, 7, dir / "second");
  const auto other = writeScenarioFamily("random-2d", 20, 8, dir / "other");
  ASSERT_TRUE(first.ok() && second.ok() && other.ok());
  ASSERT_EQ(first->size(), 20u);
  int differing = 0;
  for (std::size_t i = 0; i < first->size(); ++i) {
    EXPECT_EQ((*first)[i].filename(), (*second)[i].filename());
    EXPECT_EQ(*readWholeFile((*first)[i]), *readWholeFile((*second)[i]));
    if (*readWholeFile((*first)[i]) != *readWholeFile((*other)[i])) ++differing;
  }
  EXPECT_EQ(differing, 20);  // another seed gives other scenarios
  EXPECT_EQ((*first)[7].filename(), "random-2d-s7-0007.json");
  fs::remove_all(dir);
}

TEST(ScenarioGenerator, ScenarioDoesNotDependOnCount) {
  const auto alone = generateScenario("random-3d", 99, 5);
  ASSERT_TRUE(alone.ok());
  const testing::ScopedTempDir temp("generator-count");
  const fs::path dir = temp / "out";
  const auto files = writeScenarioFamily("random-3d", 6, 99, dir);
  ASSERT_TRUE(files.ok());
  EXPECT_EQ(*readWholeFile(files->back()), alone->json_text);
  fs::remove_all(dir);
}

TEST(ScenarioGenerator, ScenariosLoadAndLieInTheDocumentedRanges) {
  std::set<int> degrees;
  for (const std::string family : {"random-2d", "random-3d"}) {
    const int dim = family == "random-3d" ? 3 : 2;
    for (int i = 0; i < 200; ++i) {
      const auto scenario = generateScenario(family, 12345, i);
      ASSERT_TRUE(scenario.ok());
      const auto problem = parseScenario(scenario->json_text, scenario->name);
      ASSERT_TRUE(problem.ok()) << problem.error() << "\n" << scenario->json_text;
      EXPECT_EQ(problem->name, scenario->name);
      EXPECT_EQ(problem->dim, dim);
      EXPECT_GE(problem->degree, 5);
      EXPECT_LE(problem->degree, 10);
      degrees.insert(problem->degree);
      EXPECT_GE((problem->goal.position - problem->start.position).norm(), 2.0 - 1e-9);
      for (const auto* pose : {&problem->start, &problem->goal}) {
        EXPECT_GE(pose->position.minCoeff(), 0.0);
        EXPECT_LE(pose->position.head(2).maxCoeff(), 10.0);
        if (dim == 3) {
          EXPECT_LE(pose->position.z(), 3.0);
          EXPECT_LE(std::abs(pose->pitch_deg), 20.0);
        }
        EXPECT_GE(pose->yaw_deg, -180.0);
        EXPECT_LE(pose->yaw_deg, 180.0);
      }
      EXPECT_EQ(problem->weights, kGeneratedWeights);
    }
  }
  EXPECT_EQ(degrees, (std::set<int>{5, 6, 7, 8, 9, 10}));
}

TEST(ScenarioGenerator, UnknownFamilyListsTheFamilies) {
  const auto result = generateScenario("random-4d", 1, 0);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().find("'random-4d'"), std::string::npos);
  EXPECT_NE(result.error().find("random-2d, random-3d"), std::string::npos);
  EXPECT_FALSE(writeScenarioFamily("random-2d", 0, 1, "/tmp/unused").ok());
}

}  // namespace
}  // namespace smoothbench
