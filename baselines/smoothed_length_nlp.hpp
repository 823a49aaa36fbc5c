// One stage of exact-length's continuation (baselines/exact_length.cpp) as Ipopt sees it: the
// smoothed arc length L_ε of baselines/smoothed_length_model.hpp over the model's variables x, no
// constraints, exact gradient and Hessian. Stops Ipopt (User_Requested_Stop) once the deadline has
// passed; the intermediate callback runs once per iteration, iteration 0 included.
#pragma once

#include <coin/IpTNLP.hpp>

#include <utility>
#include <vector>

#include "baselines/smoothed_length_model.hpp"
#include "baselines/time_limit.hpp"

namespace smoothbench {

class SmoothedLengthNlp final : public Ipopt::TNLP {
 public:
  SmoothedLengthNlp(SmoothedLengthModel& model, double epsilon, std::vector<double> start,
                    const Deadline& deadline)
      : model_(model),
        epsilon_(epsilon),
        start_(std::move(start)),
        final_x_(start_),
        deadline_(deadline) {}

  long iterations() const { return iterations_; }
  long evaluations() const { return evaluations_; }
  bool finalized() const { return finalized_; }
  bool timedOut() const { return timed_out_; }
  const std::vector<double>& finalX() const { return final_x_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override;

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override;

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override;

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override;

  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override;

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override;

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override;

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override;

 private:
  SmoothedLengthModel& model_;
  double epsilon_;
  std::vector<double> start_;
  std::vector<double> final_x_;
  Deadline deadline_;
  long iterations_ = 0;
  long evaluations_ = 0;
  bool finalized_ = false;
  bool timed_out_ = false;
};

}  // namespace smoothbench
