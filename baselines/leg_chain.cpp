#include "baselines/leg_chain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The pose at junction j of the path (1 ≤ j ≤ waypoints: a waypoint).
Expected<Pose> waypointPose(const Problem& problem, int index) {
  const Waypoint& waypoint = problem.waypoints[static_cast<std::size_t>(index)];
  Pose pose;
  pose.position = waypoint.position;
  pose.speed = waypoint.speed ? *waypoint.speed : waypointSpeed(problem, index);
  if (waypoint.heading) {
    pose.yaw_deg = waypoint.heading->yaw_deg;
    pose.pitch_deg = waypoint.heading->pitch_deg;
    return pose;
  }
  auto tangent = waypointTangent(problem, index);
  if (!tangent) return Error{tangent.error()};
  const Point& t = *tangent;
  pose.yaw_deg = std::atan2(t(1), t(0)) * kRadToDeg;
  pose.pitch_deg = problem.dim == 3 ? std::asin(std::clamp(t(2), -1.0, 1.0)) * kRadToDeg : 0.0;
  return pose;
}

std::string diagnosticText(const DiagnosticValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else if constexpr (std::is_same_v<T, double>) {
          return formatNumber(v);
        } else {
          return std::to_string(v);
        }
      },
      value);
}

void addOptional(std::optional<long>& sum, const std::optional<long>& value) {
  if (value) sum = sum.value_or(0) + *value;
}

}  // namespace

Expected<std::vector<Problem>> legProblems(const Problem& problem) {
  std::vector<Problem> legs;
  if (problem.waypoints.empty()) {
    legs.push_back(problem);
    return legs;
  }
  const int waypoint_count = static_cast<int>(problem.waypoints.size());
  std::vector<Pose> junctions;
  junctions.push_back(problem.start);
  for (int i = 0; i < waypoint_count; ++i) {
    auto pose = waypointPose(problem, i);
    if (!pose) return Error{pose.error()};
    junctions.push_back(std::move(pose).value());
  }
  junctions.push_back(problem.goal);
  for (std::size_t k = 0; k + 1 < junctions.size(); ++k) {
    Problem leg = problem;
    leg.name = problem.name + " leg " + std::to_string(k);
    leg.waypoints.clear();
    leg.start = junctions[k];
    leg.goal = junctions[k + 1];
    legs.push_back(std::move(leg));
  }
  return legs;
}

Result solveLegByLeg(const Problem& problem,
                     const std::function<Result(const Problem& leg)>& solve_leg) {
  auto legs = legProblems(problem);
  if (!legs) return Result::failure(SolveStatus::kInvalidInput, legs.error());
  if (legs->size() == 1) return solve_leg(legs->front());

  Result chain;
  chain.status = SolveStatus::kOk;
  chain.path.dim = problem.dim;
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;  // per key, per leg
  std::vector<std::string> messages;
  std::optional<double> start_pitch_error, goal_pitch_error;
  double objective = 0.0;
  bool have_objective = true;
  for (std::size_t k = 0; k < legs->size(); ++k) {
    const Problem& leg = (*legs)[k];
    Result result = solve_leg(leg);
    if (!result.ok()) {
      const std::string where = "leg " + std::to_string(k) + " of " + std::to_string(legs->size()) +
                                " (junction " + std::to_string(k) + " to " + std::to_string(k + 1) +
                                ")";
      Result failed = Result::failure(result.status, where + ": " + result.message);
      failed.diagnostics.set("failed_leg", static_cast<std::int64_t>(k));
      return failed;
    }
    // A declared end-pitch error (conformance convention) belongs to the path's own ends.
    const auto declared = [&](std::string_view key) -> std::optional<double> {
      const DiagnosticValue* value = result.diagnostics.find(key);
      if (value == nullptr || !std::holds_alternative<double>(*value)) return std::nullopt;
      return std::get<double>(*value);
    };
    if (k == 0) start_pitch_error = declared("start_pitch_error_deg");
    if (k + 1 == legs->size()) goal_pitch_error = declared("goal_pitch_error_deg");
    for (auto& segment : result.path.segments) chain.path.segments.push_back(std::move(segment));
    addOptional(chain.summary.iterations, result.summary.iterations);
    addOptional(chain.summary.evaluations, result.summary.evaluations);
    // What a leg leaves free by design, the chain does too (the harness then does not check it).
    chain.summary.free_end_pitch = chain.summary.free_end_pitch || result.summary.free_end_pitch;
    chain.summary.free_end_speed = chain.summary.free_end_speed || result.summary.free_end_speed;
    if (result.summary.objective) {
      objective += *result.summary.objective;
    } else {
      have_objective = false;
    }
    for (const auto& [key, value] : result.diagnostics.entries()) {
      std::size_t index = 0;
      while (index < keys.size() && keys[index] != key) ++index;
      if (index == keys.size()) {
        keys.push_back(key);
        values.emplace_back(legs->size());
      }
      values[index][k] = diagnosticText(value);
    }
    if (!result.message.empty() && result.message != "ok" &&
        std::find(messages.begin(), messages.end(), result.message) == messages.end()) {
      messages.push_back(result.message);
    }
  }
  if (have_objective) chain.summary.objective = objective;
  chain.summary.path_kind = PathKind::kAnswer;
  chain.message = "ok: chain of " + std::to_string(legs->size()) +
                  " legs through the waypoints (G1 joins; free headings: bisectors of the "
                  "adjacent legs)";
  for (const auto& message : messages) chain.message += "; " + message;
  chain.diagnostics.set("legs", static_cast<std::int64_t>(legs->size()));
  if (start_pitch_error) chain.diagnostics.set("start_pitch_error_deg", *start_pitch_error);
  if (goal_pitch_error) chain.diagnostics.set("goal_pitch_error_deg", *goal_pitch_error);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    std::string joined;
    for (std::size_t k = 0; k < values[i].size(); ++k) joined += (k ? ";" : "") + values[i][k];
    chain.diagnostics.set("leg_" + keys[i], joined);
  }
  return chain;
}

}  // namespace smoothbench
