// baselines/time_limit: every iterative baseline declares the one max_time_s (range (0, 86400],
// default 60 s), resolveParams holds it to that range, and the deadline it sets.
#include "baselines/time_limit.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "solvers/solver.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

const ParamSpec* findSpec(const Solver& solver, std::string_view name) {
  for (const ParamSpec& spec : solver.parameters()) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

TEST(TimeLimit, EveryIterativeBaselineDeclaresTheOneMaxTime) {
  std::set<std::string> with_limit, without_limit;
  for (const Solver* solver : builtinSolvers().all()) {
    const ParamSpec* spec = findSpec(*solver, "max_time_s");
    if (solver->capabilities().method != SolverCapabilities::Method::kIterative) {
      EXPECT_EQ(spec, nullptr) << solver->name() << ": a direct method with a time limit";
      continue;
    }
    if (spec == nullptr) {
      without_limit.insert(std::string(solver->name()));
      continue;
    }
    with_limit.insert(std::string(solver->name()));
    SCOPED_TRACE(std::string(solver->name()));
    EXPECT_EQ(spec->type, ParamType::kReal);
    EXPECT_EQ(spec->default_number, 60.0);
    EXPECT_EQ(spec->range.lower, 0.0);
    EXPECT_EQ(spec->range.upper, 86400.0);
    EXPECT_EQ(spec->range.lower_end, ParamRange::End::kOpen);
    EXPECT_EQ(spec->range.upper_end, ParamRange::End::kClosed);
    EXPECT_EQ(spec->range.text(), "(0, 86400]");
    EXPECT_EQ(spec->description.rfind("time limit in seconds, wall clock, ", 0), 0u)
        << spec->description;
  }
  EXPECT_EQ(with_limit, (std::set<std::string>{"bounded-curvature", "exact-bending", "exact-length",
                                               "ph-quintic"}));
  // OMPL's smoothing runs a fixed number of steps (shortcut_steps, bspline_steps): no clock.
  EXPECT_EQ(without_limit, (std::set<std::string>{"ompl-smoothing"}));
}

TEST(TimeLimit, ResolveParamsHoldsMaxTimeToItsRange) {
  for (const std::string name :
       {"bounded-curvature", "exact-bending", "exact-length", "ph-quintic"}) {
    SCOPED_TRACE(name);
    const Solver* solver = builtinSolvers().find(name);
    ASSERT_NE(solver, nullptr);
    for (const double seconds : {1e-9, 60.0, 86400.0}) {
      EXPECT_TRUE(resolveParams(solver->parameters(), {{"max_time_s", seconds}}).ok()) << seconds;
    }
    for (const double seconds : {0.0, -1.0, 86400.5}) {
      const auto resolved = resolveParams(solver->parameters(), {{"max_time_s", seconds}});
      ASSERT_FALSE(resolved.ok()) << seconds;
      EXPECT_NE(resolved.error().find("max_time_s"), std::string::npos) << resolved.error();
      EXPECT_NE(resolved.error().find("(0, 86400]"), std::string::npos) << resolved.error();
    }
  }
}

TEST(TimeLimit, DeadlineCountsFromConstruction) {
  const Deadline past(-1.0);
  EXPECT_TRUE(past.passed());
  EXPECT_LE(past.secondsLeft(), -1.0);
  const Deadline hour(3600.0);
  EXPECT_FALSE(hour.passed());
  EXPECT_LE(hour.secondsLeft(), 3600.0);
  EXPECT_GT(hour.secondsLeft(), 3500.0);
}

}  // namespace
}  // namespace smoothbench
