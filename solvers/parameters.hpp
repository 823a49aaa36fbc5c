// Solver parameters, declared by name with type, default and range, so that the CLI and the
// runner can list, set and validate them without knowing the solver.
#pragma once

#include <cstddef>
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

/// The allowed values of a numeric parameter: an interval whose ends are each open or closed,
/// e.g. (0, 1e9] for a radius. resolveParams checks it (the one check: solvers do not repeat it)
/// and `smoothbench list` prints it as text().
struct ParamRange {
  enum class End { kClosed, kOpen };
  double lower = 0.0;
  double upper = 0.0;
  End lower_end = End::kClosed;
  End upper_end = End::kClosed;

  static constexpr ParamRange closed(double lower, double upper) {  // [lower, upper]
    return {lower, upper, End::kClosed, End::kClosed};
  }
  static constexpr ParamRange open(double lower, double upper) {  // (lower, upper)
    return {lower, upper, End::kOpen, End::kOpen};
  }
  static constexpr ParamRange openClosed(double lower, double upper) {  // (lower, upper]
    return {lower, upper, End::kOpen, End::kClosed};
  }
  static constexpr ParamRange closedOpen(double lower, double upper) {  // [lower, upper)
    return {lower, upper, End::kClosed, End::kOpen};
  }

  /// Whether `value` lies in the range (NaN never does).
  bool contains(double value) const;
  /// "[0, 1e+06]", "(0, 1e+09]", "(0, 90)": the form of resolveParams' messages and of `list`.
  std::string text() const;
};

/// "closed" or "open" (the `list --format json` keys min_bound, max_bound).
std::string_view endName(ParamRange::End end);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kReal;
  std::string description;           // one line, with the unit
  double default_number = 0.0;       // kReal, kInteger
  ParamRange range;                  // kReal, kInteger (integers: closed at both ends)
  std::vector<std::string> choices;  // kChoice: allowed values
  std::string default_choice;        // kChoice

  static ParamSpec real(std::string name, double default_value, ParamRange range,
                        std::string description);
  /// An integer in [min, max].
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

/// A complete, validated set of values for one solver's declared parameters. Only resolveParams
/// makes a non-empty one, so every value a solver reads has passed its spec's type and range
/// check (an empty one, default-constructed, makes every lookup throw std::logic_error).
class ParamValues {
 public:
  ParamValues() = default;

  double real(std::string_view name) const;   // kReal or kInteger
  long integer(std::string_view name) const;  // kInteger
  const std::string& choice(std::string_view name) const;
  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }
  const ParamSettings& all() const { return values_; }

  /// Whether these values were resolved from this very `specs` object (by address; meaningful for
  /// specs that outlive the values, as a solver's parameters() does). Then realAt() reads a number
  /// by the spec's index without a name lookup (for reads inside every timed solve).
  bool resolvedFrom(const std::vector<ParamSpec>& specs) const { return specs_ == &specs; }
  /// The value of specs[index] (kReal or kInteger) for the `specs` of resolvedFrom(); throws
  /// std::logic_error for an index out of range or of a choice.
  double realAt(std::size_t index) const {
    if (index >= numbers_.size() || !numeric_[index]) throwNotANumberAt(index);
    return numbers_[index];
  }

 private:
  ParamValues(ParamSettings values, const std::vector<ParamSpec>& specs);
  friend Expected<ParamValues> resolveParams(const std::vector<ParamSpec>& specs,
                                             const ParamSettings& given);
  [[noreturn]] void throwNotANumberAt(std::size_t index) const;

  ParamSettings values_;
  const std::vector<ParamSpec>* specs_ = nullptr;
  std::vector<double> numbers_;  // in the order of *specs_; a choice's entry is unused
  std::vector<unsigned char> numeric_;  // whether specs_[i] is kReal or kInteger
};

/// Checks `given` against `specs` (known names, types, ranges, choices) and fills in defaults.
/// The error names the parameter, the value and the rule, e.g.
///   "parameter 'w1' = -1: must be in [0, 1e+06]", "parameter 'radius' = 0: must be in (0, 1e+09]".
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
