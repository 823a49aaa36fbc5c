#include "bench/io/path_json.hpp"

#include <cmath>
#include <string>
#include <variant>

#include "solvers/overloaded.hpp"

namespace smoothbench {
namespace {

constexpr bool kAllowNonFinite = true;

Expected<double> readValue(const JsonCursor& value, bool required) {
  if (value.absent()) {
    if (required) return value.missingError("a number");
    return 0.0;
  }
  return value.numberOrNonFinite();
}

Expected<Segment> readSegment(const JsonCursor& value) {
  if (!value.isObject()) return value.error("must be an object with a string 'type'");
  auto type = value.member("type").string();
  if (!type) return Error{type.error()};
  if (*type == "bezier") {
    const JsonCursor points = value.member("control_points");
    const std::size_t count = points.size();
    if (count == 0 || count > static_cast<std::size_t>(kMaxDegree + 1)) {
      return points.error("must hold 1 to " + std::to_string(kMaxDegree + 1) + " points");
    }
    ControlPoints control;
    for (std::size_t i = 0; i < count; ++i) {
      const int dim = i == 0 ? 0 : static_cast<int>(control.cols());
      auto point = points.element(i).point(dim, kAllowNonFinite);
      if (!point) return Error{point.error()};
      if (i == 0) control.resize(static_cast<Eigen::Index>(count), point->size());
      control.row(static_cast<Eigen::Index>(i)) = point->transpose();
    }
    return Segment{BezierSegment{BezierCurve(std::move(control))}};
  }
  if (*type == "arc") {
    ArcSegment arc;
    auto center = value.member("center").point(0, kAllowNonFinite);
    if (!center) return Error{center.error()};
    arc.center = *center;
    auto radius = readValue(value.member("radius"), true);
    auto start = readValue(value.member("start_angle"), true);
    auto sweep = readValue(value.member("sweep"), true);
    auto climb = readValue(value.member("climb"), false);
    for (const auto* number : {&radius, &start, &sweep, &climb}) {
      if (!*number) return Error{number->error()};
    }
    arc.radius = *radius;
    arc.start_angle = *start;
    arc.sweep = *sweep;
    arc.climb = *climb;
    return Segment{arc};
  }
  if (*type == "line") {
    auto start = value.member("start").point(0, kAllowNonFinite);
    if (!start) return Error{start.error()};
    auto end = value.member("end").point(static_cast<int>(start->size()), kAllowNonFinite);
    if (!end) return Error{end.error()};
    return Segment{LineSegment{*start, *end}};
  }
  return value.member("type").error("must be \"bezier\", \"arc\" or \"line\"");
}

}  // namespace

OutputJson pointToJson(const Point& point) {
  OutputJson out = OutputJson::array();
  for (Eigen::Index i = 0; i < point.size(); ++i) out.push_back(numberToJson(point[i]));
  return out;
}

OutputJson controlPointsToJson(const ControlPoints& points) {
  OutputJson out = OutputJson::array();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    out.push_back(pointToJson(points.row(i).transpose()));
  }
  return out;
}

OutputJson segmentToJson(const Segment& segment) {
  return std::visit(Overloaded{
                        [](const BezierSegment& s) {
                          OutputJson out;
                          out["type"] = "bezier";
                          out["control_points"] = controlPointsToJson(s.curve.controlPoints());
                          return out;
                        },
                        [](const ArcSegment& s) {
                          OutputJson out;
                          out["type"] = "arc";
                          out["center"] = pointToJson(s.center);
                          out["radius"] = numberToJson(s.radius);
                          out["start_angle"] = numberToJson(s.start_angle);
                          out["sweep"] = numberToJson(s.sweep);
                          out["climb"] = numberToJson(s.climb);
                          return out;
                        },
                        [](const LineSegment& s) {
                          OutputJson out;
                          out["type"] = "line";
                          out["start"] = pointToJson(s.start);
                          out["end"] = pointToJson(s.end);
                          return out;
                        },
                    },
                    segment);
}

OutputJson pathToJson(const Path& path) {
  OutputJson out = OutputJson::array();
  for (const auto& segment : path.segments) out.push_back(segmentToJson(segment));
  return out;
}

OutputJson singleCurveControlPointsToJson(const Path& path) {
  if (path.segments.size() != 1) return nullptr;
  const auto* bezier = std::get_if<BezierSegment>(&path.segments.front());
  if (!bezier) return nullptr;
  return controlPointsToJson(bezier->curve.controlPoints());
}

Expected<Path> readPath(const JsonCursor& segments) {
  Path path;
  if (segments.absent()) return path;
  if (!segments.isArray()) return segments.error("must be an array of segments");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const JsonCursor item = segments.element(i);
    auto segment = readSegment(item);
    if (!segment) return Error{segment.error()};
    const int dim = segmentDim(*segment);
    if (i == 0) path.dim = dim;
    if (dim != path.dim) {
      return item.error("has dim " + std::to_string(dim) + ", the first segment " +
                        std::to_string(path.dim) + " (segments of mixed dimension)");
    }
    path.segments.push_back(std::move(*segment));
  }
  return path;
}

OutputJson obstaclesToJson(const std::vector<Obstacle>& obstacles) {
  OutputJson array = OutputJson::array();
  for (const Obstacle& obstacle : obstacles) {
    OutputJson item = OutputJson::object();
    item["center"] = pointToJson(obstacle.center);
    item["radius"] = obstacle.radius;
    array.push_back(std::move(item));
  }
  return array;
}

Expected<std::vector<Obstacle>> readObstacles(const JsonCursor& obstacles) {
  std::vector<Obstacle> out;
  if (obstacles.absent()) return out;
  if (!obstacles.isArray()) return obstacles.error("must be an array of obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const JsonCursor item = obstacles.element(i);
    if (!item.isObject()) return item.error("must be an object {\"center\", \"radius\"}");
    auto center = item.member("center").point(0, kAllowNonFinite);
    if (!center) return Error{center.error()};
    auto radius = readValue(item.member("radius"), true);
    if (!radius) return Error{radius.error()};
    out.push_back(Obstacle{*center, *radius});
  }
  return out;
}

Expected<Path> parsePathJson(std::string_view json_text) {
  auto root = parseJsonDocument(json_text, "path");
  if (!root) return Error{root.error()};
  // A bare array is read as the "segments" member, so messages name "segments[i]" either way.
  InputJson document = InputJson::object();
  if (root->is_object()) {
    document = std::move(*root);
  } else {
    document["segments"] = std::move(*root);
  }
  return readPath(JsonCursor(document, "path").member("segments"));
}

}  // namespace smoothbench
