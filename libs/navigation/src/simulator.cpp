#include "manava/navigation/simulator.h"

#include <algorithm>
#include <cmath>

namespace manava::navigation {

bool lineOfSight(const OccupancyGrid& g, const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * g.resolution()))));
  for (int i = 1; i < n; ++i) {
    const Cell c = g.cellAt(a + (b - a) * (static_cast<double>(i) / n));
    if (g.inside(c) && g.at(c) == CellState::kOccupied) return false;
  }
  return true;
}

Simulation::Simulation(OccupancyGrid map, const RuleSet& rules, SimConfig config)
    : truth_(map), known_(std::move(map)), rules_(rules), config_(config), rng_(config.seed) {
  structure_ = buildStructure(known_, rules_.structure);
}

int Simulation::addPerson(PersonState initial, std::unique_ptr<PersonBehaviour> behaviour) {
  people_.push_back(initial);
  behaviours_.push_back(std::move(behaviour));
  active_.push_back(1);
  visible_.push_back(0);
  return static_cast<int>(people_.size()) - 1;
}

void Simulation::addHiddenObstacle(const Vec2& centre, double radius) {
  const Cell lo = truth_.cellAt(centre - Vec2::Constant(radius));
  const Cell hi = truth_.cellAt(centre + Vec2::Constant(radius));
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (truth_.inside({x, y}) && (truth_.centre({x, y}) - centre).norm() <= radius) {
        truth_.set({x, y}, CellState::kOccupied);
        hidden_cells_.push_back({x, y});
      }
    }
  }
}

void Simulation::setRobot(const RobotState& start, const Vec2& goal) {
  robot_ = start;
  goal_ = goal;
}

WorldView Simulation::view(bool changed) const {
  return WorldView{t_, config_.dt_s, known_, structure_, truth_, robot_, people_, visible_, changed};
}

bool Simulation::discoverObstacles() {
  // Hidden cells become known when within half the sensing range and in line of sight (spec §7).
  std::vector<Cell> seen;
  const double range = 0.5 * config_.sensing_range_m;
  for (const Cell& c : hidden_cells_) {
    if (known_.at(c) == CellState::kOccupied) continue;
    const Vec2 p = known_.centre(c);
    if ((p - robot_.p_M).norm() <= range && lineOfSight(known_, robot_.p_M, p)) seen.push_back(c);
  }
  if (seen.empty()) return false;
  for (const Cell& c : seen) known_.set(c, CellState::kOccupied);
  updateStructureLocal(structure_, known_, seen);
  log_.events.push_back({t_, "obstacle_detected", "", -1, "", 0.0});
  return true;
}

void Simulation::updateVisibility() {
  for (std::size_t i = 0; i < people_.size(); ++i) {
    visible_[i] = active_[i] && (people_[i].p_M - robot_.p_M).norm() <= config_.sensing_range_m &&
                  lineOfSight(truth_, robot_.p_M, people_[i].p_M);
  }
}

void Simulation::integrate(const RobotCommand& cmd) {
  const RobotParams& rp = rules_.robot;
  const double dt = config_.dt_s;
  const double v_target = std::clamp(cmd.v_mps, -std::max(0.0, rp.max_reverse_speed_mps), rp.max_speed_mps);
  const double dv = std::clamp(v_target - robot_.v_mps, -rp.max_accel_mps2 * dt, rp.max_accel_mps2 * dt);
  robot_.v_mps += dv;
  robot_.w_rps = std::clamp(cmd.w_rps, -rp.max_turn_rate_rps, rp.max_turn_rate_rps);
  // Exact unicycle arc over the step (midpoint heading is accurate to O(dt³)).
  const double mid = robot_.theta_rad + 0.5 * robot_.w_rps * dt;
  robot_.p_M += robot_.v_mps * dt * Vec2(std::cos(mid), std::sin(mid));
  robot_.theta_rad = wrapAngle(robot_.theta_rad + robot_.w_rps * dt);
}

void Simulation::record() {
  log_.robot.push_back({t_, robot_.p_M, robot_.velocity(), robot_.theta_rad, true});
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const PersonBehaviour& b = *behaviours_[i];
    if (!b.reacts() || !active_[i]) continue;
    PersonEffect& e = log_.people_effect[i];
    e.reacts = true;
    e.mean_deviation_m += (people_[i].p_M - b.undisturbedAt(t_)).norm();  // a sum until result()
    ++effect_samples_[i];
    e.delay_s = b.delayAt(t_);
    const double undisturbed_speed = (b.undisturbedAt(t_) - b.undisturbedAt(t_ - config_.dt_s)).norm() / config_.dt_s;
    if (t_ > 0.0 && people_[i].v_M.norm() < 0.1 && undisturbed_speed > 0.1) e.stopped_s += config_.dt_s;
  }
  for (std::size_t i = 0; i < people_.size(); ++i) {
    log_.people[i].push_back(
        {t_, people_[i].p_M, people_[i].v_M, people_[i].heading(rules_.groups.moving_speed_mps), active_[i] != 0});
  }
}

void Simulation::begin(RobotController& controller) {
  controller_ = &controller;
  t_ = 0.0;
  done_ = false;
  log_ = SimResult{};
  log_.people.assign(people_.size(), {});
  log_.people_effect.assign(people_.size(), {});
  effect_samples_.assign(people_.size(), 0);
  for (const PersonState& p : people_) {
    log_.person_ids.push_back(p.id);
    log_.person_radii.push_back(p.radius_m);
  }
  for (std::size_t i = 0; i < people_.size(); ++i) active_[i] = behaviours_[i]->active(0.0);
  changed_ = discoverObstacles();
  updateVisibility();
  controller.reset(view(changed_), goal_);
  record();
}

bool Simulation::step(RobotController& controller) {
  if (done_) return false;
  changed_ = discoverObstacles();
  updateVisibility();
  std::vector<SimEvent> ev;
  const RobotCommand cmd = controller.control(view(changed_), ev);
  log_.events.insert(log_.events.end(), ev.begin(), ev.end());
  // People move on the state of the previous step (simultaneous update), then the robot.
  const WorldView v = view(changed_);
  std::vector<PersonState> next = people_;
  for (std::size_t i = 0; i < people_.size(); ++i) {
    if (!active_[i]) continue;
    behaviours_[i]->step(v, next[i], rng_);
  }
  integrate(cmd);
  people_ = std::move(next);
  t_ += config_.dt_s;
  for (std::size_t i = 0; i < people_.size(); ++i) active_[i] = behaviours_[i]->active(t_);
  record();
  if ((robot_.p_M - goal_).norm() <= config_.goal_tolerance_m) {
    success_ = true;
    done_ = true;
    log_.events.push_back({t_, "goal_reached", "", -1, "", 0.0});
  } else if (t_ >= config_.max_time_s - 1e-9 || controller.gaveUp()) {
    done_ = true;
  }
  return !done_;
}

SimResult Simulation::result() const {
  SimResult r = log_;
  for (std::size_t i = 0; i < r.people_effect.size(); ++i) {
    if (effect_samples_[i] > 0) r.people_effect[i].mean_deviation_m /= effect_samples_[i];
  }
  r.success = success_;
  r.time_s = t_;
  if (controller_) {
    r.plan_ms = controller_->planTimesMs();
    r.last_path_M = controller_->currentPath();
  }
  return r;
}

SimResult Simulation::run(RobotController& controller) {
  success_ = false;
  begin(controller);
  while (step(controller)) {
  }
  return result();
}

}  // namespace manava::navigation
