#include "bench/io/path_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace smoothbench {
namespace {

using nlohmann::json;

Expected<Point> readPoint(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() < 2 || value.size() > 3) {
    return Error{"path field '" + field + "': must be a point [x, y] or [x, y, z]"};
  }
  Point point(static_cast<Eigen::Index>(value.size()));
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_number()) return Error{"path field '" + field + "': must hold numbers"};
    point[static_cast<Eigen::Index>(i)] = value[i].get<double>();
  }
  return point;
}

Expected<double> readNumber(const json& object, const char* key, const std::string& field,
                            double fallback, bool required) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) {
    if (required) return Error{"path field '" + field + "." + key + "': missing number"};
    return fallback;
  }
  if (!it->is_number()) return Error{"path field '" + field + "." + key + "': must be a number"};
  return it->get<double>();
}

Expected<Segment> readSegment(const json& value, const std::string& field) {
  if (!value.is_object() || !value.contains("type") || !value["type"].is_string()) {
    return Error{"path field '" + field + "': must be an object with a string 'type'"};
  }
  const std::string type = value["type"].get<std::string>();
  if (type == "bezier") {
    const auto points = value.find("control_points");
    if (points == value.end() || !points->is_array() || points->empty() ||
        points->size() > static_cast<std::size_t>(kMaxDegree + 1)) {
      return Error{"path field '" + field + ".control_points': must hold 1 to " +
                   std::to_string(kMaxDegree + 1) + " points"};
    }
    ControlPoints control;
    for (std::size_t i = 0; i < points->size(); ++i) {
      auto point = readPoint((*points)[i], field + ".control_points[" + std::to_string(i) + "]");
      if (!point) return Error{point.error()};
      if (i == 0) control.resize(static_cast<Eigen::Index>(points->size()), point->size());
      if (point->size() != control.cols()) {
        return Error{"path field '" + field + "': control points of mixed dimension"};
      }
      control.row(static_cast<Eigen::Index>(i)) = point->transpose();
    }
    return Segment{BezierSegment{BezierCurve(std::move(control))}};
  }
  if (type == "arc") {
    ArcSegment arc;
    auto center = readPoint(value.value("center", json()), field + ".center");
    if (!center) return Error{center.error()};
    arc.center = *center;
    auto radius = readNumber(value, "radius", field, 0.0, true);
    auto start = readNumber(value, "start_angle", field, 0.0, true);
    auto sweep = readNumber(value, "sweep", field, 0.0, true);
    auto climb = readNumber(value, "climb", field, 0.0, false);
    for (const auto* number : {&radius, &start, &sweep, &climb}) {
      if (!*number) return Error{number->error()};
    }
    arc.radius = *radius;
    arc.start_angle = *start;
    arc.sweep = *sweep;
    arc.climb = *climb;
    return Segment{arc};
  }
  if (type == "line") {
    auto start = readPoint(value.value("start", json()), field + ".start");
    if (!start) return Error{start.error()};
    auto end = readPoint(value.value("end", json()), field + ".end");
    if (!end) return Error{end.error()};
    return Segment{LineSegment{*start, *end}};
  }
  return Error{"path field '" + field + ".type' = \"" + type +
               "\": must be \"bezier\", \"arc\" or \"line\""};
}

}  // namespace

Expected<Path> parsePathJson(std::string_view json_text) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {
    return Error{std::string("path: not valid JSON: ") + e.what()};
  }
  const json* segments = &root;
  if (root.is_object() && root.contains("segments")) segments = &root["segments"];
  if (!segments->is_array()) return Error{"path: must be an array of segments"};
  Path path;
  for (std::size_t i = 0; i < segments->size(); ++i) {
    auto segment = readSegment((*segments)[i], "segments[" + std::to_string(i) + "]");
    if (!segment) return Error{segment.error()};
    const int dim = segmentDim(*segment);
    if (i == 0) path.dim = dim;
    if (dim != path.dim) return Error{"path: segments of mixed dimension"};
    path.segments.push_back(std::move(*segment));
  }
  return path;
}

}  // namespace smoothbench
