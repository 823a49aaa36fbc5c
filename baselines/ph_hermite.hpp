// Quintic Pythagorean-hodograph (PH) Hermite interpolation, closed form.
//
// A PH curve has a hodograph P'(t) whose length |P'(t)| = σ(t) is a polynomial, so its arc length
// is exact. The quintic PH interpolant of end points p0, p5 and end derivatives d0 = P'(0),
// d1 = P'(1) is not unique:
//  - Planar (Farouki & Neff 1995, "Hermite interpolation by Pythagorean hodograph quintics",
//    Math. Comp. 64): in complex notation P' = w², w(t) = w0 (1−t)² + 2 w1 t(1−t) + w2 t², with
//      w0 = √d0, w2 = ±√d1, w1 = −¾(w0 + w2) ± ¼ √(120(p5 − p0) − 15(d0 + d1) + 10 w0 w2),
//    i.e. four interpolants (the overall sign of w does not change the curve).
//  - Spatial (Farouki, al-Kandari & Sakkalis 2002, "Hermite interpolation by rotation-invariant
//    spatial Pythagorean-hodograph curves", Adv. Comput. Math. 17): in quaternions P' = A i A*,
//    A(t) = A0 (1−t)² + 2 A1 t(1−t) + A2 t², with A0 = Sol(d0, φ0), A2 = Sol(d1, φ2),
//    A1 = −¾(A0 + A2) + ¼ Sol(120(p5 − p0) − 15(d0 + d1) + 5(A0 i A2* + A2 i A0*), φ1),
//    where Sol(d, φ) = Sol(d, 0)·(cos φ + i sin φ) is the circle of quaternions with A i A* = d.
//    A common shift of φ0, φ1, φ2 leaves the curve unchanged: two free angles.
//
// Frames and charts (spatial): Sol(d, 0) = √(½(1+λ)|d|)(i + μ/(1+λ) j + ν/(1+λ) k) with
// (λ, μ, ν) = d/|d| is singular at λ = −1. The construction therefore works in a frame whose
// x axis is the chord p5 − p0 (as in the papers' canonical form), computes 1 + λ without
// cancellation, and for a vector still within ~1e-4 rad of −x uses the rotated chart
// k·Sol(k* d k, 0) (a π turn about z first). So φ is measured from a data-dependent reference; the
// set of curves is the same for every reference.
//
// Output: Bézier control points of degree 5 (rows p0..p5, world frame, same units as the input),
// the speed σ(t) as Bernstein coefficients of degree 4, and the arc length L = Σσ_k / 5.
// Nothing here throws; degenerate input (zero end derivative, p5 = p0) gives finite but
// meaningless curves, so callers validate first (the ph-quintic solver does).
#pragma once

#include <array>

#include <Eigen/Core>

#include "solvers/quadrature.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

struct PhQuintic {
  ControlPoints points;           // 6 rows (p0..p5), 2 or 3 columns
  std::array<double, 5> speed{};  // σ(t) = Σ speed[k] B_{k,4}(t) = |P'(t)|
  double arc_length = 0.0;        // ∫0^1 σ dt = Σ speed[k] / 5, exact
};

/// The four planar interpolants. Index = 2·a + b: a = 0 for w2 = +√d1, 1 for −√d1; b = 0 for the
/// + root in w1, 1 for the − root (principal complex square roots).
std::array<PhQuintic, 4> planarPhHermite(const Eigen::Vector2d& p0, const Eigen::Vector2d& d0,
                                         const Eigen::Vector2d& p5, const Eigen::Vector2d& d1);

/// The spatial interpolant with free angles φ0, φ1, φ2 (radians; see the frame note above).
PhQuintic spatialPhHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& d0,
                           const Eigen::Vector3d& p5, const Eigen::Vector3d& d1, double phi0,
                           double phi1, double phi2);

/// ∫κ² ds = ∫0^1 |P'×P''|² / σ⁵ dt on a fixed rule, using the exact polynomial speed σ (no square
/// root). Speeds are floored at 1e-12·(max σ coefficient) so a cusp gives a huge finite value.
/// Dimensionless units of 1/length.
double phBendingEnergy(const PhQuintic& curve, const QuadratureRule& rule);

/// σ(t) from the Bernstein coefficients (de Casteljau).
double phSpeed(const PhQuintic& curve, double t);

}  // namespace smoothbench
