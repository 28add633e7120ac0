// KinematicModel bookkeeping (tree check, parent-first ordering, limits) and the one-pass forward
// kinematics over it.
#include "manava/world/kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace manava::world {

namespace {

bool isMovable(JointType t) { return t != JointType::Fixed; }
bool hasLimits(JointType t) { return t == JointType::Revolute || t == JointType::Prismatic; }

std::string jointLabel(const Joint& j, std::size_t i) {
  return j.name.empty() ? "joint #" + std::to_string(i) : "joint '" + j.name + "'";
}

}  // namespace

int KinematicModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int KinematicModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd KinematicModel::neutral() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(dof_);
  clamp(q);
  return q;
}

void KinematicModel::clamp(Eigen::VectorXd& q) const {
  if (q.size() != dof_) {
    throw std::invalid_argument("KinematicModel::clamp: configuration has " + std::to_string(q.size()) +
                                " values, the model has " + std::to_string(dof_) + " degrees of freedom");
  }
  for (const Joint& j : joints) {
    if (j.q_index < 0 || !hasLimits(j.type)) continue;
    q[j.q_index] = std::clamp(q[j.q_index], j.lower, j.upper);
  }
}

bool KinematicModel::withinLimits(const Eigen::VectorXd& q, double tol) const {
  if (q.size() != dof_) return false;
  for (const Joint& j : joints) {
    if (j.q_index < 0) continue;
    const double v = q[j.q_index];
    if (!std::isfinite(v)) return false;
    if (hasLimits(j.type) && (v < j.lower - tol || v > j.upper + tol)) return false;
  }
  return true;
}

std::vector<int> KinematicModel::subtree(int link) const {
  std::vector<int> out;
  if (link < 0 || link >= static_cast<int>(links.size())) return out;
  // Parent-first order: a link is in the subtree iff its parent is (or it is `link`), and every
  // descendant of `link` has a larger index.
  std::vector<char> in(links.size(), 0);
  in[link] = 1;
  out.push_back(link);
  for (std::size_t i = static_cast<std::size_t>(link) + 1; i < links.size(); ++i) {
    const int pj = links[i].parent_joint;
    if (pj >= 0 && in[joints[pj].parent_link]) {
      in[i] = 1;
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

int KinematicModel::parentMovableJoint(int link) const {
  if (link < 0 || link >= static_cast<int>(links.size())) return -1;
  for (int l = link; l >= 0;) {
    const int pj = links[l].parent_joint;
    if (pj < 0) return -1;
    if (isMovable(joints[pj].type)) return pj;
    l = joints[pj].parent_link;
  }
  return -1;
}

void KinematicModel::finalize() {
  const int n_links = static_cast<int>(links.size());
  if (n_links == 0) throw std::invalid_argument("KinematicModel::finalize: the model has no links");
  if (static_cast<int>(joints.size()) != n_links - 1) {
    throw std::invalid_argument("KinematicModel::finalize: a tree of " + std::to_string(n_links) + " links needs " +
                                std::to_string(n_links - 1) + " joints, got " + std::to_string(joints.size()));
  }
  // Parent joint of every link, as filled in by the caller through joint.child_link.
  std::vector<int> parent_joint(n_links, -1);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    Joint& j = joints[i];
    if (j.parent_link < 0 || j.parent_link >= n_links || j.child_link < 0 || j.child_link >= n_links) {
      throw std::invalid_argument("KinematicModel::finalize: " + jointLabel(j, i) + " refers to link index " +
                                  std::to_string(j.parent_link) + " -> " + std::to_string(j.child_link) +
                                  ", expected 0.." + std::to_string(n_links - 1));
    }
    if (j.parent_link == j.child_link) {
      throw std::invalid_argument("KinematicModel::finalize: " + jointLabel(j, i) + " connects link '" +
                                  links[j.child_link].name + "' to itself");
    }
    if (parent_joint[j.child_link] >= 0) {
      throw std::invalid_argument("KinematicModel::finalize: link '" + links[j.child_link].name +
                                  "' has two parent joints, expected a tree");
    }
    parent_joint[j.child_link] = static_cast<int>(i);
    if (isMovable(j.type)) {
      const double norm = j.axis.norm();
      if (!(norm > 1e-12) || !std::isfinite(norm)) {
        throw std::invalid_argument("KinematicModel::finalize: " + jointLabel(j, i) + " has a zero axis");
      }
      j.axis /= norm;
    }
    if (hasLimits(j.type) && !(j.lower <= j.upper)) {
      throw std::invalid_argument("KinematicModel::finalize: " + jointLabel(j, i) + " has lower limit " +
                                  std::to_string(j.lower) + " above upper limit " + std::to_string(j.upper));
    }
  }
  int root = -1;
  for (int l = 0; l < n_links; ++l) {
    if (parent_joint[l] < 0) {
      if (root >= 0) {
        throw std::invalid_argument("KinematicModel::finalize: links '" + links[root].name + "' and '" + links[l].name +
                                    "' both have no parent, expected one root");
      }
      root = l;
    }
  }
  if (root < 0) throw std::invalid_argument("KinematicModel::finalize: the joints form a cycle");

  // Breadth-first from the root gives a parent-first order; children keep their input order so the
  // result is deterministic.
  std::vector<std::vector<int>> child_joints(n_links);
  for (std::size_t i = 0; i < joints.size(); ++i) child_joints[joints[i].parent_link].push_back(static_cast<int>(i));
  std::vector<int> order;  // old link indices in new order
  order.reserve(n_links);
  order.push_back(root);
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int ji : child_joints[order[k]]) order.push_back(joints[ji].child_link);
  }
  if (static_cast<int>(order.size()) != n_links) {
    throw std::invalid_argument("KinematicModel::finalize: some links are not connected to root '" + links[root].name +
                                "' (the joints form a cycle)");
  }
  std::vector<int> new_index(n_links);
  for (int k = 0; k < n_links; ++k) new_index[order[k]] = k;

  // Joints are reordered too, so that joints[k] is the parent joint of links[k + 1]; q indices
  // follow that order.
  std::vector<Link> new_links(n_links);
  std::vector<Joint> new_joints(joints.size());
  for (int k = 0; k < n_links; ++k) {
    new_links[k] = std::move(links[order[k]]);
    new_links[k].parent_joint = k == 0 ? -1 : k - 1;
  }
  dof_ = 0;
  for (int k = 1; k < n_links; ++k) {
    Joint j = std::move(joints[parent_joint[order[k]]]);
    j.parent_link = new_index[j.parent_link];
    j.child_link = k;
    j.q_index = isMovable(j.type) ? dof_++ : -1;
    new_joints[k - 1] = std::move(j);
  }
  links = std::move(new_links);
  joints = std::move(new_joints);
}

void forwardKinematics(const KinematicModel& model, const Pose& X_WB, const Eigen::VectorXd& q,
                       std::vector<Pose>& out) {
  if (q.size() != model.dof()) {
    throw std::invalid_argument("forwardKinematics: configuration has " + std::to_string(q.size()) +
                                " values, the model has " + std::to_string(model.dof()) + " degrees of freedom");
  }
  const std::size_t n = model.links.size();
  if (out.size() != n) out.resize(n);
  if (n == 0) return;
  out[0] = X_WB;
  for (std::size_t i = 1; i < n; ++i) {
    const Joint& j = model.joints[model.links[i].parent_joint];
    Pose X_WC = out[j.parent_link] * j.X_PJ;
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Continuous:
        X_WC.linear() = X_WC.linear() * Eigen::AngleAxisd(q[j.q_index], j.axis).toRotationMatrix();
        break;
      case JointType::Prismatic: X_WC.translation() += X_WC.linear() * (j.axis * q[j.q_index]); break;
    }
    out[i] = X_WC;
  }
}

}  // namespace manava::world
