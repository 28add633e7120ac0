#include "manava/navigation/scenarios.h"

#include <algorithm>
#include <cmath>

#include "manava/navigation/behaviours.h"
#include "manava/navigation/reactive_people.h"

namespace manava::navigation {

PersonSpec replayedPerson(const Track& track) {
  PersonSpec p;
  p.kind = PersonSpec::Kind::kReplay;
  p.track = track;
  p.initial.id = track.id;
  p.initial.p_M = track.positionAt(0.0);
  p.initial.v_M = track.velocityAt(0.0);
  return p;
}

namespace {

constexpr double kRes = 0.05;

/// Empty map with a 1-cell wall around it.
OccupancyGrid boxMap(double w, double h) {
  OccupancyGrid g(static_cast<int>(std::lround(w / kRes)), static_cast<int>(std::lround(h / kRes)), kRes);
  g.fillRect({0, 0}, {w, kRes * 0.5}, CellState::kOccupied);
  g.fillRect({0, h - kRes * 0.5}, {w, h}, CellState::kOccupied);
  g.fillRect({0, 0}, {kRes * 0.5, h}, CellState::kOccupied);
  g.fillRect({w - kRes * 0.5, 0}, {w, h}, CellState::kOccupied);
  return g;
}

/// A straight corridor along x of inner width `width`, walls 0.2 m thick, open area beyond.
OccupancyGrid corridorMap(double length, double width) {
  OccupancyGrid g = boxMap(length, width + 0.4);
  g.fillRect({0, 0}, {length, 0.2}, CellState::kOccupied);
  g.fillRect({0, width + 0.2}, {length, width + 0.4}, CellState::kOccupied);
  return g;
}

PersonSpec walker(int id, const Vec2& from, const Vec2& to, double speed, double start_s = 0.0) {
  PersonSpec p;
  p.initial.id = id;
  p.initial.p_M = from;
  p.initial.facing_rad = std::atan2(to.y() - from.y(), to.x() - from.x());
  p.initial.v_M = start_s <= 0.0 ? Vec2(speed * (to - from).normalized()) : Vec2::Zero();
  p.waypoints_M = {from, to};
  p.speed_mps = speed;
  p.start_s = start_s;
  return p;
}

PersonSpec stander(int id, const Vec2& at, double facing) {
  PersonSpec p;
  p.initial.id = id;
  p.initial.p_M = at;
  p.initial.facing_rad = facing;
  p.waypoints_M = {at};
  p.speed_mps = 0.0;
  return p;
}

Scenario make(std::string name, std::string desc, OccupancyGrid map, Vec2 start, double heading, Vec2 goal) {
  Scenario s;
  s.name = std::move(name);
  s.description = std::move(desc);
  s.map = std::move(map);
  s.map.name = s.name;
  s.start.p_M = start;
  s.start.theta_rad = heading;
  s.goal_M = goal;
  return s;
}

}  // namespace

std::vector<Scenario> scriptedScenarios() {
  std::vector<Scenario> out;
  // (a) head-on in a 2.4 m corridor (narrow: S.1 applies), the person walks in the middle.
  {
    Scenario s = make("corridor_head_on", "person walking towards the robot in a narrow corridor", corridorMap(22, 2.4),
                      {1.0, 1.4}, 0.0, {21.0, 1.4});
    s.people.push_back(walker(1, {19.0, 1.4}, {0.5, 1.4}, 0.9));
    out.push_back(std::move(s));
  }
  // (b) overtaking a slow person in a 4 m corridor.
  {
    Scenario s = make("overtaking", "robot overtakes a slower person walking the same way", corridorMap(24, 4.0),
                      {1.0, 2.2}, 0.0, {23.0, 2.2});
    s.people.push_back(walker(1, {4.0, 2.2}, {23.5, 2.2}, 0.3));
    out.push_back(std::move(s));
  }
  // (c) a standing person near the straight line.
  {
    Scenario s = make("standing_person", "a person stands close to the straight path", boxMap(14, 8), {1.0, 4.0}, 0.0,
                      {13.0, 4.0});
    s.people.push_back(stander(1, {7.0, 4.3}, -kPi / 2));
    out.push_back(std::move(s));
  }
  // (d) a group of three walking towards the robot.
  {
    Scenario s = make("group_of_three", "three people walking together towards the robot", boxMap(24, 9), {1.0, 4.5},
                      0.0, {23.0, 4.5});
    s.people.push_back(walker(1, {18.0, 4.0}, {0.5, 4.0}, 0.8));
    s.people.push_back(walker(2, {18.0, 4.9}, {0.5, 4.9}, 0.8));
    s.people.push_back(walker(3, {18.7, 4.45}, {1.2, 4.45}, 0.8));
    out.push_back(std::move(s));
  }
  // (e) P.3: the robot is already beside a person (on their right) and must not cross over.
  {
    Scenario s = make("p3_beside", "robot starts beside a slower person, goal straight ahead of the person",
                      boxMap(24, 10), {4.6, 3.35}, 0.0, {22.0, 7.5});
    s.people.push_back(walker(1, {4.0, 4.5}, {23.5, 4.5}, 0.4));
    out.push_back(std::move(s));
  }
  // (f) no room on the person's left: they walk along the wall that is on their left.
  {
    Scenario s =
        make("no_room_left", "person walks close to the wall on their left; the robot must pass on their right",
             corridorMap(22, 4.0), {1.0, 1.2}, 0.0, {21.0, 1.2});
    s.people.push_back(walker(1, {18.0, 0.85}, {0.5, 0.85}, 0.8));
    out.push_back(std::move(s));
  }
  // (g) a blind corner in an L-shaped corridor.
  {
    OccupancyGrid g = boxMap(14, 14);
    g.fillRect({0, 2.6}, {9.6, 14}, CellState::kOccupied);  // inner block leaves an L: y<2.6 and x>9.6
    g.fillRect({12.4, 0}, {14, 14}, CellState::kOccupied);
    Scenario s =
        make("blind_corner", "turning around an occluding corner", std::move(g), {1.0, 1.3}, 0.0, {11.0, 12.5});
    out.push_back(std::move(s));
  }
  // (h) an unknown obstacle on the corridor centre line.
  {
    Scenario s = make("unknown_obstacle", "an obstacle not in the map blocks the straight path", corridorMap(22, 4.0),
                      {1.0, 2.2}, 0.0, {21.0, 2.2});
    s.hidden_obstacles.push_back({{11.0, 2.2}, 0.5});
    out.push_back(std::move(s));
  }
  // Wide hall with pillars: nothing social at stake, the path should be close to the shortest.
  {
    OccupancyGrid g = boxMap(25, 25);
    for (double x : {6.0, 12.5, 19.0}) {
      for (double y : {6.0, 12.5, 19.0}) g.fillDisc({x, y}, 0.4, CellState::kOccupied);
    }
    out.push_back(make("wide_hall", "a 25 m hall with pillars (thesis Fig. 6.7 setting)", std::move(g), {2.0, 3.0}, 0.0,
                       {23.0, 21.0}));
  }
  // Narrow door between two rooms: the crossing should be at the door's middle (Voronoi clearance).
  {
    OccupancyGrid g = boxMap(16, 10);
    g.fillRect({7.9, 0}, {8.1, 10}, CellState::kOccupied);
    g.fillRect({7.85, 6.0}, {8.15, 7.0}, CellState::kFree);  // 1.0 m door near the top
    out.push_back(make("narrow_door", "a 1 m door between two rooms", std::move(g), {2.0, 2.0}, 0.0, {14.0, 2.0}));
  }
  return out;
}

std::optional<Scenario> scriptedScenario(const std::string& name) {
  for (Scenario& s : scriptedScenarios()) {
    if (s.name == name) return std::move(s);
  }
  return std::nullopt;
}

double shortestLength(const Scenario& s, const RuleSet& rules, const Structure& structure) {
  // The reference is the true shortest path at the robot's radius (no wall margin).
  ShortestPlanner planner(s.map, structure, rules.robot.radius_m, ShortestParams{.wall_margin_m = 0.0});
  PlanRequest req;
  req.start_M = s.start.p_M;
  req.goal_M = s.goal_M;
  const PlanResult r = planner.plan(req, Deadline::never());
  return r.ok() ? r.length_m : 0.0;
}

Scenario withReactivePeople(Scenario s) {
  for (PersonSpec& p : s.people) {
    if (p.kind == PersonSpec::Kind::kReplay) p.kind = PersonSpec::Kind::kYieldingReplay;
  }
  return s;
}

ScenarioRun runScenario(const Scenario& s, PlannerKind planner, const RuleSet& rules, std::uint64_t seed) {
  return runScenario(s, planner, rules, seed, ControllerParams{});
}

ScenarioRun runScenario(const Scenario& s, PlannerKind planner, const RuleSet& rules, std::uint64_t seed,
                        const ControllerParams& params) {
  SimConfig cfg;
  cfg.max_time_s = s.max_time_s;
  cfg.seed = seed;
  Simulation sim(s.map, rules, cfg);
  for (const PersonSpec& p : s.people) {
    std::unique_ptr<PersonBehaviour> b;
    switch (p.kind) {
      case PersonSpec::Kind::kScripted:
        b = std::make_unique<ScriptedBehaviour>(p.waypoints_M, p.speed_mps, p.start_s);
        break;
      case PersonSpec::Kind::kReplay: b = std::make_unique<ReplayBehaviour>(p.track); break;
      case PersonSpec::Kind::kYieldingReplay:
        b = std::make_unique<YieldingReplayBehaviour>(p.track, defaultPeopleParams().yield);
        break;
      case PersonSpec::Kind::kSocialForce: {
        SocialForceParams sp = defaultPeopleParams().social_force;
        sp.desired_speed_mps = p.speed_mps;
        b = std::make_unique<SocialForceBehaviour>(p.waypoints_M, sp);
        break;
      }
    }
    sim.addPerson(p.initial, std::move(b));
  }
  for (const auto& [c, r] : s.hidden_obstacles) sim.addHiddenObstacle(c, r);
  sim.setRobot(s.start, s.goal_M);
  NavigationController ctl(planner, rules, params);
  ScenarioRun out;
  out.scenario = s.name;
  out.planner = planner;
  out.structure = buildStructure(s.map, rules.structure);
  out.sim = sim.run(ctl);
  out.plans = ctl.plans();
  // Metrics on the true map (hidden obstacles included) and its structure.
  OccupancyGrid truth = s.map;
  for (const auto& [c, r] : s.hidden_obstacles) truth.fillDisc(c, r, CellState::kOccupied);
  const Structure truth_structure = s.hidden_obstacles.empty() ? out.structure : buildStructure(truth, rules.structure);
  MetricsContext ctx{truth, truth_structure, rules, shortestLength(s, rules, out.structure), 0.1};
  out.metrics = computeMetrics(out.sim, ctx);
  return out;
}

}  // namespace manava::navigation
