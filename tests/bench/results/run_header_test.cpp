// The run header's git revision: "-dirty" only when a tracked file changed.
#include "bench/run/run_header.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bench/io/atomic_write.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

int shell(const std::string& command) {
  return WEXITSTATUS(std::system((command + " > /dev/null 2>&1").c_str()));
}

TEST(RunHeader, DirtyMeansATrackedFileChangedNotAnUntrackedOne) {
  if (shell("git --version") != 0) GTEST_SKIP() << "git is not installed";
  const testing::ScopedTempDir temp("git-revision");
  const std::string git = "git -C '" + temp.path().string() + "' ";
  ASSERT_EQ(shell(git + "init -q"), 0);
  ASSERT_TRUE(writeFileAtomically(temp / "tracked.txt", "one\n").ok());
  ASSERT_EQ(shell(git + "add tracked.txt"), 0);
  ASSERT_EQ(shell(git + "-c user.name=t -c user.email=t@t commit -q -m first"), 0);
  const std::string clean = gitRevision(temp.path());
  ASSERT_NE(clean, "unknown");
  EXPECT_EQ(clean.find("-dirty"), std::string::npos) << clean;

  // An untracked folder (a scratch output) is not a change of the code.
  ASSERT_TRUE(writeFileAtomically(temp / "reports/latest/report.md", "x\n").ok());
  EXPECT_EQ(gitRevision(temp.path()), clean);

  ASSERT_TRUE(writeFileAtomically(temp / "tracked.txt", "two\n").ok());
  EXPECT_EQ(gitRevision(temp.path()), clean + "-dirty");
}

}  // namespace
}  // namespace smoothbench
