#include "baselines/ph_hermite.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Geometry>

namespace smoothbench {
namespace {

using Complex = std::complex<double>;

// A quaternion w + x i + y j + z k; only what the construction needs.
struct Quaternion {
  double w = 0.0, x = 0.0, y = 0.0, z = 0.0;
};

Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
Quaternion operator*(double s, const Quaternion& a) {
  return {s * a.w, s * a.x, s * a.y, s * a.z};
}
Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
Quaternion conjugate(const Quaternion& a) {
  return {a.w, -a.x, -a.y, -a.z};
}
double dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
Eigen::Vector3d vectorPart(const Quaternion& a) {
  return {a.x, a.y, a.z};
}

const Quaternion kI{0.0, 1.0, 0.0, 0.0};
const Quaternion kK{0.0, 0.0, 0.0, 1.0};

// ½(A i B* + B i A*): the symmetric product, a pure vector.
Eigen::Vector3d symmetricProduct(const Quaternion& a, const Quaternion& b) {
  return 0.5 * (vectorPart(a * kI * conjugate(b)) + vectorPart(b * kI * conjugate(a)));
}

// A quaternion A with A i A* = d (the φ = 0 member of the circle Sol(d, φ)).
Quaternion particularSolution(const Eigen::Vector3d& d) {
  const double norm = d.norm();
  if (norm == 0.0) return {};
  const double lambda = d.x() / norm, mu = d.y() / norm, nu = d.z() / norm;
  // 1 + λ without cancellation when λ is near −1.
  const double one_plus = lambda >= 0.0 ? 1.0 + lambda : (mu * mu + nu * nu) / (1.0 - lambda);
  if (one_plus < 1e-8) {
    // Within ~1e-4 rad of −x: solve for the vector turned by π about z, then turn back.
    const Eigen::Vector3d turned(-d.x(), -d.y(), d.z());  // k* d k
    return kK * particularSolution(turned);
  }
  const double scale = std::sqrt(0.5 * norm / one_plus);  // = √(½(1+λ)|d|) / (1+λ)
  return {0.0, scale * one_plus, scale * mu, scale * nu};
}

Quaternion sol(const Eigen::Vector3d& d, double phi) {
  return particularSolution(d) * Quaternion{std::cos(phi), std::sin(phi), 0.0, 0.0};
}

// Orthonormal frame with first row along `axis` (unit): frame * world_vector = frame coordinates.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& axis) {
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d helper = Eigen::Vector3d::Unit(least);
  const Eigen::Vector3d second = (helper - helper.dot(axis) * axis).normalized();
  Eigen::Matrix3d frame;
  frame.row(0) = axis.transpose();
  frame.row(1) = second.transpose();
  frame.row(2) = axis.cross(second).transpose();
  return frame;
}

template <class Vector>
ControlPoints pointsFromHodograph(const Vector& p0, const std::array<Vector, 5>& h) {
  ControlPoints points(6, p0.size());
  points.row(0) = p0.transpose();
  for (int k = 0; k < 5; ++k) points.row(k + 1) = points.row(k) + h[k].transpose() / 5.0;
  return points;
}

// Degree-4 Bernstein coefficients → power-basis coefficients (index = power of t):
// a_j = C(4, j) Σ_{i ≤ j} (−1)^(j−i) C(j, i) b_i.
std::array<double, 5> bernsteinToPower(const std::array<double, 5>& b) {
  return {b[0], 4.0 * (b[1] - b[0]), 6.0 * (b[2] - 2.0 * b[1] + b[0]),
          4.0 * (b[3] - 3.0 * b[2] + 3.0 * b[1] - b[0]),
          b[4] - 4.0 * b[3] + 6.0 * b[2] - 4.0 * b[1] + b[0]};
}

double sumOverFive(const std::array<double, 5>& s) {
  return (s[0] + s[1] + s[2] + s[3] + s[4]) / 5.0;
}

}  // namespace

std::array<PhQuintic, 4> planarPhHermite(const Eigen::Vector2d& p0, const Eigen::Vector2d& d0,
                                         const Eigen::Vector2d& p5, const Eigen::Vector2d& d1) {
  const Complex z0(d0.x(), d0.y()), z1(d1.x(), d1.y());
  const Complex chord(p5.x() - p0.x(), p5.y() - p0.y());
  const Complex w0 = std::sqrt(z0);
  std::array<PhQuintic, 4> result;
  for (int a = 0; a < 2; ++a) {
    const Complex w2 = (a == 0 ? 1.0 : -1.0) * std::sqrt(z1);
    const Complex root = std::sqrt(120.0 * chord - 15.0 * (z0 + z1) + 10.0 * w0 * w2);
    for (int b = 0; b < 2; ++b) {
      const Complex w1 = -0.75 * (w0 + w2) + (b == 0 ? 0.25 : -0.25) * root;
      const std::array<Complex, 5> hc{w0 * w0, w0 * w1, (2.0 * w1 * w1 + w0 * w2) / 3.0, w1 * w2,
                                      w2 * w2};
      std::array<Eigen::Vector2d, 5> h;
      for (int k = 0; k < 5; ++k) h[k] = {hc[k].real(), hc[k].imag()};
      PhQuintic& curve = result[2 * a + b];
      curve.points = pointsFromHodograph(p0, h);
      curve.speed = {std::norm(w0), (w0 * std::conj(w1)).real(),
                     (2.0 * std::norm(w1) + (w0 * std::conj(w2)).real()) / 3.0,
                     (w1 * std::conj(w2)).real(), std::norm(w2)};
      curve.arc_length = sumOverFive(curve.speed);
    }
  }
  return result;
}

PhQuintic spatialPhHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& d0,
                           const Eigen::Vector3d& p5, const Eigen::Vector3d& d1, double phi0,
                           double phi1, double phi2) {
  const Eigen::Vector3d chord = p5 - p0;
  const double chord_length = chord.norm();
  const Eigen::Matrix3d frame =
      chord_length > 0.0 ? frameAlong(chord / chord_length) : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d d0f = frame * d0, d1f = frame * d1, chordf = frame * chord;

  const Quaternion a0 = sol(d0f, phi0);
  const Quaternion a2 = sol(d1f, phi2);
  const Eigen::Vector3d alpha =
      120.0 * chordf - 15.0 * (d0f + d1f) + 10.0 * symmetricProduct(a0, a2);
  const Quaternion a1 = -0.75 * (a0 + a2) + 0.25 * sol(alpha, phi1);

  const std::array<Eigen::Vector3d, 5> hf{
      symmetricProduct(a0, a0), symmetricProduct(a0, a1),
      (4.0 * symmetricProduct(a1, a1) + 2.0 * symmetricProduct(a0, a2)) / 6.0,
      symmetricProduct(a1, a2), symmetricProduct(a2, a2)};
  std::array<Eigen::Vector3d, 5> h;
  for (int k = 0; k < 5; ++k) h[k] = frame.transpose() * hf[k];

  PhQuintic curve;
  curve.points = pointsFromHodograph(p0, h);
  curve.speed = {dot(a0, a0), dot(a0, a1), (2.0 * dot(a1, a1) + dot(a0, a2)) / 3.0, dot(a1, a2),
                 dot(a2, a2)};
  curve.arc_length = sumOverFive(curve.speed);
  return curve;
}

double phSpeed(const PhQuintic& curve, double t) {
  const double s = 1.0 - t;
  const auto& c = curve.speed;
  return c[0] * s * s * s * s + 4.0 * c[1] * t * s * s * s + 6.0 * c[2] * t * t * s * s +
         4.0 * c[3] * t * t * t * s + c[4] * t * t * t * t;
}

double phBendingEnergy(const PhQuintic& curve, const QuadratureRule& rule) {
  const ControlPoints& p = curve.points;
  const int dim = static_cast<int>(p.cols());
  // Power-basis coefficients of P'(t) (degree 4, Bernstein coefficients 5Δp_k) and of σ(t):
  // a Horner step per node is several times cheaper than Bernstein sums, and the hermite mode
  // evaluates this for every candidate (target ≤ 5 µs per solve).
  std::array<std::array<double, 5>, 3> hodograph{};  // [component][power]
  for (int c = 0; c < dim; ++c) {
    std::array<double, 5> bernstein{};
    for (int k = 0; k < 5; ++k) bernstein[k] = 5.0 * (p(k + 1, c) - p(k, c));
    hodograph[c] = bernsteinToPower(bernstein);
  }
  const std::array<double, 5> speed = bernsteinToPower(curve.speed);

  double max_coefficient = 0.0;
  for (double c : curve.speed) max_coefficient = std::max(max_coefficient, std::abs(c));
  const double speed_floor = 1e-12 * max_coefficient;

  double sum = 0.0;
  for (size_t q = 0; q < rule.nodes.size(); ++q) {
    const double t = rule.nodes[q];
    std::array<double, 3> d1{}, d2{};
    for (int c = 0; c < dim; ++c) {
      const auto& h = hodograph[c];
      d1[c] = h[0] + t * (h[1] + t * (h[2] + t * (h[3] + t * h[4])));
      d2[c] = h[1] + t * (2.0 * h[2] + t * (3.0 * h[3] + t * 4.0 * h[4]));
    }
    const double cz = d1[0] * d2[1] - d1[1] * d2[0];  // in 2D the whole cross product
    const double cx = d1[1] * d2[2] - d1[2] * d2[1];
    const double cy = d1[2] * d2[0] - d1[0] * d2[2];
    const double cross_squared = cx * cx + cy * cy + cz * cz;
    const double sigma = std::max(
        speed[0] + t * (speed[1] + t * (speed[2] + t * (speed[3] + t * speed[4]))), speed_floor);
    const double sigma2 = sigma * sigma;
    sum += rule.weights[q] * cross_squared / (sigma2 * sigma2 * sigma);
  }
  return sum;
}

}  // namespace smoothbench
