// baselines/nlopt_glue: runNlopt turns NLopt's exceptions (from optimize() and from set-up) into
// codes, and solveStatusOf says what each code means for a solve.
#include "baselines/nlopt_glue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace smoothbench {
namespace {

// f(x) = Σ (x_k − k − 1)², minimizer (1, 2, ...); throws what `thrower` throws once called.
struct Quadratic {
  int evaluations = 0;
  void (*thrower)() = nullptr;

  static double call(unsigned n, const double* x, double* gradient, void* data) {
    auto& self = *static_cast<Quadratic*>(data);
    ++self.evaluations;
    if (self.thrower != nullptr) self.thrower();
    double value = 0.0;
    for (unsigned k = 0; k < n; ++k) {
      const double d = x[k] - (k + 1.0);
      value += d * d;
      if (gradient != nullptr) gradient[k] = 2.0 * d;
    }
    return value;
  }
};

NloptStop minimize(Quadratic& quadratic, std::vector<double>& x, int max_evaluations = 1000,
                   nlopt::algorithm algorithm = nlopt::LD_LBFGS) {
  double value = 0.0;
  return runNlopt([&] {
    nlopt::opt opt(algorithm, static_cast<unsigned>(x.size()));
    opt.set_min_objective(&Quadratic::call, &quadratic);
    opt.set_xtol_rel(1e-12);
    opt.set_maxeval(max_evaluations);
    return opt.optimize(x, value);
  });
}

TEST(NloptGlue, ConvergesToTheMinimizer) {
  Quadratic quadratic;
  std::vector<double> x{10.0, -10.0, 0.5};
  const NloptStop stop = minimize(quadratic, x);
  EXPECT_EQ(solveStatusOf(stop.code), SolveStatus::kOk) << nloptResultName(stop.code);
  EXPECT_TRUE(stop.library_message.empty());
  for (size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(x[k], k + 1.0, 1e-8);
}

TEST(NloptGlue, EvaluationLimitIsACode) {
  Quadratic quadratic;
  std::vector<double> x{10.0, -10.0, 0.5};
  // Derivative-free: far more than 5 evaluations to 1e-12 (LBFGS would solve the quadratic in 3).
  const NloptStop stop = minimize(quadratic, x, 5, nlopt::LN_SBPLX);
  EXPECT_EQ(stop.code, nlopt::MAXEVAL_REACHED) << nloptResultName(stop.code);
  EXPECT_EQ(solveStatusOf(stop.code), SolveStatus::kIterationLimit);
  EXPECT_EQ(quadratic.evaluations, 5);
}

TEST(NloptGlue, ExceptionsOutOfTheObjectiveComeBackAsCodes) {
  struct Case {
    void (*thrower)();
    nlopt::result code;
  };
  const Case cases[] = {
      {[] { throw nlopt::forced_stop(); }, nlopt::FORCED_STOP},
      {[] { throw nlopt::roundoff_limited(); }, nlopt::ROUNDOFF_LIMITED},
      {[] { throw std::bad_alloc(); }, nlopt::OUT_OF_MEMORY},
      {[] { throw std::invalid_argument("bad"); }, nlopt::INVALID_ARGS},
      {[] { throw std::runtime_error("boom"); }, nlopt::FAILURE},
  };
  for (const Case& c : cases) {
    Quadratic quadratic;
    quadratic.thrower = c.thrower;
    std::vector<double> x{0.0, 0.0};
    NloptStop stop;
    EXPECT_NO_THROW(stop = minimize(quadratic, x));
    EXPECT_EQ(stop.code, c.code) << nloptResultName(stop.code) << ": " << stop.library_message;
    EXPECT_EQ(quadratic.evaluations, 1);
  }
}

TEST(NloptGlue, ASetUpThatThrowsComesBackAsACode) {
  std::vector<double> x{0.0, 0.0};
  double value = 0.0;
  Quadratic quadratic;
  const NloptStop stop = runNlopt([&] {
    nlopt::opt opt(nlopt::LN_BOBYQA, 2);
    opt.set_min_objective(&Quadratic::call, &quadratic);
    opt.set_lower_bounds(std::vector<double>{0.0, 0.0, 0.0});  // three bounds for two unknowns
    return opt.optimize(x, value);
  });
  EXPECT_EQ(stop.code, nlopt::INVALID_ARGS) << nloptResultName(stop.code);
  EXPECT_FALSE(stop.library_message.empty());
  EXPECT_EQ(quadratic.evaluations, 0);
}

TEST(NloptGlue, ExceptionToStop) {
  auto stopOf = [](auto thrower) {
    try {
      thrower();
    } catch (...) {
      return nloptStopOfCurrentException();
    }
    return NloptStop{nlopt::SUCCESS, ""};
  };
  EXPECT_EQ(stopOf([] { throw nlopt::roundoff_limited(); }).code, nlopt::ROUNDOFF_LIMITED);
  EXPECT_EQ(stopOf([] { throw nlopt::forced_stop(); }).code, nlopt::FORCED_STOP);
  const NloptStop memory = stopOf([] { throw std::bad_alloc(); });
  EXPECT_EQ(memory.code, nlopt::OUT_OF_MEMORY);
  EXPECT_EQ(memory.library_message, "out of memory");
  const NloptStop invalid = stopOf([] { throw std::invalid_argument("bad bound"); });
  EXPECT_EQ(invalid.code, nlopt::INVALID_ARGS);
  EXPECT_EQ(invalid.library_message, "bad bound");
  const NloptStop other = stopOf([] { throw std::runtime_error("boom"); });
  EXPECT_EQ(other.code, nlopt::FAILURE);
  EXPECT_EQ(other.library_message, "boom");
  EXPECT_EQ(stopOf([] { throw 3; }).code, nlopt::FAILURE);
}

TEST(NloptGlue, CodeToStatus) {
  struct Case {
    nlopt::result code;
    SolveStatus status;
  };
  const Case cases[] = {
      {nlopt::FAILURE, SolveStatus::kNumericalFailure},
      {nlopt::INVALID_ARGS, SolveStatus::kInternalError},
      {nlopt::OUT_OF_MEMORY, SolveStatus::kInternalError},
      {nlopt::ROUNDOFF_LIMITED, SolveStatus::kNotConverged},
      {nlopt::FORCED_STOP, SolveStatus::kNumericalFailure},
      {nlopt::SUCCESS, SolveStatus::kOk},
      {nlopt::STOPVAL_REACHED, SolveStatus::kOk},
      {nlopt::FTOL_REACHED, SolveStatus::kOk},
      {nlopt::XTOL_REACHED, SolveStatus::kOk},
      {nlopt::MAXEVAL_REACHED, SolveStatus::kIterationLimit},
      {nlopt::MAXTIME_REACHED, SolveStatus::kTimeLimit},
  };
  std::vector<std::string> names;
  for (const Case& c : cases) {
    const std::string name = nloptResultName(c.code);
    EXPECT_EQ(solveStatusOf(c.code), c.status) << name;
    EXPECT_EQ(name.find("UNKNOWN"), std::string::npos) << name;
    for (const std::string& other : names) EXPECT_NE(name, other);
    names.push_back(name);
  }
  // (A value outside the enumeration is undefined behaviour to form, which UBSan rejects: the
  // fallback for unknown codes is not exercised here.)
}

}  // namespace
}  // namespace smoothbench
