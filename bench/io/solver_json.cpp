#include "bench/io/solver_json.hpp"

#include <cmath>
#include <cstdint>
#include <variant>

#include "solvers/overloaded.hpp"

namespace smoothbench {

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

Expected<Diagnostics> readDiagnostics(const JsonCursor& object) {
  Diagnostics diagnostics;
  if (object.absent()) return diagnostics;
  if (!object.isObject()) return object.error("must be an object of numbers and strings");
  for (const auto& [key, value] : object.value().items()) {
    if (value.is_number_integer()) {
      diagnostics.set(key, value.get<std::int64_t>());
    } else if (value.is_number()) {
      diagnostics.set(key, value.get<double>());
    } else if (value.is_null()) {
      diagnostics.set(key, std::nan(""));
    } else if (value.is_string()) {
      const std::string text = value.get<std::string>();
      if (const auto special = nonFiniteFromText(text)) {
        diagnostics.set(key, *special);
      } else {
        diagnostics.set(key, text);
      }
    } else {
      return object.member(key).error("must be a number or a string");
    }
  }
  return diagnostics;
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

std::string_view pathKindName(PathKind kind) {
  switch (kind) {
    case PathKind::kNone:
      return "none";
    case PathKind::kAnswer:
      return "answer";
    case PathKind::kLastIterate:
      return "last_iterate";
  }
  return "none";
}

Expected<PathKind> readPathKind(const JsonCursor& value) {
  if (value.absent()) return PathKind::kNone;
  if (value.value().is_string()) {
    const std::string name = value.value().get<std::string>();
    for (const PathKind kind : {PathKind::kNone, PathKind::kAnswer, PathKind::kLastIterate}) {
      if (name == pathKindName(kind)) return kind;
    }
  }
  return value.error("must be \"none\", \"answer\" or \"last_iterate\"");
}

}  // namespace smoothbench
