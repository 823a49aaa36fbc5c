#include "bench/results/json_writer.hpp"

#include <cmath>
#include <variant>

#include "solvers/overloaded.hpp"

namespace smoothbench {

OutputJson numberToJson(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

OutputJson numberToJson(const std::optional<double>& value) {
  return value ? numberToJson(*value) : OutputJson(nullptr);
}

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

OutputJson metricsToJson(const PathMetrics& m) {
  OutputJson out;
  out["length"] = numberToJson(m.length);
  out["max_curvature"] = numberToJson(m.max_curvature);
  out["max_curvature_t"] = numberToJson(m.max_curvature_t);
  out["bending_energy"] = numberToJson(m.bending_energy);
  out["e1"] = numberToJson(m.e1);
  out["e2"] = numberToJson(m.e2);
  out["e3"] = numberToJson(m.e3);
  out["min_speed"] = numberToJson(m.min_speed);
  out["length_error_estimate"] = numberToJson(m.length_error_estimate);
  out["total_curvature"] = numberToJson(m.total_curvature);
  out["curvature_jumps"] = m.curvature_jumps;
  out["max_curvature_jump"] = numberToJson(m.max_curvature_jump);
  out["max_tangent_jump_deg"] = numberToJson(m.max_tangent_jump_deg);
  out["max_join_gap"] = numberToJson(m.max_join_gap);
  out["start_position_error"] = numberToJson(m.start_position_error);
  out["goal_position_error"] = numberToJson(m.goal_position_error);
  out["start_heading_error_deg"] = numberToJson(m.start_heading_error_deg);
  out["goal_heading_error_deg"] = numberToJson(m.goal_heading_error_deg);
  return out;
}

OutputJson diagnosticsToJson(const Diagnostics& diagnostics) {
  OutputJson out = OutputJson::object();
  for (const auto& [key, value] : diagnostics.entries()) {
    out[key] = std::visit(Overloaded{
                              [](std::int64_t v) { return OutputJson(v); },
                              [](double v) { return numberToJson(v); },
                              [](const std::string& v) { return OutputJson(v); },
                          },
                          value);
  }
  return out;
}

OutputJson paramsToJson(const ParamSettings& settings) {
  OutputJson out = OutputJson::object();
  for (const auto& [name, value] : settings) {
    out[name] = std::visit(Overloaded{
                               [](double v) { return numberToJson(v); },
                               [](const std::string& v) { return OutputJson(v); },
                           },
                           value);
  }
  return out;
}

std::string dumpOneMemberPerLine(const OutputJson& value) {
  if (!value.is_object()) return value.dump();
  if (value.empty()) return "{}";
  std::string out = "{";
  bool first = true;
  for (const auto& [key, member] : value.items()) {
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += OutputJson(key).dump() + ": " + member.dump();
  }
  return out + "\n}";
}

}  // namespace smoothbench
