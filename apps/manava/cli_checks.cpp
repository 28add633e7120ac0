// Option validators shared by the subcommands (command.h): strict text checks before conversion.
#include "cli_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace manava::cli {

namespace {

bool parseFinite(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(v) && errno != ERANGE;
}

std::string number(double x) {
  std::string s = std::to_string(x);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

CLI::Validator seedValue() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits = !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits) std::strtoull(s.c_str(), nullptr, 10);
        if (!digits || errno == ERANGE) return "expected an integer in [0, 18446744073709551615], got '" + s + "'";
        return "";
      },
      "UINT64", "seed");
}

CLI::Validator finiteIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0.0;
        if (!parseFinite(s, v) || v < lo || v > hi)
          return "expected a finite number in [" + number(lo) + ", " + number(hi) + "], got '" + s + "'";
        return "";
      },
      "NUMBER in [" + number(lo) + ", " + number(hi) + "]", "finite range");
}

CLI::Validator finiteAbove(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0.0;
        if (!parseFinite(s, v) || !(v > lo) || v > hi)
          return "expected a finite number in (" + number(lo) + ", " + number(hi) + "], got '" + s + "'";
        return "";
      },
      "NUMBER in (" + number(lo) + ", " + number(hi) + "]", "finite range");
}

CLI::Validator integerIn(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        const std::string digits = !s.empty() && s[0] == '-' ? s.substr(1) : s;
        bool ok = !digits.empty() && digits.size() <= 18 && digits.find_first_not_of("0123456789") == std::string::npos;
        if (ok) {
          const long long v = std::strtoll(s.c_str(), nullptr, 10);
          ok = v >= lo && v <= hi;
        }
        if (!ok)
          return "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'";
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "integer range");
}

}  // namespace manava::cli
