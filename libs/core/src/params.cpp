#include "manava/core/params.h"

#include <algorithm>
#include <numbers>
#include <sstream>

namespace manava::params {

bool Check::accepts(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Check::describe(bool integer) const {
  const std::string what = integer ? "an integer" : "a number";
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return what + " in " + (min_open ? "(" : "[") + detail::formatNumber(min) + ", " + detail::formatNumber(max) +
           (max_open ? ")" : "]") + u;
  }
  if (has_min) return what + (min_open ? " > " : " >= ") + detail::formatNumber(min) + u;
  if (has_max) return what + (max_open ? " < " : " <= ") + detail::formatNumber(max) + u;
  return what + (unit.empty() ? "" : " (" + unit + ")");
}

Check degrees(Check range) {
  range.to_code = std::numbers::pi / 180.0;
  range.unit = "deg";
  return range;
}

namespace detail {

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void rejectUnknown(const YamlValue& node, const std::vector<std::string>& known) {
  for (const std::string& k : node.keys()) {
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    const YAML::Mark m = [&] {
      for (auto it = node.raw().begin(); it != node.raw().end(); ++it) {
        if (it->first.Scalar() == k) return it->first.Mark();
      }
      return node.raw().Mark();
    }();
    throw InputError(InputIssue{{node.file(), m.line + 1, m.column + 1},
                                node.path().empty() ? k : node.path() + "." + k,
                                "one of the keys " + joinNames(known),
                                "unknown key '" + k + "'"});
  }
}

}  // namespace detail
}  // namespace manava::params
