// The stages of the ch. 7 planner, cheap and discriminative first (spec ch07 §2.5): effort step,
// candidate places (bitset algebra on Mightability Maps), orientations, grasps, wrist alignment,
// pick feasibility (cached per arm x grasp), place IK, collision with the object attached,
// visibility with the robot posed, and the carry / place / release / retreat motions.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "planner_internal.h"

namespace manava::manipulation {
namespace {

using perspective::Ability;
using perspective::Effort;

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

std::string deg(double rad) { return fmt::format("{:.0f}°", rad2deg(rad)); }

class Stages {
 public:
  explicit Stages(PlannerContext& c) : ctx_(c) {}

  // ---- 0: effort step (outer loop, least effort first) ----
  void effort(const Candidate&, StageSink<Candidate>& sink) {
    // The target's constraints that the loop's effort sets: those "in the map" without a level of
    // their own (hidden / not-seen / harder places do not get easier with the target's effort).
    bool see_step = false, reach_step = false;
    for (const affordance::TaskConstraint& c : ctx_.place_task->constraints)
      if (c.role == affordance::Role::kTarget && c.relation == affordance::Relation::kIn && !c.effort)
        (c.ability == Ability::kSee ? see_step : reach_step) = true;
    for (std::size_t i = 0; i < ctx_.tasks.schedule.size(); ++i) {
      const EffortStep& st = ctx_.tasks.schedule[i];
      if ((see_step && st.see > ctx_.caps.see) || (reach_step && st.reach > ctx_.caps.reach)) {
        sink.reject("above the target's effort cap");
        continue;
      }
      if (i > 0 && !see_step && !reach_step) {
        sink.reject("the task's constraints do not depend on the effort step");
        continue;
      }
      Candidate c;
      c.step = static_cast<int>(i);
      sink.pass(c);
    }
  }

  /// "human1 reaches within Arm", "hidden from human1 within Head", …; `negated`: the reason a
  /// cell fails it ("human1 does not reach within Arm", "not hidden from human1 within Head").
  std::string constraintText(const affordance::TaskConstraint& c, Effort e, bool negated) const {
    const auto& h = ctx_.engine.hierarchy();
    const std::string& who = (c.role == affordance::Role::kTarget ? ctx_.human : ctx_.robot)->name;
    const bool see = c.ability == Ability::kSee;
    const std::string lvl = h.name(c.ability, e);
    const std::string verb = see ? "see" : "reach";
    bool in = c.relation == affordance::Relation::kIn;
    switch (c.relation) {
      case affordance::Relation::kIn:
      case affordance::Relation::kNotIn:
        if (negated) in = !in;
        return in ? fmt::format("{} {} within {}", who, see ? "sees" : "reaches", lvl)
                  : fmt::format("{} does not {} within {}", who, verb, lvl);
      case affordance::Relation::kHidden:
        return fmt::format("{}hidden from {} within {}", negated ? "not " : "", who, lvl);
      case affordance::Relation::kHarderThanNow:
        return negated ? fmt::format("as easy for {} to {} as now ({})", who, verb, lvl)
                       : fmt::format("harder for {} to {} than now ({})", who, verb, lvl);
    }
    return {};
  }

  // ---- 1: candidate places: the affordance layer's task at the step's efforts (Eq. 5.5) ----
  void places(const Candidate& in, StageSink<Candidate>& sink) {
    const auto& g = ctx_.engine.grid();
    const TaskSpec& t = ctx_.task;
    const EffortStep& st = ctx_.tasks.schedule[static_cast<std::size_t>(in.step)];
    const affordance::TaskQuery q{t.places, ctx_.req.performer, ctx_.req.target, ctx_.req.object};
    const affordance::AgentEfforts robot{t.robot_see, t.robot_reach}, human{st.see, st.reach};
    const affordance::TaskResult r = ctx_.evaluator->evaluate(q, robot, human, false);
    // The reduction of each constraint, in the library's order, as this stage's rejections.
    std::string what;
    for (std::size_t i = 1; i < r.reduction.size(); ++i) {
      const affordance::TaskConstraint& c = ctx_.place_task->constraints[i - 1];
      const std::optional<Effort> e = ctx_.evaluator->constraintLevel(c, q, robot, human);
      const std::string text = e ? constraintText(c, *e, false) : r.outcome.failures.front().message;
      const auto n =
          static_cast<std::int64_t>(r.reduction[i - 1].cells) - static_cast<std::int64_t>(r.reduction[i].cells);
      sink.reject(e ? constraintText(c, *e, true) : text, n);
      if (r.reduction[i].cells == 0 && r.reduction[i - 1].cells > 0)
        sink.emptiedBy(e ? "no place where " + text : text);
      what += (what.empty() ? "" : " and ") + text;
    }
    sink.detail(fmt::format("{} of {} {} cells where {} ({})", r.cells.count(), r.reduction.front().cells,
                            t.place == PlaceType::kHold ? "free" : "support", what, t.places));
    struct Cell {
      std::size_t idx;
      Vec3 p;
      EntityId support;
      double w;
    };
    std::vector<Cell> cells;
    std::int64_t retested = 0, bad_support = 0;
    r.cells.forEach([&](std::size_t idx) {
      if (ctx_.tested_cells.count(idx)) {
        ++retested;
        return;
      }
      Cell c{idx, g.center(idx), EntityId(), 0.0};
      if (t.place == PlaceType::kSupport) {
        const std::int32_t o = g.supportOwner(idx);
        const EntityId s = o >= 0 ? EntityId(static_cast<EntityId::value_type>(o)) : EntityId();
        if (!s.valid() || s == ctx_.req.object || ctx_.scene.entity(s).kind == world::EntityKind::Agent) {
          ++bad_support;
          return;
        }
        c.support = s;
        c.p.z() = ctx_.scene.entityAabb(s).max.z();
      }
      c.w = -(c.p - (t.weight_near_target ? comfortPoint() : ctx_.X_WO0.translation())).norm();
      cells.push_back(c);
    });
    sink.reject("tested at a lower effort step", retested);
    sink.reject("support is the object itself or an agent", bad_support);
    std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.w > b.w; });
    if (cells.size() > static_cast<std::size_t>(ctx_.params.search.max_places)) {
      sink.reject("beyond the place budget", static_cast<std::int64_t>(cells.size()) - ctx_.params.search.max_places);
      cells.resize(static_cast<std::size_t>(ctx_.params.search.max_places));
    }
    for (const Cell& c : cells) {
      ctx_.tested_cells.insert(c.idx);
      Candidate k = in;
      k.cell = c.idx;
      k.p = c.p;
      k.support = c.support;
      sink.pass(k);
    }
  }

  // ---- 2: orientations (in space, or stable placements x yaws on the support) ----
  void orientations(const Candidate& in, StageSink<Candidate>& sink, bool filter) {
    const TaskSpec& t = ctx_.task;
    struct Option {
      Candidate c;
      double score;
    };
    std::vector<Option> opts;
    if (t.place == PlaceType::kHold) {
      const std::vector<Mat3>& rots = spaceRotations();
      for (std::size_t k = 0; k < rots.size(); ++k) {
        const Mat3& R = rots[k];
        if (filter && !aligned(R, in.p, sink)) continue;
        Candidate c = in;
        c.orientation = static_cast<int>(k);
        c.X_WO = Pose::Identity();
        c.X_WO.linear() = R;
        c.X_WO.translation() = in.p;
        opts.push_back({c, alignment(R, in.p)});
      }
    } else {
      // Stable placements of the affordance layer (facet on the plane z = 0 of a support frame,
      // centre of mass over its origin) at the cell, turned by each yaw.
      const Aabb sup = ctx_.scene.entityAabb(in.support);
      const auto& yaws = ctx_.props.yaws;
      const Eigen::Translation3d at(in.p.x(), in.p.y(), in.p.z() + ctx_.params.search.place_offset);
      for (std::size_t f = 0; f < ctx_.props.placements.size(); ++f) {
        const affordance::StablePlacement& sp = ctx_.props.placements[f];
        for (std::size_t j = 0; j < yaws.size(); ++j) {
          const Pose X = at * sp.at(yaws[j]);
          if (filter && t.top_tol && angleBetween(X.linear().col(2), Vec3::UnitZ()) > *t.top_tol) {
            sink.reject("top not upright within " + deg(*t.top_tol));
            continue;
          }
          bool inside = true;
          for (const Vec3& v : sp.polygon_O) {
            const Vec3 w = X * v;
            if (w.x() < sup.min.x() || w.x() > sup.max.x() || w.y() < sup.min.y() || w.y() > sup.max.y())
              inside = false;
          }
          if (!inside) {
            sink.reject("footprint outside the support");
            continue;
          }
          Candidate c = in;
          c.orientation = static_cast<int>(f * yaws.size() + j);
          c.facet = static_cast<int>(f);
          c.X_WO = X;
          opts.push_back({c, -sp.stability});
        }
      }
    }
    std::stable_sort(opts.begin(), opts.end(), [](const Option& a, const Option& b) { return a.score < b.score; });
    for (Option& o : opts) sink.pass(std::move(o.c));
  }

  // ---- 2b: the object alone at (p, o) is collision-free (spec §2.5 row 9) ----
  void objectPose(const Candidate& in, StageSink<Candidate>& sink) {
    ctx_.putObject(in.X_WO);
    if (const std::string hit = ctx_.work.objectContact({}); !hit.empty()) {
      sink.reject("object collides with " + hit);
      return;
    }
    sink.pass(in);
  }

  // ---- 0b: the grasp set: context collision at the current pose, Eq. 7.5 for give ----
  void graspSet(const Candidate& in, StageSink<Candidate>& sink) {
    if (ctx_.props.robot_grasps.empty()) {
      const Aabb b = shapeAabb(ctx_.scene.entity(ctx_.req.object).shape, Pose::Identity());
      double opening = 0;
      for (const auto& m : ctx_.props.robot_hand.modes) opening = std::max(opening, m.max_opening);
      sink.reject(fmt::format("no grasp fits the gripper opening ({:.3f} m; object {:.2f} x {:.2f} x {:.2f} m)",
                              opening, b.size().x(), b.size().y(), b.size().z()));
      return;
    }
    bool any = false;
    for (std::size_t a = 0; a < ctx_.arms.size(); ++a) any |= !graspList(static_cast<int>(a), sink).empty();
    if (!any) {
      sink.detail(fmt::format("all {} grasps rejected for every arm", ctx_.props.robot_grasps.size()));
      return;
    }
    sink.pass(in);
  }

  /// The front/top cones of §7.5.3 (hold) or the upright cone (support); rejects with the reason.
  bool aligned(const Mat3& R, const Vec3& p, StageSink<Candidate>& sink) {
    const TaskSpec& t = ctx_.task;
    if (t.top_tol && angleBetween(R.col(2), Vec3::UnitZ()) > *t.top_tol) {
      sink.reject("top not upright within " + deg(*t.top_tol));
      return false;
    }
    if (t.front_tol && t.place == PlaceType::kHold && angleBetween(R.col(0), ctx_.eye - p) > *t.front_tol) {
      sink.reject(fmt::format("front not toward {} within {}", ctx_.human->name, deg(*t.front_tol)));
      return false;
    }
    return true;
  }

  double alignment(const Mat3& R, const Vec3& p) const {
    return angleBetween(R.col(2), Vec3::UnitZ()) + angleBetween(R.col(0), ctx_.eye - p);
  }

  // ---- 3: grasps (context collision at the current pose; Eq. 7.5 for give), per arm ----
  void grasps(const Candidate& in, StageSink<Candidate>& sink) {
    std::vector<int> order(ctx_.arms.size());
    for (std::size_t a = 0; a < order.size(); ++a) order[a] = static_cast<int>(a);
    auto dist = [&](int a) {
      const int s = ctx_.robot->model->semantics.arms[static_cast<std::size_t>(a)].shoulder_link;
      return (ctx_.X_WL0[static_cast<std::size_t>(s)].translation() - in.p).norm();
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist(a) < dist(b); });
    for (int a : order) {
      // Grasps whose approach points away from the shoulder, at the pick and at the place, first:
      // those are the ones an arm can take from its own side (a reachability order; every grasp is
      // still tried, so the search stays exhaustive).
      const int sl = ctx_.robot->model->semantics.arms[static_cast<std::size_t>(a)].shoulder_link;
      const Vec3 sh = ctx_.X_WL0[static_cast<std::size_t>(sl)].translation();
      std::vector<std::pair<double, int>> ranked;
      for (int g : graspList(a, sink)) {
        // A grasp whose pick already failed is not tried again at any place (cache per grasp).
        const auto it = ctx_.picks.find({a, g});
        if (it != ctx_.picks.end() && !it->second.failure.empty()) {
          sink.reject("pick failed before (cached)");
          continue;
        }
        const affordance::Grasp& gr = ctx_.props.robot_grasps[static_cast<std::size_t>(g)];
        const Pose X0 = ctx_.X_WO0 * gr.X_OG, X1 = in.X_WO * gr.X_OG;
        ranked.emplace_back(angleBetween(approachAxis(X0), X0.translation() - sh) +
                                angleBetween(approachAxis(X1), X1.translation() - sh),
                            g);
      }
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [score, g] : ranked) {
        Candidate c = in;
        c.arm = a;
        c.grasp = g;
        sink.pass(c);
      }
    }
  }

  const std::vector<int>& graspList(int arm, StageSink<Candidate>& sink) {
    auto& slot = ctx_.grasp_lists[static_cast<std::size_t>(arm)];
    if (slot) return *slot;
    slot.emplace();
    const auto& sem = ctx_.robot->model->semantics.arms[static_cast<std::size_t>(arm)];
    const Pose X_WT0 = ctx_.X_WL0[static_cast<std::size_t>(sem.hand_link)];
    for (std::size_t gi = 0; gi < ctx_.props.robot_grasps.size(); ++gi) {
      const int g = static_cast<int>(gi);
      // Free-flying gripper at the grasp on the object where it lies now (spec §2.5 row 3).
      const Pose X_WT = ctx_.toolPose(g, ctx_.X_WO0);
      std::vector<Pose> X = ctx_.X_WL0;
      for (int l : ctx_.hand_links[static_cast<std::size_t>(arm)])
        X[static_cast<std::size_t>(l)] = X_WT * X_WT0.inverse() * ctx_.X_WL0[static_cast<std::size_t>(l)];
      const std::string hit =
          ctx_.work.robotContact(X, ctx_.hand_links[static_cast<std::size_t>(arm)], {ctx_.req.object}, false);
      if (!hit.empty()) {
        sink.reject("gripper collides with " + hit + " at the current pose");
        continue;
      }
      if (ctx_.task.simultaneous_grasp && ctx_.props.compatible[gi].empty()) {
        sink.reject("no compatible human grasp remains");
        continue;
      }
      slot->push_back(g);
    }
    return *slot;
  }

  // ---- 4: wrist toward the human (show, give; ±75°) ----
  void wrist(const Candidate& in, StageSink<Candidate>& sink) {
    if (ctx_.task.wrist_tol) {
      const Pose X_WG = in.X_WO * ctx_.props.robot_grasps[static_cast<std::size_t>(in.grasp)].X_OG;
      if (angleBetween(approachAxis(X_WG), ctx_.eye - X_WG.translation()) > *ctx_.task.wrist_tol) {
        sink.reject(fmt::format("wrist not toward {} within {}", ctx_.human->name, deg(*ctx_.task.wrist_tol)));
        return;
      }
    }
    sink.pass(in);
  }

  // ---- 5: pick feasibility, cached per arm x grasp (blocks 2-A..2-D) ----
  void pick(const Candidate& in, StageSink<Candidate>& sink, bool cached) {
    const std::pair<int, int> key{in.arm, in.grasp};
    auto it = ctx_.picks.find(key);
    if (it == ctx_.picks.end() || !cached) it = ctx_.picks.insert_or_assign(key, computePick(in.arm, in.grasp)).first;
    if (!it->second.failure.empty()) {
      sink.reject(it->second.failure);
      return;
    }
    sink.pass(in);
  }

  PickResult computePick(int arm, int gi) {
    PickResult r;
    const auto& sem = ctx_.robot->model->semantics.arms[static_cast<std::size_t>(arm)];
    const ArmKinematics& k = ctx_.arms[static_cast<std::size_t>(arm)];
    const Pose X_WT = ctx_.toolPose(gi, ctx_.X_WO0);
    if ((X_WT.translation() - ctx_.X_WL0[static_cast<std::size_t>(sem.shoulder_link)].translation()).norm() >
        ctx_.reach_length[static_cast<std::size_t>(arm)]) {
      r.failure = "grasp beyond the arm's length";
      return r;
    }
    const Eigen::VectorXd q0 = k.armOf(ctx_.robot->q);
    const auto au = static_cast<std::uint64_t>(arm), gu = static_cast<std::uint64_t>(gi);
    const ObjectMode ignored{ObjectMode::kIgnored, Pose::Identity(), {}};
    const ObjectMode obstacle{ObjectMode::kObstacle, ctx_.X_WO0, {}};
    std::string why;
    auto qg = ctx_.ik(arm, X_WT, q0, mixSeed(1, {au, gu}), ignored, "the grasp", why);
    if (!qg) return fail(r, why);
    r.qa_grasp = *qg;
    const Pose X_pre = ctx_.backedOff(gi, ctx_.X_WO0, ctx_.params.motion.approach);
    auto qp = ctx_.ik(arm, X_pre, r.qa_grasp, mixSeed(2, {au, gu}), obstacle, "the pre-grasp", why);
    if (!qp) return fail(r, why);
    r.qa_pre = *qp;
    const ObjectMode held{ObjectMode::kAttached, X_WT.inverse() * ctx_.X_WO0, {}};
    const Pose X_lift = Eigen::Translation3d(0, 0, ctx_.params.motion.lift) * X_WT;
    auto ql = ctx_.ik(arm, X_lift, r.qa_grasp, mixSeed(3, {au, gu}), held, "the lift", why);
    if (!ql) return fail(r, why);
    r.qa_lift = *ql;
    if (!segmentValid(r.qa_pre, r.qa_grasp, ctx_.validity(arm, ignored), ctx_.params.motion.check_step))
      return fail(r, "approach to the grasp collides");
    ObjectMode lifting = held;
    if (ctx_.initial_support.valid()) lifting.ignore.push_back(ctx_.initial_support);
    if (!segmentValid(r.qa_grasp, r.qa_lift, ctx_.validity(arm, lifting), ctx_.params.motion.check_step))
      return fail(r, "lift collides");
    if (auto why = ctx_.configInvalid(arm, q0, obstacle); !why.empty()) return fail(r, "start configuration: " + why);
    // The reach path to the pre-grasp is planned by the motion stage, last: motion planning is the
    // most expensive check and most candidates fail a cheaper one first (spec §2.5 order).
    r.approach = {r.qa_pre, r.qa_grasp};
    r.lift = {r.qa_grasp, r.qa_lift};
    return r;
  }

  static PickResult fail(PickResult& r, std::string why) {
    r.failure = std::move(why);
    return r;
  }

  MotionRequest motion(int arm, const Eigen::VectorXd& a, const Eigen::VectorXd& b, const ObjectMode& mode,
                       std::uint64_t seed) {
    const ArmKinematics& k = ctx_.arms[static_cast<std::size_t>(arm)];
    MotionRequest mr;
    mr.from = a;
    mr.to = b;
    mr.lower.resize(k.dof());
    mr.upper.resize(k.dof());
    for (int i = 0; i < k.dof(); ++i) {
      mr.lower[i] = k.lower(i);
      mr.upper[i] = k.upper(i);
    }
    mr.valid = ctx_.validity(arm, mode);
    mr.check_step = ctx_.params.motion.check_step;
    mr.range = ctx_.params.motion.range;
    mr.budget_ms = ctx_.params.motion.planner_ms;
    mr.max_iterations = ctx_.params.motion.planner_iterations;
    mr.seed = mixSeed(ctx_.req.seed, {seed});
    mr.deadline = ctx_.deadline;
    return mr;
  }

  std::uint64_t candidateKey(const Candidate& c, std::uint64_t tag) const {
    return mixSeed(tag, {static_cast<std::uint64_t>(c.cell), static_cast<std::uint64_t>(c.orientation),
                         static_cast<std::uint64_t>(c.arm), static_cast<std::uint64_t>(c.grasp)});
  }

  // ---- 6: collision-free place IK with the object attached (blocks 7-A, CFC) ----
  void placeIk(const Candidate& in, StageSink<Candidate>& sink) {
    const auto& sem = ctx_.robot->model->semantics.arms[static_cast<std::size_t>(in.arm)];
    const Pose X_WT = ctx_.toolPose(in.grasp, in.X_WO);
    if ((X_WT.translation() - ctx_.X_WL0[static_cast<std::size_t>(sem.shoulder_link)].translation()).norm() >
        ctx_.reach_length[static_cast<std::size_t>(in.arm)]) {
      sink.reject("place beyond the arm's length");
      return;
    }
    const PickResult& pk = ctx_.picks.at({in.arm, in.grasp});
    // Collision-free IK with the object attached (CFC, §7.5.5): restarts until a free solution.
    std::string why;
    auto q = ctx_.ik(in.arm, X_WT, pk.qa_lift, candidateKey(in, 5), heldMode(in), "the place", why);
    if (!q) {
      sink.reject(why);
      return;
    }
    Candidate c = in;
    c.qa_place = *q;
    sink.pass(c);
  }

  ObjectMode heldMode(const Candidate& c) const {
    return {ObjectMode::kAttached, ctx_.toolPose(c.grasp, Pose::Identity()).inverse(), {}};
  }

  // ---- 8: visibility from the target's eye, robot posed (§7.5.6) ----
  void visibility(const Candidate& in, StageSink<Candidate>& sink) {
    const TaskSpec& t = ctx_.task;
    // Held objects: the robot holds it at the place; put-down tasks: the robot has withdrawn to
    // its start configuration (the 2011 original code's choice).
    ctx_.work.poseRobot(t.place == PlaceType::kHold ? ctx_.fullConfig(in.arm, in.qa_place) : ctx_.robot->q);
    // (the robot stays at its start configuration for put-down tasks: no arm needed)
    ctx_.putObject(in.X_WO);
    const double v = ctx_.work.visibleFraction(ctx_.eye, ctx_.human->entity, ctx_.samples);
    if (v < t.vis_min) {
      sink.reject(fmt::format("less than {:.0f}% visible", 100 * t.vis_min));
      sink.detail(fmt::format("last visible fraction {:.2f}", v));
      return;
    }
    if (v > t.vis_max) {
      sink.reject(fmt::format("more than {:.0f}% visible", 100 * t.vis_max));
      sink.detail(fmt::format("last visible fraction {:.2f}", v));
      return;
    }
    Candidate c = in;
    c.visibility = v;
    sink.pass(c);
  }

  /// The reach path from the start configuration to the pre-grasp, planned once per arm x grasp
  /// (a failure is cached with the pick, so the grasp is not tried again).
  bool planReach(int arm, int gi, StageSink<Candidate>& sink) {
    PickResult& pk = ctx_.picks.at({arm, gi});
    if (!pk.reach_planned) {
      pk.reach_planned = true;
      const ArmKinematics& k = ctx_.arms[static_cast<std::size_t>(arm)];
      const ObjectMode obstacle{ObjectMode::kObstacle, ctx_.X_WO0, {}};
      const auto au = static_cast<std::uint64_t>(arm), gu = static_cast<std::uint64_t>(gi);
      auto path = planArmMotion(motion(arm, k.armOf(ctx_.robot->q), pk.qa_pre, obstacle, mixSeed(4, {au, gu})));
      if (path)
        pk.reach = *path;
      else
        pk.failure = "no path to the pre-grasp";
    }
    if (!pk.failure.empty()) {
      sink.reject(pk.failure);
      return false;
    }
    return true;
  }

  // ---- 9: reach, carry and place / hold, release, retreat (block 7-B) ----
  void motionStage(const Candidate& in, StageSink<Candidate>& sink) {
    if (!planReach(in.arm, in.grasp, sink)) return;
    const PickResult& pk = ctx_.picks.at({in.arm, in.grasp});
    const ObjectMode held = heldMode(in);
    Candidate c = in;
    c.carry.clear();
    if (ctx_.task.place == PlaceType::kHold) {
      auto path = planArmMotion(motion(in.arm, pk.qa_lift, in.qa_place, held, candidateKey(in, 6)));
      if (!path) {
        sink.reject("no carry path");
        return;
      }
      c.carry.push_back(ctx_.segment("carry", true, *path));
      c.carry.push_back(ctx_.segment("hold", true, {in.qa_place}));
      sink.pass(c);
      return;
    }
    const Pose X_WT = ctx_.toolPose(in.grasp, in.X_WO);
    std::string why;
    auto qa_above = ctx_.ik(in.arm, Eigen::Translation3d(0, 0, ctx_.params.motion.lift) * X_WT, in.qa_place,
                            candidateKey(in, 7), held, "above the place", why);
    if (!qa_above) {
      sink.reject("no free configuration above the place");
      return;
    }
    auto path = planArmMotion(motion(in.arm, pk.qa_lift, *qa_above, held, candidateKey(in, 8)));
    if (!path) {
      sink.reject("no carry path");
      return;
    }
    if (!segmentValid(*qa_above, in.qa_place, ctx_.validity(in.arm, held), ctx_.params.motion.check_step)) {
      sink.reject("lowering onto the support collides");
      return;
    }
    const Pose X_ret = ctx_.backedOff(in.grasp, in.X_WO, ctx_.params.motion.approach);
    const ObjectMode placed{ObjectMode::kObstacle, in.X_WO, {}};
    const ObjectMode released{ObjectMode::kIgnored, Pose::Identity(), {}};
    auto qa_ret = ctx_.ik(in.arm, X_ret, in.qa_place, candidateKey(in, 9), placed, "the retreat", why);
    if (!qa_ret ||
        !segmentValid(in.qa_place, *qa_ret, ctx_.validity(in.arm, released), ctx_.params.motion.check_step)) {
      sink.reject("no retreat from the placed object");
      return;
    }
    c.qa_retreat = *qa_ret;
    c.carry.push_back(ctx_.segment("carry", true, *path));
    c.carry.push_back(ctx_.segment("place", true, {*qa_above, in.qa_place}));
    c.carry.push_back(ctx_.segment("release", false, {in.qa_place}));
    c.carry.push_back(ctx_.segment("retreat", false, {in.qa_place, *qa_ret}));
    sink.pass(c);
  }

  /// Naive order only: the alignment and wrist checks after the expensive stages.
  void lateAlignment(const Candidate& in, StageSink<Candidate>& sink) {
    if (ctx_.task.place == PlaceType::kHold
            ? !aligned(in.X_WO.linear(), in.p, sink)
            : (ctx_.task.top_tol && angleBetween(in.X_WO.linear().col(2), Vec3::UnitZ()) > *ctx_.task.top_tol)) {
      if (ctx_.task.place == PlaceType::kSupport) sink.reject("top not upright within " + deg(*ctx_.task.top_tol));
      return;
    }
    ctx_.putObject(in.X_WO);
    if (const std::string hit = ctx_.work.objectContact({}); !hit.empty()) {
      sink.reject("object collides with " + hit);
      return;
    }
    sink.pass(in);
  }

 private:
  Vec3 comfortPoint() const {
    // In front of the target's eye at chest height: 0.4 m ahead (horizontally), 0.35 m lower.
    const auto& hs = ctx_.human->model->semantics;
    const Pose X_WE = ctx_.human->X_WL[static_cast<std::size_t>(hs.eye_link)] * hs.X_LE;
    Vec3 f = X_WE.linear().col(0);
    f.z() = 0;
    if (f.norm() < 1e-6) f = Vec3::UnitX();
    return ctx_.eye + 0.4 * f.normalized() - Vec3(0, 0, 0.35);
  }

  const std::vector<Mat3>& spaceRotations() {
    if (!rotations_.empty()) return rotations_;
    const int n = std::max(1, static_cast<int>(std::lround(2 * kPi / ctx_.params.search.orientation_step)));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double s = 2 * kPi / n;
          const Mat3 R = rotationFromRpy(i * s, j * s, k * s);
          const bool dup = std::any_of(rotations_.begin(), rotations_.end(),
                                       [&](const Mat3& o) { return (o - R).cwiseAbs().maxCoeff() < 1e-6; });
          if (!dup) rotations_.push_back(R);
        }
    return rotations_;
  }

  PlannerContext& ctx_;
  std::vector<Mat3> rotations_;
};

}  // namespace

void buildStages(PlannerContext& ctx, Pipeline<Candidate>& pipe) {
  auto st = std::make_shared<Stages>(ctx);
  using K = StageKind;
  using S = StageSink<Candidate>;
  const bool naive = ctx.req.naive_order;
  pipe.add("effort", K::kGenerator, [st](const Candidate& c, S& s) { st->effort(c, s); });
  if (!naive) pipe.add("grasp_set", K::kFilter, [st](const Candidate& c, S& s) { st->graspSet(c, s); });
  pipe.add("places", K::kGenerator, [st](const Candidate& c, S& s) { st->places(c, s); });
  pipe.add("orientations", K::kGenerator, [st, naive](const Candidate& c, S& s) { st->orientations(c, s, !naive); });
  // Put-down tasks: the robot withdraws before the visibility test, so it depends on (p, o) only and
  // runs before any grasp is tried; held objects are tested with the robot posed, after IK.
  const bool early_vis = ctx.task.place == PlaceType::kSupport;
  if (!naive) pipe.add("object_pose", K::kFilter, [st](const Candidate& c, S& s) { st->objectPose(c, s); });
  if (!naive && early_vis) pipe.add("visibility", K::kFilter, [st](const Candidate& c, S& s) { st->visibility(c, s); });
  pipe.add("grasps", K::kGenerator, [st](const Candidate& c, S& s) { st->grasps(c, s); });
  if (!naive) {
    pipe.add("wrist", K::kFilter, [st](const Candidate& c, S& s) { st->wrist(c, s); });
    pipe.add("pick", K::kFilter, [st](const Candidate& c, S& s) { st->pick(c, s, true); });
    pipe.add("ik", K::kFilter, [st](const Candidate& c, S& s) { st->placeIk(c, s); });
    if (!early_vis) pipe.add("visibility", K::kFilter, [st](const Candidate& c, S& s) { st->visibility(c, s); });
    pipe.add("motion", K::kConnecting, [st](const Candidate& c, S& s) { st->motionStage(c, s); });
    return;
  }
  // Unstaged reference: the same checks (and the same per-grasp pick cache), with the motion
  // planning before the cheap filters.
  pipe.add("pick", K::kFilter, [st](const Candidate& c, S& s) { st->pick(c, s, true); });
  pipe.add("ik", K::kFilter, [st](const Candidate& c, S& s) { st->placeIk(c, s); });
  pipe.add("motion", K::kConnecting, [st](const Candidate& c, S& s) { st->motionStage(c, s); });
  pipe.add("alignment", K::kFilter, [st](const Candidate& c, S& s) { st->lateAlignment(c, s); });
  pipe.add("wrist", K::kFilter, [st](const Candidate& c, S& s) { st->wrist(c, s); });
  pipe.add("visibility", K::kFilter, [st](const Candidate& c, S& s) { st->visibility(c, s); });
}

}  // namespace manava::manipulation
