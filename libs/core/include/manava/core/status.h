// One outcome vocabulary for every planner and solver in manava (social / crowd / baseline path
// planners, the manipulation planner, affordance and task searches).
//
// A planner never throws for an outcome: it returns a Status and, when it did not fully succeed,
// the FailureRecords that say which stage emptied the search and why (MoveIt Task Constructor
// stores every rejected candidate; OMPL distinguishes exact from approximate solutions). Apps map a
// Status to an exit code once (exitCode below), nowhere else.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace manava {

enum class Status : std::uint8_t {
  kExact,         ///< a solution meeting every constraint
  kApproximate,   ///< a best-effort solution: a budget or relaxation stopped short of exact
  kInvalidStart,  ///< the start (pose, configuration, cell) is itself invalid
  kInvalidGoal,   ///< the goal is invalid (blocked, unknown, outside, unreachable region)
  kInfeasible,    ///< the search completed and no solution exists under the constraints
  kTimeout,       ///< the deadline passed before a solution was found
  kInvalidInput,  ///< the request itself is malformed (unknown id, bad parameter)
};

/// The JSON / log spelling: "exact", "approximate", "invalid_start", "invalid_goal",
/// "infeasible", "timeout", "invalid_input".
constexpr std::string_view toString(Status s) {
  switch (s) {
    case Status::kExact: return "exact";
    case Status::kApproximate: return "approximate";
    case Status::kInvalidStart: return "invalid_start";
    case Status::kInvalidGoal: return "invalid_goal";
    case Status::kInfeasible: return "infeasible";
    case Status::kTimeout: return "timeout";
    case Status::kInvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

/// Parses the spelling of toString; nullopt for anything else.
std::optional<Status> statusFromString(std::string_view s);

/// True for the outcomes that carry a usable solution.
constexpr bool hasSolution(Status s) { return s == Status::kExact || s == Status::kApproximate; }

/// Process exit code for an outcome: 0 with a solution, 2 for bad requests (invalid start / goal /
/// input: the user can fix the call), 1 for the rest (no solution exists or none was found in time).
constexpr int exitCode(Status s) {
  switch (s) {
    case Status::kExact:
    case Status::kApproximate: return 0;
    case Status::kInvalidStart:
    case Status::kInvalidGoal:
    case Status::kInvalidInput: return 2;
    case Status::kInfeasible:
    case Status::kTimeout: return 1;
  }
  return 1;
}

/// Why a stage of a search produced nothing (or less than it was given).
/// Example: {stage "place", constraint "reach(cleo) <= Arm_Torso", counts {in: 412, out: 0},
/// message "no place that cleo reaches within Arm_Torso and pr2 reaches within Arm: 0 of 412 cells"}.
struct FailureRecord {
  std::string stage;                           ///< pipeline stage or planner phase ("grasps", "ik", "C3", "deadline")
  std::string constraint;                      ///< the constraint or rule that rejected candidates; may be empty
  std::map<std::string, std::int64_t> counts;  ///< named counts ("in", "out", "rejected", ...)
  std::string message;                         ///< one human-readable line, with the numbers

  /// "stage: message" (or "stage [constraint]: message" when a constraint is named).
  std::string format() const;
};

/// A Status with the records that explain it. `failures` may also be non-empty for kApproximate
/// (what was relaxed or cut short).
struct Outcome {
  Status status = Status::kExact;
  std::vector<FailureRecord> failures;

  bool ok() const { return hasSolution(status); }
  /// The first failure's formatted line, or toString(status) when there is none.
  std::string summary() const;
};

}  // namespace manava
