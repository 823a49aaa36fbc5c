#include "baselines/dubins_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace smoothbench {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// p² down to this is rounding of a tangent configuration (p = 0), below it the word is infeasible.
constexpr double kNegativeP2Tolerance = -1e-7;
// Slack of shortestDubinsWord's pruning, relative to 1 + the best normalized length: above the
// rounding of the bounds and closed forms (~1e−15) and the kDubinsLoopSnap a piece may lose.
constexpr double kBoundMargin = 1e-6;
// LSL/RSR circle centres closer than this (in units of ρ) are one circle: the path is one arc.
constexpr double kCoincidentCircles = 1e-12;

// x mod 2π in [0, 2π), for input angles (no snapping: α and β are data, not results).
double wrapAngle(double x) {
  // |x| < 2π (all but extreme inputs): fmod(x, 2π) is x itself, so skip the call; the result is
  // the same bits.
  double r = std::abs(x) < kTwoPi ? x : std::fmod(x, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r >= kTwoPi ? 0.0 : r;
}

// x mod 2π for piece lengths: a value just under 2π is a rounding error of 0, not a full loop.
double pieceAngle(double x) {
  const double r = wrapAngle(x);
  return r > kTwoPi - kDubinsLoopSnap ? 0.0 : r;
}

// The normalized query: d = |Δxy|/ρ and the end headings relative to the start→goal direction.
struct Normalized {
  double d, alpha, beta, sa, ca, sb, cb, cab;
};

DubinsCandidate infeasible(DubinsWord word) {
  DubinsCandidate c;
  c.word = word;
  c.feasible = false;
  c.length = kInfinity;
  return c;
}

DubinsCandidate feasible(DubinsWord word, double t, double p, double q) {
  DubinsCandidate c;
  c.word = word;
  c.feasible = true;
  c.normalized = {t, p, q};
  c.length = t + p + q;  // normalized here; scaled by ρ by the caller
  return c;
}

// Same-side words (LSL, RSR): the straight piece joins two circles turning the same way, so p is
// the distance between their centres, (x, y) in normalized coordinates. Computed with hypot, not
// from the expanded p² (whose rounding would give p ≈ √ε when the circles coincide). Coinciding
// circles mean a single arc; the direction of (x, y) is then noise, so the arc is set directly.
DubinsCandidate sameSide(DubinsWord word, int turn, const Normalized& n, double x, double y) {
  const double p = std::hypot(x, y);
  if (p < kCoincidentCircles) {
    return feasible(word, pieceAngle(turn * (n.beta - n.alpha)), 0.0, 0.0);
  }
  const double phi = std::atan2(y, x);
  return feasible(word, pieceAngle(turn * (phi - n.alpha)), p, pieceAngle(turn * (n.beta - phi)));
}

DubinsCandidate lsl(const Normalized& n) {
  return sameSide(DubinsWord::kLSL, 1, n, n.d + n.sa - n.sb, n.cb - n.ca);
}

DubinsCandidate rsr(const Normalized& n) {
  return sameSide(DubinsWord::kRSR, -1, n, n.d - n.sa + n.sb, n.ca - n.cb);
}

// Cross words (LSR, RSL): the inner tangent of two circles whose centres are D = |(x, y)| apart
// has p² = D² − 4, formed as (D − 2)(D + 2) to avoid cancellation. Near D = 2 p is only √ε
// accurate, but the word's length t + p + q is flat there (it varies as p³), so the length is not.
// Returns √p² with the tangent-case clamp, or a negative value when the word is infeasible.
double crossStraight(double x, double y) {
  const double centre_distance = std::hypot(x, y);
  const double p2 = (centre_distance - 2.0) * (centre_distance + 2.0);
  if (p2 < kNegativeP2Tolerance) return -1.0;
  return std::sqrt(std::max(0.0, p2));
}

DubinsCandidate lsr(const Normalized& n) {
  const double x = n.d + n.sa + n.sb;
  const double y = -n.ca - n.cb;
  const double p = crossStraight(x, y);
  if (p < 0.0) return infeasible(DubinsWord::kLSR);
  const double phi = std::atan2(y, x) - std::atan2(-2.0, p);
  return feasible(DubinsWord::kLSR, pieceAngle(phi - n.alpha), p, pieceAngle(phi - n.beta));
}

DubinsCandidate rsl(const Normalized& n) {
  const double x = n.d - n.sa - n.sb;
  const double y = n.ca + n.cb;
  const double p = crossStraight(x, y);
  if (p < 0.0) return infeasible(DubinsWord::kRSL);
  const double phi = std::atan2(y, x) - std::atan2(2.0, p);
  return feasible(DubinsWord::kRSL, pieceAngle(n.alpha - phi), p, pieceAngle(n.beta - phi));
}

DubinsCandidate rlr(const Normalized& n) {
  const double c = (6.0 - n.d * n.d + 2.0 * n.cab + 2.0 * n.d * (n.sa - n.sb)) / 8.0;
  if (!(std::abs(c) <= 1.0)) return infeasible(DubinsWord::kRLR);
  // The middle arc of a CCC word is the long one, 2π − acos c (the short one never closes).
  const double p = kTwoPi - std::acos(c);
  const double t = pieceAngle(n.alpha - std::atan2(n.ca - n.cb, n.d - n.sa + n.sb) + p / 2.0);
  const double q = pieceAngle(n.alpha - n.beta - t + p);
  return feasible(DubinsWord::kRLR, t, p, q);
}

DubinsCandidate lrl(const Normalized& n) {
  const double c = (6.0 - n.d * n.d + 2.0 * n.cab - 2.0 * n.d * (n.sa - n.sb)) / 8.0;
  if (!(std::abs(c) <= 1.0)) return infeasible(DubinsWord::kLRL);
  const double p = kTwoPi - std::acos(c);
  const double t = pieceAngle(std::atan2(n.cb - n.ca, n.d + n.sa - n.sb) - n.alpha + p / 2.0);
  const double q = pieceAngle(n.beta - n.alpha - t + p);
  return feasible(DubinsWord::kLRL, t, p, q);
}

// Lower bounds of the six words' normalized lengths, from quantities cheaper than the words
// themselves (no atan2, no acos): same-side words p + r with r the turn β − α they must make
// (t + q ≡ ±(β − α) mod 2π, so t + q ≥ that angle in [0, 2π)); cross words p + min(r, 2π − r)
// (t − q ≡ β − α); CCC words their middle arc 2π − acos c ≥ 2π − π√((1 − c)/2) (as
// acos c = 2 asin √((1 − c)/2) and asin x ≤ πx/2 on [0, 1]). +∞ for a word that is infeasible
// by the same test as its closed form. The snap of near-2π angles to 0 is applied to r as to the
// pieces, so a bound never exceeds a length computed by the closed forms by more than rounding.
std::array<double, kDubinsWordCount> lowerBounds(const Normalized& n) {
  std::array<double, kDubinsWordCount> bound{};
  const double left_turn = pieceAngle(n.beta - n.alpha);
  const double right_turn = pieceAngle(n.alpha - n.beta);
  const double either_turn = std::min(left_turn, right_turn);
  bound[0] = std::hypot(n.d + n.sa - n.sb, n.cb - n.ca) + left_turn;   // LSL
  bound[1] = std::hypot(n.d - n.sa + n.sb, n.ca - n.cb) + right_turn;  // RSR
  const auto cross = [&](double x, double y) {
    const double p = crossStraight(x, y);
    return p < 0.0 ? kInfinity : p + either_turn;
  };
  bound[2] = cross(n.d + n.sa + n.sb, -n.ca - n.cb);  // LSR
  bound[3] = cross(n.d - n.sa - n.sb, n.ca + n.cb);   // RSL
  const auto middle = [](double c) {
    return std::abs(c) <= 1.0 ? kTwoPi - std::numbers::pi * std::sqrt(0.5 * (1.0 - c)) : kInfinity;
  };
  bound[4] = middle((6.0 - n.d * n.d + 2.0 * n.cab + 2.0 * n.d * (n.sa - n.sb)) / 8.0);  // RLR
  bound[5] = middle((6.0 - n.d * n.d + 2.0 * n.cab - 2.0 * n.d * (n.sa - n.sb)) / 8.0);  // LRL
  return bound;
}

DubinsCandidate candidate(int word, const Normalized& n) {
  switch (word) {
    case 0:
      return lsl(n);
    case 1:
      return rsr(n);
    case 2:
      return lsr(n);
    case 3:
      return rsl(n);
    case 4:
      return rlr(n);
    default:
      return lrl(n);
  }
}

Normalized normalize(const PlanarPose& start, const PlanarPose& goal, double radius) {
  const double dx = goal.x - start.x;
  const double dy = goal.y - start.y;
  const double theta = std::atan2(dy, dx);  // 0 when the positions coincide
  Normalized n;
  n.d = std::hypot(dx, dy) / radius;
  n.alpha = wrapAngle(start.heading - theta);
  n.beta = wrapAngle(goal.heading - theta);
  n.sa = std::sin(n.alpha);
  n.ca = std::cos(n.alpha);
  n.sb = std::sin(n.beta);
  n.cb = std::cos(n.beta);
  n.cab = std::cos(n.alpha - n.beta);
  return n;
}

}  // namespace

std::string_view dubinsWordName(DubinsWord word) {
  switch (word) {
    case DubinsWord::kLSL:
      return "LSL";
    case DubinsWord::kRSR:
      return "RSR";
    case DubinsWord::kLSR:
      return "LSR";
    case DubinsWord::kRSL:
      return "RSL";
    case DubinsWord::kRLR:
      return "RLR";
    case DubinsWord::kLRL:
      return "LRL";
  }
  return "?";
}

int dubinsPieceTurn(DubinsWord word, int piece) {
  const std::string_view name = dubinsWordName(word);
  const char letter = name[static_cast<std::size_t>(piece)];
  return letter == 'L' ? 1 : letter == 'R' ? -1 : 0;
}

DubinsPath2D shortestDubinsPath(const PlanarPose& start, const PlanarPose& goal, double radius) {
  const Normalized n = normalize(start, goal, radius);
  DubinsPath2D path;
  path.radius = radius;
  path.candidates = {lsl(n), rsr(n), lsr(n), rsl(n), rlr(n), lrl(n)};
  path.length = kInfinity;
  for (auto& candidate : path.candidates) {
    if (candidate.feasible) candidate.length *= radius;
    // Strictly shorter wins, so ties keep the first word in DubinsWord order (deterministic).
    if (candidate.length < path.length) {
      path.length = candidate.length;
      path.word = candidate.word;
      path.normalized = candidate.normalized;
    }
  }
  return path;
}

DubinsShortest shortestDubinsWord(const PlanarPose& start, const PlanarPose& goal, double radius) {
  const Normalized n = normalize(start, goal, radius);
  const std::array<double, kDubinsWordCount> bound = lowerBounds(n);
  // The words by ascending bound (insertion sort of six; equal bounds keep DubinsWord order).
  std::array<int, kDubinsWordCount> order{0, 1, 2, 3, 4, 5};
  for (int i = 1; i < kDubinsWordCount; ++i) {
    for (int j = i; j > 0 && bound[order[j]] < bound[order[j - 1]]; --j) {
      std::swap(order[j], order[j - 1]);
    }
  }
  DubinsShortest best;
  best.radius = radius;
  best.length = kInfinity;
  double best_normalized = kInfinity;
  int best_word = kDubinsWordCount;
  for (const int w : order) {
    // A word whose bound exceeds the best length found cannot win, nor tie; neither can the
    // words after it. The margin covers the rounding of bounds and pieces and the 2π snap.
    if (!(bound[w] <= best_normalized + kBoundMargin * (1.0 + best_normalized))) break;
    const DubinsCandidate c = candidate(w, n);
    if (!c.feasible) continue;
    const double length = c.length * radius;
    // The same choice as shortestDubinsPath: strictly shorter, ties to the first word in order.
    if (length < best.length || (length == best.length && w < best_word)) {
      best.length = length;
      best.word = c.word;
      best.normalized = c.normalized;
      best_normalized = c.length;
      best_word = w;
    }
  }
  return best;
}

}  // namespace smoothbench
