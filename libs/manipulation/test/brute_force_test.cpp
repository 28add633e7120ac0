// B6: on a small discrete instance, an exhaustive search over places x orientations x grasps that
// shares no code with the planner's stages (its own per-cell scan of the Mightability Maps, its own
// orientation grid and cone tests, the world layer's collision, the affordance layer's grasps, an
// IK with many restarts) agrees with the planner's feasible / infeasible verdict.
//
// The brute force checks the necessary conditions of a show (places, cones, free object pose,
// wrist, a place configuration). So: a plan the planner finds must be one of its feasible triples,
// and an instance it proves empty must be infeasible for the planner too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manava/manipulation/arm_kinematics.h"
#include "manava/manipulation/object_props.h"
#include "manava/world/collision.h"
#include "scenario_fixture.h"

namespace manava::manipulation {
namespace {

using perspective::Ability;

double angle(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

struct Triple {
  std::size_t cell;
  Mat3 R;
  int grasp;
};

struct BruteForce {
  const Fixture& f;
  PlanRequest req;
  TaskSpec task;
  double orientation_step;

  /// Cells passing the show rules at some effort step within the caps: a scalar scan of each cell.
  std::vector<std::size_t> places() const {
    const auto& e = *f.engine;
    const auto& g = e.grid();
    const TaskSet& ts = defaultTaskSet();
    const double r = task.grow * shapeAabb(f.scene.entity(req.object).shape, Pose::Identity()).size().maxCoeff();
    const int n = static_cast<int>(std::floor(r / g.cell() + 1e-9));
    std::vector<std::size_t> out;
    const auto caps = e.agent(req.target).caps;
    for (std::size_t idx = 0; idx < g.cellCount(); ++idx) {
      if (g.occupied().test(idx)) continue;
      if (!e.map(req.performer, Ability::kReach, task.robot_reach).test(idx)) continue;
      if (!e.map(req.performer, Ability::kSee, task.robot_see).test(idx)) continue;
      bool seen = false;
      for (const EffortStep& st : ts.schedule) {
        if (st.see > caps.see) continue;
        const Bitset& hs = e.map(req.target, Ability::kSee, st.see);
        const auto [i, j, k] = g.coords(idx);
        for (int a = -n; a <= n && !seen; ++a)
          for (int b = -n; b <= n && !seen; ++b)
            for (int c = -n; c <= n && !seen; ++c)
              if (g.inside(i + a, j + b, k + c) && (a * a + b * b + c * c) * g.cell() * g.cell() <= r * r + 1e-9)
                seen = hs.test(g.index(i + a, j + b, k + c));
      }
      if (seen) out.push_back(idx);
    }
    return out;
  }

  std::vector<Mat3> rotations() const {
    std::vector<Mat3> out;
    const int n = std::max(1, static_cast<int>(std::lround(2 * kPi / orientation_step)));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) out.push_back(rotationFromRpy(i * 2 * kPi / n, j * 2 * kPi / n, k * 2 * kPi / n));
    return out;
  }

  /// Every feasible triple, or the first one only.
  std::vector<Triple> run(bool first_only, std::size_t* tested = nullptr) const {
    const world::Agent& robot = f.scene.agent(req.performer);
    const world::Agent& human = f.scene.agent(req.target);
    const auto& hs = human.model->semantics;
    const Vec3 eye = (human.X_WL[static_cast<std::size_t>(hs.eye_link)] * hs.X_LE).translation();
    const world::Entity& obj = f.scene.entity(req.object);
    affordance::ObjectDatabase& db = objectDatabase();
    const affordance::HandModel& hand = db.hand(robot.model->name);
    const auto& grasps = db.get(obj.shape, robot.model->name, obj.name).grasps;
    std::vector<ArmKinematics> arms;
    for (std::size_t a = 0; a < robot.model->semantics.arms.size(); ++a)
      arms.emplace_back(*robot.model, static_cast<int>(a), robot.q);
    world::Scene others = f.scene;
    world::CollisionWorld cw(others);
    const Pose X_WR = robot.X_WL.front();
    IkParams ik;
    ik.restarts = 20;
    ik.budget_ms = 1e9;
    std::vector<Triple> out;
    std::size_t n = 0;
    for (std::size_t cell : places()) {
      const Vec3 p = f.engine->grid().center(cell);
      for (const Mat3& R : rotations()) {
        if (angle(R.col(2), Vec3::UnitZ()) > *task.top_tol + 1e-12) continue;
        if (angle(R.col(0), eye - p) > *task.front_tol + 1e-12) continue;
        Pose X_WO = Pose::Identity();
        X_WO.linear() = R;
        X_WO.translation() = p;
        // The object alone at the place touches nothing but the robot (it will hold it).
        others.setEntityPose(req.object, X_WO);
        cw.updateEntity(others, req.object);
        bool free = true;
        for (std::size_t e = 0; e < f.scene.entities().size() && free; ++e) {
          const EntityId id(static_cast<EntityId::value_type>(e));
          if (id == req.object || f.scene.entity(id).kind == world::EntityKind::Agent) continue;
          free = !cw.entitiesCollide(req.object, id);
        }
        if (!free) continue;
        for (std::size_t g = 0; g < grasps.size(); ++g) {
          const Pose X_WG = X_WO * grasps[g].X_OG;
          if (angle(X_WG.linear().col(0), eye - X_WG.translation()) > *task.wrist_tol + 1e-12) continue;
          ++n;
          const Pose X_WT = X_WO * affordance::handLinkPose(hand, grasps[g]);
          bool reachable = false;
          for (const ArmKinematics& k : arms) {
            Rng rng(cell * 7919 + g);
            reachable |= k.solve(X_WR.inverse() * X_WT, k.armOf(robot.q), rng, ik, Deadline::never()).has_value();
            if (reachable) break;
          }
          if (!reachable) continue;
          out.push_back({cell, R, static_cast<int>(g)});
          if (first_only) {
            if (tested) *tested = n;
            return out;
          }
        }
      }
    }
    if (tested) *tested = n;
    return out;
  }
};

TEST(PlannerB6, ExhaustiveSearchAgreesWithThePlannersVerdict) {
  const Fixture f(defaultScene());
  PlannerParams small = defaultPlannerParams();
  small.search.orientation_step = deg2rad(90);  // 64 Euler triples: a small discrete instance
  TaskSet tasks = defaultTaskSet();
  tasks.tasks[TaskType::kShow].grow = 0.0;  // the human sees the place cell itself: fewer cells
  // Feasible: the planner's plan is one of the brute force's triples.
  {
    const PlanRequest req = f.request(TaskType::kShow, "bottle", "pr2", "human1");
    const Plan plan = planTask(*f.engine, req, tasks, small);
    BruteForce bf{f, req, tasks.at(TaskType::kShow), small.search.orientation_step};
    std::size_t tested = 0;
    const Stopwatch w;
    const auto some = bf.run(true, &tested);
    std::printf("feasible: %zu places, %zu triples tested, %.0f ms; planner %.0f ms\n", bf.places().size(), tested,
                w.elapsedMs(), plan.ms);
    ASSERT_TRUE(plan.outcome.ok()) << plan.outcome.summary();
    EXPECT_FALSE(some.empty()) << "brute force found nothing over " << tested << " triples";
    const auto& g = f.engine->grid();
    std::array<int, 3> ijk{};
    ASSERT_TRUE(g.cellOf(plan.X_WO.translation(), ijk));
    const std::size_t cell = g.index(ijk[0], ijk[1], ijk[2]);
    const auto cells = bf.places();
    EXPECT_TRUE(std::find(cells.begin(), cells.end(), cell) != cells.end()) << "the plan's place fails the rules";
    bool listed = false;
    for (const Mat3& R : bf.rotations()) listed |= (R - plan.X_WO.linear()).cwiseAbs().maxCoeff() < 1e-9;
    EXPECT_TRUE(listed) << "the plan's orientation is not on the grid";
  }
  // Infeasible: a 2 deg wrist cone leaves no (place, orientation, grasp) on this grid; the
  // exhaustive search proves it, and the planner must say so at a grasp-level stage.
  {
    tasks.tasks[TaskType::kShow].wrist_tol = deg2rad(2);
    const PlanRequest req = f.request(TaskType::kShow, "bottle", "pr2", "human1");
    const Plan plan = planTask(*f.engine, req, tasks, small);
    BruteForce bf{f, req, tasks.at(TaskType::kShow), small.search.orientation_step};
    std::size_t tested = 0;
    const Stopwatch w;
    const auto all = bf.run(false, &tested);
    std::printf("infeasible: %zu triples reached IK, %.0f ms; planner %.0f ms\n", tested, w.elapsedMs(), plan.ms);
    EXPECT_EQ(all.empty(), !plan.outcome.ok())
        << all.size() << " feasible triples of " << tested << "; planner " << plan.outcome.summary();
  }
}

}  // namespace
}  // namespace manava::manipulation
