// One field list per parameter struct drives its strict YAML reader, its JSON echo and its range
// checks, so adding a parameter is one line. docs/params.md shows the pattern.
//
//   struct FooParams {
//     double radius_m = 0.5;           ///< spec §x
//     double lean_step_rad = deg2rad(5);
//     int max_iterations = 100;
//     GridParams grid;                 // a nested struct with its own fields()
//
//     template <class Self, class Visit>
//     static void fields(Self& p, Visit&& v) {
//       v("radius_m", p.radius_m, params::positive());
//       v("lean_step_deg", p.lean_step_rad, params::degrees(params::between(0, 90)));
//       v("max_iterations", p.max_iterations, params::atLeast(1));
//       v("grid", p.grid);
//     }
//   };
//
//   FooParams p = params::readYamlFile<FooParams>(path);   // file:line:key errors, unknown keys
//   nlohmann::json echo = params::toJson(p);                // the same keys and file units
//   std::vector<std::string> bad = params::validate(p);     // "radius_m: expected ..., got ..."
//
// Keys absent from a file keep their defaults (a file may override a few fields); unknown keys
// and out-of-range values are errors. Numbers are written in file units (degrees for angles, the
// only conversion), so a JSON echo read back as YAML gives the same parameters.
#pragma once

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "manava/core/error.h"
#include "manava/core/yaml_input.h"

namespace manava::params {

/// The accepted range of a number, in file units, and the file-to-code scale.
struct Check {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is excluded
  bool max_open = false;  ///< max itself is excluded
  double to_code = 1.0;   ///< value in code = value in file * to_code (degrees: pi / 180)
  std::string unit;       ///< file unit for messages ("deg"), empty for none

  /// Whether `file_value` (in file units) is accepted.
  bool accepts(double file_value) const;
  /// What is accepted, for messages: "a number > 0", "a number in [0, 1)", "an integer >= 1".
  std::string describe(bool integer) const;
};

/// A range with the given bounds (infinite bounds for none).
inline Check range(double lo, double hi, bool lo_open = false, bool hi_open = false) {
  Check c;
  c.min = lo;
  c.max = hi;
  c.min_open = lo_open;
  c.max_open = hi_open;
  return c;
}
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline Check any() { return {}; }
/// > 0
inline Check positive() { return range(0.0, kInf, true); }
/// >= 0
inline Check nonNegative() { return range(0.0, kInf); }
/// >= lo
inline Check atLeast(double lo) { return range(lo, kInf); }
/// > lo
inline Check above(double lo) { return range(lo, kInf, true); }
/// [lo, hi]
inline Check between(double lo, double hi) { return range(lo, hi); }
/// [0, 1]
inline Check fraction() { return between(0.0, 1.0); }
/// The same range read as degrees in files and stored as radians in code.
Check degrees(Check range);
/// Excludes the upper bound: halfOpen(between(0, 1)) is [0, 1).
inline Check halfOpen(Check c) {
  c.max_open = true;
  return c;
}

/// Spellings of an enum's values in files: `v("mode", p.mode, params::names<Mode>({{"fast", Mode::kFast}}))`.
template <class E>
struct Names {
  std::vector<std::pair<std::string, E>> table;
};
template <class E>
Names<E> names(std::vector<std::pair<std::string, E>> table) {
  return Names<E>{std::move(table)};
}

/// A parameter struct: has `template <class Self, class V> static void fields(Self&, V&&)`.
template <class P>
concept Fielded = requires(P& p) {
  P::fields(p, [](const char*, auto&, auto&&...) {});
};

template <class T>
constexpr bool kIsNumber = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

template <class T>
struct IsStringMap : std::false_type {};
template <class V>
struct IsStringMap<std::map<std::string, V>> : std::true_type {};

namespace detail {

std::string formatNumber(double v);
std::string joinNames(const std::vector<std::string>& names);
/// Throws the InputError for an unknown key of `node` not in `known`.
void rejectUnknown(const YamlValue& node, const std::vector<std::string>& known);

template <class T>
void readValue(const YamlValue& v, T& out, const Check& c, IssueCollector& issues);

template <class E>
void readValue(const YamlValue& v, E& out, const Names<E>& n, IssueCollector& issues) {
  const std::string s = v.asString();
  std::vector<std::string> spelled;
  for (const auto& [name, value] : n.table) {
    if (name == s) {
      out = value;
      return;
    }
    spelled.push_back(name);
  }
  issues.add(v.issue("one of " + joinNames(spelled), v.describe()));
}

template <class P>
void readFields(const YamlValue& node, P& p, IssueCollector& issues);

template <class T, class... Spec>
void readAny(const YamlValue& v, T& out, IssueCollector& issues, const Spec&... spec) {
  if constexpr (Fielded<T>) {
    readFields(v, out, issues);
  } else if constexpr (IsStringMap<T>::value) {
    if (!v.isMap()) v.fail("a mapping of names to values", v.describe());
    for (const std::string& k : v.keys()) {
      auto [it, fresh] = out.try_emplace(k);
      readAny(v.at(k), it->second, issues, spec...);
    }
  } else if constexpr (std::is_same_v<T, bool>) {
    out = v.asBool();
  } else if constexpr (std::is_same_v<T, std::string>) {
    out = v.asString();
  } else if constexpr (std::is_enum_v<T>) {
    readValue(v, out, spec..., issues);
  } else {
    static_assert(kIsNumber<T>, "params: unsupported field type");
    if constexpr (sizeof...(Spec) == 0) {
      readValue(v, out, Check{}, issues);
    } else {
      readValue(v, out, spec..., issues);
    }
  }
}

template <class T>
void readValue(const YamlValue& v, T& out, const Check& c, IssueCollector& issues) {
  const double x = std::is_integral_v<T> ? static_cast<double>(v.asInt()) : v.asDouble();
  if (!c.accepts(x)) {
    issues.add(v.issue(c.describe(std::is_integral_v<T>), formatNumber(x) + (c.unit.empty() ? "" : " " + c.unit)));
    return;
  }
  out = static_cast<T>(x * c.to_code);
}

template <class P>
void readFields(const YamlValue& node, P& p, IssueCollector& issues) {
  if (!node.isMap()) node.fail("a mapping of parameters", node.describe());
  std::vector<std::string> known;
  P::fields(p, [&](const char* key, auto&, const auto&...) { known.emplace_back(key); });
  rejectUnknown(node, known);
  P::fields(p, [&](const char* key, auto& field, const auto&... spec) {
    if (auto v = node.find(key)) readAny(*v, field, issues, spec...);
  });
}

template <class T, class... Spec>
nlohmann::json jsonOf(const T& value, const Spec&... spec);

template <class P>
nlohmann::json jsonFields(const P& p) {
  nlohmann::json out = nlohmann::json::object();
  P::fields(p, [&](const char* key, const auto& field, const auto&... spec) { out[key] = jsonOf(field, spec...); });
  return out;
}

template <class T, class... Spec>
nlohmann::json jsonOf(const T& value, const Spec&... spec) {
  if constexpr (Fielded<T>) {
    return jsonFields(value);
  } else if constexpr (IsStringMap<T>::value) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : value) out[k] = jsonOf(v, spec...);
    return out;
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [name, e] : (spec.table, ...)) {
      if (e == value) return name;
    }
    return static_cast<long long>(value);
  } else if constexpr (kIsNumber<T> && sizeof...(Spec) == 1) {
    const double scale = (spec.to_code, ...);
    if (scale == 1.0) return value;
    return static_cast<double>(value) / scale;
  } else {
    return value;
  }
}

template <class P>
void validateFields(const P& p, const std::string& prefix, std::vector<std::string>& bad);

template <class T, class... Spec>
void validateAny(const T& value, const std::string& key, std::vector<std::string>& bad, const Spec&... spec) {
  if constexpr (Fielded<T>) {
    validateFields(value, key + ".", bad);
  } else if constexpr (IsStringMap<T>::value) {
    for (const auto& [k, v] : value) validateAny(v, key + "." + k, bad, spec...);
  } else if constexpr (kIsNumber<T> && sizeof...(Spec) == 1) {
    const Check& c = (spec, ...);
    const double x = static_cast<double>(value) / c.to_code;
    if (!std::isfinite(x) || !c.accepts(x)) {
      bad.push_back(key + ": expected " + c.describe(std::is_integral_v<T>) + ", got " + formatNumber(x) +
                    (c.unit.empty() ? "" : " " + c.unit));
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) bad.push_back(key + ": expected a finite number, got " + formatNumber(value));
  }
}

template <class P>
void validateFields(const P& p, const std::string& prefix, std::vector<std::string>& bad) {
  P::fields(p, [&](const char* key, const auto& field, const auto&... spec) {
    validateAny(field, prefix + key, bad, spec...);
  });
}

}  // namespace detail

/// Overwrites the fields of `p` present in `node` (a mapping). Collects every bad value and
/// throws one InputError with all of them (file, line, key path, expected, got); an unknown key
/// throws at once. Struct-level checks (`p.validate()`) are the caller's.
template <Fielded P>
void readYaml(const YamlValue& node, P& p) {
  IssueCollector issues;
  detail::readFields(node, p, issues);
  issues.throwIfAny();
}

/// Defaults overridden by the file at `path`.
template <Fielded P>
P readYamlFile(const std::filesystem::path& path, P defaults = {}) {
  readYaml(loadYamlFile(path), defaults);
  return defaults;
}

/// Every field under its file key, in file units.
template <Fielded P>
nlohmann::json toJson(const P& p) {
  return detail::jsonFields(p);
}

/// One message per field outside its range ("grid.cell: expected a number > 0, got -1"); empty
/// when every field is in range. Relations between fields are the struct's own validate().
template <Fielded P>
std::vector<std::string> validate(const P& p) {
  std::vector<std::string> bad;
  detail::validateFields(p, "", bad);
  return bad;
}

/// The dotted keys of every field, in declaration order (docs, tests, `--help`).
template <Fielded P>
std::vector<std::string> keys(const P& p = {}) {
  std::vector<std::string> out;
  P::fields(p, [&](const char* key, const auto& field, const auto&...) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (Fielded<T>) {
      for (const std::string& k : keys(field)) out.push_back(std::string(key) + "." + k);
    } else {
      out.emplace_back(key);
    }
  });
  return out;
}

}  // namespace manava::params
