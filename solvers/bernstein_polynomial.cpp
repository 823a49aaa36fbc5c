// PLACEHOLDER: being written this session.
#include "solvers/bernstein_polynomial.hpp"

#include <stdexcept>

namespace smoothbench {
BernsteinPolynomial::BernsteinPolynomial(std::vector<double> c) : coefficients_(std::move(c)) {}
double BernsteinPolynomial::evaluate(double) const { throw std::logic_error("PLACEHOLDER"); }
std::vector<double> BernsteinPolynomial::rootsInUnitInterval() const { throw std::logic_error("PLACEHOLDER"); }
}  // namespace smoothbench
