// Kinematic trees of agents, loaded at run time (URDF or the parametric human), and forward
// kinematics. Free functions over a const model, Pinocchio-style: the model never changes after
// loading; configurations and results live in plain vectors owned by the caller.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/world/shape.h"

namespace manava::world {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

/// One joint. Its frame sits at X_PJ in the parent link's frame; the child link frame equals the
/// joint frame moved by the joint value along/about `axis` (unit, joint frame). Limits in rad or m.
struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  Vec3 axis = Vec3::UnitZ();
  Pose X_PJ = Pose::Identity();
  double lower = 0.0;
  double upper = 0.0;
  int parent_link = -1;
  int child_link = -1;
  int q_index = -1;  ///< index into the configuration vector; -1 for fixed joints
};

/// A collision/visual body of a link, at X_LG in the link frame.
struct LinkGeometry {
  Shape shape;
  Pose X_LG = Pose::Identity();
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  std::vector<LinkGeometry> geometry;
};

/// A tree of links and joints. Links are stored so that a link's parent always comes first
/// (index 0 is the root), which lets forwardKinematics run in one pass.
class KinematicModel {
 public:
  std::vector<Link> links;
  std::vector<Joint> joints;

  /// Number of movable joints (size of a configuration vector).
  int dof() const { return dof_; }
  /// -1 when absent.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  /// Configuration with every joint at 0 clamped into its limits.
  Eigen::VectorXd neutral() const;
  /// Clamps each movable joint value into [lower, upper] (continuous joints untouched).
  void clamp(Eigen::VectorXd& q) const;
  /// True when joint values are inside limits (with tolerance `tol`).
  bool withinLimits(const Eigen::VectorXd& q, double tol = 1e-9) const;
  /// Links strictly below `link` in the tree, `link` included.
  std::vector<int> subtree(int link) const;
  /// Index of the movable joint nearest above `link`, or -1.
  int parentMovableJoint(int link) const;

  /// Sorts links parent-first, assigns q indices; call once after filling links/joints.
  /// @throws std::invalid_argument when the graph is not a tree.
  void finalize();

 private:
  int dof_ = 0;
};

/// World poses of every link, X_WL[i] for link i, given the base pose X_WB (pose of the root link)
/// and configuration q (size dof()). O(links). `out` is resized on the first call only.
void forwardKinematics(const KinematicModel& model, const Pose& X_WB, const Eigen::VectorXd& q, std::vector<Pose>& out);

/// Builds a model from URDF text. `source` names the file in messages; mesh file names are
/// resolved relative to `mesh_base` (package:// prefixes are stripped to a path under it).
/// @throws InputError for malformed URDF or unreadable meshes.
KinematicModel modelFromUrdf(const std::string& urdf_xml, const std::string& source,
                             const std::filesystem::path& mesh_base);

}  // namespace manava::world
