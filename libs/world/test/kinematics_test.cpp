// Kinematic model and forward kinematics: hand-computed poses on a crafted URDF, tree checks, limits,
// URDF errors, and a cross-check against KDL on random trees and on the real PR2 description.
#include "manava/world/kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <random>
#include <sstream>

#include "manava/core/error.h"
#include "manava/world/agent_model.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava::world {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

constexpr double kTol = 1e-9;

// base --j1 (revolute z, at x=1)--> a --j2 (prismatic x, at z=0.5, yaw 90°)--> b --j3 (fixed, x=0.2)--> c
// base --j4 (continuous y, at y=1)--> d (box, cylinder and sphere geometry)
const char* kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d">
    <collision><origin xyz="0 0 0.5" rpy="0 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
    <collision><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="2.0" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="a"/><child link="b"/><origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/><axis xyz="1 0 0"/>
    <limit lower="0.1" upper="0.6" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="b"/><child link="c"/><origin xyz="0.2 0 0"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="base"/><child link="d"/><origin xyz="0 1 0"/><axis xyz="0 2 0"/>
  </joint>
</robot>)";

KinematicModel tinyModel() { return modelFromUrdf(kTinyUrdf, "tiny.urdf", "."); }

double qOf(const KinematicModel& m, const Eigen::VectorXd& q, const std::string& joint) {
  return q[m.joints[m.jointIndex(joint)].q_index];
}
void setQ(const KinematicModel& m, Eigen::VectorXd& q, const std::string& joint, double v) {
  q[m.joints[m.jointIndex(joint)].q_index] = v;
}

void expectPoseNear(const Pose& a, const Pose& b, double tol, const std::string& what) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol) << what << "\n"
                                                             << a.translation().transpose() << "\nvs\n"
                                                             << b.translation().transpose();
  EXPECT_LT((a.linear() - b.linear()).norm(), tol) << what;
}

TEST(KinematicModelTest, TinyUrdfStructure) {
  const KinematicModel m = tinyModel();
  ASSERT_EQ(m.links.size(), 5u);
  ASSERT_EQ(m.joints.size(), 4u);
  EXPECT_EQ(m.dof(), 3);  // j1, j2, j4; j3 is fixed
  EXPECT_EQ(m.links[0].name, "base");
  EXPECT_EQ(m.links[0].parent_joint, -1);
  // Parent-first: every link's parent has a smaller index.
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[m.links[i].parent_joint];
    EXPECT_EQ(j.child_link, static_cast<int>(i));
    EXPECT_LT(j.parent_link, static_cast<int>(i));
  }
  EXPECT_EQ(m.joints[m.jointIndex("j3")].q_index, -1);
  EXPECT_EQ(m.joints[m.jointIndex("j1")].type, JointType::Revolute);
  EXPECT_EQ(m.joints[m.jointIndex("j2")].type, JointType::Prismatic);
  EXPECT_EQ(m.joints[m.jointIndex("j4")].type, JointType::Continuous);
  EXPECT_TRUE(m.joints[m.jointIndex("j4")].axis.isApprox(Vec3::UnitY()));  // normalised from (0, 2, 0)
  EXPECT_DOUBLE_EQ(m.joints[m.jointIndex("j1")].lower, -1.5);
  EXPECT_DOUBLE_EQ(m.joints[m.jointIndex("j2")].upper, 0.6);
  EXPECT_EQ(m.linkIndex("nope"), -1);
  EXPECT_EQ(m.jointIndex("nope"), -1);

  const Link& d = m.links[m.linkIndex("d")];
  ASSERT_EQ(d.geometry.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<Box>(d.geometry[0].shape));
  EXPECT_TRUE(std::get<Box>(d.geometry[0].shape).size.isApprox(Vec3(0.1, 0.2, 0.3)));
  EXPECT_TRUE(d.geometry[0].X_LG.translation().isApprox(Vec3(0, 0, 0.5)));
  ASSERT_TRUE(std::holds_alternative<Cylinder>(d.geometry[1].shape));
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(d.geometry[1].shape).radius, 0.05);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(d.geometry[1].shape).height, 0.4);
  ASSERT_TRUE(std::holds_alternative<Sphere>(d.geometry[2].shape));
  EXPECT_DOUBLE_EQ(std::get<Sphere>(d.geometry[2].shape).radius, 0.07);
}

TEST(ForwardKinematicsTest, TinyUrdfHandComputed) {
  const KinematicModel m = tinyModel();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  setQ(m, q, "j1", kPi / 2);
  setQ(m, q, "j2", 0.3);
  setQ(m, q, "j4", kPi / 2);
  // Base at (10, 0, 0), turned 90° left.
  const Pose X_WB = makePose(Vec3(10, 0, 0), Vec3(0, 0, kPi / 2));
  std::vector<Pose> X;
  forwardKinematics(m, X_WB, q, X);
  ASSERT_EQ(X.size(), m.links.size());
  // a: joint at base x=1 -> world (10, 1, 0); orientation base yaw 90 + j1 90 = 180.
  const Pose a = X[m.linkIndex("a")];
  EXPECT_TRUE(a.translation().isApprox(Vec3(10, 1, 0), kTol));
  EXPECT_TRUE(a.linear().isApprox(rotationFromRpy(0, 0, kPi), kTol));
  // b: joint 0.5 above a, yaw 270 in total; sliding 0.3 along its x = world -y.
  const Pose b = X[m.linkIndex("b")];
  EXPECT_LT((b.translation() - Vec3(10, 0.7, 0.5)).norm(), kTol);
  EXPECT_TRUE(b.linear().isApprox(rotationFromRpy(0, 0, 1.5 * kPi), kTol));
  // c: 0.2 further along b's x (world -y).
  EXPECT_LT((X[m.linkIndex("c")].translation() - Vec3(10, 0.5, 0.5)).norm(), kTol);
  // d: joint at base y=1 -> world (9, 0, 0); rotated 90° about its own y, which is world -x.
  const Pose d = X[m.linkIndex("d")];
  EXPECT_LT((d.translation() - Vec3(9, 0, 0)).norm(), kTol);
  // Its local z (0,0,1) turns about y by +90° to local +x, i.e. world +y after the base yaw.
  EXPECT_LT((d.linear() * Vec3::UnitZ() - Vec3(0, 1, 0)).norm(), kTol);
  EXPECT_LT((d.linear() * Vec3::UnitY() - Vec3(-1, 0, 0)).norm(), kTol);

  // Wrong configuration size is a precondition break.
  EXPECT_THROW(forwardKinematics(m, X_WB, Eigen::VectorXd::Zero(2), X), std::invalid_argument);
}

TEST(KinematicModelTest, NeutralClampAndLimits) {
  const KinematicModel m = tinyModel();
  const Eigen::VectorXd n = m.neutral();
  EXPECT_DOUBLE_EQ(qOf(m, n, "j1"), 0.0);  // 0 is inside [-1.5, 2]
  EXPECT_DOUBLE_EQ(qOf(m, n, "j2"), 0.1);  // 0 clamped up to the lower limit
  EXPECT_DOUBLE_EQ(qOf(m, n, "j4"), 0.0);
  EXPECT_TRUE(m.withinLimits(n));

  Eigen::VectorXd q = n;
  setQ(m, q, "j1", 3.0);
  setQ(m, q, "j2", -1.0);
  setQ(m, q, "j4", 10.0);  // continuous: never clamped, always within limits
  EXPECT_FALSE(m.withinLimits(q));
  m.clamp(q);
  EXPECT_DOUBLE_EQ(qOf(m, q, "j1"), 2.0);
  EXPECT_DOUBLE_EQ(qOf(m, q, "j2"), 0.1);
  EXPECT_DOUBLE_EQ(qOf(m, q, "j4"), 10.0);
  EXPECT_TRUE(m.withinLimits(q));
  setQ(m, q, "j1", 2.0 + 1e-6);
  EXPECT_FALSE(m.withinLimits(q));
  EXPECT_TRUE(m.withinLimits(q, 1e-5));
  EXPECT_FALSE(m.withinLimits(Eigen::VectorXd::Zero(1)));
}

TEST(KinematicModelTest, SubtreeAndParentMovableJoint) {
  const KinematicModel m = tinyModel();
  std::vector<int> sub = m.subtree(m.linkIndex("a"));
  std::sort(sub.begin(), sub.end());
  std::vector<int> expected{m.linkIndex("a"), m.linkIndex("b"), m.linkIndex("c")};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(sub, expected);
  EXPECT_EQ(m.subtree(0).size(), m.links.size());
  EXPECT_EQ(m.subtree(m.linkIndex("d")), std::vector<int>{m.linkIndex("d")});
  EXPECT_TRUE(m.subtree(-1).empty());
  // c hangs below the fixed j3, whose nearest movable joint above is j2.
  EXPECT_EQ(m.parentMovableJoint(m.linkIndex("c")), m.jointIndex("j2"));
  EXPECT_EQ(m.parentMovableJoint(m.linkIndex("a")), m.jointIndex("j1"));
  EXPECT_EQ(m.parentMovableJoint(0), -1);
}

KinematicModel chainOf(int n_links) {
  KinematicModel m;
  for (int i = 0; i < n_links; ++i) m.links.push_back(Link{"l" + std::to_string(i), -1, {}});
  return m;
}
Joint jointBetween(int parent, int child, JointType type = JointType::Revolute) {
  Joint j;
  j.name = "j" + std::to_string(parent) + "_" + std::to_string(child);
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.lower = -1;
  j.upper = 1;
  return j;
}

TEST(KinematicModelTest, FinalizeSortsParentFirstAndRejectsNonTrees) {
  // Links given child-first: l2 -> l0 -> l1 (l2 is the root).
  KinematicModel m = chainOf(3);
  m.joints = {jointBetween(0, 1), jointBetween(2, 0, JointType::Fixed)};
  m.finalize();
  EXPECT_EQ(m.links[0].name, "l2");
  EXPECT_EQ(m.links[1].name, "l0");
  EXPECT_EQ(m.links[2].name, "l1");
  EXPECT_EQ(m.dof(), 1);
  EXPECT_EQ(m.joints[m.jointIndex("j0_1")].q_index, 0);
  EXPECT_EQ(m.joints[m.jointIndex("j0_1")].parent_link, 1);

  KinematicModel two_roots = chainOf(3);
  two_roots.joints = {jointBetween(0, 1)};
  EXPECT_THROW(two_roots.finalize(), std::invalid_argument);

  KinematicModel two_parents = chainOf(3);
  two_parents.joints = {jointBetween(0, 2), jointBetween(1, 2)};
  EXPECT_THROW(two_parents.finalize(), std::invalid_argument);

  KinematicModel cycle = chainOf(3);  // l0 root; l1 <-> l2 loop
  cycle.joints = {jointBetween(1, 2), jointBetween(2, 1)};
  EXPECT_THROW(cycle.finalize(), std::invalid_argument);

  KinematicModel bad_limits = chainOf(2);
  bad_limits.joints = {jointBetween(0, 1)};
  bad_limits.joints[0].lower = 1;
  bad_limits.joints[0].upper = 0;
  EXPECT_THROW(bad_limits.finalize(), std::invalid_argument);

  KinematicModel zero_axis = chainOf(2);
  zero_axis.joints = {jointBetween(0, 1)};
  zero_axis.joints[0].axis = Vec3::Zero();
  EXPECT_THROW(zero_axis.finalize(), std::invalid_argument);

  KinematicModel empty;
  EXPECT_THROW(empty.finalize(), std::invalid_argument);
}

// ---- KDL cross-check (Pinocchio unittest/kinematics.cpp style: two algorithms, random models) ----

KDL::Frame toKdl(const Pose& X) {
  const Mat3& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}
Pose fromKdl(const KDL::Frame& F) {
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

/// The same tree as a KDL::Tree, joint for joint (as kdl_parser builds it from URDF).
KDL::Tree toKdlTree(const KinematicModel& m) {
  KDL::Tree tree(m.links[0].name);
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[m.links[i].parent_joint];
    const KDL::Frame F = toKdl(j.X_PJ);
    const Vec3 a = j.axis;
    const KDL::Vector axis = F.M * KDL::Vector(a.x(), a.y(), a.z());
    KDL::Joint kj(j.name, KDL::Joint::None);
    if (j.type == JointType::Revolute || j.type == JointType::Continuous) {
      kj = KDL::Joint(j.name, F.p, axis, KDL::Joint::RotAxis);
    } else if (j.type == JointType::Prismatic) {
      kj = KDL::Joint(j.name, F.p, axis, KDL::Joint::TransAxis);
    }
    EXPECT_TRUE(tree.addSegment(KDL::Segment(m.links[i].name, kj, F), m.links[j.parent_link].name));
  }
  return tree;
}

void crossCheckWithKdl(const KinematicModel& m, int configurations, unsigned seed) {
  const KDL::Tree tree = toKdlTree(m);
  std::mt19937 rng(seed);
  std::vector<Pose> X;
  for (int c = 0; c < configurations; ++c) {
    Eigen::VectorXd q(m.dof());
    for (const Joint& j : m.joints) {
      if (j.q_index < 0) continue;
      const double lo = j.type == JointType::Continuous ? -kPi : j.lower;
      const double hi = j.type == JointType::Continuous ? kPi : j.upper;
      q[j.q_index] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    std::uniform_real_distribution<double> u(-2, 2);
    const Pose X_WB = makePose(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)));
    forwardKinematics(m, X_WB, q, X);
    for (std::size_t i = 1; i < m.links.size(); ++i) {
      KDL::Chain chain;
      ASSERT_TRUE(tree.getChain(m.links[0].name, m.links[i].name, chain));
      KDL::JntArray qc(chain.getNrOfJoints());
      unsigned k = 0;
      for (const KDL::Segment& s : chain.segments) {
        if (s.getJoint().getType() == KDL::Joint::None) continue;
        qc(k++) = q[m.joints[m.jointIndex(s.getJoint().getName())].q_index];
      }
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(qc, F), 0);
      expectPoseNear(X[i], X_WB * fromKdl(F), 1e-9, m.links[i].name);
    }
  }
}

/// A random tree: each new link hangs from a random earlier one, with a random joint type, axis and
/// offset. Links are then shuffled so finalize() has to sort them.
KinematicModel randomTree(int n_links, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  KinematicModel m;
  std::vector<int> perm(n_links);
  for (int i = 0; i < n_links; ++i) perm[i] = i;
  std::shuffle(perm.begin() + 1, perm.end(), rng);
  for (int i = 0; i < n_links; ++i) m.links.push_back(Link{"link" + std::to_string(i), -1, {}});
  for (int i = 1; i < n_links; ++i) {
    Joint j;
    j.name = "joint" + std::to_string(i);
    j.type = static_cast<JointType>(std::uniform_int_distribution<int>(0, 3)(rng));
    j.axis = Vec3(u(rng), u(rng), u(rng));
    j.X_PJ = makePose(Vec3(u(rng), u(rng), u(rng)), Vec3(3 * u(rng), 3 * u(rng), 3 * u(rng)));
    j.lower = -1.0 - std::abs(u(rng));
    j.upper = 1.0 + std::abs(u(rng));
    j.parent_link = perm[std::uniform_int_distribution<int>(0, i - 1)(rng)];
    j.child_link = perm[i];
    m.joints.push_back(j);
  }
  m.finalize();
  return m;
}

TEST(ForwardKinematicsTest, MatchesKdlOnRandomTrees) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const KinematicModel m = randomTree(25, seed);
    ASSERT_EQ(m.links.size(), 25u);
    crossCheckWithKdl(m, 5, seed);
  }
}

TEST(ForwardKinematicsTest, MatchesKdlOnHumanAndRobots) {
  crossCheckWithKdl(makeHumanModel({.height = 1.75})->kinematics, 5, 7);
  for (const std::string& name : builtinRobotNames()) {
    crossCheckWithKdl(loadRobotModel(name, ".")->kinematics, 5, 11);
  }
}

TEST(ForwardKinematicsTest, ReusesOutputBuffer) {
  const KinematicModel m = tinyModel();
  std::vector<Pose> X;
  forwardKinematics(m, Pose::Identity(), m.neutral(), X);
  const Pose* data = X.data();
  forwardKinematics(m, Pose::Identity(), m.neutral(), X);
  EXPECT_EQ(X.data(), data);
}

// ---- URDF errors ----

std::string urdfErrorOf(const std::string& xml) {
  try {
    modelFromUrdf(xml, "broken.urdf", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfErrorTest, MalformedDocumentsNameTheFileAndWhatWasExpected) {
  const std::string not_xml = urdfErrorOf("<robot name='x'><link name='a'>");
  EXPECT_THAT(not_xml, HasSubstr("broken.urdf"));
  EXPECT_THAT(not_xml, HasSubstr("expected a well-formed URDF <robot> description"));

  EXPECT_THAT(urdfErrorOf("<notarobot/>"), HasSubstr("expected a well-formed URDF <robot> description"));
  EXPECT_THAT(urdfErrorOf(""), HasSubstr("broken.urdf"));

  // A revolute joint without <limit>: urdfdom rejects it, and its message is passed on.
  const std::string no_limit = urdfErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)");
  EXPECT_THAT(no_limit, HasSubstr("broken.urdf"));
  EXPECT_THAT(no_limit, HasSubstr("limit"));

  const std::string unknown_child = urdfErrorOf(R"(<robot name="r"><link name="a"/>
      <joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint></robot>)");
  EXPECT_THAT(unknown_child, HasSubstr("broken.urdf"));

  // Joint cycles, with a root and without one (fuzz_urdf: urdfdom leaked the links of a rootless
  // cycle, which it builds and then drops; LeakSanitizer checks this test under scripts/test-asan.sh).
  const std::string kCycleExpected = "expected a kinematic tree (each link the child of one joint, no cycles)";
  const std::string rootless = urdfErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  EXPECT_THAT(rootless, HasSubstr(kCycleExpected));
  EXPECT_THAT(rootless, HasSubstr("form a cycle through 'a'"));
  const std::string rooted = urdfErrorOf(R"(<robot name="r"><link name="base"/><link name="a"/><link name="b"/>
      <joint name="ba" type="fixed"><parent link="base"/><child link="a"/></joint>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="b_a" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  EXPECT_THAT(rooted, HasSubstr(kCycleExpected));
  EXPECT_THAT(rooted, HasSubstr("form a cycle through 'a'"));
  EXPECT_THAT(urdfErrorOf(R"(<robot name="r"><link name="a"/>
      <joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)"),
              HasSubstr(kCycleExpected));
  // Two joints onto one child without a cycle are not a cycle (urdfdom names that fault itself).
  EXPECT_THAT(urdfErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="ac" type="fixed"><parent link="a"/><child link="c"/></joint>
      <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint></robot>)"),
              Not(HasSubstr("cycle")));

  const std::string floating = urdfErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_THAT(floating, HasSubstr("joint 'free'"));
  EXPECT_THAT(floating, HasSubstr("expected type revolute, continuous, prismatic or fixed, got floating"));

  const std::string inverted = urdfErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="1" upper="0" effort="1" velocity="1"/></joint></robot>)");
  EXPECT_THAT(inverted, HasSubstr("joint 'j' limit"));
  EXPECT_THAT(inverted, HasSubstr("lower <= upper"));

  const std::string zero_radius = urdfErrorOf(R"(<robot name="r"><link name="a">
      <collision><geometry><sphere radius="0"/></geometry></collision></link></robot>)");
  EXPECT_THAT(zero_radius, HasSubstr("link 'a' collision 0"));
  EXPECT_THAT(zero_radius, HasSubstr("positive finite sphere radius"));

  const std::string missing_mesh = urdfErrorOf(R"(<robot name="r"><link name="a">
      <collision><geometry><mesh filename="package://pkg/meshes/none.stl"/></geometry></collision></link></robot>)");
  EXPECT_THAT(missing_mesh, HasSubstr("broken.urdf"));
  EXPECT_THAT(missing_mesh, HasSubstr("readable mesh file"));
  EXPECT_THAT(missing_mesh, HasSubstr("package://pkg/meshes/none.stl"));
}

TEST(UrdfLoaderTest, ResolvesPackageMeshesUnderMeshBase) {
  // A one-triangle ASCII STL under <tmp>/pkg/meshes/, named package://pkg/meshes/tri.stl: found
  // both as mesh_base/pkg/meshes (mesh_base = tmp) and as mesh_base/meshes (mesh_base = tmp/pkg).
  const fs::path dir = fs::temp_directory_path() / ("manava_kin_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir / "pkg" / "meshes");
  {
    std::ofstream stl(dir / "pkg" / "meshes" / "tri.stl");
    stl << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
           "endsolid t\n";
  }
  const std::string xml = R"(<robot name="r"><link name="a"><collision><geometry>
      <mesh filename="package://pkg/meshes/tri.stl" scale="2 2 2"/></geometry></collision></link></robot>)";
  for (const fs::path& base : {dir, dir / "pkg"}) {
    const KinematicModel m = modelFromUrdf(xml, "mesh.urdf", base);
    ASSERT_EQ(m.links[0].geometry.size(), 1u);
    const auto* mesh = std::get_if<MeshShape>(&m.links[0].geometry[0].shape);
    ASSERT_NE(mesh, nullptr);
    ASSERT_TRUE(mesh->mesh);
    EXPECT_EQ(mesh->mesh->triangles.size(), 1u);
    // Scale 2 applied by the loader: the far vertex is at 2 m.
    EXPECT_NEAR(mesh->mesh->bounds().max.x(), 2.0, 1e-6);
  }
  fs::remove_all(dir);
}

// ---- The real PR2 description (../shared/data), when present ----

TEST(UrdfLoaderTest, RealPr2Loads) {
  const fs::path urdf = fs::path(MANAVA_SHARED_DIR) / "data/robots/pr2/urdf/pr2.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << "shared PR2 description not present at " << urdf;
  std::ifstream in(urdf);
  std::stringstream text;
  text << in.rdbuf();
  const KinematicModel m = modelFromUrdf(text.str(), urdf.string(), urdf.parent_path());
  EXPECT_EQ(m.links[0].name, "base_footprint");
  const int torso = m.jointIndex("torso_lift_joint");
  ASSERT_GE(torso, 0);
  EXPECT_EQ(m.joints[torso].type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(m.joints[torso].lower, 0.0);
  EXPECT_DOUBLE_EQ(m.joints[torso].upper, 0.33);
  EXPECT_EQ(m.joints[m.jointIndex("r_forearm_roll_joint")].type, JointType::Continuous);
  int meshes = 0;
  for (const Link& l : m.links) {
    for (const LinkGeometry& g : l.geometry) {
      if (const auto* mesh = std::get_if<MeshShape>(&g.shape)) {
        ++meshes;
        EXPECT_TRUE(mesh->mesh && !mesh->mesh->triangles.empty()) << mesh->source;
      }
    }
  }
  EXPECT_GT(meshes, 20);
  // Neutral right tool frame from the URDF's numbers: base_link 0.051 up, torso (-0.05, 0, 0.739675),
  // shoulder pan (0, -0.188, 0), lift +0.1, elbow +0.4, wrist +0.321, tool +0.18 along x.
  std::vector<Pose> X;
  forwardKinematics(m, Pose::Identity(), m.neutral(), X);
  EXPECT_LT((X[m.linkIndex("r_gripper_tool_frame")].translation() - Vec3(0.951, -0.188, 0.790675)).norm(), 1e-9);
  crossCheckWithKdl(m, 3, 5);
}

}  // namespace
}  // namespace manava::world
