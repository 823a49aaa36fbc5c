#include "baselines/dubins_airplane.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <system_error>

namespace smoothbench {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHalfPi = std::numbers::pi / 2.0;
// Low altitude accepts |Δz| up to L_d·tan γ̄ times this, as the solver always has.
constexpr double kLowAltitudeSlack = 1.0 + 1e-12;
// A medium-altitude member whose horizontal length is at most this much (relative) above L_req
// meets it: its climb angle is the bound to 1e−12.
constexpr double kMeetsLengthTolerance = 1e-12;
// A medium-altitude member must fly to the goal within this (metres per metre of scale, radians),
// well inside the solver's 1e−9 check of its joins.
constexpr double kClosureTolerance = 1e-10;
// The search below halves its bracket at least every fourth step: 200 steps reach adjacent doubles.
constexpr int kMaxSearchSteps = 200;

std::string text(double value) {
  char buffer[32];
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 6);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}

PlanarPose planarPose(const AirplanePose& pose) {
  return {pose.x, pose.y, pose.heading};
}

// The pose reached by turning `turn` through `angle` on the circle of `radius` tangent to `pose`.
// Same formulas as the solver's arc segments, so the planar part starts where the arc ends.
PlanarPose turnedForward(const PlanarPose& pose, int turn, double radius, double angle) {
  const double cx = pose.x - turn * radius * std::sin(pose.heading);
  const double cy = pose.y + turn * radius * std::cos(pose.heading);
  const double theta = (pose.heading - turn * kHalfPi) + turn * angle;
  return {cx + radius * std::cos(theta), cy + radius * std::sin(theta),
          pose.heading + turn * angle};
}

// The pose from which turning `turn` through `angle` on a circle of `radius` ends at `pose`.
PlanarPose turnedBackward(const PlanarPose& pose, int turn, double radius, double angle) {
  const double cx = pose.x - turn * radius * std::sin(pose.heading);
  const double cy = pose.y + turn * radius * std::cos(pose.heading);
  const double theta = (pose.heading - turn * kHalfPi) - turn * angle;
  return {cx + radius * std::cos(theta), cy + radius * std::sin(theta),
          pose.heading - turn * angle};
}

// A medium-altitude family: the intermediate arc at the start or just before the goal, turning
// `turn`, and the shortest planar Dubins path on its other side.
struct Family {
  bool at_start = true;
  int turn = 1;
};

struct Member {
  double angle = 0.0;       // the intermediate arc's angle, radians
  DubinsPath2D planar;      // the planar Dubins path on its other side
  double horizontal = 0.0;  // ρ·angle + planar.length: f(angle)
};

Member familyMember(const PlanarPose& start, const PlanarPose& goal, double radius,
                    const Family& family, double angle) {
  Member member;
  member.angle = angle;
  member.planar =
      family.at_start
          ? shortestDubinsPath(turnedForward(start, family.turn, radius, angle), goal, radius)
          : shortestDubinsPath(start, turnedBackward(goal, family.turn, radius, angle), radius);
  member.horizontal = radius * angle + member.planar.length;
  return member;
}

// Whether `member` flies from `start` to `goal`: position to kClosureTolerance·scale, heading to
// kClosureTolerance rad. Near degenerate configurations (a word about to cease to exist) the
// closed-form pieces are only √ε accurate; such a member is passed over.
bool memberCloses(const PlanarPose& start, const PlanarPose& goal, double radius,
                  const Family& family, const Member& member) {
  PlanarPose pose = start;
  if (family.at_start) pose = turnedForward(pose, family.turn, radius, member.angle);
  for (int i = 0; i < 3; ++i) {
    const double n = member.planar.normalized[static_cast<std::size_t>(i)];
    const int turn = dubinsPieceTurn(member.planar.word, i);
    if (turn == 0) {
      pose.x += radius * n * std::cos(pose.heading);
      pose.y += radius * n * std::sin(pose.heading);
    } else {
      pose = turnedForward(pose, turn, radius, n);
    }
  }
  if (!family.at_start) pose = turnedForward(pose, family.turn, radius, member.angle);
  const double scale =
      1.0 + std::abs(start.x) + std::abs(start.y) + std::abs(goal.x) + std::abs(goal.y) + radius;
  return std::hypot(pose.x - goal.x, pose.y - goal.y) <= kClosureTolerance * scale &&
         std::abs(std::remainder(pose.heading - goal.heading, kTwoPi)) <= kClosureTolerance;
}

// The member of `family` whose horizontal length is `target`, L_d < target < L_d + 2πρ. f(a)
// never decreases, f(0) = L_d and f(2π) = L_d + 2πρ (not evaluated: they are exact), so a
// bracket [lo, hi] with f(lo) < target ≤ f(hi) is kept: Illinois false position (superlinear
// where f is smooth), and a bisection when three steps did not halve the bracket (where f jumps;
// so it halves at least every fourth step). About ten evaluations where f is smooth. Returns the
// member at the final upper end: it meets the target unless f jumps over it there; std::nullopt
// when every member evaluated is shorter than the target (f jumps at 2π itself).
std::optional<Member> searchFamily(const PlanarPose& start, const PlanarPose& goal, double radius,
                                   const Family& family, double planar_length, double target) {
  double lo = 0.0;
  double hi = kTwoPi;
  double g_lo = planar_length - target;                    // f(lo) − target < 0
  double g_hi = planar_length + kTwoPi * radius - target;  // f(hi) − target > 0
  int kept = 0;  // the end the last step kept: +1 hi, −1 lo
  std::optional<Member> upper;
  double width_mark = hi - lo;  // the bracket's width at the last check, every third step
  for (int step = 0; step < kMaxSearchSteps; ++step) {
    double angle = lo - g_lo * (hi - lo) / (g_hi - g_lo);
    bool bisect = false;
    if (step % 3 == 0) {
      bisect = step > 0 && hi - lo > 0.5 * width_mark;  // not halved in three steps
      width_mark = hi - lo;
    }
    if (bisect || !(angle > lo && angle < hi)) angle = 0.5 * (lo + hi);
    if (!(angle > lo && angle < hi)) break;  // lo and hi are adjacent doubles
    Member member = familyMember(start, goal, radius, family, angle);
    const double g = member.horizontal - target;
    if (g < 0.0) {
      lo = angle;
      g_lo = g;
      if (kept == 1) g_hi *= 0.5;  // Illinois: an end kept twice counts half
      kept = 1;
    } else {
      hi = angle;
      g_hi = g;
      upper = std::move(member);
      if (g <= kMeetsLengthTolerance * target) break;
      if (kept == -1) g_lo *= 0.5;
      kept = -1;
    }
  }
  return upper;
}

void finish(DubinsAirplanePath& path) {
  path.horizontal_length = path.extension.radius * path.extension.angle + path.planar.length;
  path.slope = path.climb / path.horizontal_length;
  path.length = path.horizontal_length * std::sqrt(1.0 + path.slope * path.slope);
}

}  // namespace

std::string_view dubinsAltitudeName(DubinsAltitude altitude) {
  switch (altitude) {
    case DubinsAltitude::kLow:
      return "low";
    case DubinsAltitude::kMedium:
      return "medium";
    case DubinsAltitude::kHigh:
      return "high";
  }
  return "?";
}

Expected<DubinsAirplanePath> shortestDubinsAirplanePath(const AirplanePose& start,
                                                        const AirplanePose& goal, double radius,
                                                        double max_climb_rad) {
  const PlanarPose start_xy = planarPose(start);
  const PlanarPose goal_xy = planarPose(goal);
  DubinsAirplanePath path;
  path.planar = shortestDubinsPath(start_xy, goal_xy, radius);
  const double planar_length = path.planar.length;
  const double dz = goal.z - start.z;
  const double tan_bound = std::tan(max_climb_rad);
  path.planar_dubins_length = planar_length;
  path.climb = dz;
  path.required_horizontal_length = std::abs(dz) / tan_bound;
  if (!std::isfinite(planar_length) || !std::isfinite(dz) || !(tan_bound > 0.0)) {
    return Error{"non-finite Dubins airplane input: planar length " + text(planar_length) +
                 " m, climb " + text(dz) + " m, tan(max climb) " + text(tan_bound)};
  }

  // Low altitude: one climb angle over the planar Dubins path (the solver's historical numbers).
  if (dz == 0.0 ||
      (planar_length > 0.0 && std::abs(dz) <= planar_length * tan_bound * kLowAltitudeSlack)) {
    path.altitude = DubinsAltitude::kLow;
    path.horizontal_length = planar_length;
    path.slope = dz == 0.0 ? 0.0 : dz / planar_length;
    path.length = planar_length * std::sqrt(1.0 + path.slope * path.slope);
    return path;
  }

  const double target = path.required_horizontal_length;
  const double loop_length = planar_length + kTwoPi * radius;
  const bool climbing = dz > 0.0;
  const int start_turn = dubinsPieceTurn(path.planar.word, 0);
  const int goal_turn = dubinsPieceTurn(path.planar.word, 2);
  const int preferred_turn = climbing ? start_turn : goal_turn;

  if (target >= loop_length) {
    // High altitude: k whole turns, their radius grown so the horizontal length is L_req.
    const double turns = std::floor((target - planar_length) / (kTwoPi * radius));
    if (!(turns <= kMaxHelixTurns)) {
      return Error{"the climb of " + text(std::abs(dz)) + " m needs " + text(turns) +
                   " whole helix turns of radius " + text(radius) + " m (horizontal length " +
                   text(target) + " m at the climb bound, planar Dubins length " +
                   text(planar_length) + " m): more than " + std::to_string(kMaxHelixTurns) +
                   " are not built (the angle of one helix segment would lose precision)"};
    }
    path.altitude = DubinsAltitude::kHigh;
    path.helix_turns = std::max(1, static_cast<int>(turns));
    const double helix_radius =
        std::max(radius, (target - planar_length) / (kTwoPi * path.helix_turns));
    path.extension = {preferred_turn, helix_radius, kTwoPi * path.helix_turns};
    path.extension_at_start = climbing;
    path.at_climb_bound = true;
    finish(path);
    return path;
  }

  // Medium altitude: the first family whose intermediate arc meets L_req, in the order: the
  // preferred end (start for climbs), turning against the Dubins path's turn there, then with
  // it; then the other end. Turning against it first: f then grows from a = 0 on (turning with it
  // f stays L_d along the path's own first arc), which meets L_req in ~96% of random medium cases.
  path.altitude = DubinsAltitude::kMedium;
  const int other_turn = climbing ? goal_turn : start_turn;
  const Family families[] = {{climbing, -preferred_turn},
                             {climbing, preferred_turn},
                             {!climbing, -other_turn},
                             {!climbing, other_turn}};
  std::optional<Member> shortest_longer;  // when none meets L_req: the shortest member above it
  Family shortest_longer_family;
  // Start and goal with the same xy and heading (L_d = 0): no horizontal path back to the pose is
  // shorter than one whole turn (its tangent turns through 2π at curvature ≤ 1/ρ): no search.
  const std::span<const Family> searched =
      planar_length > 0.0 ? std::span<const Family>(families) : std::span<const Family>();
  for (const Family& family : searched) {
    std::optional<Member> member =
        searchFamily(start_xy, goal_xy, radius, family, planar_length, target);
    if (!member || !memberCloses(start_xy, goal_xy, radius, family, *member)) continue;
    if (member->horizontal - target <= kMeetsLengthTolerance * target) {
      path.planar = member->planar;
      path.extension = {family.turn, radius, member->angle};
      path.extension_at_start = family.at_start;
      path.at_climb_bound = true;
      finish(path);
      return path;
    }
    if (!shortest_longer || member->horizontal < shortest_longer->horizontal) {
      shortest_longer = std::move(member);
      shortest_longer_family = family;
    }
  }
  // No member meets L_req: the shortest longer one, or one whole turn of radius ρ (L_d + 2πρ),
  // the longest member, when none is shorter beyond rounding (the search can end there at a tiny
  // arc followed by a loop, e.g. when start and goal share position and yaw).
  if (shortest_longer &&
      shortest_longer->horizontal < loop_length * (1.0 - kMeetsLengthTolerance)) {
    path.planar = shortest_longer->planar;
    path.extension = {shortest_longer_family.turn, radius, shortest_longer->angle};
    path.extension_at_start = shortest_longer_family.at_start;
  } else {
    path.helix_turns = 1;
    path.extension = {preferred_turn, radius, kTwoPi};
    path.extension_at_start = climbing;
  }
  path.at_climb_bound = false;
  finish(path);
  return path;
}

}  // namespace smoothbench
