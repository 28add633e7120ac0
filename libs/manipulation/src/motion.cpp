#include "manava/manipulation/motion.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>

#include "manava/core/random.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace manava::manipulation {
namespace {

/// Uniform sampling from manava's seeded generator (OMPL's own RNG is seeded once per process).
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = s->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < s->getDimension(); ++i) v->values[i] = rng_.uniform(b.low[i], b.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < s->getDimension(); ++i) v->values[i] = n->values[i] + rng_.uniform(-distance, distance);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto* s = space_->as<ob::RealVectorStateSpace>();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < s->getDimension(); ++i) v->values[i] = m->values[i] + rng_.normal(0.0, stddev);
    space_->enforceBounds(state);
  }

 private:
  Rng rng_;
};

Eigen::VectorXd toEigen(const ob::State* s, unsigned n) {
  Eigen::VectorXd q(n);
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (unsigned i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

/// Greedy shortcut: from each kept waypoint jump to the farthest later one reachable in a straight
/// valid segment. Deterministic, and never longer than the input.
JointPath shortcut(const JointPath& p, const StateValidity& valid, double step) {
  if (p.size() <= 2) return p;
  JointPath out{p.front()};
  std::size_t i = 0;
  while (i + 1 < p.size()) {
    std::size_t j = p.size() - 1;
    while (j > i + 1 && !segmentValid(p[i], p[j], valid, step)) --j;
    out.push_back(p[j]);
    i = j;
  }
  return out;
}

}  // namespace

bool segmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double step) {
  const double len = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int k = 0; k <= n; ++k)
    if (!valid(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

std::optional<JointPath> planArmMotion(const MotionRequest& req) {
  if (!req.valid(req.from) || !req.valid(req.to)) return std::nullopt;
  if (segmentValid(req.from, req.to, req.valid, req.check_step)) return JointPath{req.from, req.to};
  static const bool quiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    return true;
  }();
  (void)quiet;
  const unsigned n = static_cast<unsigned>(req.from.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    bounds.setLow(i, req.lower[i]);
    bounds.setHigh(i, req.upper[i]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = req.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const StateValidity valid = req.valid;
  si->setStateValidityChecker([valid, n](const ob::State* s) { return valid(toEigen(s, n)); });
  const double extent = space->getMaximumExtent();
  si->setStateValidityCheckingResolution(std::min(1.0, req.check_step / std::max(extent, 1e-9)));
  si->setup();
  ob::ScopedState<> start(space), goal(space);
  for (unsigned i = 0; i < n; ++i) {
    start[i] = req.from[i];
    goal[i] = req.to[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(req.range);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setProblemDefinition(pdef);
  planner->setup();
  const Deadline until = req.deadline.earliest(Deadline::in(req.budget_ms / 1000.0));
  // An iteration count, not a clock, ends the search so that equal seeds give equal paths.
  int iterations = 0;
  const int max_iterations = req.max_iterations;
  const ob::PlannerStatus st =
      planner->solve(ob::PlannerTerminationCondition([&] { return ++iterations > max_iterations || until.expired(); }));
  if (st != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  JointPath raw;
  for (const ob::State* s : path->getStates()) raw.push_back(toEigen(s, n));
  return shortcut(raw, req.valid, req.check_step);
}

JointPath densify(const JointPath& path, double step) {
  JointPath out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd& a = path[i - 1];
    const Eigen::VectorXd& b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

}  // namespace manava::manipulation
