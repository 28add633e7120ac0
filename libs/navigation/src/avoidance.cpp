// Avoid_Individual / Avoid_Group of Algorithm .3 (spec §6 "milestone generation", §8): points
// around the predicted person or group on the chosen side, converted to the world frame at the
// times the robot is expected to reach them.
#include <algorithm>
#include <cmath>

#include "manava/navigation/social_planner.h"
#include "path_util.h"

namespace manava::navigation {

namespace {

Vec2 toWorld(const Vec2& centre, double heading, const Vec2& q) {
  const double c = std::cos(heading), s = std::sin(heading);
  return centre + Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
}

}  // namespace

std::vector<Vec2> SocialPlanner::avoidanceMilestones(const Conflict& c, const std::vector<Vec2>& path,
                                                     const std::vector<PersonState>& people, PlanResult& out) {
  const RuleSet& R = rules_;
  // The entity as one person frame: the member itself or the group's centre and mean heading.
  PersonState h = people[static_cast<std::size_t>(c.people.front())];
  RegionShape personal = R.proximity.personal;
  RegionShape social = R.proximity.social;
  if (c.group) {
    std::vector<PersonState> members;
    for (int m : c.people) members.push_back(people[static_cast<std::size_t>(m)]);
    const auto groups = extractGroups(members, R.groups, R.proximity);
    if (!groups.empty()) {
      const double radius = h.radius_m;
      const int id = h.id;
      h = groups.front().asPerson();
      h.radius_m = radius;
      h.id = id;
      personal = groups.front().personal;
      social = groups.front().social;
    }
  }
  const Vec2 robot = path.front();
  const std::size_t k = c.sample;
  const Vec2 dir = path[std::min(k + 1, path.size() - 1)] - path[k > 0 ? k - 1 : 0];
  const SideChoice choice = chooseSide(robot, dir, h, social, c.side, c.time_s);
  const std::string side_name = choice.side * R.sideSign() > 0 ? "left" : "right";
  const double dist_now = (h.p_M - robot).norm();
  const char* reason = c.group ? "group" : (c.kind == Conflict::Kind::kPersonalSpace ? "personal_space" : "wrong_side");
  out.events.push_back({"replan", reason, h.id, "", dist_now});
  if (choice.side == 0.0) {
    out.events.push_back({"wait", "C1", h.id, "", dist_now});
    return {};
  }
  // side_chosen reports the person's side in its own frame: +1 is the person's left.
  out.events.push_back({"side_chosen", choice.rule, h.id, choice.side > 0 ? "left" : "right", dist_now});

  const double hh = h.heading(R.groups.moving_speed_mps);
  const double t_pass = c.time_s;
  const Vec2 hp = h.predict(t_pass);
  // Lateral offset: personal extent on that side + robot radius + margin, limited by the room (C.1).
  const double extent = choice.side > 0 ? personal.left_m : personal.right_m;
  const double want = extent + R.robot.radius_m + R.pass_margin_m;
  const double room = lateralRoom(hp, hh, choice.side) - R.robot.radius_m - R.robot.margin_m;
  const double lat = choice.side * std::max(std::min(want, room), h.radius_m + R.robot.radius_m + 0.05);
  // Where the robot comes from and goes to, in the predicted person frame.
  PersonState at_pass = h;
  at_pass.p_M = hp;
  const std::vector<double> arc = detail::cumulative(path);
  const double v = R.robot.nominal_speed_mps;
  auto localAt = [&](double t) {
    std::size_t i = 0;
    while (i + 1 < path.size() && arc[i] / v < t) ++i;
    PersonState p = h;
    p.p_M = h.predict(t);
    return p.toLocal(path[i], R.groups.moving_speed_mps);
  };
  const Vec2 before = localAt(std::max(0.0, t_pass - 2.0));
  const Vec2 after = localAt(t_pass + 2.0);
  const bool from_front = before.x() >= after.x();
  const double fx = personal.front_m;
  const double bx = personal.back_m + R.robot.radius_m;
  std::vector<double> xs = from_front ? std::vector<double>{fx, 0.0, -bx} : std::vector<double>{-bx, 0.0, fx};
  // Relative longitudinal speed (person frame): converts relative x into the time it is reached.
  const Vec2 rdir = dir.norm() > 1e-9 ? Vec2(dir.normalized()) : Vec2(1.0, 0.0);
  const Vec2 vrel_M = v * rdir - h.v_M;
  const double vx = std::cos(hh) * vrel_M.x() + std::sin(hh) * vrel_M.y();
  const double x_pass = at_pass.toLocal(path[k], R.groups.moving_speed_mps).x();
  std::vector<Vec2> pts;
  for (double x : xs) {
    double t = t_pass;
    if (std::abs(vx) > 0.2) t = std::max(0.0, t_pass + (x - x_pass) / vx);
    if (t < 0.3) continue;  // already there: nothing to steer towards
    Vec2 p = toWorld(h.predict(t), hh, {x, lat});
    // C-rules first: slide towards the person until the robot fits, else drop the point.
    bool ok = false;
    for (double shrink = 0.0; shrink <= 0.6 && !ok; shrink += 0.1) {
      const Vec2 q = toWorld(h.predict(t), hh, {x, lat - choice.side * shrink});
      if (structure_.clearance(grid_, q) >= R.d2()) {
        p = q;
        ok = true;
      }
    }
    if (ok && (p - robot).norm() > 0.3) pts.push_back(p);
  }
  return pts;
}

}  // namespace manava::navigation
