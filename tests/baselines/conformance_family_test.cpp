// The conformance checks over seeded generated families (bench/scenario/scenario_generator.hpp),
// for every registered solver (and the example external solver), as randomized invariant tests:
// hundreds of problems the solvers were not tuned on. Every problem of a dimension a solver
// declares must be ok with its scenario's default setting (or fail in a way listed below, with the
// reason), meet its poses, give finite metrics, and solve identically twice. Iterative methods get
// fewer problems than direct ones to keep the suite fast.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/solver_registry.hpp"
#include "support/conformance_checks.hpp"
#include "support/conformance_registry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/sanitizers.hpp"

namespace smoothbench {
namespace {

constexpr std::uint64_t kSeed = 20261220;

std::vector<Problem> familyProblems(const std::string& family, int count) {
  std::vector<Problem> problems;
  for (int index = 0; index < count; ++index) {
    auto generated = generateScenario(family, kSeed, index);
    if (!generated) throw std::runtime_error(generated.error());
    auto problem = parseScenario(generated->json_text, generated->name);
    if (!problem) throw std::runtime_error(problem.error());
    problems.push_back(std::move(problem).value());
  }
  return problems;
}

// What a built-in solver may answer instead of ok on a generated problem, and why. Anything else
// not ok fails the test, and a solver not listed must solve every problem of its dimensions.
struct AllowedFailure {
  std::string_view solver;
  SolveStatus status;
  std::string_view message_start;  // the message must begin with this
  std::string_view reason;
};
const std::vector<AllowedFailure> kAllowedFailures = {
    {"exact-bending", SolveStatus::kNotConverged, "no minimizer",
     "∫κ² ds often has no minimizer over Bézier curves with fixed ends "
     "(reports/README.md, findings)"},
    {"exact-bending", SolveStatus::kNumericalFailure, "",
     "the final curve's curvature spike defeats the fixed quadrature rule "
     "(reports/README.md, findings)"},
    {"bounded-curvature", SolveStatus::kInfeasible, "no curve of the family",
     "the default bound 1/turning_radius can be below the least κmax the family reaches"},
};

bool allowedFailure(std::string_view solver, const Result& result) {
  for (const auto& allowed : kAllowedFailures) {
    if (allowed.solver == solver && allowed.status == result.status &&
        result.message.starts_with(allowed.message_start)) {
      return true;
    }
  }
  return false;
}

class FamilyConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return *testing::conformanceRegistry().find(GetParam()); }

  Result solveDefault(const Problem& problem) const {
    return testing::solveWithScenarioSetting(solver(), problem);
  }

  int problemCount() const {
    // A third of them under the sanitizers (support/sanitizers.hpp).
    return solver().capabilities().method == SolverCapabilities::Method::kDirect
               ? testing::casesToCheck(150, 50)
               : testing::casesToCheck(8, 3);
  }
};

TEST_P(FamilyConformance, EveryGeneratedProblemIsSolvedMeetsItsPosesAndRepeats) {
  const SolverCapabilities can = solver().capabilities();
  for (const std::string family : {"random-2d", "random-3d"}) {
    const bool supported = family == "random-2d" ? can.planar : can.spatial;
    int ok = 0;
    const auto problems = familyProblems(family, problemCount());
    for (const Problem& problem : problems) {
      SCOPED_TRACE(GetParam() + " on " + problem.name);
      const Result result = solveDefault(problem);
      if (!supported) {
        EXPECT_EQ(result.status, SolveStatus::kUnsupported) << result.message;
        continue;
      }
      const Result again = solveDefault(problem);
      EXPECT_EQ(again.status, result.status);
      EXPECT_EQ(again.message, result.message);
      EXPECT_TRUE(testing::sameSegments(again.path, result.path)) << "not deterministic";
      if (!result.ok()) {
        ASSERT_TRUE(allowedFailure(GetParam(), result))
            << statusName(result.status) << ": " << result.message;
        continue;
      }
      ++ok;
      testing::expectPosesMetAndFiniteMetrics(problem, result);
    }
    if (supported) {
      EXPECT_GT(ok, 0) << family << ": no problem solved";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, FamilyConformance,
                         ::testing::ValuesIn(testing::conformanceSolverNames()),
                         testing::solverTestName);

}  // namespace
}  // namespace smoothbench
