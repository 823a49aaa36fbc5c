#include "bench/scenario/scenario_writer.hpp"

#include "bench/io/path_json.hpp"

namespace smoothbench {
namespace {

OutputJson poseToJson(const Pose& pose) {
  OutputJson out = OutputJson::object();
  out["position"] = pointToJson(pose.position);
  out["yaw_deg"] = numberToJson(pose.yaw_deg);
  out["pitch_deg"] = numberToJson(pose.pitch_deg);
  if (pose.speed) out["speed"] = numberToJson(*pose.speed);
  return out;
}

OutputJson waypointToJson(const Waypoint& waypoint) {
  OutputJson out = OutputJson::object();
  out["position"] = pointToJson(waypoint.position);
  if (waypoint.heading) {
    out["yaw_deg"] = numberToJson(waypoint.heading->yaw_deg);
    out["pitch_deg"] = numberToJson(waypoint.heading->pitch_deg);
  }
  if (waypoint.speed) out["speed"] = numberToJson(*waypoint.speed);
  return out;
}

}  // namespace

OutputJson scenarioToJson(const Problem& problem) {
  OutputJson out = OutputJson::object();
  out["name"] = problem.name;
  out["description"] = problem.description;
  out["degree"] = problem.degree;
  out["start"] = poseToJson(problem.start);
  if (!problem.waypoints.empty()) {
    OutputJson waypoints = OutputJson::array();
    for (const auto& waypoint : problem.waypoints) waypoints.push_back(waypointToJson(waypoint));
    out["waypoints"] = std::move(waypoints);
  }
  out["goal"] = poseToJson(problem.goal);
  out["end_curvature_zero"] = problem.end_curvature_zero;
  if (!problem.control_points.empty()) {
    OutputJson points = OutputJson::array();
    for (const auto& point : problem.control_points) {
      points.push_back(point ? pointToJson(*point) : OutputJson(nullptr));
    }
    out["control_points"] = std::move(points);
  }
  OutputJson weights = OutputJson::array();
  for (const auto& entry : problem.weights) {
    OutputJson numbers = OutputJson::array();
    for (double w : entry) numbers.push_back(numberToJson(w));
    weights.push_back(std::move(numbers));
  }
  out["weights"] = std::move(weights);
  out["turning_radius"] = numberToJson(problem.turning_radius);
  out["max_climb_deg"] = numberToJson(problem.max_climb_deg);
  OutputJson obstacles = OutputJson::array();
  for (const auto& obstacle : problem.obstacles) {
    OutputJson o = OutputJson::object();
    o["center"] = pointToJson(obstacle.center);
    o["radius"] = numberToJson(obstacle.radius);
    obstacles.push_back(std::move(o));
  }
  out["obstacles"] = std::move(obstacles);
  out["tags"] = problem.tags;
  return out;
}

}  // namespace smoothbench
