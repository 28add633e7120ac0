#include "manava/navigation/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "manava/navigation/behaviours.h"
#include "path_util.h"

namespace manava::navigation {

std::vector<TrajectorySample> resample(const std::vector<TrajectorySample>& tr, double dt) {
  if (tr.size() < 2) return tr;
  std::vector<TrajectorySample> out;
  std::size_t j = 0;
  for (double t = tr.front().t_s; t <= tr.back().t_s + 1e-9; t += dt) {
    while (j + 2 < tr.size() && tr[j + 1].t_s < t) ++j;
    const TrajectorySample& a = tr[j];
    const TrajectorySample& b = tr[j + 1];
    const double u = std::clamp((t - a.t_s) / std::max(1e-12, b.t_s - a.t_s), 0.0, 1.0);
    TrajectorySample s = u < 0.5 ? a : b;
    s.t_s = t;
    s.p_M = (1 - u) * a.p_M + u * b.p_M;
    s.v_M = (1 - u) * a.v_M + u * b.v_M;
    s.active = a.active && b.active;
    out.push_back(s);
  }
  return out;
}

namespace {

PersonState personAt(const TrajectorySample& s, double radius) {
  PersonState p;
  p.p_M = s.p_M;
  p.v_M = s.v_M;
  p.facing_rad = s.heading_rad;
  p.radius_m = radius;
  return p;
}

/// The robot's direction of motion, or its facing while (almost) standing.
double robotHeading(const TrajectorySample& s, double moving_mps) {
  return s.v_M.norm() >= moving_mps ? std::atan2(s.v_M.y(), s.v_M.x()) : s.heading_rad;
}

bool narrowAt(const MetricsContext& c, const Vec2& p) {
  return 2.0 * c.structure.clearance(c.map, p) < c.rules.structure.narrow_width_m;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double idx = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Per-person event pass over the run: zones, episodes, passes, surprise (spec §10.3 I–III); the
/// regions, the front cone, the pass rule and the weights are the SocialCostModel's.
void personEvents(const MetricsContext& c, const SocialCostModel& model, const std::vector<TrajectorySample>& robot,
                  const std::vector<TrajectorySample>& person, double radius, Metrics& m,
                  std::vector<double>& lateral) {
  const RuleSet& R = c.rules;
  const double dt = c.resample_dt_s;
  const double moving = R.groups.moving_speed_mps;
  Zone prev_zone = Zone::kOutside;
  bool prev_visible = true;
  bool have_prev = false;
  Vec2 prev_local = Vec2::Zero();
  const std::size_t n = std::min(robot.size(), person.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!person[k].active) {
      have_prev = false;
      prev_zone = Zone::kOutside;
      continue;
    }
    const PersonState h = personAt(person[k], radius);
    const Vec2 q = h.toLocal(robot[k].p_M, moving);
    const Zone z = model.zone(q);
    // A person who appears (a track starts, or the run starts) with the robot already in their
    // space was not entered by the robot: the first sample only sets the zone.
    if (!have_prev) prev_zone = z;
    if (z == Zone::kIntimate) m.intimate_time_s += dt;
    if (z == Zone::kPersonal) m.personal_time_s += dt;
    if (z == Zone::kSocial) m.social_time_s += dt;
    const bool narrow = narrowAt(c, robot[k].p_M);
    // I: one event per entry episode into personal or intimate space.
    const bool inside = z == Zone::kIntimate || z == Zone::kPersonal;
    const bool was_inside = prev_zone == Zone::kIntimate || prev_zone == Zone::kPersonal;
    if (inside && !was_inside) {
      ++m.discomfort.physical;
      m.discomfort.weighted_physical += model.entryWeight(model.inFront(q), narrow);
    }
    // II: the robot becomes visible (line of sight, in the field of view) inside personal space.
    const bool visible = model.inFieldOfView(q) && lineOfSight(c.map, person[k].p_M, robot[k].p_M);
    if (have_prev && visible && !prev_visible && inside) {
      ++m.surprise_events;
      ++m.discomfort.unexpected;
      m.discomfort.weighted_unexpected += model.surpriseWeight(h.moving(moving));
    }
    // Encounters with a moving person: the robot's longitudinal coordinate changes sign nearby
    // (closest approach along the person's heading). Only head-on passes and overtakings have a
    // side convention; crossing the person's flow is counted apart (spec anchors, passing side).
    if (have_prev && h.moving(moving) && model.passed(prev_local, q)) {
      PassJudgement pass = model.judgePass(prev_local, q, robotHeading(robot[k], moving), h.heading(moving));
      if (!pass.hasConvention()) {
        ++m.crossings;
      } else {
        ++m.passes;
        lateral.push_back(std::abs(q.y()));
        model.applyRoomRule(pass, c.map, h.p_M, h.heading(moving), radius);  // C-rules first
        if (!pass.wrongSide()) {
          ++m.correct_side_passes;
        } else {
          ++m.discomfort.unintuitive;
          m.discomfort.weighted_unintuitive += model.wrongSideWeight(pass.robot_behind, narrow);
        }
      }
    }
    prev_zone = z;
    prev_visible = visible;
    prev_local = q;
    have_prev = true;
  }
}

int countCollisions(const MetricsContext& c, const SimResult& run, const std::vector<TrajectorySample>& robot,
                    const std::vector<std::vector<TrajectorySample>>& people, Metrics& m) {
  const double rr = c.rules.robot.radius_m;
  int count = 0;
  bool in_contact = false;
  // A replayed track that starts on top of the robot or just in front of it (people appear at
  // the edge of the recorded area) gives a contact nobody could avoid: a contact that begins
  // within kAppearanceGraceS of the person's appearance is, until it ends, counted apart.
  const auto grace = static_cast<std::size_t>(std::lround(Metrics::kAppearanceGraceS / c.resample_dt_s));
  std::vector<std::uint8_t> appeared(people.size(), 0);
  std::vector<std::size_t> since(people.size(), 0);  // first sample of the current active stretch
  for (std::size_t k = 0; k < robot.size(); ++k) {
    bool contact = false;
    bool robot_closing = false;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const bool active = k < people[i].size() && people[i][k].active;
      if (active && (k == 0 || !people[i][k - 1].active)) since[i] = k;
      const bool touching = active && (people[i][k].p_M - robot[k].p_M).norm() < rr + run.person_radii[i];
      const bool was_touching = k > 0 && k - 1 < people[i].size() && people[i][k - 1].active &&
                                (people[i][k - 1].p_M - robot[k - 1].p_M).norm() < rr + run.person_radii[i];
      if (touching && !was_touching && k - since[i] <= grace) {
        appeared[i] = 1;
        ++m.collisions_at_appearance;
      }
      if (!touching) appeared[i] = 0;
      if (touching && !appeared[i]) {
        contact = true;
        const Vec2 d = people[i][k].p_M - robot[k].p_M;
        if (d.norm() > 1e-9 && robot[k].v_M.dot(d.normalized()) > Metrics::kRobotClosingMps) robot_closing = true;
      }
    }
    const bool person_contact = contact;
    // Static: any blocked cell centre inside the robot disc (true map).
    const Cell lo = c.map.cellAt(robot[k].p_M - Vec2::Constant(rr));
    const Cell hi = c.map.cellAt(robot[k].p_M + Vec2::Constant(rr));
    for (int y = lo.y; y <= hi.y && !contact; ++y) {
      for (int x = lo.x; x <= hi.x && !contact; ++x) {
        if (c.map.blocked({x, y}) && (c.map.centre({x, y}) - robot[k].p_M).norm() < 0.9 * rr) contact = true;
      }
    }
    if (contact && !in_contact) {
      ++count;
      // A wall contact is always the robot's doing; a person contact is when it was closing in.
      if (!person_contact || robot_closing)
        ++m.collisions_robot_caused;
      else
        ++m.collisions_person_caused;
    }
    in_contact = contact;
  }
  return count;
}

void motionMetrics(const std::vector<TrajectorySample>& robot, double dt, Metrics& m) {
  std::vector<Vec2> p;
  for (const auto& s : robot) p.push_back(s.p_M);
  m.path_length_m = polylineLength(p);
  double jerk = 0.0;
  int nj = 0;
  for (std::size_t k = 3; k < p.size(); ++k) {
    const Vec2 j = (p[k] - 3.0 * p[k - 1] + 3.0 * p[k - 2] - p[k - 3]) / (dt * dt * dt);
    jerk += j.norm();
    ++nj;
  }
  m.mean_jerk_mps3 = nj ? jerk / nj : 0.0;
  double turn = 0.0;
  double last = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 1; k < p.size(); ++k) {
    const Vec2 d = p[k] - p[k - 1];
    if (d.norm() < 0.02) continue;  // heading is undefined while (almost) standing
    const double h = std::atan2(d.y(), d.x());
    if (!std::isnan(last)) turn += std::abs(wrapAngle(h - last));
    last = h;
  }
  m.path_irregularity_rad_per_m = m.path_length_m > 1e-9 ? turn / m.path_length_m : 0.0;
  // Speed and acceleration from positions (the recorded velocities are the commands' result).
  double speed_sum = 0.0, accel_sum = 0.0, prev_speed = 0.0;
  Vec2 prev_v = Vec2::Zero();
  for (std::size_t k = 1; k < p.size(); ++k) {
    const Vec2 v = (p[k] - p[k - 1]) / dt;
    const double sp = v.norm();
    speed_sum += sp;
    m.max_speed_mps = std::max(m.max_speed_mps, sp);
    if (sp < Metrics::kStillMps) m.time_not_moving_s += dt;
    if (k >= 2) {
      const double a = (v - prev_v).norm() / dt;
      accel_sum += a;
      m.max_accel_mps2 = std::max(m.max_accel_mps2, a);
    }
    prev_v = v;
    prev_speed = sp;
  }
  (void)prev_speed;
  if (p.size() >= 2) m.mean_speed_mps = speed_sum / static_cast<double>(p.size() - 1);
  if (p.size() >= 3) m.mean_accel_mps2 = accel_sum / static_cast<double>(p.size() - 2);
}

/// Per step, the most intimate zone any active person has the robot in; shares of the run.
void zoneShares(const MetricsContext& c, const std::vector<TrajectorySample>& robot,
                const std::vector<std::vector<TrajectorySample>>& people, const std::vector<double>& radii,
                Metrics& m) {
  if (robot.empty()) return;
  const double moving = c.rules.groups.moving_speed_mps;
  std::array<int, 4> count{};  // intimate, personal, social, public
  for (std::size_t k = 0; k < robot.size(); ++k) {
    int best = 3;
    for (std::size_t i = 0; i < people.size(); ++i) {
      if (k >= people[i].size() || !people[i][k].active) continue;
      const Vec2 q = personAt(people[i][k], radii[i]).toLocal(robot[k].p_M, moving);
      const Zone z = c.rules.proximity.zoneOf(q);
      best = std::min(best, z == Zone::kIntimate ? 0 : z == Zone::kPersonal ? 1 : z == Zone::kSocial ? 2 : 3);
    }
    ++count[static_cast<std::size_t>(best)];
  }
  const double n = static_cast<double>(robot.size());
  m.intimate_share = count[0] / n;
  m.personal_share = count[1] / n;
  m.social_share = count[2] / n;
  m.public_share = count[3] / n;
}

/// The robot term of the social-force model (behaviours.h defaults) on each person, integrated.
void socialWork(const std::vector<TrajectorySample>& robot, const std::vector<std::vector<TrajectorySample>>& people,
                const std::vector<double>& radii, Metrics& m) {
  const SocialForceParams sf;
  constexpr double kRobotRadius = 0.3;  // as SocialForceBehaviour sees the robot
  if (robot.size() < 2) return;
  const double dt = robot[1].t_s - robot[0].t_s;
  for (std::size_t k = 0; k < robot.size(); ++k) {
    for (std::size_t i = 0; i < people.size(); ++i) {
      if (k >= people[i].size() || !people[i][k].active) continue;
      const double d = (people[i][k].p_M - robot[k].p_M).norm();
      if (d > 5.0) continue;
      m.social_work += dt * sf.robot_strength * std::exp((radii[i] + kRobotRadius - d) / sf.robot_range_m);
    }
  }
}

/// What the robot did to people who react: deviation from and delay against their undisturbed
/// motion, time stood still (the simulator records both for reacting behaviours).
void peopleEffect(const SimResult& run, double /*dt*/, Metrics& m) {
  for (std::size_t i = 0; i < run.people_effect.size(); ++i) {
    const PersonEffect& e = run.people_effect[i];
    if (!e.reacts) continue;
    m.people_deviation_m += e.mean_deviation_m;
    m.people_delay_s += e.delay_s;
    m.people_stopped_time_s += e.stopped_s;
  }
}

/// Entries of the robot into the shared space of a group (two or more people standing or walking
/// together, extractGroups): one per entry episode per group membership set.
int groupIntrusions(const MetricsContext& c, const std::vector<TrajectorySample>& robot,
                    const std::vector<std::vector<TrajectorySample>>& people, const std::vector<double>& radii) {
  int count = 0;
  bool inside_prev = false;
  for (std::size_t k = 0; k < robot.size(); k += 2) {  // every 0.2 s is enough for entries
    std::vector<PersonState> now;
    for (std::size_t i = 0; i < people.size(); ++i) {
      if (k < people[i].size() && people[i][k].active) now.push_back(personAt(people[i][k], radii[i]));
    }
    bool inside = false;
    if (now.size() >= 2) {
      for (const PersonGroup& g : extractGroups(now, c.rules.groups, c.rules.proximity)) {
        if (g.members.size() < 2) continue;
        // The o-space: the disc around the members' centroid reaching to the farthest member.
        double reach = 0.0;
        for (int mi : g.members) reach = std::max(reach, (now[static_cast<std::size_t>(mi)].p_M - g.centre_M).norm());
        inside = inside || (robot[k].p_M - g.centre_M).norm() < reach;
      }
    }
    if (inside && !inside_prev) ++count;
    inside_prev = inside;
  }
  return count;
}

}  // namespace

Metrics computeMetrics(const SimResult& run, const MetricsContext& c) {
  Metrics m;
  const double dt = c.resample_dt_s;
  const std::vector<TrajectorySample> robot = resample(run.robot, dt);
  std::vector<std::vector<TrajectorySample>> people;
  for (const auto& tr : run.people) people.push_back(resample(tr, dt));
  m.time_to_goal_s = run.time_s;
  motionMetrics(robot, dt, m);
  m.shortest_length_m = c.shortest_length_m;
  if (c.shortest_length_m > 1e-9) m.path_ratio = m.path_length_m / c.shortest_length_m;
  m.collisions = countCollisions(c, run, robot, people, m);
  m.reached = run.success;
  m.success = m.reached && m.collisions == 0 && m.collisions_at_appearance == 0;
  // Closest-person distance, centre to centre.
  double min_d = std::numeric_limits<double>::infinity(), sum_d = 0.0;
  int nd = 0;
  for (std::size_t k = 0; k < robot.size(); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& tr : people) {
      if (k < tr.size() && tr[k].active) best = std::min(best, (tr[k].p_M - robot[k].p_M).norm());
    }
    if (std::isfinite(best)) {
      min_d = std::min(min_d, best);
      sum_d += best;
      ++nd;
    }
  }
  if (nd) {
    m.min_person_distance_m = min_d;
    m.mean_person_distance_m = sum_d / nd;
  }
  zoneShares(c, robot, people, run.person_radii, m);
  socialWork(robot, people, run.person_radii, m);
  peopleEffect(run, dt, m);
  m.group_intrusions = groupIntrusions(c, robot, people, run.person_radii);
  std::vector<double> lateral;
  const SocialCostModel model(c.rules, c.encounter.value_or(c.rules.encounter));
  for (std::size_t i = 0; i < people.size(); ++i)
    personEvents(c, model, robot, people[i], run.person_radii[i], m, lateral);
  if (!lateral.empty()) {
    m.min_lateral_pass_m = *std::min_element(lateral.begin(), lateral.end());
    double s = 0.0;
    for (double l : lateral) s += l;
    m.mean_lateral_pass_m = s / static_cast<double>(lateral.size());
  }
  // S.1 compliance: where the robot crossed narrow IBLs, in which half.
  std::vector<Vec2> rp;
  for (const auto& s : robot) rp.push_back(s.p_M);
  const std::vector<Crossing> crossed =
      detail::extractCrossings(c.map, c.structure, detail::densify(rp, 0.5 * c.map.resolution()));
  int right = 0;
  for (const Crossing& x : crossed) {
    const Ibl& l = c.structure.ibls[static_cast<std::size_t>(x.ibl)];
    if (l.kind == IblKind::kWide) continue;
    ++m.narrow_crossings;
    // Strictly in the traffic-side half: a crossing on the centre line (within half a cell) is
    // on neither side, so a centred path scores 0 whichever way it is driven.
    const double off = x.s_m - 0.5 * l.length_m;  // > 0: nearer E_R, the robot's right
    const double tol = 0.5 * c.map.resolution();
    if ((c.rules.traffic == TrafficSide::kRight) ? off > tol : off < -tol) ++right;
  }
  if (m.narrow_crossings) m.right_half_share = static_cast<double>(right) / m.narrow_crossings;
  double sig = 0.0;
  int ns = 0;
  for (const SimEvent& e : run.events) {
    if (e.type == "side_chosen") {
      sig += e.distance_m;
      ++ns;
    }
    if (e.type == "replan") ++m.replans;
  }
  if (ns) m.signalling_distance_m = sig / ns;
  if (!run.plan_ms.empty()) {
    double s = 0.0;
    for (double t : run.plan_ms) s += t;
    m.plan_ms_mean = s / static_cast<double>(run.plan_ms.size());
    m.plan_ms_p95 = percentile(run.plan_ms, 0.95);
    m.plan_ms_max = *std::max_element(run.plan_ms.begin(), run.plan_ms.end());
  }
  m.weighted_discomfort = m.discomfort.total();
  return m;
}

}  // namespace manava::navigation

namespace manava::navigation {
namespace {
MetricValue count(int v) { return {MetricValue::Kind::kCount, static_cast<double>(v)}; }
MetricValue number(double v) { return {MetricValue::Kind::kNumber, v}; }
MetricValue flag(bool v) { return {MetricValue::Kind::kBool, v ? 1.0 : 0.0}; }
MetricValue maybe(const std::optional<double>& v) { return v ? number(*v) : MetricValue{}; }
}  // namespace

std::vector<std::pair<std::string, MetricValue>> metricFields(const Metrics& m) {
  return {{"reached", flag(m.reached)},
          {"success", flag(m.success)},
          {"collisions", count(m.collisions)},
          {"collisions_robot_caused", count(m.collisions_robot_caused)},
          {"collisions_person_caused", count(m.collisions_person_caused)},
          {"collisions_at_appearance", count(m.collisions_at_appearance)},
          {"time_to_goal_s", number(m.time_to_goal_s)},
          {"path_length_m", number(m.path_length_m)},
          {"shortest_length_m", number(m.shortest_length_m)},
          {"path_ratio", maybe(m.path_ratio)},
          {"min_person_distance_m", maybe(m.min_person_distance_m)},
          {"mean_person_distance_m", maybe(m.mean_person_distance_m)},
          {"intimate_time_s", number(m.intimate_time_s)},
          {"personal_time_s", number(m.personal_time_s)},
          {"social_time_s", number(m.social_time_s)},
          {"intimate_share", number(m.intimate_share)},
          {"personal_share", number(m.personal_share)},
          {"social_share", number(m.social_share)},
          {"public_share", number(m.public_share)},
          {"passes", count(m.passes)},
          {"correct_side_passes", count(m.correct_side_passes)},
          {"crossings", count(m.crossings)},
          {"min_lateral_pass_m", maybe(m.min_lateral_pass_m)},
          {"mean_lateral_pass_m", maybe(m.mean_lateral_pass_m)},
          {"narrow_crossings", count(m.narrow_crossings)},
          {"right_half_share", maybe(m.right_half_share)},
          {"signalling_distance_m", maybe(m.signalling_distance_m)},
          {"surprise_events", count(m.surprise_events)},
          {"group_intrusions", count(m.group_intrusions)},
          {"mean_jerk_mps3", number(m.mean_jerk_mps3)},
          {"path_irregularity_rad_per_m", number(m.path_irregularity_rad_per_m)},
          {"time_not_moving_s", number(m.time_not_moving_s)},
          {"mean_speed_mps", number(m.mean_speed_mps)},
          {"max_speed_mps", number(m.max_speed_mps)},
          {"mean_accel_mps2", number(m.mean_accel_mps2)},
          {"max_accel_mps2", number(m.max_accel_mps2)},
          {"social_work", number(m.social_work)},
          {"people_deviation_m", number(m.people_deviation_m)},
          {"people_delay_s", number(m.people_delay_s)},
          {"people_stopped_time_s", number(m.people_stopped_time_s)},
          {"plan_ms", number(m.plan_ms_mean)},
          {"plan_ms_p95", number(m.plan_ms_p95)},
          {"plan_ms_max", number(m.plan_ms_max)},
          {"replans", count(m.replans)},
          {"discomfort_physical", number(m.discomfort.weighted_physical)},
          {"discomfort_unexpected", number(m.discomfort.weighted_unexpected)},
          {"discomfort_unintuitive", number(m.discomfort.weighted_unintuitive)},
          {"weighted_discomfort", number(m.weighted_discomfort)}};
}
}  // namespace manava::navigation
