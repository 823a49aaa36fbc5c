#include "solvers/parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace smoothbench {
namespace {

const ParamSpec* findSpec(const std::vector<ParamSpec>& specs, std::string_view name) {
  for (const auto& spec : specs) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::string knownNames(const std::vector<ParamSpec>& specs) {
  if (specs.empty()) return "(this solver has no parameters)";
  std::string out;
  for (const auto& spec : specs) out += (out.empty() ? "" : ", ") + spec.name;
  return out;
}

std::string joinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

std::optional<double> parseDouble(std::string_view text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
  return value;
}

Status checkValue(const ParamSpec& spec, const ParamValue& value) {
  const std::string prefix = "parameter '" + spec.name + "'";
  if (spec.type == ParamType::kChoice) {
    const auto* text = std::get_if<std::string>(&value);
    if (!text) {
      return Error{prefix + " = " + formatNumber(std::get<double>(value)) + ": must be one of " +
                   joinChoices(spec.choices)};
    }
    for (const auto& c : spec.choices) {
      if (c == *text) return okStatus();
    }
    return Error{prefix + " = '" + *text + "': must be one of " + joinChoices(spec.choices)};
  }
  const auto* number = std::get_if<double>(&value);
  if (!number) {
    return Error{prefix + " = '" + std::get<std::string>(value) + "': must be a number"};
  }
  if (!std::isfinite(*number)) {
    return Error{prefix + " = " + formatNumber(*number) + ": must be finite"};
  }
  if (spec.type == ParamType::kInteger && std::floor(*number) != *number) {
    return Error{prefix + " = " + formatNumber(*number) + ": must be an integer"};
  }
  if (!spec.range.contains(*number)) {
    return Error{prefix + " = " + formatNumber(*number) + ": must be in " + spec.range.text()};
  }
  return okStatus();
}

}  // namespace

bool ParamRange::contains(double value) const {
  const bool above = lower_end == End::kOpen ? value > lower : value >= lower;
  const bool below = upper_end == End::kOpen ? value < upper : value <= upper;
  return above && below;
}

std::string ParamRange::text() const {
  // Appended piece by piece (a leading "(" + std::string trips GCC 12's -Wrestrict).
  std::string out(lower_end == End::kOpen ? "(" : "[");
  out += formatNumber(lower);
  out += ", ";
  out += formatNumber(upper);
  out += upper_end == End::kOpen ? ")" : "]";
  return out;
}

std::string_view endName(ParamRange::End end) {
  return end == ParamRange::End::kOpen ? "open" : "closed";
}

ParamSpec ParamSpec::real(std::string name, double default_value, ParamRange range,
                          std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = ParamType::kReal;
  spec.default_number = default_value;
  spec.range = range;
  spec.description = std::move(description);
  return spec;
}

ParamSpec ParamSpec::integer(std::string name, long default_value, long min, long max,
                             std::string description) {
  ParamSpec spec = real(std::move(name), static_cast<double>(default_value),
                        ParamRange::closed(static_cast<double>(min), static_cast<double>(max)),
                        std::move(description));
  spec.type = ParamType::kInteger;
  return spec;
}

ParamSpec ParamSpec::choice(std::string name, std::vector<std::string> choices,
                            std::string default_choice, std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = ParamType::kChoice;
  spec.choices = std::move(choices);
  spec.default_choice = std::move(default_choice);
  spec.description = std::move(description);
  return spec;
}

ParamValues::ParamValues(ParamSettings values, const std::vector<ParamSpec>& specs)
    : values_(std::move(values)), specs_(&specs) {
  numbers_.reserve(specs.size());
  numeric_.reserve(specs.size());
  for (const auto& spec : specs) {
    const bool numeric = spec.type != ParamType::kChoice;
    numeric_.push_back(numeric);
    numbers_.push_back(numeric ? std::get<double>(values_.find(spec.name)->second) : 0.0);
  }
}

void ParamValues::throwNotANumberAt(std::size_t index) const {
  throw std::logic_error("parameter #" + std::to_string(index) +
                         (index >= numbers_.size() ? ": out of range" : ": not a number"));
}

double ParamValues::real(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + std::string(name) + "' not set");
  return std::get<double>(it->second);
}

long ParamValues::integer(std::string_view name) const {
  return std::lround(real(name));
}

const std::string& ParamValues::choice(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + std::string(name) + "' not set");
  return std::get<std::string>(it->second);
}

Expected<ParamValues> resolveParams(const std::vector<ParamSpec>& specs,
                                    const ParamSettings& given) {
  ParamSettings resolved;
  for (const auto& [name, value] : given) {
    const ParamSpec* spec = findSpec(specs, name);
    if (!spec) {
      return Error{"parameter '" + name + "': unknown; known parameters: " + knownNames(specs)};
    }
    if (auto status = checkValue(*spec, value); !status) return Error{status.error()};
    resolved[name] = value;
  }
  for (const auto& spec : specs) {
    if (resolved.count(spec.name)) continue;
    if (spec.type == ParamType::kChoice) {
      resolved[spec.name] = spec.default_choice;
    } else {
      resolved[spec.name] = spec.default_number;
    }
  }
  return ParamValues(std::move(resolved), specs);
}

Status parseParamAssignment(const std::vector<ParamSpec>& specs, std::string_view assignment,
                            ParamSettings& settings) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    return Error{"--set '" + std::string(assignment) + "': must have the form name=value"};
  }
  const std::string name(assignment.substr(0, eq));
  const std::string_view text = assignment.substr(eq + 1);
  const ParamSpec* spec = findSpec(specs, name);
  if (!spec) {
    return Error{"parameter '" + name + "': unknown; known parameters: " + knownNames(specs)};
  }
  if (spec->type == ParamType::kChoice) {
    settings[name] = std::string(text);
    return okStatus();
  }
  const auto number = parseDouble(text);
  if (!number) {
    return Error{"parameter '" + name + "' = '" + std::string(text) + "': must be a number"};
  }
  settings[name] = *number;
  return okStatus();
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) return std::to_string(value);
  return std::string(buffer, ptr);
}

std::string formatParams(const ParamSettings& settings) {
  std::string out;
  for (const auto& [name, value] : settings) {
    if (!out.empty()) out += ';';
    out += name + '=';
    if (const auto* number = std::get_if<double>(&value)) {
      out += formatNumber(*number);
    } else {
      out += std::get<std::string>(value);
    }
  }
  return out;
}

Expected<ParamSettings> parseParams(std::string_view text) {
  ParamSettings settings;
  while (!text.empty()) {
    const auto end = text.find(';');
    const std::string_view item = text.substr(0, end);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      return Error{"params '" + std::string(item) + "': must have the form name=value"};
    }
    const std::string name(item.substr(0, eq));
    const std::string_view value = item.substr(eq + 1);
    if (auto number = parseDouble(value)) {
      settings[name] = *number;
    } else {
      settings[name] = std::string(value);
    }
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return settings;
}

}  // namespace smoothbench
