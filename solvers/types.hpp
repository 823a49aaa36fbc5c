// Basic numeric types shared by every part of smoothbench.
//
// Conventions used throughout:
//  - Coordinates are in metres in a right-handed world frame; 2D problems use (x, y), 3D (x, y, z).
//  - A Point's size() is its dimension (2 or 3). Fixed maximum sizes keep everything off the heap.
//  - Bézier control points are stored one per row: row i is p_i, so rows() == degree + 1.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace smoothbench {

/// Highest Bézier degree the library accepts. Beyond it the composite normal equations lose more
/// than ~7 of double precision's 16 digits (cond(Q_MM) ≈ 3e9 at n = 20, ≈ 3e15 at n = 30).
inline constexpr int kMaxDegree = 20;
/// Lowest degree of a planning problem: p0, p1, p_{n-1}, p_n are fixed by the poses, so n ≥ 3.
inline constexpr int kMinProblemDegree = 3;
inline constexpr int kMaxDim = 3;

/// A point or vector in 2D or 3D; size() is the dimension.
using Point = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDim, 1>;

/// Control points of one Bézier curve of degree ≤ kMaxDegree: row i is p_i, columns are x, y(, z).
using ControlPoints = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                                   kMaxDegree + 1, kMaxDim>;

/// Bit i set ⇔ control point i is movable (free for the optimizer). Degree ≤ 20 fits in 32 bits.
using MovableMask = std::uint32_t;

}  // namespace smoothbench
