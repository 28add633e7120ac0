// Agent models: the parametric human (standing, sitting, leaning, stretched arms — every expected
// value computed by hand from the stature fractions of docs/human-model.md), the three built-in
// robots (eye and hand frames from their URDF numbers), postures, and semantic-YAML errors.
#include "manava/world/agent_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "manava/core/error.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava::world {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kTol = 1e-9;

struct Posed {
  std::shared_ptr<const AgentModel> model;
  Eigen::VectorXd q;
  std::vector<Pose> X;

  explicit Posed(std::shared_ptr<const AgentModel> m) : model(std::move(m)), q(model->kinematics.neutral()) {}
  void set(const std::string& joint, double v) {
    const int j = model->kinematics.jointIndex(joint);
    ASSERT_GE(j, 0) << joint;
    ASSERT_GE(model->kinematics.joints[j].q_index, 0) << joint;
    q[model->kinematics.joints[j].q_index] = v;
  }
  void posture(const std::string& name) { ASSERT_TRUE(applyPosture(*model, name, q)) << name; }
  void fk(const Pose& X_WB = Pose::Identity()) { forwardKinematics(model->kinematics, X_WB, q, X); }
  Vec3 at(const std::string& link) const {
    const int l = model->kinematics.linkIndex(link);
    EXPECT_GE(l, 0) << link;
    return l < 0 ? Vec3::Constant(NAN) : Vec3(X[l].translation());
  }
  Pose eye() const { return X[model->semantics.eye_link] * model->semantics.X_LE; }
};

void expectNear(const Vec3& got, const Vec3& want, const std::string& what, double tol = kTol) {
  EXPECT_LT((got - want).norm(), tol) << what << ": got " << got.transpose() << ", want " << want.transpose();
}

// ---------------------------------------------------------------------------------------------
// Human, H = 1.75 m. Fractions of stature (Winter Fig. 4.1): eye 0.936, chin 0.870, shoulder 0.818,
// hip 0.530, knee 0.285, ankle 0.039, shoulder width 0.259, hip width 0.191, upper arm 0.186,
// forearm 0.146, hand 0.108 (palm at half of it: 0.054). Eyes 0.05 H in front of the neck axis,
// lumbar pivot 0.075 H above the hips, hip joints 0.191/4 H off the midline.
constexpr double H = 1.75;
constexpr double kArm = (0.186 + 0.146 + 0.054) * H;  // shoulder -> palm, 0.6755 m

TEST(HumanModelTest, JointsAndLinksHaveTheDocumentedNames) {
  const auto human = makeHumanModel({.height = H});
  const KinematicModel& k = human->kinematics;
  for (const char* j : {"base_z", "waist_yaw", "waist_pitch", "neck_pan", "neck_tilt", "r_shoulder_yaw",
                        "r_shoulder_pitch", "r_shoulder_roll", "l_shoulder_yaw", "l_shoulder_pitch", "l_shoulder_roll",
                        "r_elbow", "l_elbow", "r_wrist", "l_wrist", "r_hip", "l_hip", "r_knee", "l_knee"}) {
    const int i = k.jointIndex(j);
    ASSERT_GE(i, 0) << j;
    EXPECT_GE(k.joints[i].q_index, 0) << j;
  }
  EXPECT_EQ(k.dof(), 19);
  EXPECT_EQ(k.joints[k.jointIndex("base_z")].type, JointType::Prismatic);
  EXPECT_EQ(k.links[0].name, "base");
  const AgentSemantics& s = human->semantics;
  EXPECT_EQ(s.kind, AgentKind::Human);
  EXPECT_EQ(k.links[s.eye_link].name, "head");
  EXPECT_EQ(s.neck_pan, k.jointIndex("neck_pan"));
  EXPECT_EQ(s.neck_tilt, k.jointIndex("neck_tilt"));
  EXPECT_EQ(s.torso_yaw, k.jointIndex("waist_yaw"));
  EXPECT_EQ(s.torso_lean, k.jointIndex("waist_pitch"));
  EXPECT_TRUE(s.can_stand);
  EXPECT_NEAR(s.fov_h, deg2rad(100), 1e-12);
  EXPECT_NEAR(s.fov_v, deg2rad(75), 1e-12);
  ASSERT_EQ(s.arms.size(), 2u);
  EXPECT_EQ(s.arms[0].side, "right");
  EXPECT_EQ(s.arms[1].side, "left");
  for (const Arm& a : s.arms) {
    const std::string p = a.side == "right" ? "r_" : "l_";
    EXPECT_EQ(k.links[a.shoulder_link].name, p + "shoulder");
    EXPECT_EQ(k.links[a.hand_link].name, p + "hand");
    ASSERT_EQ(a.joints.size(), 5u);
    EXPECT_EQ(k.joints[a.joints[0]].name, p + "shoulder_yaw");
    EXPECT_EQ(k.joints[a.joints[4]].name, p + "wrist");
    EXPECT_NEAR(a.reach_length, kArm, 1e-6);
  }
  std::vector<std::string> upper;
  for (int l : s.upper_torso_links) upper.push_back(k.links[l].name);
  EXPECT_THAT(upper, ::testing::UnorderedElementsAre("torso", "head", "r_upper_arm", "l_upper_arm"));
  // Every body segment has collision geometry; the head is a sphere.
  for (const char* l : {"torso", "head", "r_upper_arm", "l_forearm", "r_hand", "l_thigh", "r_shank"}) {
    EXPECT_FALSE(k.links[k.linkIndex(l)].geometry.empty()) << l;
  }
  EXPECT_TRUE(std::holds_alternative<Sphere>(k.links[k.linkIndex("head")].geometry[0].shape));
}

TEST(HumanModelTest, StandingEyeShoulderAndHands) {
  Posed h(makeHumanModel({.height = H}));
  h.posture("standing");
  EXPECT_TRUE(h.model->kinematics.withinLimits(h.q));
  h.fk();
  const Pose eye = h.eye();
  expectNear(eye.translation(), Vec3(0.05 * H, 0, 0.936 * H), "eye");  // 1.638 m high
  // Eye frame looks along +x with z up.
  EXPECT_TRUE(eye.linear().isApprox(Mat3::Identity(), kTol));
  expectNear(h.at("r_shoulder"), Vec3(0, -0.1295 * H, 0.818 * H), "right shoulder");
  expectNear(h.at("l_shoulder"), Vec3(0, 0.1295 * H, 0.818 * H), "left shoulder");
  expectNear(h.at("pelvis"), Vec3(0, 0, 0.530 * H), "pelvis");
  // Arms hanging: palm below the shoulder by the arm length; elbow and wrist at Winter's heights.
  expectNear(h.at("r_hand"), Vec3(0, -0.1295 * H, 0.818 * H - kArm), "right palm, hanging");
  expectNear(h.at("r_forearm"), Vec3(0, -0.1295 * H, (0.818 - 0.186) * H), "right elbow");
  expectNear(h.at("l_hand_base"), Vec3(0, 0.1295 * H, (0.818 - 0.186 - 0.146) * H), "left wrist");
  // Legs straight: ankles 0.039 H above the floor.
  expectNear(h.at("r_shank"), Vec3(0, -0.04775 * H, 0.285 * H), "right knee");
}

TEST(HumanModelTest, ArmsStretched) {
  Posed h(makeHumanModel({.height = H}));
  h.posture("standing");
  h.set("r_shoulder_pitch", kPi / 2);  // forward
  h.set("l_shoulder_roll", kPi / 2);   // sideways (abduction)
  h.fk();
  expectNear(h.at("r_hand"), Vec3(kArm, -0.1295 * H, 0.818 * H), "right palm stretched forward");
  expectNear(h.at("l_hand"), Vec3(0, 0.1295 * H + kArm, 0.818 * H), "left palm stretched sideways");
  h.set("r_shoulder_pitch", kPi);  // straight up
  h.set("l_shoulder_roll", 0);
  h.set("l_elbow", kPi / 2);  // forearm forward, palm (0.146 + 0.054) H ahead of the elbow
  h.fk();
  expectNear(h.at("r_hand"), Vec3(0, -0.1295 * H, 0.818 * H + kArm), "right palm straight up");
  expectNear(h.at("l_hand"), Vec3(0.2 * H, 0.1295 * H, (0.818 - 0.186) * H), "left palm, elbow at 90");
  // Yaw + turns both arms to the left: right arm forward then yawed 90 points along +y.
  h.set("r_shoulder_pitch", kPi / 2);
  h.set("r_shoulder_yaw", kPi / 2);
  h.fk();
  expectNear(h.at("r_hand"), Vec3(0, -0.1295 * H + kArm, 0.818 * H), "right palm across the body");
}

TEST(HumanModelTest, Sitting) {
  Posed h(makeHumanModel({.height = H}));
  h.posture("sitting");
  EXPECT_TRUE(h.model->kinematics.withinLimits(h.q));
  h.fk();
  // Hips at knee height (0.285 H), thighs horizontal, shanks vertical: the upper body is lowered by
  // 0.530 H - 0.285 H = 0.245 H.
  expectNear(h.eye().translation(), Vec3(0.05 * H, 0, 0.691 * H), "eye sitting");  // 1.209 m
  expectNear(h.at("r_shoulder"), Vec3(0, -0.1295 * H, 0.573 * H), "right shoulder sitting");
  expectNear(h.at("r_shank"), Vec3(0.245 * H, -0.04775 * H, 0.285 * H), "right knee sitting");
  // Ankle (bottom of the shank) straight below the knee at ankle height: feet on the floor.
  const Pose X_shank = h.X[h.model->kinematics.linkIndex("l_shank")];
  expectNear(X_shank * Vec3(0, 0, -0.246 * H), Vec3(0.245 * H, 0.04775 * H, 0.039 * H), "left ankle sitting");
  // Placed as in the default scene: at (0.95, 0.3, 0), turned 180°.
  h.fk(makePose(Vec3(0.95, 0.3, 0), Vec3(0, 0, kPi)));
  expectNear(h.eye().translation(), Vec3(0.95 - 0.05 * H, 0.3, 0.691 * H), "eye of human1");
  expectNear(h.eye().linear() * Vec3::UnitX(), Vec3(-1, 0, 0), "gaze of human1");
}

TEST(HumanModelTest, LeanTurnAndHeadMotion) {
  Posed h(makeHumanModel({.height = H}));
  h.posture("standing");
  const double a = deg2rad(30);
  // Forward lean about the lumbar pivot (0.605 H high): the eye, (0.05, 0, 0.331) H from the pivot,
  // rotates about +y.
  h.set("waist_pitch", a);
  h.fk();
  expectNear(
      h.eye().translation(),
      Vec3((0.05 * std::cos(a) + 0.331 * std::sin(a)) * H, 0, (0.605 - 0.05 * std::sin(a) + 0.331 * std::cos(a)) * H),
      "eye leaning 30");
  expectNear(h.eye().linear() * Vec3::UnitX(), Vec3(std::cos(a), 0, -std::sin(a)), "gaze leaning 30 (downward)");
  // Head tilt + is downward, pan + is to the left.
  h.set("waist_pitch", 0);
  h.set("neck_tilt", a);
  h.fk();
  expectNear(h.eye().linear() * Vec3::UnitX(), Vec3(std::cos(a), 0, -std::sin(a)), "gaze tilted down 30");
  h.set("neck_tilt", 0);
  h.set("neck_pan", a);
  h.fk();
  expectNear(h.eye().linear() * Vec3::UnitX(), Vec3(std::cos(a), std::sin(a), 0), "gaze panned left 30");
  expectNear(h.eye().translation(), Vec3(0.05 * H * std::cos(a), 0.05 * H * std::sin(a), 0.936 * H), "eye panned");
  // Torso yaw + turns the shoulders to the left.
  h.set("neck_pan", 0);
  h.set("waist_yaw", deg2rad(45));
  h.fk();
  const double c = std::cos(deg2rad(45));
  expectNear(h.at("r_shoulder"), Vec3(0.1295 * H * c, -0.1295 * H * c, 0.818 * H), "right shoulder, torso turned 45");
}

TEST(HumanModelTest, ScalesWithHeightAndRejectsImpossibleOnes) {
  for (double height : {1.0, 1.6, 2.3}) {
    Posed h(makeHumanModel({.height = height}));
    h.posture("standing");
    h.fk();
    expectNear(h.eye().translation(), Vec3(0.05 * height, 0, 0.936 * height), "eye at " + std::to_string(height));
    EXPECT_NEAR(h.model->semantics.arms[0].reach_length, 0.386 * height, 1e-6);
  }
  EXPECT_THROW(makeHumanModel({.height = 0.99}), std::invalid_argument);
  EXPECT_THROW(makeHumanModel({.height = 2.31}), std::invalid_argument);
  EXPECT_THROW(makeHumanModel({.height = NAN}), std::invalid_argument);
}

TEST(HumanModelTest, LimitsAreAdultRanges) {
  const auto human = makeHumanModel({.height = H});
  const KinematicModel& k = human->kinematics;
  auto deg = [&](const char* j) {
    const Joint& jt = k.joints[k.jointIndex(j)];
    return std::pair<double, double>(rad2deg(jt.lower), rad2deg(jt.upper));
  };
  EXPECT_NEAR(deg("waist_pitch").second, 60, 1e-9);
  EXPECT_NEAR(deg("waist_yaw").second, 45, 1e-9);
  EXPECT_NEAR(deg("neck_pan").second, 80, 1e-9);
  EXPECT_NEAR(deg("r_knee").first, 0, 1e-9);
  EXPECT_NEAR(deg("r_knee").second, 135, 1e-9);
  EXPECT_NEAR(deg("l_elbow").second, 150, 1e-9);
  // Clamping a lean past the limit stops at the limit.
  Eigen::VectorXd q = k.neutral();
  q[k.joints[k.jointIndex("waist_pitch")].q_index] = deg2rad(90);
  k.clamp(q);
  EXPECT_NEAR(q[k.joints[k.jointIndex("waist_pitch")].q_index], deg2rad(60), 1e-12);
}

TEST(PostureTest, ApplyPosture) {
  const auto human = makeHumanModel({.height = H});
  Eigen::VectorXd q = human->kinematics.neutral();
  const int knee = human->kinematics.joints[human->kinematics.jointIndex("r_knee")].q_index;
  const int yaw = human->kinematics.joints[human->kinematics.jointIndex("waist_yaw")].q_index;
  q[yaw] = 0.3;  // joints outside the preset are kept
  EXPECT_TRUE(applyPosture(*human, "sitting", q));
  EXPECT_NEAR(q[knee], kPi / 2, 1e-12);
  EXPECT_NEAR(q[yaw], 0.3, 1e-12);
  EXPECT_TRUE(applyPosture(*human, "standing", q));
  EXPECT_NEAR(q[knee], 0, 1e-12);
  EXPECT_FALSE(applyPosture(*human, "flying", q));
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(applyPosture(*human, "sitting", wrong), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Built-in robots; expected frames from the numbers in data/robots/*.urdf.

TEST(RobotLibraryTest, BuiltinsLoadAndAreCached) {
  const auto names = builtinRobotNames();
  EXPECT_THAT(names, ::testing::ElementsAre("pr2", "jido", "hrp2"));
  for (const std::string& n : names) {
    const auto m = loadRobotModel(n, "/nonexistent");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->name, n);
    EXPECT_EQ(m->semantics.kind, AgentKind::Robot);
    EXPECT_EQ(loadRobotModel(n, "/elsewhere"), m) << "cached by resolved path";
    EXPECT_GE(m->semantics.eye_link, 0);
    EXPECT_FALSE(m->semantics.upper_torso_links.empty());
  }
  // The same file by path is the same model.
  const auto by_path = loadRobotModel("robots/pr2.urdf", MANAVA_DATA_DIR);
  EXPECT_EQ(by_path, loadRobotModel("pr2", "."));
}

TEST(RobotLibraryTest, Pr2Frames) {
  Posed r(loadRobotModel("pr2", "."));
  const AgentSemantics& s = r.model->semantics;
  EXPECT_EQ(s.torso_lean, -1);  // cannot lean
  EXPECT_EQ(s.torso_yaw, -1);
  EXPECT_FALSE(s.can_stand);
  EXPECT_EQ(s.gripper, "parallel");
  EXPECT_NEAR(s.fov_h, deg2rad(100), 1e-12);
  EXPECT_EQ(r.model->kinematics.joints[s.neck_pan].name, "head_pan");
  EXPECT_EQ(r.model->kinematics.joints[s.neck_tilt].name, "head_tilt");
  const int torso = r.model->kinematics.jointIndex("torso_lift");
  ASSERT_GE(torso, 0);
  EXPECT_EQ(r.model->kinematics.joints[torso].type, JointType::Prismatic);
  r.fk();
  // Camera: base_link 0.051 + torso 0.739675 + head pan 0.38145 + camera 0.09 up;
  // x: torso -0.05, head pan -0.01707, tilt +0.068, camera +0.11.
  expectNear(r.eye().translation(), Vec3(0.11093, 0, 1.262125), "PR2 camera, torso down");
  EXPECT_TRUE(r.eye().linear().isApprox(Mat3::Identity(), kTol));
  // Arms straight ahead at neutral: shoulder 0.1 + upper arm 0.4 + forearm 0.321 + tool 0.18.
  expectNear(r.at("r_gripper_tool_frame"), Vec3(0.951, -0.188, 0.790675), "PR2 right tool");
  expectNear(r.at("l_gripper_tool_frame"), Vec3(0.951, 0.188, 0.790675), "PR2 left tool");
  ASSERT_EQ(s.arms.size(), 2u);
  for (const Arm& a : s.arms) {
    EXPECT_NEAR(a.reach_length, 1.001, 1e-6) << a.side;
    EXPECT_EQ(a.joints.size(), 7u);
  }
  r.set("torso_lift", 0.1);
  r.set("head_tilt", deg2rad(30));
  r.fk();
  // The tilt joint sits 0.068 ahead of the pan axis; the camera (0.11, 0, 0.09) turns about it.
  const double a = deg2rad(30);
  expectNear(r.eye().translation(),
             Vec3(-0.05 - 0.01707 + 0.068 + 0.11 * std::cos(a) + 0.09 * std::sin(a), 0,
                  0.051 + 0.739675 + 0.1 + 0.38145 - 0.11 * std::sin(a) + 0.09 * std::cos(a)),
             "PR2 camera, torso up 0.1 and head down 30");
}

TEST(RobotLibraryTest, JidoFrames) {
  Posed r(loadRobotModel("jido", "."));
  const AgentSemantics& s = r.model->semantics;
  ASSERT_EQ(s.arms.size(), 1u);
  EXPECT_EQ(s.arms[0].side, "right");
  EXPECT_EQ(s.arms[0].joints.size(), 7u);
  EXPECT_EQ(s.torso_lean, -1);
  EXPECT_NEAR(s.fov_h, deg2rad(60), 1e-12);
  EXPECT_NEAR(s.fov_v, deg2rad(45), 1e-12);
  // Arm 0.4 + 0.39 + flange 0.078 + tool 0.12.
  EXPECT_NEAR(s.arms[0].reach_length, 0.988, 1e-6);
  r.fk();
  // Cameras: mast at (-0.25, 0, 0.475), pan 0.925 up, tilt 0.05 up, cameras 0.05 ahead.
  expectNear(r.eye().translation(), Vec3(-0.2, 0, 1.45), "Jido cameras");
  // LWR straight up at neutral from the shoulder (0.2, -0.15, 0.7855).
  expectNear(r.at("arm_mount"), Vec3(0.2, -0.15, 0.7855), "Jido shoulder");
  expectNear(r.at("gripper_tool_frame"), Vec3(0.2, -0.15, 0.7855 + 0.988), "Jido tool");
  r.set("arm_2", kPi / 2);  // shoulder pitch +90 about y: the arm turns from +z to +x
  r.fk();
  expectNear(r.at("gripper_tool_frame"), Vec3(0.2 + 0.988, -0.15, 0.7855), "Jido tool, arm forward");
}

TEST(RobotLibraryTest, Hrp2FramesAndPostures) {
  Posed r(loadRobotModel("hrp2", "."));
  const AgentSemantics& s = r.model->semantics;
  EXPECT_TRUE(s.can_stand);
  ASSERT_GE(s.torso_lean, 0);
  EXPECT_EQ(r.model->kinematics.joints[s.torso_lean].name, "chest_pitch");
  EXPECT_EQ(r.model->kinematics.joints[s.torso_yaw].name, "chest_yaw");
  EXPECT_NEAR(s.fov_h, deg2rad(40), 1e-12);
  ASSERT_EQ(s.arms.size(), 2u);
  for (const Arm& a : s.arms) EXPECT_NEAR(a.reach_length, 0.25 + 0.25 + 0.17, 1e-6) << a.side;
  r.posture("standing");
  EXPECT_TRUE(r.model->kinematics.withinLimits(r.q));
  r.fk();
  // Hips 0.705 up; chest pivot (0.032, 0, 0.25) above; head 0.31 above that; camera (0.11, 0, 0.14).
  expectNear(r.eye().translation(), Vec3(0.142, 0, 1.405), "HRP2 camera standing");
  // Shoulder (0, -0.25, 0.22) from the chest; arm hanging 0.67.
  expectNear(r.at("r_shoulder"), Vec3(0.032, -0.25, 1.175), "HRP2 right shoulder");
  expectNear(r.at("r_hand"), Vec3(0.032, -0.25, 1.175 - 0.67), "HRP2 right hand hanging");
  expectNear(r.at("l_foot"), Vec3(0, 0.06, 0.105), "HRP2 left ankle standing");

  r.posture("crouching");
  EXPECT_TRUE(r.model->kinematics.withinLimits(r.q));
  r.fk();
  // Hips -40, knees 80, ankles -40: knees forward, ankles back under the hips, feet flat.
  const double drop = 0.705 - (0.105 + 0.6 * std::cos(deg2rad(40)));
  expectNear(r.eye().translation(), Vec3(0.142, 0, 1.405 - drop), "HRP2 camera crouching", 1e-6);
  expectNear(r.at("r_foot"), Vec3(0, -0.06, 0.105), "HRP2 right ankle crouching", 1e-6);
  expectNear(r.at("r_shank"), Vec3(0.3 * std::sin(deg2rad(40)), -0.06, 0.105 + 0.3 * std::cos(deg2rad(40))),
             "HRP2 right knee crouching", 1e-6);
  EXPECT_TRUE(r.X[r.model->kinematics.linkIndex("r_foot")].linear().isApprox(Mat3::Identity(), 1e-9));

  // Lean + is forward: the camera moves ahead and down about the chest pivot.
  r.posture("standing");
  r.set("chest_pitch", deg2rad(30));
  r.fk();
  const double a = deg2rad(30);
  expectNear(r.eye().translation(),
             Vec3(0.032 + 0.11 * std::cos(a) + 0.45 * std::sin(a), 0, 0.955 - 0.11 * std::sin(a) + 0.45 * std::cos(a)),
             "HRP2 camera leaning 30");
}

// ---------------------------------------------------------------------------------------------
// Robot files given by path, and the errors of the semantic YAML.

const char* kTinyRobot = R"(<robot name="tiny">
  <link name="base"/>
  <link name="body"><collision><geometry><box size="0.4 0.4 1"/></geometry></collision></link>
  <link name="head"/><link name="shoulder"/><link name="upper"/><link name="hand"/>
  <joint name="body_joint" type="fixed"><parent link="base"/><child link="body"/><origin xyz="0 0 0.5"/></joint>
  <joint name="pan" type="revolute"><parent link="body"/><child link="head"/><origin xyz="0 0 0.6"/>
    <axis xyz="0 0 1"/><limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="body"/><child link="shoulder"/><origin xyz="0 -0.3 0.4"/></joint>
  <joint name="swing" type="revolute"><parent link="shoulder"/><child link="upper"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="tip" type="fixed"><parent link="upper"/><child link="hand"/><origin xyz="0.5 0 0"/></joint>
</robot>)";

const char* kTinyYaml = R"(name: tiny
eye: {link: head, xyz: [0.1, 0, 0], rpy: [0, 0, 90]}
fov: {horizontal: 90, vertical: 60}
arms:
  - {side: right, shoulder: shoulder, hand: hand}
neck: {pan: pan}
upper_torso_links: [body]
postures:
  standing: {pan: 10}
)";

class RobotFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("manava_robot_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Writes <name>.urdf and, unless yaml is null, <name>.yaml; returns the URDF file name.
  std::string write(const std::string& name, const char* urdf, const char* yaml) {
    std::ofstream(dir_ / (name + ".urdf")) << urdf;
    if (yaml) std::ofstream(dir_ / (name + ".yaml")) << yaml;
    return name + ".urdf";
  }
  std::string errorOf(const std::string& name, const char* yaml) {
    try {
      loadRobotModel(write(name, kTinyRobot, yaml), dir_);
    } catch (const InputError& e) {
      last_issues_ = e.issues().size();
      return e.formatAll();
    }
    return "(no error)";
  }
  fs::path dir_;
  std::size_t last_issues_ = 0;
};

TEST_F(RobotFileTest, LoadsByRelativePath) {
  const auto m = loadRobotModel(write("tiny", kTinyRobot, kTinyYaml), dir_);
  EXPECT_EQ(m->name, "tiny");
  ASSERT_EQ(m->semantics.arms.size(), 1u);
  EXPECT_NEAR(m->semantics.arms[0].reach_length, 0.5, 1e-9);
  EXPECT_NEAR(m->semantics.fov_h, deg2rad(90), 1e-12);
  EXPECT_TRUE(m->semantics.X_LE.translation().isApprox(Vec3(0.1, 0, 0)));
  EXPECT_LT((m->semantics.X_LE.linear() * Vec3::UnitX() - Vec3(0, 1, 0)).norm(), 1e-12);  // rpy in degrees
  EXPECT_NEAR(m->semantics.postures.at("standing").at("pan"), deg2rad(10), 1e-12);
  EXPECT_EQ(m->semantics.torso_lean, -1);
  EXPECT_TRUE(m->semantics.mobile_base);    // default
  EXPECT_EQ(m->semantics.gripper, "none");  // default
}

TEST_F(RobotFileTest, SemanticErrorsNameFileLineAndKey) {
  std::string e = errorOf("unknown_key",
                          "name: x\ncolour: red\neye: {link: head}\nfov: {horizontal: 90, vertical: 60}\n"
                          "arms: []\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("unknown_key.yaml:2:"));
  EXPECT_THAT(e, HasSubstr("unknown key 'colour'"));

  e = errorOf("bad_link",
              "eye: {link: nose}\nfov: {horizontal: 90, vertical: 60}\narms: []\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("bad_link.yaml:1:"));
  EXPECT_THAT(e, HasSubstr("key 'eye.link': expected a link of bad_link.urdf, got 'nose'"));

  e = errorOf("wide_fov",
              "eye: {link: head}\nfov: {horizontal: 200, vertical: 60}\narms: []\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("wide_fov.yaml:2:"));
  EXPECT_THAT(e, HasSubstr("key 'fov.horizontal': expected an angle in degrees within (0, 180)"));

  e = errorOf("fixed_neck",
              "eye: {link: head}\nfov: {horizontal: 90, vertical: 60}\narms: []\nneck: {pan: "
              "mount}\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("fixed_neck.yaml:4:"));
  EXPECT_THAT(e, HasSubstr("key 'neck.pan': expected a movable joint of fixed_neck.urdf, got fixed joint 'mount'"));

  e = errorOf("arm_upside_down",
              "eye: {link: head}\nfov: {horizontal: 90, vertical: 60}\n"
              "arms:\n  - {side: right, shoulder: hand, hand: shoulder}\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("arm_upside_down.yaml:4:"));
  EXPECT_THAT(e, HasSubstr("key 'arms[0].hand': expected a link below shoulder 'hand'"));

  e = errorOf("posture_limit",
              "eye: {link: head}\nfov: {horizontal: 90, vertical: 60}\narms: []\n"
              "upper_torso_links: [body]\npostures:\n  standing: {pan: 120}\n");
  EXPECT_THAT(e, HasSubstr("posture_limit.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("key 'postures.standing.pan': expected a value within [-90, 90] deg"));

  e = errorOf("posture_name",
              "eye: {link: head}\nfov: {horizontal: 90, vertical: 60}\narms: []\n"
              "upper_torso_links: [body]\npostures:\n  dancing: {pan: 1}\n");
  EXPECT_THAT(e, HasSubstr("unknown key 'dancing'"));

  e = errorOf("missing_fov", "eye: {link: head}\narms: []\nupper_torso_links: [body]\n");
  EXPECT_THAT(e, HasSubstr("missing_fov.yaml"));
  EXPECT_THAT(e, HasSubstr("key 'fov'"));

  // Every problem of one file is reported together.
  e = errorOf("two_problems",
              "eye: {link: nose}\nfov: {horizontal: 90, vertical: -1}\narms: []\nupper_torso_links: [body]\n");
  EXPECT_EQ(last_issues_, 2u) << e;
  EXPECT_THAT(e, HasSubstr("eye.link"));
  EXPECT_THAT(e, HasSubstr("fov.vertical"));
}

TEST_F(RobotFileTest, MissingFilesAndUnknownNames) {
  const std::string no_yaml = errorOf("lonely", nullptr);
  EXPECT_THAT(no_yaml, HasSubstr("lonely.yaml"));
  EXPECT_THAT(no_yaml, HasSubstr("expected the semantic description"));

  try {
    loadRobotModel("r2d2", dir_);
    FAIL() << "no error for an unknown robot name";
  } catch (const InputError& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr("key 'model': expected a built-in robot (pr2, jido, hrp2) or a path to a .urdf file, got 'r2d2'"));
  }
  try {
    loadRobotModel("nowhere/robot.urdf", dir_);
    FAIL() << "no error for a missing URDF";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("expected a readable URDF file"));
  }
  // A malformed URDF beside a valid YAML names the URDF.
  try {
    loadRobotModel(write("broken", "<robot name='b'><link name='a'>", kTinyYaml), dir_);
    FAIL() << "no error for a malformed URDF";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("broken.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("expected a well-formed URDF"));
  }
}

// Fuzz finding (issue 10): the stretched-reach search ran forward kinematics of the whole model for
// every probe, so its cost grew with arm joints times model links (12 s for PR2 under ASan; hours
// for a URDF arm of thousands of links). It now evaluates the shoulder->hand chain within a fixed
// work bound. A straight 2000-joint arm stretched at q = 0 must load in seconds with its length.
TEST_F(RobotFileTest, LongArmChainLoadsInBoundedTime) {
  constexpr int kJoints = 2000;
  constexpr double kStep = 0.0005;
  std::string urdf =
      "<robot name='snake'><link name='base'/><link name='head'/><link name='l0'/>\n"
      "<joint name='pan' type='revolute'><parent link='base'/><child link='head'/>"
      "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n"
      "<joint name='mount' type='fixed'><parent link='base'/><child link='l0'/></joint>\n";
  for (int i = 1; i <= kJoints; ++i) {
    urdf += "<link name='l" + std::to_string(i) + "'/><joint name='j" + std::to_string(i) +
            "' type='revolute'><parent link='l" + std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
            "'/><origin xyz='" + std::to_string(kStep) +
            " 0 0'/><axis xyz='0 0 1'/>"
            "<limit lower='-0.1' upper='0.1' effort='1' velocity='1'/></joint>\n";
  }
  urdf += "</robot>";
  const std::string yaml =
      "name: snake\neye: {link: head}\nfov: {horizontal: 90, vertical: 60}\n"
      "upper_torso_links: [base]\narms:\n  - {side: right, shoulder: l0, hand: l" +
      std::to_string(kJoints) + "}\n";
  const auto t0 = std::chrono::steady_clock::now();
  const auto m = loadRobotModel(write("snake", urdf.c_str(), yaml.c_str()), dir_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(m->semantics.arms.size(), 1u);
  // Every joint at 0 is the straight arm, the longest one: kJoints * kStep exactly.
  EXPECT_NEAR(m->semantics.arms[0].reach_length, kJoints * kStep, 1e-9);
  // Unbounded, the search needed about 2000 x 67 x 2000 link transforms per sweep (an hour).
  EXPECT_LT(seconds, 30.0);
}

}  // namespace
}  // namespace manava::world
