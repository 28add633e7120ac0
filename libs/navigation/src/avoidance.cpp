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
  PersonState at_pass = h;
  at_pass.p_M = hp;
  // Relative motion of the robot in the person frame: the robot passes the person across u, at an
  // offset along ±n. Head-on and overtaking have u along the person's axis, so ±n is their
  // left/right (S.2/S.3/P.3 decide); crossing a standing person, ±n is front/back and the side
  // of the current path (least detour) is kept.
  const double v = R.robot.nominal_speed_mps;
  const Vec2 rdir = dir.norm() > 1e-9 ? Vec2(dir.normalized()) : Vec2(1.0, 0.0);
  const Vec2 vrel_M = v * rdir - h.v_M;
  const double ch = std::cos(hh), sh = std::sin(hh);
  Vec2 u(ch * vrel_M.x() + sh * vrel_M.y(), -sh * vrel_M.x() + ch * vrel_M.y());
  const double vrel = u.norm();
  u = vrel > 1e-6 ? Vec2(u / vrel) : Vec2(-1.0, 0.0);
  Vec2 n(-u.y(), u.x());
  const Vec2 q_pass = at_pass.toLocal(path[k], R.groups.moving_speed_mps);
  if (std::abs(n.y()) >= std::abs(n.x())) {
    if (n.y() * choice.side < 0) n = -n;
  } else if (q_pass.dot(n) < 0) {
    n = -n;
  }
  // Offset: the personal region's extent along n + robot radius + margin, limited by the room (C.1).
  auto extentAlong = [&](const Vec2& d) {
    const double a = d.x() >= 0 ? personal.front_m : personal.back_m;
    const double b = d.y() >= 0 ? personal.left_m : personal.right_m;
    return 1.0 / std::sqrt((d.x() / a) * (d.x() / a) + (d.y() / b) * (d.y() / b));
  };
  const double want = extentAlong(n) + R.robot.radius_m + R.pass_margin_m;
  const Vec2 n_M = toWorld(Vec2::Zero(), hh, n);
  const double room =
      lateralRoom(hp, std::atan2(n_M.y(), n_M.x()) - kPi / 2, 1.0) - R.robot.radius_m - R.robot.margin_m;
  const double off = std::max(std::min(want, room), h.radius_m + R.robot.radius_m + 0.05);
  // Before / beside / after points along u, reached at times given by the relative speed.
  const double a = std::max(personal.front_m, 1.0);
  std::vector<Vec2> pts;
  for (double sk : {-a, 0.0, a}) {
    const double t = vrel > 0.2 ? std::max(0.0, t_pass + (sk - q_pass.dot(u)) / vrel) : t_pass;
    if (t < 0.3 && sk < 0) continue;  // already past the approach point
    bool ok = false;
    Vec2 p;
    for (double shrink = 0.0; shrink <= 0.6 && !ok; shrink += 0.1) {
      p = toWorld(h.predict(t), hh, (off - shrink) * n + sk * u);
      ok = structure_.clearance(grid_, p) >= R.d2();  // C-rules first: come closer rather than hit a wall
    }
    if (ok && (p - robot).norm() > 0.3) pts.push_back(p);
  }
  return pts;
}

}  // namespace manava::navigation
