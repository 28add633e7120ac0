// Hand models for grasp synthesis (thesis §5.2.1, §7.4.1): parallel-jaw robot grippers (PR2,
// Jido) read from their semantic YAML (data/robots/<name>.yaml, key `gripper_geometry`), and a
// simple anthropomorphic human hand with a power and a precision grasp (data/affordance/
// human_hand.yaml). docs/affordance.md "Hand models" explains the geometry.
//
// Grasp frame G (every hand): origin at the midpoint of the two contacts, +x the approach
// direction (from the palm towards the object), +y the closing axis (from contact b to contact
// a), z = x × y along the finger width. The fingers' tips lie `depth` ahead of the contacts along
// +x, the palm face `finger_depth - depth` behind them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "manava/core/math.h"

namespace manava::affordance {

enum class GraspType : std::uint8_t { kParallel, kPower, kPrecision };
/// "parallel", "power", "precision".
const char* graspTypeName(GraspType t);

/// One way a hand closes on an object: a pair of opposing pads (finger / thumb) ahead of a palm.
struct GraspMode {
  GraspType type = GraspType::kParallel;
  double min_opening = 0.005;         ///< m, narrowest object section the pads hold
  double max_opening = 0.086;         ///< m, widest opening of the pads
  double finger_depth = 0.07;         ///< m, pad length along the approach (palm face to tips)
  double finger_width = 0.02;         ///< m, pad size along z (across the closing plane)
  double finger_thickness = 0.015;    ///< m, pad size along y
  Vec3 palm = Vec3(0.1, 0.08, 0.05);  ///< palm box behind the pads: depth (x), across (y), width (z)
  double friction = 0.3;              ///< Coulomb coefficient for the antipodal cone (GP_FRICTION_COEFFICIENT)
  /// Contact depths behind the fingertips that are sampled (m); power grasps instead put the palm
  /// against the object (depth computed per grasp).
  std::vector<double> depths = {0.01, 0.035};
  bool palm_contact = false;   ///< power: the object must touch the palm (within palm_gap)
  double palm_gap = 0.015;     ///< m
  int breadth_lines = 1;       ///< power: finger lines across the width that must all meet the object
  double max_weight_kg = 1e9;  ///< heaviest object this mode holds in a hand-over (precision pinches are weak)
};

/// A hand: its name ("pr2", "jido", "human"), its grasp modes and where its hand link sits.
struct HandModel {
  std::string name;
  std::vector<GraspMode> modes;
  /// Offset (m) of the semantic hand link (tool frame, x = approach) ahead of the palm face along
  /// +x (PR2: r_gripper_tool_frame 6 cm ahead of the palm box).
  double tool_offset = 0.06;
  /// Orientation of the hand link relative to G (PR2: identity, x = approach; Jido: z = approach).
  Mat3 R_GH = Mat3::Identity();
  /// Clearance (m) kept between the pads and the contacts in the collision test, and between two
  /// hands in the simultaneous-grasp test (Eq. 7.5).
  double clearance = 0.002;
  double hand_clearance = 0.01;
  std::filesystem::path source;  ///< file it was read from
};

/// An oriented box of a hand's collision geometry in the grasp frame G.
struct HandBox {
  Pose X_GB = Pose::Identity();
  Vec3 size = Vec3::Zero();
};

/// Collision boxes (palm, two pads) of `mode` with its pads `opening` apart (pad inner faces at
/// ±(opening/2 + clearance)), contacts `depth` behind the tips.
std::vector<HandBox> handBoxes(const HandModel& hand, const GraspMode& mode, double opening, double depth);

/// "pr2", "jido" (robots of data/robots with `gripper_geometry`) or "human".
/// @throws InputError naming the file and key for an unknown hand or bad geometry.
HandModel loadHandModel(const std::string& name, const std::filesystem::path& data_dir);
/// The hand names loadHandModel accepts.
std::vector<std::string> handNames();

}  // namespace manava::affordance
