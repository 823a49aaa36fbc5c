// Planar Dubins geometry: the shortest path between two poses (x, y, heading) for a vehicle that
// moves forward only and turns with radius ≥ ρ (Dubins 1957). The answer is one of six words of
// three pieces, L (left arc), R (right arc) and S (straight): LSL, RSR, LSR, RSL, RLR, LRL.
//
// Own implementation of the closed forms in ../shared/docs/algorithms.md (Shkel–Lumelsky
// normalisation): distances are divided by ρ, α and β are the end headings relative to the
// start→goal direction. Rounding guards: p² in [−1e−7, 0) is taken as 0 (tangent circles), and an
// angle that mod 2π leaves within kDubinsLoopSnap of 2π is taken as 0 (else a rounding error
// becomes a spurious full loop). Same-side words (LSL, RSR) take p as the distance between the two
// circle centres (hypot) rather than √p² of the expanded formula, which is only √ε accurate when
// the goal lies on the start circle; cross words form p² as (D − 2)(D + 2). The best word is
// chosen by comparing lengths, never by word.
//
// Units: positions in metres, headings in radians (from +x towards +y), lengths in metres unless
// called "normalized" (then in units of ρ, i.e. radians for arcs).
#pragma once

#include <array>
#include <string_view>

namespace smoothbench {

/// Angles within this of 2π after mod 2π are snapped to 0 (radians). √(machine ε)-sized errors
/// appear where p = √p² is near 0, so the snap must be wider than ~1e−8.
inline constexpr double kDubinsLoopSnap = 1e-7;

enum class DubinsWord { kLSL, kRSR, kLSR, kRSL, kRLR, kLRL };
inline constexpr int kDubinsWordCount = 6;

/// "LSL", "RSR", ...
std::string_view dubinsWordName(DubinsWord word);
/// Turn direction of piece i (0..2) of `word`: +1 left (counter-clockwise), −1 right, 0 straight.
int dubinsPieceTurn(DubinsWord word, int piece);

struct PlanarPose {
  double x = 0.0;        // metres
  double y = 0.0;        // metres
  double heading = 0.0;  // radians, from +x towards +y
};

/// One of the six words for a query. Infeasible words (no real solution) have feasible = false and
/// length = +∞; their normalized lengths are then meaningless (zero).
struct DubinsCandidate {
  DubinsWord word = DubinsWord::kLSL;
  bool feasible = false;
  std::array<double, 3> normalized{};  // piece lengths / ρ: outer arcs in [0, 2π), CCC middle
                                       // arc in [π, 2π], straight middle piece any p ≥ 0
  double length = 0.0;                 // metres: ρ·(t + p + q), +∞ when infeasible
};

struct DubinsPath2D {
  double radius = 0.0;                                         // ρ, metres
  DubinsWord word = DubinsWord::kLSL;                          // the shortest word
  std::array<double, 3> normalized{};                          // its piece lengths / ρ
  double length = 0.0;                                         // its length, metres
  std::array<DubinsCandidate, kDubinsWordCount> candidates{};  // all six, in DubinsWord order

  /// Piece i's length in metres.
  double pieceLength(int i) const { return radius * normalized[static_cast<std::size_t>(i)]; }
};

/// The shortest word alone (what a solver needs).
struct DubinsShortest {
  double radius = 0.0;                 // ρ, metres
  DubinsWord word = DubinsWord::kLSL;  // the shortest word
  std::array<double, 3> normalized{};  // its piece lengths / ρ
  double length = 0.0;                 // its length, metres (+∞ only for bad input)

  /// Piece i's length in metres.
  double pieceLength(int i) const { return radius * normalized[static_cast<std::size_t>(i)]; }
};

/// The six candidates and the shortest. Requires radius finite and > 0 and finite poses (the
/// caller checks; with bad input the result holds NaN or +∞ lengths, it never crashes). At least
/// one of LSL/RSR/LSR/RSL is always feasible, so a valid input always has a finite answer.
/// Coincident poses give the zero-length LSL. Ties: among words of exactly equal length the first
/// in DubinsWord order wins (straight ahead, LSL and RSR are the same line: the word is LSL).
DubinsPath2D shortestDubinsPath(const PlanarPose& start, const PlanarPose& goal, double radius);

/// The shortest word of shortestDubinsPath, bit for bit the same word, pieces and length (ties
/// included), without the words that cannot win: every word gets a cheap lower bound of its length
/// (no atan2 or acos; see dubins_geometry.cpp), the words are solved in ascending order of bound,
/// and the search stops at the first bound above the best length found (in the spirit of the set
/// classification of Shkel & Lumelsky 2001, by bounds instead of a table of regions). Usually one
/// or two words are solved instead of six.
DubinsShortest shortestDubinsWord(const PlanarPose& start, const PlanarPose& goal, double radius);

}  // namespace smoothbench
