// Issue 9 leftovers: defect 7's phone held in the person's own hand, and quirks other layers saw
// (a warm computeAll() after moves, shoulder points in a second engine).
#include <gtest/gtest.h>

#include <cmath>

#include "manava/perspective/perspective_engine.h"
#include "manava/world/kinematics.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

// Whether p lies inside the field of view of an eye at X_WE (+x forward): written here from the
// angles, not the engine's test.
bool inView(const Pose& X_WE, const Vec3& p, double fov_h, double fov_v) {
  const Vec3 v = X_WE.linear().transpose() * (p - X_WE.translation());
  if (v.x() <= 0) return false;
  return std::abs(std::atan2(v.y(), v.x())) <= 0.5 * fov_h &&
         std::abs(std::atan2(v.z(), std::hypot(v.x(), v.y()))) <= 0.5 * fov_v;
}

// Defect 7: a phone in the standing person's own right hand lies far below the gaze. The person
// does not see it now, and every base pose displacement proposes for seeing it holds it inside
// the field of view of the eye there (a move of a few cm used to "see" it, the vertical field of
// view being ignored).
TEST(Defect7, PhoneInTheOwnHandIsSeenOnlyFromWhereItIsInView) {
  const std::string head = R"(
name: phone-in-hand
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.2], cell: 0.05}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0]}}
)";
  const world::Scene bare = test::sceneFromText(head);
  const world::Agent& a0 = bare.agents()[0];
  const auto& sem = a0.model->semantics;
  std::vector<Pose> X_WL;
  world::forwardKinematics(a0.model->kinematics, a0.X_WB, a0.q, X_WL);
  int right = 0;
  for (std::size_t h = 0; h < sem.arms.size(); ++h)
    if (sem.arms[h].side != "left") right = static_cast<int>(h);
  const Vec3 hand = X_WL[static_cast<std::size_t>(sem.arms[static_cast<std::size_t>(right)].hand_link)].translation();
  const Pose X_WE = X_WL[static_cast<std::size_t>(sem.eye_link)] * sem.X_LE;
  char obj[256];
  std::snprintf(obj, sizeof obj,
                "objects:\n  - {id: phone, type: object, shape: {box: [0.07, 0.14, 0.01]}, pose: {xyz: [%.4f, %.4f, "
                "%.4f]}}\n",
                hand.x(), hand.y(), hand.z());
  const world::Scene s = test::sceneFromText(head + obj);
  const EntityId phone = *s.findEntity("phone");
  const AgentId human = *s.findAgent("human");
  // Far below the gaze: no corner of the phone in the current field of view.
  const Aabb box = s.entityAabb(phone);
  std::vector<Vec3> pts{box.center()};
  for (int k = 0; k < 8; ++k)
    pts.emplace_back(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(),
                     k & 4 ? box.max.z() : box.min.z());
  const Vec3 d = X_WE.linear().transpose() * (box.center() - X_WE.translation());
  ASSERT_GT(std::abs(std::atan2(d.z(), std::hypot(d.x(), d.y()))), deg2rad(70)) << "the phone is not below the gaze";
  for (const Vec3& p : pts) ASSERT_FALSE(inView(X_WE, p, sem.fov_h, sem.fov_v));

  PerspectiveEngine e(s);
  e.computeAll();
  const AgentPerspective& ap = e.agent(human);
  ASSERT_FALSE(ap.see.empty());
  EXPECT_NE(ap.see[0].objects[phone.value()].status, SeeStatus::kVisible) << "seen in the current state";
  const auto cands = e.displacement(human, phone, Ability::kSee);
  ASSERT_FALSE(cands.empty()) << "seen from nowhere";
  const world::AgentModel& model = *s.agent(human).model;
  for (const DisplacementCandidate& c : cands) {
    Eigen::VectorXd q = s.agent(human).q;
    world::applyPosture(model, "standing", q);
    if (sem.torso_lean >= 0) q[model.kinematics.joints[static_cast<std::size_t>(sem.torso_lean)].q_index] += c.lean_rad;
    world::forwardKinematics(model.kinematics, c.X_WB, q, X_WL);
    const Pose X_WE2 = X_WL[static_cast<std::size_t>(sem.eye_link)] * sem.X_LE;
    bool any = false;
    for (const Vec3& p : pts) any = any || inView(X_WE2, p, sem.fov_h, sem.fov_v);
    EXPECT_TRUE(any) << "base " << c.X_WB.translation().transpose() << " lean " << c.lean_rad
                     << ": the phone is outside the field of view there";
  }
}

// A warm computeAll() after the scene changed (without update()) equals a fresh engine's.
TEST(Quirks, WarmComputeAllAfterMovesEqualsAFreshEngine) {
  world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine warm(s);
  warm.computeAll();
  const EntityId tape = *s.findEntity("tape"), box = *s.findEntity("box");
  Pose X = s.entity(tape).X_WE;
  X.translation() += Vec3(0.12, -0.2, 0);
  s.setEntityPose(tape, X);
  X = s.entity(box).X_WE;
  X.translation() += Vec3(-0.3, 0.1, 0);
  s.setEntityPose(box, X);
  warm.computeAll();
  PerspectiveEngine fresh(s);
  fresh.computeAll();
  for (std::size_t i = 0; i < s.agents().size(); ++i) {
    const AgentId a(static_cast<std::uint32_t>(i));
    for (int L = 0; L < kMapLevels; ++L)
      for (Ability ab : {Ability::kSee, Ability::kReach})
        EXPECT_TRUE(warm.map(a, ab, Effort(L)) == fresh.map(a, ab, Effort(L))) << i << " level " << L;
    for (EntityId o : fresh.objects())
      for (Ability ab : {Ability::kSee, Ability::kReach}) {
        const LeastEffort &p = warm.leastEffort(a, o, ab), &q = fresh.leastEffort(a, o, ab);
        EXPECT_EQ(p.effort, q.effort);
        EXPECT_EQ(p.state, q.state);
        EXPECT_EQ(p.blockers, q.blockers);
      }
  }
}

// Shoulder points of the reach states are the same in a second engine on the same scene, and
// hold one point per arm at every swept step.
TEST(Quirks, ShoulderStepsInASecondEngine) {
  const world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine first(s);
  first.computeAll();
  PerspectiveEngine second(s);
  second.computeAll();
  for (std::size_t i = 0; i < s.agents().size(); ++i) {
    const auto& x = first.agents()[i].states;
    const auto& y = second.agents()[i].states;
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (x[k].spec->ability != Ability::kReach) continue;
      ASSERT_FALSE(y[k].p_WS_steps.empty()) << s.agents()[i].name << " " << y[k].spec->code;
      EXPECT_EQ(x[k].p_WS_steps, y[k].p_WS_steps);
      for (const auto& step : y[k].p_WS_steps) EXPECT_EQ(step.size(), s.agents()[i].model->semantics.arms.size());
    }
  }
}

}  // namespace
}  // namespace manava::perspective
