#include "baselines/smoothed_length_nlp.hpp"

#include <cmath>

namespace smoothbench {

bool SmoothedLengthNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                     Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = model_.size();
  m = 0;
  nnz_jac_g = 0;
  nnz_h_lag = model_.hessianNonzeros();
  index_style = C_STYLE;
  return true;
}

bool SmoothedLengthNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                        Ipopt::Index, Ipopt::Number*, Ipopt::Number*) {
  for (Ipopt::Index k = 0; k < n; ++k) {
    x_l[k] = -2e19;  // beyond nlp_lower_bound_inf (−1e19): no bound
    x_u[k] = 2e19;
  }
  return true;
}

bool SmoothedLengthNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                           bool init_z, Ipopt::Number*, Ipopt::Number*,
                                           Ipopt::Index, bool init_lambda, Ipopt::Number*) {
  if (!init_x || init_z || init_lambda) return false;
  for (Ipopt::Index k = 0; k < n; ++k) x[k] = start_[static_cast<size_t>(k)];
  return true;
}

bool SmoothedLengthNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                               Ipopt::Number& obj_value) {
  ++evaluations_;
  obj_value = model_.smoothedLength(x, epsilon_, nullptr, nullptr);
  return std::isfinite(obj_value);  // false makes Ipopt back off the step
}

bool SmoothedLengthNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                    Ipopt::Number* grad_f) {
  const double value = model_.smoothedLength(x, epsilon_, grad_f, nullptr);
  bool finite = std::isfinite(value);
  for (Ipopt::Index k = 0; k < n; ++k) finite = finite && std::isfinite(grad_f[k]);
  return finite;
}

bool SmoothedLengthNlp::eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index,
                               Ipopt::Number*) {
  return true;
}

bool SmoothedLengthNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index,
                                   Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) {
  return true;  // no constraints: an empty Jacobian
}

bool SmoothedLengthNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                               Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index nele_hess,
                               Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {  // structure: the model's lower triangle
    for (Ipopt::Index k = 0; k < nele_hess; ++k) {
      iRow[k] = model_.hessianRows()[static_cast<size_t>(k)];
      jCol[k] = model_.hessianColumns()[static_cast<size_t>(k)];
    }
    return true;
  }
  model_.smoothedLength(x, epsilon_, nullptr, values);
  for (Ipopt::Index k = 0; k < nele_hess; ++k) {
    values[k] = obj_factor * values[k];
    if (!std::isfinite(values[k])) return false;
  }
  return true;
}

bool SmoothedLengthNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter,
                                              Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                              Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                              Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                              const Ipopt::IpoptData*,
                                              Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  // Called once per iteration, iteration 0 included: the wall-clock limit (max_time_s).
  timed_out_ = deadline_.passed();
  return !timed_out_;
}

void SmoothedLengthNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n,
                                          const Ipopt::Number* x, const Ipopt::Number*,
                                          const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                          const Ipopt::Number*, Ipopt::Number,
                                          const Ipopt::IpoptData*,
                                          Ipopt::IpoptCalculatedQuantities*) {
  if (x == nullptr) return;
  final_x_.assign(x, x + n);
  finalized_ = true;
}

}  // namespace smoothbench
