#include "baselines/bounded_curvature_nlp.hpp"

#include <algorithm>
#include <cmath>

namespace smoothbench {
namespace {

bool allFinite(const Ipopt::Number* values, Ipopt::Index count) {
  for (Ipopt::Index k = 0; k < count; ++k) {
    if (!std::isfinite(values[k])) return false;
  }
  return true;
}

}  // namespace

bool BoundedCurvatureNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                       Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = variables();
  m = static_cast<Ipopt::Index>(bounds_.size());
  nnz_jac_g = n * m;
  nnz_h_lag = layout_.size() * (layout_.size() + 1) / 2;  // σ enters linearly
  index_style = C_STYLE;
  return true;
}

bool BoundedCurvatureNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                          Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (Ipopt::Index k = 0; k < n; ++k) {
    x_l[k] = -2e19;  // beyond nlp_lower_bound_inf (−1e19): no bound
    x_u[k] = 2e19;
  }
  if (std::isfinite(radius_)) {
    for (Ipopt::Index k = 0; k < layout_.size(); ++k) {
      x_l[k] = start_[static_cast<size_t>(k)] - radius_;
      x_u[k] = start_[static_cast<size_t>(k)] + radius_;
    }
  }
  if (phase_ == Phase::kFeasibility) x_l[n - 1] = sigma_target_;
  for (Ipopt::Index j = 0; j < m; ++j) {
    g_l[j] = -2e19;
    g_u[j] = 0.0;
  }
  return true;
}

bool BoundedCurvatureNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                             bool init_z, Ipopt::Number* z_l, Ipopt::Number* z_u,
                                             Ipopt::Index m, bool init_lambda,
                                             Ipopt::Number* lambda) {
  if (!init_x) return false;
  for (Ipopt::Index k = 0; k < layout_.size(); ++k) x[k] = start_[static_cast<size_t>(k)];
  if (phase_ == Phase::kFeasibility) {
    // σ starts above every sampled value: the start is feasible.
    layout_.scatter(x, points_);
    double sigma = sigma_target_;
    for (const SampledBound& bound : bounds_) {
      const double h =
          bound.constraint.evaluate(points_, layout_, kappa_squared_, nullptr, nullptr);
      sigma = std::max(sigma, std::log(2.0 + h));
    }
    x[n - 1] = sigma + 0.1;
  }
  if (init_z) {  // only σ has a bound; its multiplier starts at zero
    for (Ipopt::Index k = 0; k < n; ++k) z_l[k] = z_u[k] = 0.0;
  }
  if (init_lambda) {
    if (!warm_start_) return false;
    for (Ipopt::Index j = 0; j < m; ++j) {
      const SampledBound& bound = bounds_[static_cast<size_t>(j)];
      lambda[j] = phase_ == Phase::kLength ? bound.length_multiplier : bound.feasibility_multiplier;
    }
  }
  return std::isfinite(x[n - 1]);
}

bool BoundedCurvatureNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                 Ipopt::Number& obj_value) {
  if (phase_ == Phase::kFeasibility) {
    obj_value = x[n - 1];
    return true;
  }
  layout_.scatter(x, points_);
  obj_value = length_.smoothedLength(points_, layout_, epsilon_, nullptr, nullptr);
  return std::isfinite(obj_value);  // false makes Ipopt back off the step
}

bool BoundedCurvatureNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                      Ipopt::Number* grad_f) {
  if (phase_ == Phase::kFeasibility) {
    std::fill(grad_f, grad_f + n, 0.0);
    grad_f[n - 1] = 1.0;
    return true;
  }
  layout_.scatter(x, points_);
  const double value = length_.smoothedLength(points_, layout_, epsilon_, grad_f, nullptr);
  return std::isfinite(value) && allFinite(grad_f, n);
}

bool BoundedCurvatureNlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                                 Ipopt::Number* g) {
  layout_.scatter(x, points_);
  for (Ipopt::Index j = 0; j < m; ++j) {
    const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
        points_, layout_, kappa_squared_, nullptr, nullptr);
    g[j] = phase_ == Phase::kLength ? h : std::log(2.0 + h) - x[n - 1];
  }
  return allFinite(g, m);
}

bool BoundedCurvatureNlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                                     Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                     Ipopt::Number* values) {
  if (values == nullptr) {  // structure: dense, row by row
    Ipopt::Index entry = 0;
    for (Ipopt::Index j = 0; j < m; ++j) {
      for (Ipopt::Index k = 0; k < n; ++k) {
        iRow[entry] = j;
        jCol[entry] = k;
        ++entry;
      }
    }
    return true;
  }
  layout_.scatter(x, points_);
  const Ipopt::Index movable = layout_.size();
  for (Ipopt::Index j = 0; j < m; ++j) {
    Ipopt::Number* row = values + static_cast<size_t>(j) * static_cast<size_t>(n);
    const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
        points_, layout_, kappa_squared_, row, nullptr);
    if (!std::isfinite(h)) return false;
    if (phase_ == Phase::kFeasibility) {  // ∇ log(2 + h) = ∇h / (2 + h); ∂/∂σ = −1
      for (Ipopt::Index k = 0; k < movable; ++k) row[k] /= 2.0 + h;
      row[n - 1] = -1.0;
    }
  }
  return allFinite(values, n * m);
}

bool BoundedCurvatureNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool,
                                 Ipopt::Number obj_factor, Ipopt::Index m,
                                 const Ipopt::Number* lambda, bool, Ipopt::Index,
                                 Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const Ipopt::Index movable = layout_.size();
  if (values == nullptr) {  // structure: dense lower triangle of the movable block, row by row
    Ipopt::Index entry = 0;
    for (Ipopt::Index r = 0; r < movable; ++r) {
      for (Ipopt::Index c = 0; c <= r; ++c) {
        iRow[entry] = r;
        jCol[entry] = c;
        ++entry;
      }
    }
    return true;
  }
  layout_.scatter(x, points_);
  if (phase_ == Phase::kLength) {
    length_.smoothedLength(points_, layout_, epsilon_, nullptr, &hessian_);
    hessian_ *= obj_factor;
  } else {
    hessian_.setZero(movable, movable);  // σ is linear
  }
  for (Ipopt::Index j = 0; j < m; ++j) {
    if (lambda[j] == 0.0) continue;
    const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
        points_, layout_, kappa_squared_, gradient_.data(), &constraint_hessian_);
    if (!std::isfinite(h)) return false;
    if (phase_ == Phase::kLength) {
      hessian_ += lambda[j] * constraint_hessian_;
    } else {
      // ∇² log(2 + h) = ∇²h / (2 + h) − ∇h ∇hᵀ / (2 + h)².
      const Eigen::Map<const Eigen::VectorXd> grad(gradient_.data(), movable);
      const double shifted = 2.0 + h;
      hessian_ += (lambda[j] / shifted) * constraint_hessian_ -
                  (lambda[j] / (shifted * shifted)) * (grad * grad.transpose());
    }
  }
  Ipopt::Index entry = 0;
  for (Ipopt::Index r = 0; r < movable; ++r) {
    for (Ipopt::Index c = 0; c <= r; ++c) values[entry++] = hessian_(r, c);
  }
  return allFinite(values, movable * (movable + 1) / 2);
}

bool BoundedCurvatureNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter,
                                                Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                                const Ipopt::IpoptData*,
                                                Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (deadline_.passed()) {
    deadline_passed_ = true;
    return false;  // Ipopt stops with User_Requested_Stop
  }
  return true;
}

void BoundedCurvatureNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n,
                                            const Ipopt::Number* x, const Ipopt::Number*,
                                            const Ipopt::Number*, Ipopt::Index m,
                                            const Ipopt::Number*, const Ipopt::Number* lambda,
                                            Ipopt::Number, const Ipopt::IpoptData*,
                                            Ipopt::IpoptCalculatedQuantities*) {
  if (x == nullptr) return;
  final_x_.assign(x, x + n);
  if (phase_ == Phase::kFeasibility) final_sigma_ = x[n - 1];
  if (lambda != nullptr) {
    for (Ipopt::Index j = 0; j < m; ++j) {
      SampledBound& bound = bounds_[static_cast<size_t>(j)];
      (phase_ == Phase::kLength ? bound.length_multiplier : bound.feasibility_multiplier) =
          lambda[j];
    }
  }
  finalized_ = true;
}
}  // namespace smoothbench
