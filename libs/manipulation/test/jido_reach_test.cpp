// Can the Jido-like robot take the bottle of jido-give at all? An independent check that shares no
// code with the planner's IK or stages: random configurations drawn over the arm's joint limits,
// each pulled onto a grasp's tool pose by a damped least-squares descent on the world layer's
// forward kinematics (numeric Jacobian), then classified with the world layer's collision world:
// free, touching the table (or another entity), or colliding with itself. The counts show whether
// a collision-free grasp configuration exists, and which check rejects the others.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "checkers.h"
#include "manava/core/random.h"
#include "manava/manipulation/object_props.h"
#include "manava/world/collision.h"
#include "scenario_fixture.h"

namespace manava::manipulation {
namespace {

struct ArmView {
  const world::Agent& robot;
  const world::Arm& arm;
  std::vector<int> qi;
  std::vector<double> lo, hi;
  ArmView(const world::Agent& r, int a) : robot(r), arm(r.model->semantics.arms[static_cast<std::size_t>(a)]) {
    for (int j : arm.joints) {
      const world::Joint& jt = r.model->kinematics.joints[static_cast<std::size_t>(j)];
      qi.push_back(jt.q_index);
      lo.push_back(jt.lower);
      hi.push_back(jt.upper);
    }
  }
  Eigen::VectorXd full(const Eigen::VectorXd& qa) const {
    Eigen::VectorXd q = robot.q;
    for (std::size_t i = 0; i < qi.size(); ++i) q[qi[i]] = qa[static_cast<Eigen::Index>(i)];
    return q;
  }
  std::vector<Pose> links(const Eigen::VectorXd& qa) const {
    std::vector<Pose> X;
    world::forwardKinematics(robot.model->kinematics, robot.X_WB, full(qa), X);
    return X;
  }
  Pose hand(const Eigen::VectorXd& qa) const { return links(qa)[static_cast<std::size_t>(arm.hand_link)]; }
};

Eigen::Matrix<double, 6, 1> poseError(const Pose& goal, const Pose& X) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = goal.translation() - X.translation();
  const Eigen::AngleAxisd aa(goal.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

/// Damped least squares from `q`, clamped to the limits; true when within 2 mm / 0.01 rad.
bool descend(const ArmView& v, const Pose& goal, Eigen::VectorXd& q) {
  const int n = static_cast<int>(v.qi.size());
  for (int it = 0; it < 200; ++it) {
    const Eigen::Matrix<double, 6, 1> e = poseError(goal, v.hand(q));
    if (e.head<3>().norm() < 0.002 && e.tail<3>().norm() < 0.01) return true;
    Eigen::MatrixXd J(6, n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd dq = q;
      dq[i] += 1e-6;
      J.col(i) = (poseError(goal, v.hand(q)) - poseError(goal, v.hand(dq))) / 1e-6;
    }
    const Eigen::MatrixXd A = J * J.transpose() + 1e-3 * Eigen::MatrixXd::Identity(6, 6);
    q += J.transpose() * A.ldlt().solve(e);
    for (int i = 0; i < n; ++i)
      q[i] = std::clamp(q[i], v.lo[static_cast<std::size_t>(i)], v.hi[static_cast<std::size_t>(i)]);
  }
  return false;
}

struct Census {
  int seeds = 0, converged = 0, free = 0, world_hit = 0, self_hit = 0;
  std::map<std::string, int> hit_by;
};

Census graspCensus(const Fixture& f, const std::string& robot_name, const std::string& object, int seeds_per_grasp) {
  const AgentId rid = *f.scene.findAgent(robot_name);
  const world::Agent& robot = f.scene.agent(rid);
  const EntityId obj = *f.scene.findEntity(object);
  const world::Entity& o = f.scene.entity(obj);
  const ObjectProps props = objectProps(o.shape, "jido", false, o.props.weight_kg, o.name);
  const ArmView v(robot, 0);
  const world::CollisionWorld cw(f.scene);
  const std::vector<int> arm_links = robot.model->kinematics.subtree(v.arm.shoulder_link);
  Rng rng(7);
  Census c;
  for (std::size_t g = 0; g < props.X_OT.size(); ++g) {
    const Pose goal = o.X_WE * props.X_OT[g];
    for (int s = 0; s < seeds_per_grasp; ++s) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(v.qi.size()));
      for (std::size_t i = 0; i < v.qi.size(); ++i) q[static_cast<Eigen::Index>(i)] = rng.uniform(v.lo[i], v.hi[i]);
      ++c.seeds;
      if (!descend(v, goal, q)) continue;
      ++c.converged;
      const std::vector<Pose> X = v.links(q);
      world::CollisionRequest req;
      req.ignore = {obj};
      const auto hits = cw.agentContacts(f.scene, rid, X, arm_links, req);
      if (!hits.empty()) {
        ++c.world_hit;
        ++c.hit_by[f.scene.entity(hits.front()).name];
        continue;
      }
      if (cw.selfCollides(f.scene, rid, X)) {
        ++c.self_hit;
        continue;
      }
      ++c.free;
    }
  }
  std::printf("%s %s: %zu grasps x %d seeds: %d converged, %d free, %d touch the world, %d self-collide\n",
              f.scene.name.c_str(), object.c_str(), props.X_OT.size(), seeds_per_grasp, c.converged, c.free,
              c.world_hit, c.self_hit);
  for (const auto& [name, n] : c.hit_by) std::printf("  touching %s: %d\n", name.c_str(), n);
  return c;
}

TEST(JidoReach, SomeCollisionFreeConfigurationHoldsTheBottleAtAGrasp) {
  const Fixture f(bundled("jido-give.yaml"));
  const Census c = graspCensus(f, "jido", "bottle", 6);
  EXPECT_GT(c.converged, 0);
  EXPECT_GT(c.free, 0);
}

// With that, the planner's Jido plans pass the independent checkers: a give held where the human
// sees it, and a make-accessible put down upright and stable, both collision-free along the
// trajectories at 0.01 rad.
TEST(JidoReach, JidoGivesAndMakesAccessibleTheBottle) {
  const Fixture f(bundled("jido-give.yaml"));
  for (TaskType t : {TaskType::kGive, TaskType::kMakeAccessible}) {
    const PlanRequest req = f.request(t, "bottle", "jido", "human");
    const Plan plan = planTask(*f.engine, req);
    ASSERT_TRUE(plan.outcome.ok()) << taskName(t) << ": " << plan.outcome.summary();
    EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "") << taskName(t);
    const bool held = t == TaskType::kGive;
    EXPECT_GE(check::visibleFraction(f.scene, req, plan, held), 0.85) << taskName(t);
    if (!held) EXPECT_EQ(check::stabilityProblem(f.scene, plan, req.object), "");
  }
}

// jido-give has no occluder (its only hidden cells are in the bottle's own shadow); with a box on
// the table (jido-hide) Jido hides the bottle behind it: at most 10 % visible by the checker's
// pixel rays, stable on the table, collision-free, and lying on another facet (Fig. 7.16).
TEST(JidoReach, JidoHidesTheBottleBehindTheBox) {
  const Fixture f(bundled("jido-hide.yaml"));
  const PlanRequest req = f.request(TaskType::kHide, "bottle", "jido", "human");
  const Plan plan = planTask(*f.engine, req);
  ASSERT_TRUE(plan.outcome.ok()) << plan.outcome.summary();
  EXPECT_LE(check::visibleFraction(f.scene, req, plan, false), 0.1);
  EXPECT_EQ(check::stabilityProblem(f.scene, plan, req.object), "");
  EXPECT_EQ(check::trajectoryCollision(f.scene, req, plan, 0.01), "");
  EXPECT_EQ(plan.support, *f.scene.findEntity("table"));
}

}  // namespace
}  // namespace manava::manipulation
