#include "manava/core/status.h"

#include <array>

namespace manava {

std::optional<Status> statusFromString(std::string_view s) {
  constexpr std::array kAll{Status::kExact,      Status::kApproximate, Status::kInvalidStart, Status::kInvalidGoal,
                            Status::kInfeasible, Status::kTimeout,     Status::kInvalidInput};
  for (Status v : kAll) {
    if (toString(v) == s) return v;
  }
  return std::nullopt;
}

std::string FailureRecord::format() const {
  std::string out = stage;
  if (!constraint.empty()) out += " [" + constraint + "]";
  out += ": " + message;
  return out;
}

std::string Outcome::summary() const {
  if (failures.empty()) return std::string(toString(status));
  return failures.front().format();
}

}  // namespace manava
