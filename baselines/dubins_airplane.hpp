// Dubins airplane geometry: the shortest path between two 3D poses (x, y, z, heading) for a
// vehicle whose horizontal projection is a Dubins car (forward only, turning radius ≥ ρ) and
// whose flight-path angle stays within ±γ̄ (Chitsaz & LaValle 2007; the construction follows
// Owen, Beard and McLain, "Implementing Dubins Airplane Paths on Fixed-Wing UAVs", 2014).
//
// Why one climb angle: a path whose horizontal projection is L_h long climbs at most L_h·tan γ̄
// and is at least √(L_h² + Δz²) long, with equality when it climbs at one constant angle. So the
// shortest path flies one constant climb angle over the shortest planar path of turning radius ρ
// whose length is at least L_req = |Δz| / tan γ̄. With L_d the planar Dubins length:
//  - low altitude, |Δz| ≤ L_d·tan γ̄: the planar Dubins path itself, climb angle atan(Δz / L_d),
//    length √(L_d² + Δz²) (this test allows 1e−12 relative above the bound, as before).
//  - medium altitude, L_d < L_req < L_d + 2πρ: an intermediate arc of radius ρ, then the planar
//    Dubins path from its end to the goal (or, mirrored, the Dubins path from the start and the
//    arc into the goal). Its horizontal length f(a) = ρ·a + L_D(Q(a), goal), a the arc's angle,
//    never decreases with a (triangle inequality: the arc from Q(a') to Q(a) followed by a path
//    from Q(a) is a path from Q(a')), f(0) = L_d and f(2π) = L_d + 2πρ, so a bracketing search
//    finds f(a) = L_req where f is continuous. The Dubins distance jumps where start and goal are
//    close (a few ρ), and f can jump over L_req; of the four arcs (at either end, turning either
//    way) the first whose f meets L_req is used; when none does, the shortest member longer than
//    L_req, at a climb angle below the bound (the message says so).
//  - high altitude, L_req ≥ L_d + 2πρ: k = ⌊(L_req − L_d) / 2πρ⌋ whole helix turns on a circle
//    tangent to the pose, of radius ρ_h = (L_req − L_d) / 2πk ∈ [ρ, ρ(1 + 1/k)) so that the
//    remaining climb is spread over the turns, then the planar Dubins path.
// Medium and high paths are L_req long horizontally and climb at exactly ±γ̄: their length
// |Δz| / sin γ̄ is the lower bound of every path, so they are shortest. Climbs put the extension
// at the start, descents just before the goal (as Owen et al.: spiral up first, or arrive and
// spiral down; a medium climb uses the other end when only that one meets L_req); either place
// gives the same length.
//
// Units: metres and radians; headings from +x towards +y, Δz = goal.z − start.z.
#pragma once

#include <string_view>

#include "baselines/dubins_geometry.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// More helix turns than this are refused: one arc segment of k turns carries an angle of 2πk
/// whose rounding (~k·1e−15 rad) must stay far below the harness's 1e−9 tolerances.
inline constexpr int kMaxHelixTurns = 100000;

enum class DubinsAltitude { kLow, kMedium, kHigh };

/// "low", "medium", "high".
std::string_view dubinsAltitudeName(DubinsAltitude altitude);

struct AirplanePose {
  double x = 0.0;        // metres
  double y = 0.0;        // metres
  double z = 0.0;        // metres, up
  double heading = 0.0;  // radians, horizontal, from +x towards +y
};

/// A turn added to the planar Dubins path, on a circle tangent to the start (or goal) pose.
struct AirplaneTurn {
  int turn = 0;         // +1 left, −1 right, 0 = none
  double radius = 0.0;  // metres
  double angle = 0.0;   // radians, ≥ 0 (k whole helix turns: 2πk)
};

struct DubinsAirplanePath {
  DubinsAltitude altitude = DubinsAltitude::kLow;
  /// The planar Dubins path of radius ρ: from the start to the goal (low, high), or between the
  /// intermediate arc's end and the other pose (medium).
  DubinsPath2D planar;
  /// Medium: the intermediate arc (radius ρ, angle in (0, 2π)); high: the k whole helix turns
  /// (radius ρ_h, angle 2πk); low: none (turn 0).
  AirplaneTurn extension;
  bool extension_at_start = true;  // true: flown first, from the start; false: last, into the goal
  int helix_turns = 0;             // k (high altitude), else 0
  double planar_dubins_length = 0.0;        // L_d, metres
  double required_horizontal_length = 0.0;  // L_req = |Δz| / tan γ̄, metres
  double horizontal_length = 0.0;  // L_h = extension.radius·extension.angle + planar.length
  double climb = 0.0;              // Δz, metres
  double slope = 0.0;              // Δz / L_h, climb per horizontal metre: |slope| ≤ tan γ̄
  double length = 0.0;             // L_h·√(1 + slope²), metres
  /// Medium, high: |slope| = tan γ̄ to 1e−12. False at low altitude and when no medium path of
  /// horizontal length L_req was found (the climb angle is then below the bound).
  bool at_climb_bound = false;
};

/// The shortest Dubins airplane path from `start` to `goal`. Requires radius finite and > 0,
/// max_climb_rad in (0, π/2) and finite poses (the caller checks). Fails (an error saying why,
/// with the numbers) only when more than kMaxHelixTurns turns would be needed or a number is not
/// finite. Coincident poses give the zero-length low-altitude path.
Expected<DubinsAirplanePath> shortestDubinsAirplanePath(const AirplanePose& start,
                                                        const AirplanePose& goal, double radius,
                                                        double max_climb_rad);

}  // namespace smoothbench
