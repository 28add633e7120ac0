// Arm motion planning with OMPL (RRTConnect in the arm's joint space) and path simplification,
// deterministic for a seed: the state sampler draws from manava's Rng and the trees use linear
// nearest-neighbour search, so equal seeds give equal paths bit for bit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "manava/core/deadline.h"

namespace manava::manipulation {

using JointPath = std::vector<Eigen::VectorXd>;
using StateValidity = std::function<bool(const Eigen::VectorXd&)>;

struct MotionRequest {
  Eigen::VectorXd from, to;
  Eigen::VectorXd lower, upper;
  StateValidity valid;
  double check_step = 0.02;   ///< rad between validity checks along an edge
  double range = 0.6;         ///< RRTConnect step (rad)
  int max_iterations = 3000;  ///< RRTConnect iterations: the reproducible limit
  double budget_ms = 1000;    ///< safety cap (a cut by time is not reproducible)
  std::uint64_t seed = 0;
  Deadline deadline = Deadline::never();
};

/// Whether the straight joint-space segment a -> b is valid at `step` resolution (both ends included).
bool segmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double step);

/// A collision-free path from `from` to `to`: the straight segment when it is valid, else OMPL
/// RRTConnect followed by greedy shortcutting. nullopt when none was found in the budget.
std::optional<JointPath> planArmMotion(const MotionRequest& req);

/// Waypoints at most `step` apart (joint-space max norm) along a path.
JointPath densify(const JointPath& path, double step);

}  // namespace manava::manipulation
