// KDL arm chains against world::forwardKinematics, and IK round trips with random restarts.
#include "manava/manipulation/arm_kinematics.h"

#include <gtest/gtest.h>

#include "manava/core/file_io.h"

namespace manava::manipulation {
namespace {

void roundTrip(const std::string& robot) {
  const auto model = world::loadRobotModel(robot, dataDir() / "robots");
  Rng rng(7);
  Eigen::VectorXd q = model->kinematics.neutral();
  for (std::size_t a = 0; a < model->semantics.arms.size(); ++a) {
    const ArmKinematics k(*model, static_cast<int>(a), q);
    int solved = 0;
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd qa(k.dof());
      for (int i = 0; i < k.dof(); ++i) qa[i] = rng.uniform(k.lower(i), k.upper(i));
      Eigen::VectorXd full = q;
      k.setArm(full, qa);
      std::vector<Pose> X;
      world::forwardKinematics(model->kinematics, Pose::Identity(), full, X);
      const Pose X_RH = X[static_cast<std::size_t>(model->semantics.arms[a].hand_link)];
      // KDL chain and manava's forward kinematics agree.
      const Pose K = k.handInRoot(qa);
      ASSERT_LT((K.translation() - X_RH.translation()).norm(), 1e-9) << robot;
      ASSERT_LT((K.linear() - X_RH.linear()).cwiseAbs().maxCoeff(), 1e-9) << robot;
      // IK from the neutral configuration reaches the pose (any solution), checked by FK.
      IkParams p;
      p.restarts = 30;
      p.budget_ms = 200;
      const auto sol = k.solve(X_RH, k.armOf(q), rng, p, Deadline::never());
      if (!sol) continue;
      ++solved;
      k.setArm(full, *sol);
      world::forwardKinematics(model->kinematics, Pose::Identity(), full, X);
      EXPECT_LT(
          (X[static_cast<std::size_t>(model->semantics.arms[a].hand_link)].translation() - X_RH.translation()).norm(),
          3e-3);
      EXPECT_TRUE(model->kinematics.withinLimits(full, 1e-9));
    }
    EXPECT_GE(solved, 16) << robot << " arm " << a;
  }
}

TEST(ArmKinematics, Pr2BothArmsRoundTrip) { roundTrip("pr2"); }
TEST(ArmKinematics, JidoRoundTrip) { roundTrip("jido"); }

}  // namespace
}  // namespace manava::manipulation
