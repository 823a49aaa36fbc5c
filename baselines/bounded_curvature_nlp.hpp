// One round of bounded-curvature's exchange (baselines/bounded_curvature.cpp) as Ipopt sees it.
//
// Length phase: variables = the movable coordinates x, objective the smoothed length
// L_ε = ∫ √(|P'|² + ε²) dt on the round's fixed rule, one inequality h_j ≤ 0 per enforced
// parameter t_j, h_j = κ(t_j)²/K² − 1 (baselines/curvature_bound_constraint.hpp). Feasibility
// phase: variables = x and σ (last), objective σ, inequalities log(2 + h_j) − σ ≤ 0 and
// σ ≥ σ_target (always feasible: σ starts above every sampled value). Both: every movable
// coordinate within `radius` of the round's start (the trust box; no box when radius is infinite).
// Exact first and second derivatives. Ipopt is stopped (User_Requested_Stop) once the deadline has
// passed.
#pragma once

#include <coin/IpTNLP.hpp>

#include <Eigen/Dense>
#include <limits>
#include <vector>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/curvature_bound_constraint.hpp"
#include "baselines/movable_coordinates.hpp"
#include "baselines/time_limit.hpp"
#include "solvers/bezier.hpp"

namespace smoothbench {

enum class Phase { kFeasibility, kLength };

// One enforced parameter: the constraint and its multipliers from the last solve of each phase.
struct SampledBound {
  CurvatureBoundConstraint constraint;
  double length_multiplier = 0.0;
  double feasibility_multiplier = 0.0;
};

class BoundedCurvatureNlp final : public Ipopt::TNLP {
 public:
  /// `points` is the template (its movable rows are overwritten per evaluation, in a copy),
  /// `bounds` the enforced parameters (finalize_solution stores each one's multiplier of this
  /// phase there; a warm start reads them), `start` the movable coordinates of the round's start.
  BoundedCurvatureNlp(Phase phase, const ControlPoints& points, const MovableCoordinates& layout,
                      const ArcLengthHessian& length, double epsilon, double kappa_squared,
                      double sigma_target, std::vector<SampledBound>& bounds,
                      std::vector<double> start, bool warm_start, const Deadline& deadline,
                      double radius)
      : radius_(radius),
        phase_(phase),
        layout_(layout),
        length_(length),
        bounds_(bounds),
        epsilon_(epsilon),
        kappa_squared_(kappa_squared),
        sigma_target_(sigma_target),
        warm_start_(warm_start),
        deadline_(deadline),
        points_(points),
        start_(std::move(start)),
        final_x_(start_),
        gradient_(static_cast<size_t>(layout.size())) {}

  long iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }
  bool deadlinePassed() const { return deadline_passed_; }
  /// Movable coordinates of the last iterate (the start until Ipopt finalizes).
  std::vector<double> finalX() const {
    return {final_x_.begin(), final_x_.begin() + layout_.size()};
  }
  /// Feasibility phase: σ of the last iterate.
  double finalSigma() const { return final_sigma_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override;

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override;

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override;

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override;

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override;

 private:
  Ipopt::Index variables() const {
    return layout_.size() + (phase_ == Phase::kFeasibility ? 1 : 0);
  }

  double radius_;
  Phase phase_;
  const MovableCoordinates& layout_;
  const ArcLengthHessian& length_;
  std::vector<SampledBound>& bounds_;
  double epsilon_;
  double kappa_squared_;
  double sigma_target_;
  bool warm_start_;
  Deadline deadline_;
  ControlPoints points_;
  Eigen::MatrixXd hessian_;
  Eigen::MatrixXd constraint_hessian_;
  std::vector<double> start_;
  std::vector<double> final_x_;
  std::vector<double> gradient_;
  double final_sigma_ = std::numeric_limits<double>::infinity();
  long iterations_ = 0;
  bool finalized_ = false;
  bool deadline_passed_ = false;
};
}  // namespace smoothbench
