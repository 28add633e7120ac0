// What manava needs to know about an agent beyond its kinematic tree: where it looks from, which
// links are arms and hands, which joints turn the head or torso or lean it, and its postures.
// Robots: URDF + a semantic YAML beside it (data/robots/<name>.{urdf,yaml}). Humans: built in,
// parametric in height (see docs/human-model.md for the anthropometric sources).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/params.h"
#include "manava/world/kinematics.h"

namespace manava::world {

enum class AgentKind { Human, Robot };

/// One arm: reach is measured from the shoulder; the hand link is the tool point.
struct Arm {
  std::string side;  ///< "right" or "left"
  int shoulder_link = -1;
  int hand_link = -1;
  std::vector<int> joints;  ///< movable joints from shoulder to hand, in order
  double reach_length = 0;  ///< shoulder->hand distance when stretched (m)
};

/// Semantic description of an agent; every index refers to its KinematicModel.
struct AgentSemantics {
  AgentKind kind = AgentKind::Robot;
  int eye_link = -1;
  Pose X_LE = Pose::Identity();  ///< eye frame in the eye link; looks along +x, z up
  double fov_h = deg2rad(60);    ///< horizontal field of view (rad)
  double fov_v = deg2rad(45);    ///< vertical field of view (rad)
  std::vector<Arm> arms;
  int neck_pan = -1;    ///< joint turning the head left/right (+ = left), -1 if none
  int neck_tilt = -1;   ///< joint tilting the head (+ = down), -1 if none
  int torso_yaw = -1;   ///< joint turning the torso (+ = left), -1 if none
  int torso_lean = -1;  ///< joint leaning the torso forward (+ = forward), -1 if it cannot lean
  bool mobile_base = true;
  bool can_stand = false;  ///< can change between sitting/crouching and standing
  std::string gripper = "none";
  std::vector<int> upper_torso_links;  ///< links checked for the "upper torso vs environment" test
  /// Named postures ("sitting", "standing", "crouching") as joint-name -> value presets.
  std::map<std::string, std::map<std::string, double>> postures;
};

/// A complete agent description, shared (immutable) between every agent using the model.
struct AgentModel {
  std::string name;  ///< "pr2", "human(1.75 m)", a URDF path…
  KinematicModel kinematics;
  AgentSemantics semantics;
};

/// Parameters of the built-in human.
struct HumanParams {
  double height = 1.75;  ///< stature (m), 1.0 .. 2.3 (a scene's human `height:`)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("height", p.height, params::between(1.0, 2.3));
  }
};

/// The built-in parametric human: segment lengths scaled from stature, joint limits of an adult.
/// Joints (names are stable and used in scenes): base_z (pelvis height, prismatic), waist_yaw,
/// waist_pitch (lean, + forward), neck_pan, neck_tilt, {r,l}_shoulder_{yaw,pitch,roll}, {r,l}_elbow,
/// {r,l}_wrist, {r,l}_hip, {r,l}_knee. Postures "standing" and "sitting".
/// @throws std::invalid_argument for a height outside 1.0 .. 2.3 m.
std::shared_ptr<const AgentModel> makeHumanModel(const HumanParams& params);

/// Names of the built-in robots in data/robots ("pr2", "jido", "hrp2").
std::vector<std::string> builtinRobotNames();

/// A robot by built-in name or by URDF path (the semantic YAML is the same path with .yaml).
/// Relative paths are resolved against `base_dir`. Models are cached by resolved path.
/// @throws InputError for an unknown name, unreadable or malformed URDF/YAML.
std::shared_ptr<const AgentModel> loadRobotModel(const std::string& model_or_path,
                                                 const std::filesystem::path& base_dir);

/// Joint values for `posture` applied onto q. @returns false if the model has no such posture.
bool applyPosture(const AgentModel& model, const std::string& posture, Eigen::VectorXd& q);

}  // namespace manava::world
