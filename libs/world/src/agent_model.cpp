// Parts of the agent description shared by every agent kind: postures, arm chains, reach length.
#include "manava/world/agent_model.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "agent_model_internal.h"

namespace manava::world {

bool applyPosture(const AgentModel& model, const std::string& posture, Eigen::VectorXd& q) {
  const auto it = model.semantics.postures.find(posture);
  if (it == model.semantics.postures.end()) return false;
  if (q.size() != model.kinematics.dof()) {
    throw std::invalid_argument("applyPosture: configuration has " + std::to_string(q.size()) + " values, " +
                                model.name + " has " + std::to_string(model.kinematics.dof()) + " degrees of freedom");
  }
  for (const auto& [joint_name, value] : it->second) {
    const int j = model.kinematics.jointIndex(joint_name);
    // Presets are validated when the model is built, so every name is a movable joint.
    if (j < 0 || model.kinematics.joints[j].q_index < 0) continue;
    q[model.kinematics.joints[j].q_index] = value;
  }
  return true;
}

namespace detail {

std::optional<std::vector<int>> movableJointsBetween(const KinematicModel& model, int ancestor, int link) {
  const int n = static_cast<int>(model.links.size());
  if (ancestor < 0 || ancestor >= n || link < 0 || link >= n) return std::nullopt;
  std::vector<int> up;
  int l = link;
  while (l != ancestor) {
    const int pj = model.links[l].parent_joint;
    if (pj < 0) return std::nullopt;
    if (model.joints[pj].q_index >= 0) up.push_back(pj);
    l = model.joints[pj].parent_link;
  }
  std::reverse(up.begin(), up.end());
  return up;
}

namespace {

/// Every joint (fixed ones included) from `ancestor` down to `link`, top first.
std::vector<int> chainJoints(const KinematicModel& model, int ancestor, int link) {
  std::vector<int> chain;
  for (int l = link; l != ancestor && model.links[l].parent_joint >= 0;) {
    const int pj = model.links[l].parent_joint;
    chain.push_back(pj);
    l = model.joints[pj].parent_link;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

/// Shoulder->hand distance: the norm of the chain's own transform. Only the chain's joints move
/// the hand relative to the shoulder, so the rest of the tree (wheels, fingers, the other arm)
/// never needs evaluating.
double chainDistance(const KinematicModel& model, const std::vector<int>& chain, const Eigen::VectorXd& q) {
  Pose X = Pose::Identity();
  for (int ji : chain) {
    const Joint& j = model.joints[ji];
    X = X * j.X_PJ;
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Continuous:
        X.linear() = X.linear() * Eigen::AngleAxisd(q[j.q_index], j.axis).toRotationMatrix();
        break;
      case JointType::Prismatic: X.translation() += X.linear() * (j.axis * q[j.q_index]); break;
    }
  }
  return X.translation().norm();
}

}  // namespace

double stretchedReach(const KinematicModel& model, const Arm& arm) {
  const std::vector<int> chain = chainJoints(model, arm.shoulder_link, arm.hand_link);
  // Work bound, in joint transforms: a 7-joint arm needs about 0.2 million for the full search;
  // a pathological URDF arm of thousands of links stops early with the best stretch found so far
  // (deterministic, since the bound counts work, not time).
  constexpr std::size_t kMaxTransforms = 1'000'000;
  std::size_t transforms = 0;
  auto distance = [&](const Eigen::VectorXd& q) {
    transforms += chain.size();
    return chainDistance(model, chain, q);
  };
  auto exhausted = [&] { return transforms > kMaxTransforms; };
  auto range = [&](int j) {
    const Joint& jt = model.joints[j];
    if (jt.type == JointType::Continuous) return std::pair<double, double>(-kPi, kPi);
    return std::pair<double, double>(jt.lower, jt.upper);
  };
  // Deterministic seed: the reach length is a model property and must not vary between runs.
  std::mt19937 rng(12345);
  double best = 0.0;
  const Eigen::VectorXd q0 = model.neutral();
  for (int start = 0; start < 6 && !exhausted(); ++start) {
    Eigen::VectorXd q = q0;
    if (start > 0) {
      for (int j : arm.joints) {
        const auto [lo, hi] = range(j);
        q[model.joints[j].q_index] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    }
    double d = distance(q);
    // Coordinate search: a coarse grid per joint, then shrinking steps around the best value.
    for (int sweep = 0; sweep < 8 && !exhausted(); ++sweep) {
      const double before = d;
      for (int j : arm.joints) {
        if (exhausted()) break;
        const int qi = model.joints[j].q_index;
        const auto [lo, hi] = range(j);
        double best_v = q[qi];
        for (int k = 0; k <= 24; ++k) {
          q[qi] = lo + (hi - lo) * k / 24.0;
          const double dk = distance(q);
          if (dk > d) {
            d = dk;
            best_v = q[qi];
          }
        }
        for (double step = (hi - lo) / 24.0; step > 1e-7; step *= 0.5) {
          for (double v : {best_v - step, best_v + step}) {
            q[qi] = std::clamp(v, lo, hi);
            const double dk = distance(q);
            if (dk > d) {
              d = dk;
              best_v = q[qi];
            }
          }
        }
        q[qi] = best_v;
      }
      if (d - before < 1e-10) break;
    }
    best = std::max(best, d);
  }
  return best;
}

}  // namespace detail
}  // namespace manava::world
