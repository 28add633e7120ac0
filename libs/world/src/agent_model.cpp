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

double stretchedReach(const KinematicModel& model, const Arm& arm) {
  std::vector<Pose> X;
  auto distance = [&](const Eigen::VectorXd& q) {
    forwardKinematics(model, Pose::Identity(), q, X);
    return (X[arm.hand_link].translation() - X[arm.shoulder_link].translation()).norm();
  };
  auto range = [&](int j) {
    const Joint& jt = model.joints[j];
    if (jt.type == JointType::Continuous) return std::pair<double, double>(-kPi, kPi);
    return std::pair<double, double>(jt.lower, jt.upper);
  };
  // Deterministic seed: the reach length is a model property and must not vary between runs.
  std::mt19937 rng(12345);
  double best = 0.0;
  const Eigen::VectorXd q0 = model.neutral();
  for (int start = 0; start < 6; ++start) {
    Eigen::VectorXd q = q0;
    if (start > 0) {
      for (int j : arm.joints) {
        const auto [lo, hi] = range(j);
        q[model.joints[j].q_index] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    }
    double d = distance(q);
    // Coordinate search: a coarse grid per joint, then shrinking steps around the best value.
    for (int sweep = 0; sweep < 8; ++sweep) {
      const double before = d;
      for (int j : arm.joints) {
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
