#include "manava/guide/reengage.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "manava/navigation/simulator.h"

namespace manava::guide {
namespace {

Vec2 rot(double a, const Vec2& v) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}
Vec2 local(const Vec2& origin, double heading, const Vec2& q) { return rot(-heading, q - origin); }

double segmentPointDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::vector<Vec2> predictPerson(const navigation::PersonState& person, const navigation::OccupancyGrid& grid,
                                const navigation::Structure& structure, double horizon_s, double step_s,
                                double person_radius_m) {
  std::vector<Vec2> out;
  Vec2 last = person.p_M;
  bool stopped = false;
  for (double t = 0.0; t <= horizon_s + 1e-9; t += step_s) {
    if (!stopped) {
      const Vec2 q = person.predict(t);
      if (t > 0 && structure.clearance(grid, q) < person_radius_m) {
        stopped = true;
      } else {
        last = q;
      }
    }
    out.push_back(last);
  }
  return out;
}

MeetingPoint predictMeetingPoint(const navigation::PersonState& person, const Vec2& robot_M, double robot_speed,
                                 navigation::GridSearch& search, const GuideParams& params, double robot_radius) {
  const std::vector<Vec2> h =
      predictPerson(person, search.grid(), search.structure(), params.prediction_horizon_s, params.prediction_step_s);
  MeetingPoint m;
  m.heading_rad = person.heading(params.moving_mps);
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double t = static_cast<double>(k) * params.prediction_step_s;
    double len = (h[k] - robot_M).norm();
    if (!search.lineFree(robot_M, h[k], robot_radius)) {
      // A* only on every fourth sample and the last one: the intercept time is coarse anyway.
      if (k % 4 != 0 && k + 1 != h.size()) continue;
      navigation::SearchRequest rq;
      rq.start_M = robot_M;
      rq.goal_M = h[k];
      rq.inflation_m = robot_radius;
      const navigation::SearchResult r = search.search(rq);
      if (r.status != navigation::SearchStatus::kFound) continue;
      len = r.length_m;
    }
    if (len / robot_speed <= t) {
      m.p_M = h[k];
      m.t_s = t;
      m.intercept = true;
      return m;
    }
  }
  m.p_M = h.back();
  m.t_s = params.prediction_horizon_s;
  return m;
}

Vec2 intermediateGoal(const navigation::OccupancyGrid& grid, const Vec2& meet, const std::vector<Vec2>& route) {
  if (route.empty()) return meet;
  if (navigation::lineOfSight(grid, meet, route.back())) return route.back();
  // Walk the route finely; keep the farthest (along the route) visible sample.
  Vec2 best = route.front();
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Vec2 a = route[i - 1];
    const Vec2 b = route[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
    for (int j = 1; j <= n; ++j) {
      const Vec2 q = a + (b - a) * (static_cast<double>(j) / n);
      if (navigation::lineOfSight(grid, meet, q)) best = q;
    }
  }
  return best;
}

const char* toString(Region r) {
  switch (r) {
    case Region::kFrontLeft: return "front_left";
    case Region::kLeft: return "left";
    case Region::kBackLeft: return "back_left";
    case Region::kBackRight: return "back_right";
    case Region::kRight: return "right";
    case Region::kFrontRight: return "front_right";
  }
  return "?";
}

Region regionOf(const Vec2& meet, double heading, const Vec2& q) {
  const Vec2 l = local(meet, heading, q);
  const double a = rad2deg(std::atan2(l.y(), l.x()));
  if (a >= 0 && a < 60) return Region::kFrontLeft;
  if (a >= 60 && a < 120) return Region::kLeft;
  if (a >= 120) return Region::kBackLeft;
  if (a < -120) return Region::kBackRight;
  if (a < -60) return Region::kRight;
  return Region::kFrontRight;
}

DeviationPlan deviationPoints(const Vec2& robot, const MeetingPoint& meet, const Vec2& ig, const GuideParams& prm,
                              const navigation::GridSearch& search, double robot_radius) {
  DeviationPlan plan;
  const double h = meet.heading_rad;
  const Vec2 rl = local(meet.p_M, h, robot);
  const Vec2 gl = local(meet.p_M, h, ig);
  plan.robot_region = regionOf(meet.p_M, h, robot);
  plan.goal_region = regionOf(meet.p_M, h, ig);
  const auto sideOf = [&prm](const Vec2& l, int fallback) {
    return std::abs(l.y()) < prm.side_dead_band_m ? fallback : (l.y() > 0 ? 1 : -1);
  };
  const int robot_side = sideOf(rl, 1);
  const double goal_angle = std::abs(std::atan2(gl.y(), gl.x()));
  const bool goal_straight_ahead = goal_angle < deg2rad(prm.goal_ahead_deg);
  plan.goal_side = goal_straight_ahead ? robot_side : sideOf(gl, robot_side);
  const bool robot_front = plan.robot_region == Region::kFrontLeft || plan.robot_region == Region::kFrontRight;
  const bool robot_back = plan.robot_region == Region::kBackLeft || plan.robot_region == Region::kBackRight;
  const bool goal_back = plan.goal_region == Region::kBackLeft || plan.goal_region == Region::kBackRight;

  const auto world = [&](const Vec2& l) { return Vec2(meet.p_M + rot(h, l)); };
  const Vec2 p0 = world({prm.front_offset_m, 0.0});
  const Vec2 p1 = world({prm.side_ahead_m, prm.side_offset_m});
  const Vec2 p2 = world({prm.side_ahead_m, -prm.side_offset_m});
  const auto sidePoint = [&](int side) {
    return side > 0 ? std::pair{std::string("P1"), p1} : std::pair{std::string("P2"), p2};
  };

  std::vector<std::pair<std::string, Vec2>> seq;
  if (plan.goal_side == robot_side) {
    seq = {sidePoint(plan.goal_side)};
    plan.rule = goal_straight_ahead ? "goal ahead: join on the robot's side" : "robot already on the goal side";
  } else if (robot_front) {
    seq = {std::pair{std::string("P0"), p0}, sidePoint(plan.goal_side)};
    plan.rule = "robot in front, goal on the other side: cross in front via P0";
  } else if (robot_back && goal_back) {
    seq = {sidePoint(robot_side), std::pair{std::string("P0"), p0}, sidePoint(plan.goal_side)};
    plan.rule = "robot and goal behind on opposite sides: around the front via P0";
  } else {
    seq = {sidePoint(plan.goal_side)};
    plan.rule = "robot on the other side: pass behind to the goal side";
  }
  // The exit point P3: from the goal-side point toward P_IG.
  const Vec2 gs = seq.back().second;
  const Vec2 to_ig = ig - gs;
  if (to_ig.norm() > 0.5)
    seq.emplace_back("P3", gs + std::min(prm.exit_offset_m, 0.8 * to_ig.norm()) * to_ig.normalized());

  for (auto& [name, p] : seq) {
    Vec2 q = p;
    bool ok = search.lineFree(q, q, robot_radius);
    for (double f : {0.8, 0.65}) {
      if (ok) break;
      q = meet.p_M + f * (p - meet.p_M);
      ok = search.lineFree(q, q, robot_radius);
    }
    if (!ok) continue;
    // Never run the straight chord through the person's personal space at the meeting point.
    const Vec2 prev = plan.points_M.empty() ? robot : plan.points_M.back();
    if (name != "P3" && plan.points_M.empty() && (robot - meet.p_M).norm() > prm.chord_check_from_m &&
        segmentPointDistance(prev, q, meet.p_M) < prm.chord_clearance_m && !robot_front) {
      const Vec2 behind = world({-prm.front_offset_m, 0.0});
      if (search.lineFree(behind, behind, robot_radius) && (behind - robot).norm() > 0.5) {
        plan.names.push_back("P4");
        plan.points_M.push_back(behind);
      }
    }
    plan.names.push_back(name);
    plan.points_M.push_back(q);
  }
  return plan;
}

// ---------------------------------------------------------------------------------------------
// Clamped cubic B-spline.

namespace {

double basis(const std::vector<double>& U, int i, int p, double u) {
  if (p == 0) {
    const bool last =
        u >= U.back() && U[static_cast<std::size_t>(i + 1)] == U.back() && U[static_cast<std::size_t>(i)] < U.back();
    return (U[static_cast<std::size_t>(i)] <= u && u < U[static_cast<std::size_t>(i + 1)]) || last ? 1.0 : 0.0;
  }
  double a = 0.0;
  double b = 0.0;
  const double d1 = U[static_cast<std::size_t>(i + p)] - U[static_cast<std::size_t>(i)];
  const double d2 = U[static_cast<std::size_t>(i + p + 1)] - U[static_cast<std::size_t>(i + 1)];
  if (d1 > 0) a = (u - U[static_cast<std::size_t>(i)]) / d1 * basis(U, i, p - 1, u);
  if (d2 > 0) b = (U[static_cast<std::size_t>(i + p + 1)] - u) / d2 * basis(U, i + 1, p - 1, u);
  return a + b;
}

}  // namespace

ClampedBSpline::ClampedBSpline(const std::vector<Vec2>& q, const Vec2& start_dir, const Vec2& end_dir) {
  if (q.size() < 2) throw std::invalid_argument("ClampedBSpline: need at least 2 points");
  if (start_dir.norm() < 1e-9 || end_dir.norm() < 1e-9)
    throw std::invalid_argument("ClampedBSpline: zero end direction");
  const int n = static_cast<int>(q.size()) - 1;
  std::vector<double> ubar(q.size(), 0.0);
  for (int k = 1; k <= n; ++k) {
    const double d = (q[static_cast<std::size_t>(k)] - q[static_cast<std::size_t>(k - 1)]).norm();
    if (d < 1e-9) throw std::invalid_argument("ClampedBSpline: repeated consecutive points");
    ubar[static_cast<std::size_t>(k)] = ubar[static_cast<std::size_t>(k - 1)] + d;
  }
  length_ = ubar.back();
  for (double& u : ubar) u /= length_;
  knots_.assign(4, 0.0);
  for (int k = 1; k < n; ++k) knots_.push_back(ubar[static_cast<std::size_t>(k)]);
  knots_.insert(knots_.end(), 4, 1.0);
  const int ncp = n + 3;
  ctrl_.assign(static_cast<std::size_t>(ncp), Vec2::Zero());
  const Vec2 d0 = start_dir.normalized() * length_;
  const Vec2 dn = end_dir.normalized() * length_;
  ctrl_[0] = q.front();
  ctrl_[static_cast<std::size_t>(ncp - 1)] = q.back();
  ctrl_[1] = q.front() + d0 * knots_[4] / 3.0;
  ctrl_[static_cast<std::size_t>(ncp - 2)] = q.back() - dn * (1.0 - knots_[static_cast<std::size_t>(n + 2)]) / 3.0;
  if (n >= 2) {
    // Unknowns P2..Pn interpolate Q1..Q(n-1).
    const int m = n - 1;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    Eigen::MatrixXd B(m, 2);
    for (int r = 0; r < m; ++r) {
      const double u = ubar[static_cast<std::size_t>(r + 1)];
      Vec2 rhs = q[static_cast<std::size_t>(r + 1)];
      for (int i = 0; i < ncp; ++i) {
        const double N = basis(knots_, i, 3, u);
        if (N == 0.0) continue;
        if (i >= 2 && i <= n) {
          A(r, i - 2) += N;
        } else {
          rhs -= N * ctrl_[static_cast<std::size_t>(i)];
        }
      }
      B.row(r) = rhs.transpose();
    }
    const Eigen::MatrixXd X = A.partialPivLu().solve(B);
    for (int r = 0; r < m; ++r) ctrl_[static_cast<std::size_t>(r + 2)] = X.row(r).transpose();
  }
}

Vec2 ClampedBSpline::position(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  Vec2 p = Vec2::Zero();
  for (int i = 0; i < static_cast<int>(ctrl_.size()); ++i)
    p += basis(knots_, i, 3, u) * ctrl_[static_cast<std::size_t>(i)];
  return p;
}

Vec2 ClampedBSpline::derivative(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  Vec2 d = Vec2::Zero();
  for (int i = 0; i + 1 < static_cast<int>(ctrl_.size()); ++i) {
    const double den = knots_[static_cast<std::size_t>(i + 4)] - knots_[static_cast<std::size_t>(i + 1)];
    if (den <= 0) continue;
    d += basis(knots_, i + 1, 2, u) * 3.0 / den *
         (ctrl_[static_cast<std::size_t>(i + 1)] - ctrl_[static_cast<std::size_t>(i)]);
  }
  return d;
}

std::vector<Vec2> ClampedBSpline::sample(double step) const {
  const int n = std::max(2, static_cast<int>(std::ceil(length_ * 1.3 / step)));
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= n; ++k) out.push_back(position(static_cast<double>(k) / n));
  return out;
}

const char* toString(Activity a) { return a == Activity::kSupportive ? "supportive" : "suspending"; }

ActivityResult classifyActivity(const ActivityInput& in, const GuideParams& p) {
  ActivityResult r;
  const double eps = 1e-3;
  if (in.person_moving && std::abs(wrapAngle(in.heading_diff_rad)) > deg2rad(p.passing_heading_deg) &&
      std::abs(in.lateral_m) < p.passing_lateral_m) {
    r.which = ActivityCase::kPassing;
    r.activity = in.d_passing < p.thresholds.passing() ? Activity::kSupportive : Activity::kSuspending;
  } else if (std::abs(in.robot_angle_rad) <= deg2rad(p.fov_half_deg)) {
    r.which = ActivityCase::kInView;
    const bool decreasing = in.d_context < in.d_context_before - eps;
    r.activity = decreasing || in.d_context < p.thresholds.deviate() ? Activity::kSupportive : Activity::kSuspending;
  } else {
    r.which = ActivityCase::kBehind;
    const bool not_growing = in.d_meeting <= in.d_meeting_before + eps;
    r.activity = in.d_meeting < p.thresholds.meeting() && not_growing ? Activity::kSupportive : Activity::kSuspending;
  }
  return r;
}

double meetingDistance(const MeetingPoint& meet, const Vec2& q, const VarianceSet& var) {
  const Vec2 l = local(meet.p_M, meet.heading_rad, q);
  const double a = l.norm() < 1e-9 ? 0.0 : std::atan2(l.y(), l.x());
  return l.x() * l.x() / var.var_x + l.y() * l.y() / var.var_y + a * a / var.var_angle;
}

}  // namespace manava::guide
