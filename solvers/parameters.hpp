// Solver parameters, declared by name with type, default and range, so that the CLI and the
// runner can list, set and validate them without knowing the solver.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "solvers/expected.hpp"

namespace smoothbench {

enum class ParamType { kReal, kInteger, kChoice };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kReal;
  std::string description;      // one line, with the unit
  double default_number = 0.0;  // kReal, kInteger
  double min = 0.0;             // inclusive bounds for kReal, kInteger
  double max = 0.0;
  std::vector<std::string> choices;  // kChoice: allowed values
  std::string default_choice;        // kChoice

  static ParamSpec real(std::string name, double default_value, double min, double max,
                        std::string description);
  static ParamSpec integer(std::string name, long default_value, long min, long max,
                           std::string description);
  static ParamSpec choice(std::string name, std::vector<std::string> choices,
                          std::string default_choice, std::string description);
};

using ParamValue = std::variant<double, std::string>;

/// Parameter values by name. As given (a setting) it holds only what was set; resolved it holds a
/// value for every declared parameter.
using ParamSettings =
    std::map<std::string, ParamValue, std::less<>>;  // transparent: find(string_view)

/// A complete, validated set of values for one solver's declared parameters.
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(ParamSettings values) : values_(std::move(values)) {}

  double real(std::string_view name) const;   // kReal or kInteger
  long integer(std::string_view name) const;  // kInteger
  const std::string& choice(std::string_view name) const;
  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }
  const ParamSettings& all() const { return values_; }

 private:
  ParamSettings values_;
};

/// Checks `given` against `specs` (known names, types, ranges, choices) and fills in defaults.
/// The error names the parameter, the value and the rule, e.g.
///   "parameter 'w1' = -1: must be in [0, 1e+06]".
Expected<ParamValues> resolveParams(const std::vector<ParamSpec>& specs,
                                    const ParamSettings& given);

/// Parses "name=value" (as given to --set) into `settings`, typed by the named spec.
Status parseParamAssignment(const std::vector<ParamSpec>& specs, std::string_view assignment,
                            ParamSettings& settings);

/// Canonical text of a setting: "w1=0.2;w2=0.8" (names sorted, numbers in shortest round-trip
/// form). Used as the `params` column of results, so equal settings give equal text.
std::string formatParams(const ParamSettings& settings);
/// Inverse of formatParams (numbers become doubles, anything else a string).
Expected<ParamSettings> parseParams(std::string_view text);

/// Shortest decimal text that reads back as exactly `value` ("0.1", "1e-07", "nan", "inf").
std::string formatNumber(double value);

}  // namespace smoothbench
