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

/// File keys grouped in a sub-mapping whose values live in the enclosing (flat) struct:
/// `v("speeds", p, params::section([](auto& p, auto&& v) { v("nominal_mps", p.nominal_speed_mps); }))`.
/// Read, echoed and checked like a nested struct.
template <class F>
struct Section {
  F fields;
};
template <class F>
Section<F> section(F fields) {
  return Section<F>{std::move(fields)};
}

/// A field with its own reader, `read(const YamlValue&, Field&, IssueCollector&)`, for a second
/// spelling such as a list form; it is echoed and checked as the field's kind. With `echo` false
/// it is an alias that writes fields echoed under their own keys (skipped by toJson/validate).
template <class F>
struct Custom {
  F read;
  bool echo = true;
};
template <class F>
Custom<F> custom(F read) {
  return Custom<F>{std::move(read), true};
}
template <class F>
Custom<F> alias(F read) {
  return Custom<F>{std::move(read), false};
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

template <class T>
struct IsSection : std::false_type {};
template <class F>
struct IsSection<Section<F>> : std::true_type {};
template <class T>
struct IsCustom : std::false_type {};
template <class F>
struct IsCustom<Custom<F>> : std::true_type {};
/// The spec pack is one Section / one Custom.
template <class... Spec>
constexpr bool kSection = sizeof...(Spec) == 1 && (IsSection<std::decay_t<Spec>>::value && ...);
template <class... Spec>
constexpr bool kCustom = sizeof...(Spec) == 1 && (IsCustom<std::decay_t<Spec>>::value && ...);
/// An alias field: read only.
template <class... Spec>
bool isAlias(const Spec&... spec) {
  if constexpr (kCustom<Spec...>) {
    return !(spec.echo && ...);
  } else {
    return false;
  }
}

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

template <class List>
void readFieldList(const YamlValue& node, List&& list, IssueCollector& issues);
template <class P>
void readFields(const YamlValue& node, P& p, IssueCollector& issues);

template <class T, class... Spec>
void readAny(const YamlValue& v, T& out, IssueCollector& issues, const Spec&... spec) {
  if constexpr (kSection<Spec...>) {
    readFieldList(
        v, [&](auto&& visit) { (spec.fields(out, visit), ...); }, issues);
  } else if constexpr (kCustom<Spec...>) {
    (spec.read(v, out, issues), ...);
  } else if constexpr (Fielded<T>) {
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

/// `list(visitor)` calls the visitor on each field (a struct's `fields`, or a section's).
template <class List>
void readFieldList(const YamlValue& node, List&& list, IssueCollector& issues) {
  if (!node.isMap()) node.fail("a mapping of parameters", node.describe());
  std::vector<std::string> known;
  list([&](const char* key, auto&, const auto&...) { known.emplace_back(key); });
  rejectUnknown(node, known);
  list([&](const char* key, auto& field, const auto&... spec) {
    if (auto v = node.find(key)) readAny(*v, field, issues, spec...);
  });
}

template <class P>
void readFields(const YamlValue& node, P& p, IssueCollector& issues) {
  readFieldList(
      node, [&](auto&& visit) { P::fields(p, visit); }, issues);
}

template <class T, class... Spec>
nlohmann::json jsonOf(const T& value, const Spec&... spec);

template <class List>
nlohmann::json jsonFieldList(List&& list) {
  nlohmann::json out = nlohmann::json::object();
  list([&](const char* key, const auto& field, const auto&... spec) {
    if (!isAlias(spec...)) out[key] = jsonOf(field, spec...);
  });
  return out;
}

template <class P>
nlohmann::json jsonFields(const P& p) {
  return jsonFieldList([&](auto&& visit) { P::fields(p, visit); });
}

template <class T, class... Spec>
nlohmann::json jsonOf(const T& value, const Spec&... spec) {
  if constexpr (kSection<Spec...>) {
    return jsonFieldList([&](auto&& visit) { (spec.fields(value, visit), ...); });
  } else if constexpr (kCustom<Spec...>) {
    return jsonOf(value);
  } else if constexpr (Fielded<T>) {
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

template <class List>
void validateFieldList(List&& list, const std::string& prefix, std::vector<std::string>& bad);
template <class P>
void validateFields(const P& p, const std::string& prefix, std::vector<std::string>& bad);

template <class T, class... Spec>
void validateAny(const T& value, const std::string& key, std::vector<std::string>& bad, const Spec&... spec) {
  if constexpr (kSection<Spec...>) {
    validateFieldList([&](auto&& visit) { (spec.fields(value, visit), ...); }, key + ".", bad);
  } else if constexpr (kCustom<Spec...>) {
    if (!isAlias(spec...)) validateAny(value, key, bad);
  } else if constexpr (Fielded<T>) {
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

template <class List>
void validateFieldList(List&& list, const std::string& prefix, std::vector<std::string>& bad) {
  list(
      [&](const char* key, const auto& field, const auto&... spec) { validateAny(field, prefix + key, bad, spec...); });
}

template <class P>
void validateFields(const P& p, const std::string& prefix, std::vector<std::string>& bad) {
  validateFieldList([&](auto&& visit) { P::fields(p, visit); }, prefix, bad);
}

template <class List>
void keyList(List&& list, const std::string& prefix, std::vector<std::string>& out);

/// One specialization per struct (not per caller's lambda): an alias whose field is the struct
/// itself would otherwise instantiate new visitor types without end.
template <class P>
void keyFields(const P& p, const std::string& prefix, std::vector<std::string>& out) {
  keyList([&](auto&& visit) { P::fields(p, visit); }, prefix, out);
}

template <class T, class... Spec>
void keysOf(const T& field, const std::string& key, std::vector<std::string>& out, const Spec&... spec) {
  if constexpr (kSection<Spec...>) {
    keyList([&](auto&& visit) { (spec.fields(field, visit), ...); }, key + ".", out);
  } else if constexpr (Fielded<T>) {
    if (isAlias(spec...)) {
      out.push_back(key);
    } else {
      keyFields(field, key + ".", out);
    }
  } else {
    out.push_back(key);
  }
}

template <class List>
void keyList(List&& list, const std::string& prefix, std::vector<std::string>& out) {
  list([&](const char* key, const auto& field, const auto&... spec) { keysOf(field, prefix + key, out, spec...); });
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
  detail::keyFields(p, "", out);
  return out;
}

}  // namespace manava::params
