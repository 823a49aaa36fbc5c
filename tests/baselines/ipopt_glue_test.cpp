// baselines/ipopt_glue: runIpopt applies the settings, holds the process-wide lock while Ipopt
// runs, and returns a code (never an exception) when a callback throws; the exception → code and
// code → status mappings.
#include "baselines/ipopt_glue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace smoothbench {
namespace {

// min (x0 − a)² + (x1 − b)², no constraints; its minimizer is (a, b). Can throw from eval_f and
// can check the glue's lock from another thread while Ipopt runs.
class ShiftedParaboloid final : public Ipopt::TNLP {
 public:
  enum class Throw { kNothing, kBadAlloc, kRuntimeError };

  ShiftedParaboloid(double a, double b, Throw what = Throw::kNothing) : a_(a), b_(b), what_(what) {}

  std::vector<double> solution;
  bool lock_free_during_solve = true;  // try_lock from another thread succeeded in eval_f

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = 2;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 2;  // diagonal
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      x_l[k] = -2e19;
      x_u[k] = 2e19;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    x[0] = 10.0;
    x[1] = 10.0;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    if (what_ == Throw::kBadAlloc) throw std::bad_alloc();
    if (what_ == Throw::kRuntimeError) throw std::runtime_error("from eval_f");
    auto other_thread_locks = std::async(std::launch::async, [] {
      const bool locked = ipoptMutex().try_lock();
      if (locked) ipoptMutex().unlock();
      return locked;
    });
    lock_free_during_solve = lock_free_during_solve && other_thread_locks.get();
    value = (x[0] - a_) * (x[0] - a_) + (x[1] - b_) * (x[1] - b_);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    g[0] = 2.0 * (x[0] - a_);
    g[1] = 2.0 * (x[1] - b_);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override {
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = cols[0] = 0;
      rows[1] = cols[1] = 1;
      return true;
    }
    values[0] = values[1] = 2.0 * obj_factor;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) solution.assign(x, x + n);
  }

 private:
  double a_, b_;
  Throw what_;
};

TEST(IpoptGlue, SolvesAndReturnsTheMinimizer) {
  Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(1.5, -2.0);
  IpoptSettings settings;
  settings.tolerance = 1e-12;
  const Ipopt::ApplicationReturnStatus status = runIpopt(Ipopt::GetRawPtr(nlp), settings);
  EXPECT_EQ(status, Ipopt::Solve_Succeeded) << ipoptStatusName(status);
  EXPECT_TRUE(ipoptConverged(status));
  ASSERT_EQ(nlp->solution.size(), 2u);
  EXPECT_NEAR(nlp->solution[0], 1.5, 1e-9);
  EXPECT_NEAR(nlp->solution[1], -2.0, 1e-9);
}

TEST(IpoptGlue, HoldsTheProcessWideLockWhileIpoptRuns) {
  Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(0.0, 0.0);
  runIpopt(Ipopt::GetRawPtr(nlp), IpoptSettings{});
  EXPECT_FALSE(nlp->lock_free_during_solve);
  // Released afterwards.
  ASSERT_TRUE(ipoptMutex().try_lock());
  ipoptMutex().unlock();
}

TEST(IpoptGlue, AppliesTheSettings) {
  {  // max_iter 0: Ipopt stops before its first step.
    Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(1.0, 1.0);
    IpoptSettings settings;
    settings.max_iterations = 0;
    const auto status = runIpopt(Ipopt::GetRawPtr(nlp), settings);
    EXPECT_EQ(status, Ipopt::Maximum_Iterations_Exceeded) << ipoptStatusName(status);
    EXPECT_EQ(solveStatusOf(status), SolveStatus::kIterationLimit);
  }
  // Settings Ipopt rejects: Invalid_Option without a solve, not an ignored option.
  IpoptSettings negative_tolerance;  // 'tol' must be > 0
  negative_tolerance.tolerance = -1.0;
  IpoptSettings negative_mu;  // 'mu_init' must be > 0
  negative_mu.numeric_options = {{"mu_init", -1.0}};
  IpoptSettings unknown_name;
  unknown_name.string_options = {{"no_such_option", "yes"}};
  IpoptSettings unknown_value;
  unknown_value.hessian_approximation = "quasi-exact";
  for (const IpoptSettings& settings :
       {negative_tolerance, negative_mu, unknown_name, unknown_value}) {
    Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(1.0, 1.0);
    const auto status = runIpopt(Ipopt::GetRawPtr(nlp), settings);
    EXPECT_EQ(status, Ipopt::Invalid_Option) << ipoptStatusName(status);
    EXPECT_EQ(solveStatusOf(status), SolveStatus::kInternalError);
    EXPECT_TRUE(nlp->solution.empty());
  }
  {  // Valid options of each kind are taken, and the solve converges.
    Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(1.0, 1.0);
    IpoptSettings settings;
    settings.hessian_approximation = "limited-memory";
    settings.string_options = {{"warm_start_init_point", "no"}};
    settings.numeric_options = {{"constr_viol_tol", 1e-10}};
    const auto status = runIpopt(Ipopt::GetRawPtr(nlp), settings);
    EXPECT_EQ(status, Ipopt::Solve_Succeeded) << ipoptStatusName(status);
  }
}

TEST(IpoptGlue, AnExceptionFromACallbackComesBackAsACode) {
  for (const auto what :
       {ShiftedParaboloid::Throw::kBadAlloc, ShiftedParaboloid::Throw::kRuntimeError}) {
    Ipopt::SmartPtr<ShiftedParaboloid> nlp = new ShiftedParaboloid(1.0, 1.0, what);
    Ipopt::ApplicationReturnStatus status = Ipopt::Solve_Succeeded;
    EXPECT_NO_THROW(status = runIpopt(Ipopt::GetRawPtr(nlp), IpoptSettings{}));
    EXPECT_FALSE(ipoptConverged(status)) << ipoptStatusName(status);
    EXPECT_EQ(solveStatusOf(status), SolveStatus::kInternalError) << ipoptStatusName(status);
  }
  // The lock is not left held by the throw.
  ASSERT_TRUE(ipoptMutex().try_lock());
  ipoptMutex().unlock();
}

TEST(IpoptGlue, ExceptionToCode) {
  auto codeOf = [](auto thrower) {
    try {
      thrower();
    } catch (...) {
      return ipoptStatusOfCurrentException();
    }
    return Ipopt::Solve_Succeeded;
  };
  EXPECT_EQ(codeOf([] { throw std::bad_alloc(); }), Ipopt::Insufficient_Memory);
  EXPECT_EQ(codeOf([] { throw std::runtime_error("x"); }), Ipopt::NonIpopt_Exception_Thrown);
  EXPECT_EQ(codeOf([] { throw 3; }), Ipopt::NonIpopt_Exception_Thrown);
}

TEST(IpoptGlue, CodeToStatus) {
  struct Case {
    Ipopt::ApplicationReturnStatus code;
    SolveStatus status;
  };
  const Case cases[] = {
      {Ipopt::Solve_Succeeded, SolveStatus::kOk},
      {Ipopt::Solved_To_Acceptable_Level, SolveStatus::kOk},
      {Ipopt::Infeasible_Problem_Detected, SolveStatus::kNotConverged},
      {Ipopt::Search_Direction_Becomes_Too_Small, SolveStatus::kNotConverged},
      {Ipopt::Diverging_Iterates, SolveStatus::kNumericalFailure},
      {Ipopt::User_Requested_Stop, SolveStatus::kNotConverged},
      {Ipopt::Feasible_Point_Found, SolveStatus::kNotConverged},
      {Ipopt::Maximum_Iterations_Exceeded, SolveStatus::kIterationLimit},
      {Ipopt::Restoration_Failed, SolveStatus::kNumericalFailure},
      {Ipopt::Error_In_Step_Computation, SolveStatus::kNumericalFailure},
      {Ipopt::Maximum_CpuTime_Exceeded, SolveStatus::kTimeLimit},
      {Ipopt::Not_Enough_Degrees_Of_Freedom, SolveStatus::kInternalError},
      {Ipopt::Invalid_Problem_Definition, SolveStatus::kInternalError},
      {Ipopt::Invalid_Option, SolveStatus::kInternalError},
      {Ipopt::Invalid_Number_Detected, SolveStatus::kNumericalFailure},
      {Ipopt::Unrecoverable_Exception, SolveStatus::kInternalError},
      {Ipopt::NonIpopt_Exception_Thrown, SolveStatus::kInternalError},
      {Ipopt::Insufficient_Memory, SolveStatus::kInternalError},
      {Ipopt::Internal_Error, SolveStatus::kInternalError},
  };
  std::vector<std::string> names;
  for (const Case& c : cases) {
    const std::string name = ipoptStatusName(c.code);
    EXPECT_EQ(solveStatusOf(c.code), c.status) << name;
    EXPECT_EQ(ipoptConverged(c.code), c.status == SolveStatus::kOk) << name;
    EXPECT_EQ(name.find("Unknown"), std::string::npos) << name;
    for (const std::string& other : names) EXPECT_NE(name, other);
    names.push_back(name);
  }
  // (A value outside the enumeration is undefined behaviour to form, which UBSan rejects: the
  // fallback for unknown codes is not exercised here.)
}

}  // namespace
}  // namespace smoothbench
