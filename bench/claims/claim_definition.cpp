#include "bench/claims/claim_definition.hpp"

#include <fmt/format.h>

#include <regex>
#include <set>

#include "bench/io/atomic_write.hpp"
#include "bench/io/json_reader.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

Expected<std::string> optionalString(const JsonCursor& value) {
  if (value.missing()) return std::string();
  return value.string();
}

Expected<ParamCondition> parseCondition(const JsonCursor& value) {
  ParamCondition condition;
  if (!value.isObject()) {
    auto number = value.finiteNumber();
    if (!number) return Error{number.error()};
    condition.equals = *number;
    return condition;
  }
  if (auto status = value.checkKeys({"above", "below"}); !status) return Error{status.error()};
  for (const char* key : {"above", "below"}) {
    const JsonCursor member = value.member(key);
    if (member.missing()) continue;
    auto number = member.finiteNumber();
    if (!number) return Error{number.error()};
    (std::string_view(key) == "above" ? condition.above : condition.below) = *number;
  }
  if (!condition.above && !condition.below) {
    return value.error("must be a number or an object with \"above\" and/or \"below\"");
  }
  return condition;
}

Expected<RowSelector> parseSelector(const JsonCursor& object) {
  if (object.missing()) return object.missingError("a row selector {\"solver\": ..., ...}");
  if (!object.isObject()) return object.error("must be an object {\"solver\": ..., ...}");
  if (auto status = object.checkKeys({"solver", "params", "setting"}); !status) {
    return Error{status.error()};
  }
  RowSelector selector;
  const JsonCursor solver = object.member("solver");
  if (solver.missing()) return solver.missingError("a solver name or a list of them");
  if (solver.isArray()) {
    if (solver.size() == 0) return solver.error("must be a non-empty list of solver names");
    for (std::size_t i = 0; i < solver.size(); ++i) {
      auto name = solver.element(i).string("must be a solver name");
      if (!name || name->empty()) return solver.element(i).error("must be a solver name");
      selector.solvers.push_back(*name);
    }
  } else {
    auto name = solver.string("must be a solver name or a list of them");
    if (!name || name->empty()) return solver.error("must be a solver name or a list of them");
    selector.solvers.push_back(*name);
  }
  const JsonCursor params = object.member("params");
  if (!params.missing()) {
    if (!params.isObject()) return params.error("must be an object of parameter conditions");
    for (auto item = params.value().begin(); item != params.value().end(); ++item) {
      auto condition = parseCondition(params.member(item.key()));
      if (!condition) return Error{condition.error()};
      selector.params[item.key()] = *condition;
    }
  }
  auto setting = optionalString(object.member("setting"));
  if (!setting) return Error{setting.error()};
  selector.setting = *setting;
  return selector;
}

Status checkMetric(const JsonCursor& value, std::string& out) {
  auto metric = value.string("must be a numeric result column (e.g. length, max_curvature)");
  if (!metric) return Error{metric.error()};
  if (!isNumericResultColumn(*metric)) {
    return value.error("must be a numeric result column (e.g. length, max_curvature)");
  }
  out = *metric;
  return okStatus();
}

Expected<double> numberInRange(const JsonCursor& value, double low, double high,
                               std::string_view rule) {
  if (value.missing()) return value.missingError(std::string(rule));
  auto number = value.finiteNumber();
  if (!number) return Error{number.error()};
  if (*number < low || *number > high) return value.error(rule);
  return *number;
}

Expected<RowPairing> parsePairing(const JsonCursor& object) {
  constexpr std::string_view kRule =
      "must be {\"a_metric\": column, \"b_param\": name} or {\"a_param\": name, \"b_metric\": "
      "column}";
  if (!object.isObject()) return object.error(kRule);
  if (auto status = object.checkKeys({"a_metric", "b_param", "a_param", "b_metric"}); !status) {
    return Error{status.error()};
  }
  RowPairing pairing;
  pairing.param_on_a = !object.member("a_param").missing();
  const JsonCursor param = object.member(pairing.param_on_a ? "a_param" : "b_param");
  const JsonCursor metric = object.member(pairing.param_on_a ? "b_metric" : "a_metric");
  if (param.missing() || metric.missing() ||
      !object.member(pairing.param_on_a ? "a_metric" : "b_metric").missing() ||
      !object.member(pairing.param_on_a ? "b_param" : "a_param").missing()) {
    return object.error(kRule);
  }
  auto name = param.string("must be a parameter name");
  if (!name || name->empty()) return param.error("must be a parameter name");
  pairing.param = *name;
  if (auto status = checkMetric(metric, pairing.metric); !status) return Error{status.error()};
  return pairing;
}

constexpr std::string_view kKindRule =
    "must be \"compare\", \"ratio\", \"maximum_near_end\", \"shape_sensitivity\" or "
    "\"bound\"";

// {"kind": "bound", "metric": M | "diagnostic": D, "relation": "at_least" | "at_most",
//  "bound": x, "a": selector}
Status parseBound(const JsonCursor& object, ClaimPredicate& predicate) {
  predicate.kind = PredicateKind::kBound;
  if (auto status = object.checkKeys({"kind", "metric", "diagnostic", "a", "relation", "bound"});
      !status) {
    return status;
  }
  const JsonCursor metric = object.member("metric");
  const JsonCursor diagnostic = object.member("diagnostic");
  if (metric.missing() == diagnostic.missing()) {
    return object.error("a bound needs exactly one of \"metric\" and \"diagnostic\"");
  }
  if (!metric.missing()) {
    if (auto status = checkMetric(metric, predicate.metric); !status) return status;
  } else {
    auto key = diagnostic.string("must be the name of a numeric diagnostic (e.g. rcond)");
    if (!key) return Error{key.error()};
    if (key->empty()) return diagnostic.error("must be the name of a numeric diagnostic");
    predicate.diagnostic = *key;
  }
  auto a = parseSelector(object.member("a"));
  if (!a) return Error{a.error()};
  predicate.a = *a;
  const JsonCursor relation = object.member("relation");
  auto text = relation.string("must be \"at_least\" or \"at_most\"");
  if (!text) return Error{text.error()};
  if (*text != "at_least" && *text != "at_most") {
    return relation.error("must be \"at_least\" or \"at_most\"");
  }
  predicate.relation = *text;
  const JsonCursor bound = object.member("bound");
  if (bound.missing()) return bound.missingError("a finite number");
  auto value = bound.finiteNumber();
  if (!value) return Error{value.error()};
  predicate.bound = *value;
  return okStatus();
}

Expected<ClaimPredicate> parsePredicate(const JsonCursor& object) {
  if (!object.isObject()) return object.error("must be an object");
  auto kind = object.member("kind").string(std::string(kKindRule));
  if (!kind) return Error{kind.error()};
  ClaimPredicate predicate;
  const JsonCursor relation = object.member("relation");
  if (*kind == "compare" || *kind == "ratio") {
    const bool compare = *kind == "compare";
    predicate.kind = compare ? PredicateKind::kCompare : PredicateKind::kRatio;
    if (auto status = object.checkKeys(
            {"kind", "metric", "a", "b", "relation", compare ? "tolerance" : "bound", "pair"});
        !status) {
      return Error{status.error()};
    }
    if (const JsonCursor pair = object.member("pair"); !pair.missing()) {
      auto pairing = parsePairing(pair);
      if (!pairing) return Error{pairing.error()};
      predicate.pair = *pairing;
    }
    if (auto status = checkMetric(object.member("metric"), predicate.metric); !status) {
      return Error{status.error()};
    }
    auto a = parseSelector(object.member("a"));
    if (!a) return Error{a.error()};
    auto b = parseSelector(object.member("b"));
    if (!b) return Error{b.error()};
    predicate.a = *a;
    predicate.b = *b;
    const std::string rule = compare ? "must be \"less\" or \"greater\""
                                     : "must be \"at_least\", \"at_most\" or \"within\"";
    auto text = relation.string(rule);
    if (!text) return Error{text.error()};
    const bool known = compare ? (*text == "less" || *text == "greater")
                               : (*text == "at_least" || *text == "at_most" || *text == "within");
    if (!known) return relation.error(rule);
    predicate.relation = *text;
    if (compare) {
      const JsonCursor tolerance = object.member("tolerance");
      if (!tolerance.missing()) {
        auto value = numberInRange(tolerance, 0.0, 1.0, "must be a relative tolerance in [0, 1]");
        if (!value) return Error{value.error()};
        predicate.tolerance = *value;
      }
    } else {
      auto bound = numberInRange(object.member("bound"), 0.0, 1e300, "must be a number >= 0");
      if (!bound) return Error{bound.error()};
      if (predicate.relation != "within" && !(*bound > 0)) {
        return object.member("bound").error("must be > 0 for at_least and at_most");
      }
      predicate.bound = *bound;
    }
  } else if (*kind == "maximum_near_end") {
    predicate.kind = PredicateKind::kMaximumNearEnd;
    if (auto status = object.checkKeys({"kind", "a", "within"}); !status) {
      return Error{status.error()};
    }
    auto a = parseSelector(object.member("a"));
    if (!a) return Error{a.error()};
    predicate.a = *a;
    predicate.metric = "max_curvature_t";
    auto within = numberInRange(object.member("within"), 0.0, 0.5,
                                "must be a distance to an end in parameter units, in [0, 0.5]");
    if (!within) return Error{within.error()};
    predicate.within = *within;
  } else if (*kind == "shape_sensitivity") {
    predicate.kind = PredicateKind::kShapeSensitivity;
    if (auto status = object.checkKeys({"kind", "a"}); !status) return Error{status.error()};
    auto a = parseSelector(object.member("a"));
    if (!a) return Error{a.error()};
    predicate.a = *a;
  } else if (*kind == "bound") {
    if (auto status = parseBound(object, predicate); !status) return Error{status.error()};
  } else {
    return object.member("kind").error(kKindRule);
  }
  return predicate;
}

bool isTimingColumn(const std::string& name) {
  const ResultColumn* column = findResultColumn(name);
  return column && column->source == ColumnSource::kTiming;
}

Expected<ClaimDefinition> parseClaim(const JsonCursor& object) {
  if (!object.isObject()) return object.error("must be an object");
  if (auto status =
          object.checkKeys({"id", "paper_words", "section", "notes", "needs", "predicates"});
      !status) {
    return Error{status.error()};
  }
  ClaimDefinition claim;
  auto id = object.member("id").string();
  if (!id) return Error{id.error()};
  static const std::regex kId("[a-z0-9-]+");
  if (!std::regex_match(*id, kId)) {
    return object.member("id").error("must be non-empty, only a-z, 0-9 and -");
  }
  claim.id = *id;
  auto words = object.member("paper_words").string();
  if (!words) return Error{words.error()};
  auto section = object.member("section").string();
  if (!section) return Error{section.error()};
  auto notes = optionalString(object.member("notes"));
  if (!notes) return Error{notes.error()};
  auto needs = optionalString(object.member("needs"));
  if (!needs) return Error{needs.error()};
  claim.paper_words = *words;
  claim.section = *section;
  claim.notes = *notes;
  claim.needs = *needs;
  const JsonCursor predicates = object.member("predicates");
  if (!predicates.missing()) {
    if (!predicates.isArray()) return predicates.error("must be a list of predicates");
    for (std::size_t i = 0; i < predicates.size(); ++i) {
      auto predicate = parsePredicate(predicates.element(i));
      if (!predicate) return Error{predicate.error()};
      if (isTimingColumn(predicate->metric)) claim.depends_on_timing = true;
      claim.predicates.push_back(std::move(*predicate));
    }
  }
  if (claim.predicates.empty() && claim.needs.empty()) {
    return predicates.error("must be a non-empty list of predicates (or give \"needs\")");
  }
  return claim;
}

}  // namespace

Expected<std::vector<ClaimDefinition>> parseClaimDefinitions(std::string_view json_text,
                                                             const std::string& source) {
  auto document = parseJsonDocument(json_text, source);
  if (!document) return Error{document.error()};
  const JsonCursor root(*document, source);
  if (!root.isObject()) return root.error("must be an object {\"claims\": [...]}");
  if (auto status = root.checkKeys({"claims"}); !status) return Error{status.error()};
  const JsonCursor list = root.member("claims");
  if (list.missing()) return list.missingError("a list of claims");
  if (!list.isArray()) return list.error("must be a list of claims");
  std::vector<ClaimDefinition> claims;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto claim = parseClaim(list.element(i));
    if (!claim) return Error{claim.error()};
    if (!ids.insert(claim->id).second) {
      return list.element(i).member("id").error("appears twice: claim ids must be unique");
    }
    claims.push_back(std::move(*claim));
  }
  return claims;
}

Expected<std::vector<ClaimDefinition>> loadClaimDefinitions(const std::filesystem::path& file) {
  auto text = readWholeFile(file);
  if (!text) return Error{text.error()};
  return parseClaimDefinitions(*text, file.string());
}

std::string_view predicateKindName(PredicateKind kind) {
  switch (kind) {
    case PredicateKind::kCompare:
      return "compare";
    case PredicateKind::kRatio:
      return "ratio";
    case PredicateKind::kMaximumNearEnd:
      return "maximum_near_end";
    case PredicateKind::kShapeSensitivity:
      return "shape_sensitivity";
    case PredicateKind::kBound:
      return "bound";
  }
  return "";
}

std::string selectorText(const RowSelector& selector) {
  std::string text = fmt::format("{}", fmt::join(selector.solvers, "|"));
  std::vector<std::string> conditions;
  for (const auto& [name, condition] : selector.params) {
    if (condition.equals) conditions.push_back(name + "=" + formatNumber(*condition.equals));
    if (condition.above) conditions.push_back(name + ">" + formatNumber(*condition.above));
    if (condition.below) conditions.push_back(name + "<" + formatNumber(*condition.below));
  }
  if (!conditions.empty()) text += fmt::format(" {}", fmt::join(conditions, ";"));
  if (!selector.setting.empty()) text += " [" + selector.setting + "]";
  return text;
}

}  // namespace smoothbench
