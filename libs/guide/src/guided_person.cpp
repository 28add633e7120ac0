#include "manava/guide/guided_person.h"

#include <algorithm>
#include <cmath>

#include "manava/core/error.h"
#include "manava/navigation/grid_search.h"

namespace manava::guide {
namespace {

using Mode = PersonPhase::Mode;
using Place = PersonPhase::Place;

Vec2 rot(double a, const Vec2& v) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

const Vec2 kBehind(-1.3, 0.0);
const Vec2 kRight(-0.1, -0.9);
const Vec2 kLeft(-0.1, 0.9);

PersonPhase keep(std::string name, Vec2 offset, double blend, double duration, bool committed = true,
                 double speed = 1.3) {
  PersonPhase p;
  p.mode = Mode::kKeepOffset;
  p.name = std::move(name);
  p.offset = offset;
  p.blend_s = blend;
  p.duration_s = duration;
  p.committed = committed;
  p.speed_mps = speed;
  return p;
}
PersonPhase dwell(std::string name, double duration, bool committed) {
  PersonPhase p;
  p.mode = Mode::kDwell;
  p.name = std::move(name);
  p.duration_s = duration;
  p.committed = committed;
  return p;
}
PersonPhase go(std::string name, Place place, double speed) {
  PersonPhase p;
  p.mode = Mode::kGoto;
  p.name = std::move(name);
  p.place = place;
  p.speed_mps = speed;
  p.committed = false;
  return p;
}

/// The program of a named behaviour. `r` draws the stochastic variations (null: scripted values).
std::vector<PersonPhase> program(const std::string& name, Rng* r) {
  const auto pick = [&](double scripted, double lo, double hi) { return r ? r->uniform(lo, hi) : scripted; };
  const double t0 = pick(7.0, 5.0, 9.0);
  if (name == "follow") return {keep("follow", kBehind + Vec2(pick(0, -0.3, 0.3), 0), 0, 1e9)};
  if (name == "accompany") return {keep("accompany", kRight + Vec2(0, pick(0, -0.2, 0.2)), 0, 1e9)};
  if (name == "side_switch") {
    return {keep("accompany_right", kRight, 0, t0), keep("switch_behind", kBehind, 4.0, 4.0),
            keep("switch_left", kLeft, 4.0, 1e9)};
  }
  if (name == "follow_to_accompany") {
    return {keep("follow", kBehind, 0, t0), keep("accompany_left", kLeft, pick(4.0, 3.0, 5.0), 1e9)};
  }
  if (name == "speed_change") {
    return {keep("follow", kBehind, 0, t0), keep("speed_up_beside", Vec2(0.3, 0.9), 3.0, pick(5.0, 3.0, 6.0)),
            keep("slow_down", Vec2(-2.6, 0.0), 4.0, pick(5.0, 3.0, 6.0), true, 0.9), keep("follow", kBehind, 3.0, 1e9)};
  }
  if (name == "lag") {
    return {keep("follow", kBehind, 0, t0), keep("lag_slow_walk", kBehind, 0, pick(9.0, 7.0, 11.0), true, 0.2),
            keep("catch_up", kBehind, 0, 1e9, true, 1.3)};
  }
  if (name == "stop") {
    return {keep("follow", kBehind, 0, t0), dwell("stop_look", pick(7.0, 5.0, 10.0), true),
            keep("catch_up", kBehind, 0, 1e9)};
  }
  if (name == "leave") {
    return {keep("follow", kBehind, 0, t0), go("leave_to_place", Place::kPointOfInterest, pick(1.0, 0.8, 1.2)),
            dwell("at_place", pick(4.0, 2.0, 6.0), false), keep("rejoin", kBehind, 0, 1e9, true, 1.1)};
  }
  if (name == "rejoin_behind") {
    return {keep("come_back_opposite", Vec2(-1.6, 1.1), 0, 6.0, true, 1.0), keep("follow", kBehind, 2.0, 1e9)};
  }
  if (name == "disappear") {
    return {keep("follow", kBehind, 0, t0), go("behind_corner", Place::kHidden, pick(1.1, 0.9, 1.3)),
            dwell("hidden", pick(6.0, 4.0, 8.0), false), keep("rejoin", kBehind, 0, 1e9, true, 1.1)};
  }
  if (name == "leave_for_good") {
    PersonPhase exit;
    exit.mode = Mode::kExit;
    exit.name = "gone";
    exit.committed = false;
    return {keep("follow", kBehind, 0, t0), go("leave_for_good", Place::kFar, pick(1.1, 1.0, 1.3)), exit};
  }
  if (name == "random") {
    // A seeded mixture of the tolerated behaviours, with one leave-taking half of the time.
    Rng local = r ? *r : Rng(1);
    std::vector<PersonPhase> out{keep("follow", kBehind, 0, local.uniform(4.0, 8.0))};
    const int n = local.uniformInt(2, 4);
    for (int i = 0; i < n; ++i) {
      switch (local.uniformInt(0, 3)) {
        case 0: out.push_back(keep("accompany_left", kLeft, 3.0, local.uniform(4.0, 8.0))); break;
        case 1: out.push_back(keep("accompany_right", kRight, 3.0, local.uniform(4.0, 8.0))); break;
        case 2: out.push_back(dwell("stop_look", local.uniform(3.0, 7.0), true)); break;
        default: out.push_back(keep("follow", kBehind, 3.0, local.uniform(4.0, 8.0))); break;
      }
      if (out.back().mode == Mode::kDwell) out.push_back(keep("catch_up", kBehind, 0, 4.0));
    }
    if (local.bernoulli(0.5)) {
      out.push_back(go("leave_to_place", Place::kPointOfInterest, local.uniform(0.8, 1.2)));
      out.push_back(dwell("at_place", local.uniform(2.0, 5.0), false));
    }
    out.push_back(keep("follow", kBehind, 0, 1e9));
    return out;
  }
  return {};
}

}  // namespace

const std::vector<std::string>& behaviourNames() {
  static const std::vector<std::string> names = {"follow",       "accompany", "side_switch",    "follow_to_accompany",
                                                 "speed_change", "lag",       "stop",           "rejoin_behind",
                                                 "leave",        "disappear", "leave_for_good", "random"};
  return names;
}

bool isLeaveTaking(const std::string& n) { return n == "leave" || n == "disappear" || n == "leave_for_good"; }

GuidedPerson::GuidedPerson(const std::string& name, std::uint64_t seed, bool stochastic)
    : name_(name), rng_(seed * 7919 + 17) {
  program_ = program(name, stochastic || name == "random" ? &rng_ : nullptr);
  if (program_.empty()) {
    std::string allowed;
    for (const auto& n : behaviourNames()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw InputError(InputIssue{{"--person", 0, 0}, "person", "a behaviour (" + allowed + ") or a track CSV", name});
  }
  start_ahead_ = name == "rejoin_behind";
}

GuidedPerson::GuidedPerson(std::vector<PersonPhase> prog, std::uint64_t seed)
    : name_("custom"), program_(std::move(prog)), rng_(seed) {}

navigation::PersonState GuidedPerson::initialState(const Vec2& robot, double theta) const {
  navigation::PersonState s;
  s.id = 1;
  s.radius_m = 0.25;
  if (start_ahead_) {
    s.p_M = robot + rot(theta, Vec2(3.0, 1.1));
    s.facing_rad = wrapAngle(theta + kPi);
  } else {
    s.p_M = robot + rot(theta, program_.front().offset);
    s.facing_rad = theta;
  }
  return s;
}

bool GuidedPerson::active(double t) const { return t < exit_at_; }

std::optional<Vec2> GuidedPerson::choosePlace(const navigation::WorldView& view, const navigation::PersonState& self,
                                              Place place) {
  navigation::GridSearch search(view.true_map, view.structure);
  const double heading = self.moving() ? self.heading() : view.robot.theta_rad;
  const Vec2 robot_ahead = view.robot.p_M + 3.0 * view.robot.velocity();
  std::optional<Vec2> best;
  double best_len = 1e18;
  const int tries = place == Place::kPointOfInterest ? 80 : 300;
  for (int i = 0; i < tries; ++i) {
    double dist = 0.0;
    double ang = 0.0;
    if (place == Place::kPointOfInterest) {
      dist = rng_.uniform(4.0, 6.0);
      const double side = rng_.bernoulli(0.5) ? 1.0 : -1.0;
      ang = heading + side * deg2rad(rng_.uniform(60.0, 120.0));
    } else {
      dist = place == Place::kHidden ? rng_.uniform(3.0, 9.0) : rng_.uniform(8.0, 16.0);
      ang = rng_.uniform(-kPi, kPi);
    }
    const Vec2 q = self.p_M + dist * Vec2(std::cos(ang), std::sin(ang));
    const navigation::Cell c = view.true_map.cellAt(q);
    if (!view.true_map.inside(c) || view.true_map.blocked(c)) continue;
    if (view.structure.clearance(view.true_map, q) < 0.6) continue;
    const bool seen = navigation::lineOfSight(view.true_map, view.robot.p_M, q) ||
                      navigation::lineOfSight(view.true_map, robot_ahead, q);
    if (place == Place::kPointOfInterest && !seen) continue;
    if (place == Place::kHidden && seen) continue;
    navigation::SearchRequest rq;
    rq.start_M = self.p_M;
    rq.goal_M = q;
    rq.inflation_m = 0.3;
    const navigation::SearchResult r = search.search(rq);
    if (r.status != navigation::SearchStatus::kFound) continue;
    double score = r.length_m;
    if (place == Place::kPointOfInterest && r.length_m > 1.6 * dist) continue;
    if (place == Place::kHidden && r.length_m > 12.0) continue;
    if (place == Place::kFar) score = -(r.length_m + (seen ? 0.0 : 10.0));  // far and hidden first
    if (score < best_len) {
      best_len = score;
      best = q;
      path_ = search.shortcut(r.path_M, 0.3);
      path_next_ = 1;
    }
    if (place == Place::kPointOfInterest && best) break;
  }
  if (!best && place != Place::kPointOfInterest) return choosePlace(view, self, Place::kPointOfInterest);
  return best;
}

void GuidedPerson::startPhase(const navigation::WorldView& view, const navigation::PersonState& self) {
  PersonPhase& ph = program_[phase_];
  phase_start_ = view.t_s;
  blend_from_ = current_offset_;
  PhaseRecord rec{view.t_s, ph.name, ph.committed, Vec2::Zero()};
  if (ph.mode == Mode::kGoto) {
    path_.clear();
    const auto place = choosePlace(view, self, ph.place);
    if (place) {
      rec.target_M = *place;
    } else {
      path_ = {self.p_M};
      path_next_ = 1;
    }
  }
  if (ph.mode == Mode::kExit) exit_at_ = view.t_s + view.dt_s;
  timeline_.push_back(rec);
}

void GuidedPerson::moveToward(const navigation::WorldView& view, navigation::PersonState& self, const Vec2& desired) {
  const double dt = view.dt_s;
  Vec2 v = desired;
  Vec2 next = self.p_M + dt * v;
  const auto ok = [&](const Vec2& q) {
    return view.structure.clearance(view.true_map, q) >= self.radius_m && (q - view.robot.p_M).norm() >= 0.6;
  };
  if (!ok(next) && (next - view.robot.p_M).norm() < 0.6 && v.norm() > 1e-6) {
    // Walk around the robot: keep the tangential part of the velocity, on the side of the motion.
    const Vec2 radial = (self.p_M - view.robot.p_M).normalized();
    Vec2 tangent(-radial.y(), radial.x());
    if (tangent.dot(v) < 0) tangent = -tangent;
    v = v.norm() * tangent;
    next = self.p_M + dt * v;
  }
  if (!ok(next)) {
    const Vec2 vx(v.x(), 0.0);
    const Vec2 vy(0.0, v.y());
    if (ok(self.p_M + dt * vx)) {
      v = vx;
    } else if (ok(self.p_M + dt * vy)) {
      v = vy;
    } else {
      v = Vec2::Zero();
    }
    next = self.p_M + dt * v;
  }
  self.p_M = next;
  self.v_M = v;
  if (v.norm() > 0.2) self.facing_rad = std::atan2(v.y(), v.x());
}

bool GuidedPerson::walkPath(const navigation::WorldView& view, navigation::PersonState& self, double speed) {
  while (path_next_ < path_.size() && (path_[path_next_] - self.p_M).norm() < 0.15) ++path_next_;
  if (path_next_ >= path_.size()) {
    moveToward(view, self, Vec2::Zero());
    return true;
  }
  const Vec2 d = path_[path_next_] - self.p_M;
  moveToward(view, self, std::min(speed, d.norm() / view.dt_s) * d.normalized());
  return false;
}

void GuidedPerson::step(const navigation::WorldView& view, navigation::PersonState& self, Rng& /*rng*/) {
  if (!started_) {
    started_ = true;
    current_offset_ = program_.front().offset;
    startPhase(view, self);
  }
  PersonPhase* ph = &program_[phase_];
  bool finished = view.t_s - phase_start_ >= ph->duration_s;
  if (ph->mode == Mode::kGoto && !path_.empty() && path_next_ >= path_.size()) finished = true;
  if (finished && phase_ + 1 < program_.size()) {
    ++phase_;
    startPhase(view, self);
    ph = &program_[phase_];
  }
  switch (ph->mode) {
    case Mode::kDwell:
    case Mode::kExit: moveToward(view, self, Vec2::Zero()); break;
    case Mode::kGoto: walkPath(view, self, ph->speed_mps); break;
    case Mode::kKeepOffset: {
      const double a = ph->blend_s > 0 ? std::clamp((view.t_s - phase_start_) / ph->blend_s, 0.0, 1.0) : 1.0;
      current_offset_ = (1.0 - a) * blend_from_ + a * ph->offset;
      Vec2 target = view.robot.p_M + rot(view.robot.theta_rad, current_offset_);
      if (view.structure.clearance(view.true_map, target) < 0.45) {
        target = view.robot.p_M + rot(view.robot.theta_rad, kBehind);
      }
      if (view.structure.clearance(view.true_map, target) < 0.45) {
        // No room behind either (a wall or a pillar): the free spot 1.3 m from the robot closest to behind it.
        bool found = false;
        for (double a : {150.0, -150.0, 120.0, -120.0, 90.0, -90.0}) {
          const Vec2 q = view.robot.p_M + rot(view.robot.theta_rad + deg2rad(a), Vec2(1.3, 0.0));
          if (view.structure.clearance(view.true_map, q) >= 0.45) {
            target = q;
            found = true;
            break;
          }
        }
        if (!found) {
          const Vec2 away = self.p_M - view.robot.p_M;
          target = view.robot.p_M + (away.norm() > 1e-6 ? Vec2(0.9 * away.normalized()) : Vec2::Zero());
        }
      }
      const Vec2 err = target - self.p_M;
      if (!search_) search_ = std::make_unique<navigation::GridSearch>(view.true_map, view.structure);
      if (err.norm() > 0.3 && !search_->lineFree(self.p_M, target, self.radius_m + 0.05)) {
        // Around a corner: walk the A* path toward the robot, replanned each second.
        if (path_.empty() || path_next_ >= path_.size() || std::fmod(view.t_s, 1.0) < view.dt_s) {
          navigation::GridSearch& search = *search_;
          navigation::SearchRequest rq;
          rq.start_M = self.p_M;
          rq.goal_M = target;
          rq.inflation_m = 0.3;
          const auto r = search.search(rq);
          if (r.status == navigation::SearchStatus::kFound) {
            path_ = search.shortcut(r.path_M, 0.3);
            path_next_ = 1;
          } else {
            path_.clear();
          }
        }
        if (!path_.empty() && path_next_ < path_.size()) {
          walkPath(view, self, ph->speed_mps);
          faceGuideWhenStanding(view, self);
          break;
        }
      }
      Vec2 v = view.robot.velocity() + 0.9 * err;
      if (v.norm() > ph->speed_mps) v = v.normalized() * ph->speed_mps;
      if (v.norm() < 0.05) v = Vec2::Zero();
      moveToward(view, self, v);
      faceGuideWhenStanding(view, self);
      break;
    }
  }
}

void GuidedPerson::faceGuideWhenStanding(const navigation::WorldView& view, navigation::PersonState& self) const {
  if (self.v_M.norm() >= 0.2) return;  // walking: the facing is the direction of motion (moveToward)
  // Standing with the guide (beside or behind it, or held up by a wall or a door jamb on the way
  // there): a person waiting for the guide faces it; once the guide moves off it turns to the
  // guide's direction of travel. Both at 0.15 rad per cycle.
  const Vec2 to_robot = view.robot.p_M - self.p_M;
  const bool robot_stopped = view.robot.v_mps < 0.2;
  const double want =
      robot_stopped && to_robot.norm() > 1e-6 ? std::atan2(to_robot.y(), to_robot.x()) : view.robot.theta_rad;
  self.facing_rad = wrapAngle(self.facing_rad + std::clamp(wrapAngle(want - self.facing_rad), -0.15, 0.15));
}

}  // namespace manava::guide
