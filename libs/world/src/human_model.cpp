// The built-in parametric human: segment lengths as fractions of stature, adult joint ranges, eyes,
// two arms, sitting/standing postures. Every number is listed with its source in docs/human-model.md.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "agent_model_internal.h"
#include "manava/world/agent_model.h"

namespace manava::world {

namespace {

// Heights above the floor and lengths, as fractions of stature H, standing upright (Winter,
// Biomechanics and Motor Control of Human Movement, Fig. 4.1, after Drillis & Contini 1966).
constexpr double kEyeHeight = 0.936;
constexpr double kChinHeight = 0.870;
constexpr double kShoulderHeight = 0.818;
constexpr double kHipHeight = 0.530;  // greater trochanter ~ hip joint centre
constexpr double kKneeHeight = 0.285;
constexpr double kAnkleHeight = 0.039;
constexpr double kShoulderWidth = 0.259;  // biacromial
constexpr double kHipWidth = 0.191;
constexpr double kUpperArm = 0.186;
constexpr double kForearm = 0.146;
constexpr double kHand = 0.108;  // wrist to fingertip
constexpr double kFootLength = 0.152;
constexpr double kFootWidth = 0.055;
// Interpretations (docs/human-model.md, "Choices"): lumbar pivot above the hip joints (ratio of the
// LAAS ACHILE model, original_code_parameters.md §1: 0.14 m of ~1.86 m), palm point at mid-hand,
// hip joint centres a quarter hip width off the midline, eyes in front of the neck axis.
constexpr double kWaistAboveHip = 0.075;
constexpr double kPalm = 0.5 * kHand;
constexpr double kHipHalfSpacing = 0.25 * kHipWidth;
constexpr double kEyeForward = 0.05;
constexpr double kEyeAboveChin = kEyeHeight - kChinHeight;
// Segment radii / depths (interpretations from typical adult girths, docs/human-model.md).
constexpr double kUpperArmRadius = 0.025;
constexpr double kForearmRadius = 0.020;
constexpr double kThighRadius = 0.045;
constexpr double kShankRadius = 0.030;
constexpr double kTorsoDepth = 0.12;
constexpr double kTorsoWidth = 0.19;
constexpr double kHeadRadius = 0.055;

class Builder {
 public:
  int link(const std::string& name) {
    Link l;
    l.name = name;
    model.links.push_back(std::move(l));
    return static_cast<int>(model.links.size()) - 1;
  }
  /// Adds joint `name` from `parent` at `xyz` (parent frame) to a new link `child`.
  int joint(const std::string& name, JointType type, int parent, const Vec3& xyz, const std::string& child,
            const Vec3& axis = Vec3::UnitZ(), double lower_deg = 0, double upper_deg = 0) {
    const int c = link(child);
    Joint j;
    j.name = name;
    j.type = type;
    j.axis = axis;
    j.X_PJ = makePose(xyz);
    j.parent_link = parent;
    j.child_link = c;
    j.lower = type == JointType::Prismatic ? lower_deg : deg2rad(lower_deg);
    j.upper = type == JointType::Prismatic ? upper_deg : deg2rad(upper_deg);
    model.joints.push_back(std::move(j));
    return c;
  }
  void geometry(int l, Shape s, const Vec3& xyz) {
    model.links[l].geometry.push_back(LinkGeometry{std::move(s), makePose(xyz)});
  }
  KinematicModel model;
};

}  // namespace

std::shared_ptr<const AgentModel> makeHumanModel(const HumanParams& params) {
  const double H = params.height;
  if (!(H >= 1.0 && H <= 2.3)) {
    throw std::invalid_argument("makeHumanModel: height must be within 1.0 .. 2.3 m, got " + std::to_string(H));
  }
  constexpr auto R = JointType::Revolute;
  const Vec3 kX = Vec3::UnitX(), kY = Vec3::UnitY(), kZ = Vec3::UnitZ();
  Builder b;

  // Root on the floor under the pelvis; base_z is the height of the hip joint centres.
  const int base = b.link("base");
  const int pelvis =
      b.joint("base_z", JointType::Prismatic, base, Vec3::Zero(), "pelvis", kZ, 0.15 * H, kHipHeight * H);
  // Pelvis block from a little below the hips up to the lumbar pivot; it overlaps the torso block by
  // 5 mm so the pair touches in every posture (and is therefore never reported as self-collision).
  b.geometry(pelvis, Box{Vec3(kTorsoDepth * H, kHipWidth * H, (kWaistAboveHip + 0.04) * H + 0.005)},
             Vec3(0, 0, 0.5 * (kWaistAboveHip - 0.04) * H + 0.0025));

  const int waist = b.joint("waist_yaw", R, pelvis, Vec3(0, 0, kWaistAboveHip * H), "waist_link", kZ, -45, 45);
  const int torso = b.joint("waist_pitch", R, waist, Vec3::Zero(), "torso", kY, -20, 60);
  const double shoulder_above_waist = (kShoulderHeight - kHipHeight - kWaistAboveHip) * H;
  const double torso_height = shoulder_above_waist + 0.02 * H;
  b.geometry(torso, Box{Vec3(kTorsoDepth * H, kTorsoWidth * H, torso_height)}, Vec3(0, 0, 0.5 * torso_height));

  const double neck_above_waist = (kChinHeight - kHipHeight - kWaistAboveHip) * H;
  const int neck = b.joint("neck_pan", R, torso, Vec3(0, 0, neck_above_waist), "neck_link", kZ, -80, 80);
  const int head = b.joint("neck_tilt", R, neck, Vec3::Zero(), "head", kY, -45, 45);
  // Head sphere slightly behind the eyes, so the eye point lies just outside it.
  b.geometry(head, Sphere{kHeadRadius * H}, Vec3(-0.01 * H, 0, 0.06 * H));

  Arm arms[2];
  for (int s = 0; s < 2; ++s) {
    const bool right = s == 0;
    const std::string p = right ? "r_" : "l_";
    const double side = right ? -1.0 : 1.0;
    // Yaw + turns the arm to the left for both sides; pitch + raises it forward (flexion); roll +
    // raises it sideways away from the body (abduction), hence the mirrored axis.
    const int shoulder = b.joint(p + "shoulder_mount", JointType::Fixed, torso,
                                 Vec3(0, side * 0.5 * kShoulderWidth * H, shoulder_above_waist), p + "shoulder");
    const int yaw_link = b.joint(p + "shoulder_yaw", R, shoulder, Vec3::Zero(), p + "shoulder_yaw_link", kZ,
                                 right ? -45 : -135, right ? 135 : 45);
    const int pitch_link =
        b.joint(p + "shoulder_pitch", R, yaw_link, Vec3::Zero(), p + "shoulder_pitch_link", -kY, -60, 180);
    const int upper_arm =
        b.joint(p + "shoulder_roll", R, pitch_link, Vec3::Zero(), p + "upper_arm", right ? -kX : kX, -30, 180);
    b.geometry(upper_arm, Cylinder{kUpperArmRadius * H, kUpperArm * H}, Vec3(0, 0, -0.5 * kUpperArm * H));
    const int forearm = b.joint(p + "elbow", R, upper_arm, Vec3(0, 0, -kUpperArm * H), p + "forearm", -kY, 0, 150);
    b.geometry(forearm, Cylinder{kForearmRadius * H, kForearm * H}, Vec3(0, 0, -0.5 * kForearm * H));
    const int hand_base = b.joint(p + "wrist", R, forearm, Vec3(0, 0, -kForearm * H), p + "hand_base", -kY, -70, 80);
    const int hand = b.joint(p + "palm", JointType::Fixed, hand_base, Vec3(0, 0, -kPalm * H), p + "hand");
    // Palm facing the thigh in the neutral pose: breadth along x, thickness along y.
    b.geometry(hand, Box{Vec3(0.05 * H, 0.018 * H, kHand * H)}, Vec3::Zero());
    arms[s].side = right ? "right" : "left";
    arms[s].shoulder_link = shoulder;
    arms[s].hand_link = hand;

    const int thigh = b.joint(p + "hip", R, pelvis, Vec3(0, side * kHipHalfSpacing * H, 0), p + "thigh", -kY, -30, 120);
    const double thigh_len = (kHipHeight - kKneeHeight) * H;
    b.geometry(thigh, Cylinder{kThighRadius * H, thigh_len}, Vec3(0, 0, -0.5 * thigh_len));
    const int shank = b.joint(p + "knee", R, thigh, Vec3(0, 0, -thigh_len), p + "shank", kY, 0, 135);
    const double shank_len = (kKneeHeight - kAnkleHeight) * H;
    b.geometry(shank, Cylinder{kShankRadius * H, shank_len}, Vec3(0, 0, -0.5 * shank_len));
    // Foot: heel a quarter foot length behind the ankle, sole on the floor when the shank is vertical.
    b.geometry(shank, Box{Vec3(kFootLength * H, kFootWidth * H, kAnkleHeight * H)},
               Vec3(0.25 * kFootLength * H, 0, -shank_len - 0.5 * kAnkleHeight * H));
  }

  auto model = std::make_shared<AgentModel>();
  char label[32];
  std::snprintf(label, sizeof label, "human(%.2f m)", H);
  model->name = label;
  model->kinematics = std::move(b.model);
  KinematicModel& km = model->kinematics;
  km.finalize();  // reorders links: look every index up by name from here on

  AgentSemantics& sem = model->semantics;
  sem.kind = AgentKind::Human;
  sem.eye_link = km.linkIndex("head");
  sem.X_LE = makePose(Vec3(kEyeForward * H, 0, kEyeAboveChin * H));
  // Human field of view 100° x 75° (vertical = 0.75 x horizontal): original_code_parameters.md §2,
  // the LAAS human models from 2012-03 on.
  sem.fov_h = deg2rad(100);
  sem.fov_v = deg2rad(75);
  sem.neck_pan = km.jointIndex("neck_pan");
  sem.neck_tilt = km.jointIndex("neck_tilt");
  sem.torso_yaw = km.jointIndex("waist_yaw");
  sem.torso_lean = km.jointIndex("waist_pitch");
  sem.mobile_base = true;
  sem.can_stand = true;
  sem.gripper = "hand";
  for (Arm& arm : arms) {
    const std::string p = arm.side == "right" ? "r_" : "l_";
    arm.shoulder_link = km.linkIndex(p + "shoulder");
    arm.hand_link = km.linkIndex(p + "hand");
    arm.joints = *detail::movableJointsBetween(km, arm.shoulder_link, arm.hand_link);
    arm.reach_length = detail::stretchedReach(km, arm);
    sem.arms.push_back(arm);
  }
  for (const char* name : {"torso", "head", "r_upper_arm", "l_upper_arm"})
    sem.upper_torso_links.push_back(km.linkIndex(name));
  const double hip90 = deg2rad(90);
  sem.postures["standing"] = {
      {"base_z", kHipHeight * H}, {"r_hip", 0.0}, {"l_hip", 0.0}, {"r_knee", 0.0}, {"l_knee", 0.0}};
  // Sitting: thighs horizontal and shanks vertical, so the hip joints sit at knee height and the
  // soles stay on the floor.
  sem.postures["sitting"] = {
      {"base_z", kKneeHeight * H}, {"r_hip", hip90}, {"l_hip", hip90}, {"r_knee", hip90}, {"l_knee", hip90}};
  return model;
}

}  // namespace manava::world
