// A test fixture that runs the built `smoothbench` executable (SMOOTHBENCH_CLI) with its stdout
// and stderr captured in files of the test's own temporary directory `temp_`.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "bench/io/atomic_write.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench::testing {

class CliFixture : public ::testing::Test {
 protected:
  explicit CliFixture(const std::string& label) : temp_(label) {}

  /// Exit code of `smoothbench <arguments>`; stdout to out.txt, stderr to err.txt.
  int smoothbench(const std::string& arguments) {
    const std::string command = std::string(SMOOTHBENCH_CLI) + " " + arguments + " > " +
                                (temp_ / "out.txt").string() + " 2> " +
                                (temp_ / "err.txt").string();
    return WEXITSTATUS(std::system(command.c_str()));
  }
  std::string out() { return readWholeFile(temp_ / "out.txt").value(); }
  std::string err() { return readWholeFile(temp_ / "err.txt").value(); }

  ScopedTempDir temp_;
};

}  // namespace smoothbench::testing
