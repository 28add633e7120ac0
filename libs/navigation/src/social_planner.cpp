#include "manava/navigation/social_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "manava/navigation/spline.h"
#include "path_util.h"

namespace manava::navigation {

const char* toString(CrossingLabel l) {
  switch (l) {
    case CrossingLabel::kWide: return "wide";
    case CrossingLabel::kNarrow: return "narrow";
    case CrossingLabel::kCorridorEntry: return "corridor_entry";
    case CrossingLabel::kCorridorExit: return "corridor_exit";
    case CrossingLabel::kInactive: return "inactive";
  }
  return "?";
}

const char* toString(PlannerKind k) {
  switch (k) {
    case PlannerKind::kSocial: return "social";
    case PlannerKind::kShortest: return "shortest";
    case PlannerKind::kVoronoi: return "voronoi";
    case PlannerKind::kReactive: return "reactive";
    case PlannerKind::kPredictive: return "predictive";
    case PlannerKind::kDwa: return "dwa";
    case PlannerKind::kSocialForce: return "social_force";
  }
  return "?";
}

std::optional<PlannerKind> plannerKindFromString(const std::string& s) {
  for (PlannerKind k : {PlannerKind::kSocial, PlannerKind::kShortest, PlannerKind::kVoronoi, PlannerKind::kReactive,
                        PlannerKind::kPredictive, PlannerKind::kDwa, PlannerKind::kSocialForce}) {
    if (s == toString(k)) return k;
  }
  return std::nullopt;
}

/// Persistent state of the static loop of Algorithm .1 for one planning call.
struct SocialPlanner::StaticState {
  bool relax_c3 = false;  ///< C.3 off: no path keeps it (plan() retries so)
  bool first = true;
  std::map<int, CrossingLabel> labels;       ///< by IBL id, set once (Alg. .2 runs on the first iteration)
  std::map<int, Crossing> processed;         ///< fixed milestones from the static rules, by IBL id
  std::vector<std::uint8_t> c3_blocked;      ///< IBLs too short for the robot (C.3)
  bool c3_extended = false;                  ///< c3_blocked grew beyond the cost field's static set
  std::vector<Vec2> path;                    ///< last SP, densified
  std::vector<Vec2> milestones;              ///< ordered milestones of the last SP (fixed + processed)
  std::vector<std::size_t> milestone_index;  ///< their sample indices in `path`
};

namespace {

constexpr double kMilestoneRepeatM = 0.15;  ///< = the smoothing's dedupe distance

/// C.3 for the whole map: every IBL shorter than d3 is impassable. Blocking them all up front
/// equals Algorithm .1's lazy blocking at its fixed point (a crossed short IBL is blocked and the
/// path re-planned until none is crossed), without the extra A* rounds.
void markShortIbls(const RuleSet& R, const OccupancyGrid& g, const Structure& s, std::vector<std::uint8_t>& blocked) {
  if (!R.enabled.c3) return;
  for (const Ibl& l : s.ibls) {
    if (l.length_m < R.d3()) detail::markIbl(g, l, blocked);
  }
}

}  // namespace

SocialPlanner::SocialPlanner(const OccupancyGrid& grid, const Structure& structure, RuleSet rules)
    : grid_(grid),
      structure_(structure),
      rules_(std::move(rules)),
      search_(grid, structure),
      field_(grid, structure),
      field_relaxed_(grid, structure) {
  const RuleSet r = rules_;
  field_.setStaticBlocked([r](const OccupancyGrid& g, const Structure& s, std::vector<std::uint8_t>& blocked) {
    markShortIbls(r, g, s, blocked);
  });
}

/// Builds SP through `fixed` + processed crossings, extracts the crossings, applies SR_P
/// until no crossing point moves (the fixed point of Alg. .1 steps 3–19).
bool SocialPlanner::staticPlan(const std::vector<Vec2>& fixed, StaticState& st, PlanResult& out, const Deadline& dl) {
  const RuleSet& R = rules_;
  const double res = grid_.resolution();
  const double r = R.robot.radius_m;
  const bool c3 = R.enabled.c3 && !st.relax_c3;
  GoalCostField& field = st.relax_c3 ? field_relaxed_ : field_;
  if (st.c3_blocked.empty()) {
    st.c3_blocked.assign(grid_.size(), 0);
    if (c3) markShortIbls(R, grid_, structure_, st.c3_blocked);
  }
  for (int it = 0; it < R.max_static_iterations; ++it) {
    out.static_iterations = it + 1;
    // Merge fixed milestones with the processed crossing points, ordered along the last SP.
    std::vector<std::pair<double, Vec2>> ordered;
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const double key = i == 0 ? -1.0 : (i + 1 == fixed.size() ? 1e18 : detail::arcParam(st.path, fixed[i]));
      ordered.emplace_back(key, fixed[i]);
    }
    for (const auto& [id, c] : st.processed) ordered.emplace_back(detail::arcParam(st.path, c.point_M), c.point_M);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Vec2> ms;
    for (const auto& [k, p] : ordered) ms.push_back(p);
    // SP: straight where the robot fits, else A* (Alg. .1 step 3).
    std::vector<Vec2> sp{ms.front()};
    std::vector<std::size_t> ms_index{0};
    for (std::size_t i = 0; i + 1 < ms.size(); ++i) {
      if ((ms[i + 1] - ms[i]).norm() < 1e-6) continue;
      std::vector<Vec2> seg;
      if (search_.lineFree(ms[i], ms[i + 1], r, &st.c3_blocked)) {
        seg = {ms[i], ms[i + 1]};
      } else {
        // Towards the goal: descent on the cached goal field (its static blocked set is the same
        // C.3 set); between intermediate milestones: a local A*.
        const bool to_goal = i + 2 == ms.size() && !st.c3_extended;
        SearchResult sr =
            to_goal ? field.search({.start_M = ms[i], .goal_M = ms[i + 1], .inflation_m = r, .deadline = dl}, search_)
                    : search_.search({.start_M = ms[i],
                                      .goal_M = ms[i + 1],
                                      .inflation_m = r,
                                      .extra_blocked = &st.c3_blocked,
                                      .deadline = dl});
        if (sr.status != SearchStatus::kFound) {
          const bool ends = i == 0 && i + 2 == ms.size();  // the request's own start and goal
          Outcome o = sr.status == SearchStatus::kTimeout || ends
                          ? searchOutcome(sr, grid_, ms[i], ms[i + 1], r, "static")
                          : Outcome{Status::kInfeasible,
                                    {{"static", c3 ? "C3" : "robot_radius", {}, "no path to a milestone"}}};
          if (o.status == Status::kInfeasible && c3) o.failures.front().constraint = "C3";
          out.status = o.status;
          out.failures = std::move(o.failures);
          return false;
        }
        seg = std::move(sr.path_M);
      }
      const std::vector<Vec2> dense = detail::densify(seg, res);
      sp.insert(sp.end(), dense.begin() + 1, dense.end());
      ms_index.push_back(sp.size() - 1);
    }
    st.path = sp;
    st.milestones = ms;
    st.milestone_index = ms_index;

    std::vector<Crossing> cbp = detail::extractCrossings(grid_, structure_, sp);
    if (st.first) {
      detail::labelCrossings(structure_, cbp, st.labels);  // Algorithm .2
      st.first = false;
    } else {
      detail::labelNewCrossings(structure_, cbp, st.labels);
    }
    bool blocked_new = false;
    bool moved = false;
    for (Crossing& c : cbp) {
      c.label = st.labels.count(c.ibl) ? st.labels[c.ibl] : CrossingLabel::kWide;
      if (auto p = st.processed.find(c.ibl); p != st.processed.end()) {
        c = p->second;
        continue;
      }
      const Ibl& ibl = structure_.ibls[static_cast<std::size_t>(c.ibl)];
      if (c3 && ibl.length_m < R.d3()) {  // C.3: not traversable, block it and re-plan
        detail::markIbl(grid_, ibl, st.c3_blocked);
        st.c3_extended = true;  // not in the field's set (cannot happen at a fixed revision): plain A* from now
        out.events.push_back({"c3_blocked", "C3", -1, "", ibl.length_m});
        blocked_new = true;
        continue;
      }
      if (c.label == CrossingLabel::kInactive) continue;
      if (detail::applyStaticRules(R, ibl, c, res)) {
        c.processed = true;
        st.processed[c.ibl] = c;
        moved = true;
      }
    }
    out.crossings = cbp;
    if (!moved && !blocked_new) return true;
    if (dl.expired()) {
      out.status = Status::kTimeout;
      out.failures.push_back(
          {"static", "deadline", {{"iterations", it + 1}}, "the deadline passed in the static loop"});
      return false;
    }
  }
  return true;  // capped: the last SP is kept (documented: the thesis converged in 2–3)
}

std::vector<Vec2> SocialPlanner::smooth(const std::vector<Vec2>& milestones, const Vec2& v0) const {
  std::vector<Vec2> ms = detail::dedupe(milestones, 0.15);
  if (ms.size() < 2) return ms;
  const double r = rules_.robot.radius_m;
  const Vec2* tangent = v0.norm() > 0.1 ? &v0 : nullptr;
  for (int round = 0; round < 12; ++round) {
    const CubicSpline2 spline(ms, tangent);
    std::vector<Vec2> samples = spline.sample(0.05);
    // C.2 on the spline: insert a milestone on the (free) milestone polyline where it hits.
    double worst = 1e9;
    std::size_t worst_i = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double cl = structure_.clearance(grid_, samples[i]);
      if (cl < worst) {
        worst = cl;
        worst_i = i;
      }
    }
    const double poly_clear = detail::minClearance(grid_, structure_, ms, 0.05);
    if (worst >= std::min(r, poly_clear) - 1e-6 || round == 11) {
      if (worst < std::min(r, poly_clear) - 1e-6)
        return detail::densify(ms, 0.05);  // give up on smoothness, keep it safe
      return samples;
    }
    const auto [seg, q] = detail::projectOntoPolyline(ms, samples[worst_i]);
    if ((q - ms[seg]).norm() < 0.1 || (q - ms[seg + 1]).norm() < 0.1) {
      return detail::densify(ms, 0.05);
    }
    ms.insert(ms.begin() + static_cast<std::ptrdiff_t>(seg) + 1, q);
  }
  return detail::densify(ms, 0.05);
}

PlanResult SocialPlanner::plan(const PlanRequest& req, const Deadline& deadline) {
  last_relaxed_ = false;
  PlanResult out = planWith(req, deadline, false);
  const bool c3_stopped = out.status == Status::kInfeasible && !out.failures.empty() &&
                          out.failures.front().constraint == "C3" && rules_.enabled.c3;
  if (!c3_stopped) return out;
  // No path keeps C.3: plan with it relaxed and say so (which passages, how narrow).
  PlanResult relaxed = planWith(req, deadline, true);
  relaxed.plan_ms += out.plan_ms;
  if (!relaxed.ok()) return relaxed;  // not C.3's doing after all: the relaxed failure says why
  last_relaxed_ = true;
  int narrow = 0;
  double narrowest = std::numeric_limits<double>::infinity();
  for (const Crossing& c : relaxed.crossings) {
    const double len = structure_.ibls[static_cast<std::size_t>(c.ibl)].length_m;
    if (len < rules_.d3()) {
      ++narrow;
      narrowest = std::min(narrowest, len);
    }
  }
  char msg[200];
  std::snprintf(msg, sizeof msg,
                "no path keeps C.3 (passages at least d3 = %.2f m wide); planned with C.3 relaxed: the path crosses "
                "%d narrower passage(s), the narrowest %.2f m",
                rules_.d3(), narrow, std::isfinite(narrowest) ? narrowest : 0.0);
  if (relaxed.status == Status::kExact) relaxed.status = Status::kApproximate;
  relaxed.relaxed_rules.push_back("C3");
  relaxed.failures.insert(relaxed.failures.begin(), FailureRecord{"static", "C3", {{"narrow_passages", narrow}}, msg});
  relaxed.events.insert(relaxed.events.begin(),
                        PlanEvent{"c3_relaxed", "C3", -1, "", std::isfinite(narrowest) ? narrowest : 0.0});
  return relaxed;
}

PlanResult SocialPlanner::planWith(const PlanRequest& req, const Deadline& deadline, bool relax_c3) {
  Stopwatch sw;
  PlanResult out;
  if (deadline.expired()) {
    out.status = Status::kTimeout;
    out.failures.push_back({"start", "deadline", {}, "the deadline had passed before planning started"});
    out.plan_ms = sw.elapsedMs();
    return out;
  }
  StaticState st;
  st.relax_c3 = relax_c3;
  st.c3_blocked = std::move(c3_scratch_);  // reuse the grid-sized buffer (no page faults per plan)
  st.c3_blocked.clear();
  std::vector<std::pair<double, Vec2>> fm_d;  // dynamic milestones with their predicted times
  std::vector<Vec2> best;
  for (int d = 0; d <= rules_.max_dynamic_iterations; ++d) {
    std::vector<Vec2> fixed{req.start_M};
    for (const auto& [t, p] : fm_d) fixed.push_back(p);
    fixed.push_back(req.goal_M);
    out.status = Status::kExact;
    if (!staticPlan(fixed, st, out, deadline)) {
      if (best.empty()) break;  // no path at all: the failure says why
      if (out.status == Status::kTimeout) {
        out.status = Status::kApproximate;  // the last complete plan, cut short by the deadline
        break;
      }
      fm_d.pop_back();  // the newest avoidance milestone is unreachable: keep the previous plan
      out.status = Status::kExact;
      out.failures.clear();
      break;
    }
    // Step 20–21: milestones = fixed ∪ crossing points, plus the corners of SP between them.
    out.milestones_M = detail::assembleMilestones(search_, st.path, st.milestone_index, out.crossings, rules_);
    out.path_M = smooth(out.milestones_M, req.start_velocity_M);
    best = out.path_M;
    out.dynamic_iterations = d;
    if (req.people.empty() || d == rules_.max_dynamic_iterations) break;
    // Algorithm .3: the nearest conflicting entity gets avoidance milestones; then loop.
    const Conflict c = firstConflict(out.path_M, req.people);
    if (c.kind == Conflict::Kind::kNone) break;
    const std::vector<Vec2> added = avoidanceMilestones(c, out.path_M, req.people, out);
    if (added.empty()) {
      out.wait = true;
      break;
    }
    // Fixed point of Algorithm .3: milestones that repeat earlier ones (within the smoothing's
    // dedupe distance) cannot change the path, so the conflict is as resolved as the room allows.
    std::vector<Vec2> fresh;
    for (const Vec2& p : added) {
      bool repeat = false;
      for (const auto& [t, q] : fm_d) repeat = repeat || (p - q).norm() < kMilestoneRepeatM;
      if (!repeat) fresh.push_back(p);
    }
    if (fresh.empty()) break;
    const double v = rules_.robot.nominal_speed_mps;
    for (const Vec2& p : fresh) fm_d.emplace_back(detail::arcParam(out.path_M, p) / v, p);
    std::stable_sort(fm_d.begin(), fm_d.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (deadline.expired()) {
      out.status = Status::kApproximate;
      out.failures.push_back({"dynamic",
                              "deadline",
                              {{"iterations", d + 1}},
                              "the deadline passed while avoiding people: the last complete plan is kept"});
      break;
    }
  }
  for (const auto& [t, p] : fm_d) out.dynamic_milestones_M.push_back(p);
  c3_scratch_ = std::move(st.c3_blocked);
  if (!out.ok()) out.path_M.clear();
  out.length_m = polylineLength(out.path_M);
  out.plan_ms = sw.elapsedMs();
  return out;
}

double SocialPlanner::lateralRoom(const Vec2& p, double heading, double side) const {
  const Vec2 n = side * Vec2(-std::sin(heading), std::cos(heading));
  const double step = 0.5 * grid_.resolution();
  for (double d = 0.0; d < 6.0; d += step) {
    if (grid_.blocked(grid_.cellAt(p + d * n))) return d;
  }
  return 6.0;
}

SocialPlanner::SideChoice SocialPlanner::chooseSide(const Vec2& robot_M, const Vec2& robot_dir, const PersonState& h,
                                                    const RegionShape& social, double path_side, double t_pass) const {
  const RuleSet& R = rules_;
  const Vec2 rl = h.toLocal(robot_M, R.groups.moving_speed_mps);
  const double left = R.sideSign();  // the person's left in right-hand traffic (mirrored for left)
  SideChoice c{path_side != 0.0 ? path_side : left, "detour"};
  const double hh = h.heading(R.groups.moving_speed_mps);
  const Vec2 hdir(std::cos(hh), std::sin(hh));
  if (R.enabled.p3 && social.contains(rl) && std::abs(rl.y()) > std::abs(rl.x())) {
    c = {rl.y() >= 0 ? 1.0 : -1.0, "P3"};  // already beside: the nearest side dominates S.2
  } else if (h.moving(R.groups.moving_speed_mps) && robot_dir.norm() > 1e-9) {
    const double align = robot_dir.normalized().dot(hdir);
    if (R.enabled.s2 && align < -0.5)
      c = {left, "S2"};
    else if (R.enabled.s3 && align > 0.5 && rl.x() < 0)
      c = {left, "S3"};
  }
  if (!R.enabled.c1) return c;
  // C.1: the chosen side needs room for the robot beside the (predicted) person or group.
  auto extent = [&](double s) {
    return s > 0 ? social.left_m - R.proximity.social.left_m + h.radius_m
                 : social.right_m - R.proximity.social.right_m + h.radius_m;
  };
  const Vec2 hp = h.predict(t_pass);
  auto feasible = [&](double s) { return lateralRoom(hp, hh, s) - extent(s) >= R.d1(); };
  if (!feasible(c.side)) {
    if (feasible(-c.side))
      c = {-c.side, "C1"};
    else
      c = {0.0, "C1"};
  }
  return c;
}

Conflict SocialPlanner::firstConflict(const std::vector<Vec2>& path, const std::vector<PersonState>& people) const {
  Conflict none;
  if (path.size() < 2 || people.empty()) return none;
  const RuleSet& R = rules_;
  struct Entity {
    PersonState h;
    RegionShape personal, social;
    std::vector<int> members;
    bool group = false;
  };
  std::vector<Entity> ents;
  const auto groups = extractGroups(people, R.groups, R.proximity);
  std::vector<char> in_group(people.size(), 0);
  for (const PersonGroup& g : groups) {
    PersonState gh = g.asPerson();
    gh.radius_m = people[static_cast<std::size_t>(g.members.front())].radius_m;
    gh.id = people[static_cast<std::size_t>(g.members.front())].id;
    ents.push_back({gh, g.personal, g.social, g.members, true});
    for (int m : g.members) in_group[static_cast<std::size_t>(m)] = 1;
  }
  for (std::size_t i = 0; i < people.size(); ++i) {
    if (!in_group[i])
      ents.push_back({people[i], R.proximity.personal, R.proximity.social, {static_cast<int>(i)}, false});
  }
  const Vec2 robot = path.front();
  std::erase_if(ents, [&](const Entity& e) { return (e.h.p_M - robot).norm() > R.trigger_range_m; });
  std::stable_sort(ents.begin(), ents.end(), [&](const Entity& a, const Entity& b) {
    return (a.h.p_M - robot).norm() < (b.h.p_M - robot).norm();
  });
  const double v = R.robot.nominal_speed_mps;
  const double rr = R.robot.radius_m;
  const std::vector<double> arc = detail::cumulative(path);
  for (const Entity& e : ents) {
    const RegionShape personal = e.personal.grown(rr, rr, rr, rr);  // keep the robot's body out
    double best = 1e18;
    std::size_t best_i = 0;
    bool in_personal = false, in_social = false;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const double t = arc[i] / v;
      if (t > R.prediction_horizon_s) break;
      PersonState hp = e.h;
      hp.p_M = e.h.predict(t);
      const Vec2 q = hp.toLocal(path[i], R.groups.moving_speed_mps);
      if ((R.enabled.p1 || R.enabled.p2) && personal.contains(q)) in_personal = true;
      if (e.social.contains(q)) in_social = true;
      if (q.norm() < best) {
        best = q.norm();
        best_i = i;
      }
    }
    if (!in_personal && !in_social) continue;
    const double t_pass = arc[best_i] / v;
    PersonState hp = e.h;
    hp.p_M = e.h.predict(t_pass);
    const Vec2 qb = hp.toLocal(path[best_i], R.groups.moving_speed_mps);
    Conflict c;
    c.group = e.group;
    c.people = e.members;
    c.time_s = t_pass;
    c.sample = best_i;
    c.side = qb.y() >= 0 ? 1.0 : -1.0;
    if (in_personal) {
      c.kind = Conflict::Kind::kPersonalSpace;
      return c;
    }
    if (R.enabled.s2 || R.enabled.s3 || R.enabled.p3) {
      const Vec2 dir = path[std::min(best_i + 1, path.size() - 1)] - path[best_i > 0 ? best_i - 1 : 0];
      const SideChoice sc = chooseSide(robot, dir, e.h, e.social, c.side, t_pass);
      if (sc.side != 0.0 && sc.side != c.side) {
        c.kind = Conflict::Kind::kWrongSide;
        return c;
      }
    }
  }
  return none;
}

}  // namespace manava::navigation
