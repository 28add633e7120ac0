#include "manava/guide/guide_run.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/navigation/behaviours.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/social_cost.h"

namespace manava::guide {
namespace {

using nlohmann::json;

bool isTrackPath(const std::string& s) { return s.size() > 4 && s.substr(s.size() - 4) == ".csv"; }

/// Whether the ground-truth phase active at t is committed.
bool committedAt(const std::vector<PhaseRecord>& tl, double t) {
  bool c = true;
  for (const PhaseRecord& r : tl) {
    if (r.t_s <= t + 1e-9) c = r.committed;
  }
  return c;
}

double mentorDistance(const navigation::TrajectorySample& robot, const navigation::TrajectorySample& person,
                      const GuideParams& p) {
  return evaluateBelief(robot.p_M, robot.v_M.norm(), person.p_M, person.heading_rad, person.v_M.norm(),
                        p.variances.mentor)
      .distance2();
}

void checkFree(const navigation::OccupancyGrid& map, const navigation::Structure& s, const Vec2& p, const char* key,
               double radius) {
  const navigation::Cell c = map.cellAt(p);
  if (!map.inside(c) || map.blocked(c) || s.clearance(map, p) < radius) {
    std::ostringstream got;
    got << "(" << p.x() << ", " << p.y() << ")"
        << (!map.inside(c) ? " outside the map" : " in or too close to an obstacle");
    std::ostringstream want;
    want << "a free point with " << radius << " m clearance";
    throw InputError(InputIssue{{map.name, 0, 0}, key, want.str(), got.str()});
  }
}

/// Contacts with and time in the personal space of the guided person (person 0).
void personComfort(const GuideRun& run, const navigation::RuleSet& rules, GuideMetrics& m) {
  if (run.sim.people.empty()) return;
  const auto& R = run.sim.robot;
  const auto& H = run.sim.people[0];
  const double touch = rules.robot.radius_m + run.sim.person_radii[0];
  const navigation::SocialCostModel model(rules);  // the navigation layer's regions
  bool was = false;
  for (std::size_t k = 0; k < std::min(R.size(), H.size()); ++k) {
    const bool now = H[k].active && (H[k].p_M - R[k].p_M).norm() < touch;
    if (now && !was) ++m.person_contacts;
    was = now;
    if (!H[k].active || k == 0) continue;
    navigation::PersonState h;
    h.p_M = H[k].p_M;
    h.v_M = H[k].v_M;
    h.facing_rad = H[k].heading_rad;
    h.radius_m = run.sim.person_radii[0];
    if (model.inPersonalSpace(h.toLocal(R[k].p_M, rules.groups.moving_speed_mps)))
      m.person_personal_time_s += H[k].t_s - H[k - 1].t_s;
  }
}

GuideMetrics computeGuideMetrics(const GuideRun& run, const GuideParams& p, double shortest_m, bool has_truth,
                                 const navigation::OccupancyGrid& map) {
  GuideMetrics m;
  const auto& R = run.sim.robot;
  const auto& H = run.sim.people.empty() ? std::vector<navigation::TrajectorySample>{} : run.sim.people[0];
  m.total_time_s = run.sim.time_s;
  m.direct_time_s = shortest_m / p.nominal_speed_mps;
  m.time_ratio = m.direct_time_s > 0 ? m.total_time_s / m.direct_time_s : 0.0;
  m.robot_at_goal = run.sim.success;
  if (!H.empty() && !R.empty()) {
    const auto& hl = H.back();
    m.goal_reached = run.sim.success && hl.active && (hl.p_M - R.back().p_M).norm() <= p.with_person_m;
    double mind = 1e18;
    for (std::size_t k = 0; k < std::min(R.size(), H.size()); ++k) {
      if (H[k].active) mind = std::min(mind, (H[k].p_M - R[k].p_M).norm());
    }
    m.min_person_distance_m = mind;
  }
  // Deviation decisions.
  std::vector<double> dev_t;
  if (run.kind == ControllerKind::kGuide) {
    for (const auto& d : run.deviation_records) dev_t.push_back(d.t_s);
    for (const auto& s : run.states) m.waits += s.state == GuideState::kWait;
    m.broke_off = !run.states.empty() && run.states.back().state == GuideState::kBreak;
  } else if (run.kind == ControllerKind::kFollowPerson) {
    dev_t = run.chase_starts;
  } else {
    for (const auto& e : run.sim.events) m.waits += e.type == "baseline_wait";
  }
  m.deviations = static_cast<int>(dev_t.size());
  std::vector<std::pair<double, double>> away_spans;  // [leave start, re-engagement or end of run]
  // Leave episodes: a committed → uncommitted switch that took the person outside the 50 % region;
  // re-engaged when the mentor-set belief is back inside 45 % for 1 s.
  const double th_out = p.thresholds.deviate();
  const double th_in = p.thresholds.wait();
  double sum_t = 0.0;
  bool prev_committed = true;
  for (const PhaseRecord& ph : run.person_phases) {
    const bool leave = prev_committed && !ph.committed;
    prev_committed = ph.committed;
    if (!leave) continue;
    bool away = false;
    double inside_since = -1.0;
    double reengaged_at = -1.0;
    for (std::size_t k = 0; k < std::min(R.size(), H.size()); ++k) {
      if (R[k].t_s < ph.t_s) continue;
      // Re-engaged needs both: inside the belief and in line of sight (the robot must see it).
      const double d =
          H[k].active && navigation::lineOfSight(map, R[k].p_M, H[k].p_M) ? mentorDistance(R[k], H[k], p) : 1e9;
      if (!away) {
        away = d >= th_out;
        continue;
      }
      if (d < th_in) {
        if (inside_since < 0) inside_since = R[k].t_s;
        if (R[k].t_s - inside_since >= 1.0 - 1e-9) {
          reengaged_at = inside_since;
          break;
        }
      } else {
        inside_since = -1.0;
      }
    }
    // The episode lasts until the re-engagement is confirmed (1 s inside).
    away_spans.emplace_back(ph.t_s, reengaged_at >= 0 ? reengaged_at + 1.0 : 1e18);
    if (!away) continue;
    ++m.leave_episodes;
    if (reengaged_at >= 0) {
      ++m.reengaged;
      sum_t += reengaged_at - ph.t_s;
    }
  }
  if (m.reengaged > 0) m.time_to_reengage_s = sum_t / m.reengaged;
  // Unnecessary: decided while the person was committed and not inside a leave episode (a person
  // coming back from a leave is still away until re-engaged).
  if (has_truth) {
    m.unnecessary_deviations = 0;
    for (double t : dev_t) {
      const bool in_leave = std::any_of(away_spans.begin(), away_spans.end(),
                                        [&](const auto& sp) { return t >= sp.first && t <= sp.second; });
      m.unnecessary_deviations += committedAt(run.person_phases, t) && !in_leave;
    }
  }
  double err = 0.0;
  int n = 0;
  for (const auto& d : run.deviation_records) {
    if (d.reengaged_t_s < 0) continue;
    err += (d.meet.p_M - d.person_at_reengage_M).norm();
    ++n;
  }
  if (n > 0) m.meeting_point_error_m = err / n;
  return m;
}

json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }
json orNull(double v) { return v < 0 ? json(nullptr) : json(v); }
json orNull(int v) { return v < 0 ? json(nullptr) : json(v); }

json trajectoryJson(const std::vector<navigation::TrajectorySample>& tr) {
  json a = json::array();
  for (const auto& s : tr) {
    a.push_back({{"t", s.t_s},
                 {"x", s.p_M.x()},
                 {"y", s.p_M.y()},
                 {"vx", s.v_M.x()},
                 {"vy", s.v_M.y()},
                 {"heading", s.heading_rad},
                 {"active", s.active}});
  }
  return a;
}

json metricsJson(const GuideMetrics& m) {
  return {{"goal_reached", m.goal_reached},
          {"robot_at_goal", m.robot_at_goal},
          {"deviations", m.deviations},
          {"unnecessary_deviations", orNull(m.unnecessary_deviations)},
          {"waits", m.waits},
          {"leave_episodes", m.leave_episodes},
          {"reengaged", m.reengaged},
          {"time_to_reengage_s", orNull(m.time_to_reengage_s)},
          {"meeting_point_error_m", orNull(m.meeting_point_error_m)},
          {"total_time_s", m.total_time_s},
          {"direct_time_s", m.direct_time_s},
          {"time_ratio", m.time_ratio},
          {"broke_off", m.broke_off},
          {"min_person_distance_m", m.min_person_distance_m},
          {"person_contacts", m.person_contacts},
          {"person_personal_time_s", m.person_personal_time_s}};
}

}  // namespace

const char* toString(ControllerKind k) {
  switch (k) {
    case ControllerKind::kGuide: return "guide";
    case ControllerKind::kWaitAndMove: return "wait_and_move";
    case ControllerKind::kFollowPerson: return "follow_person";
  }
  return "?";
}

std::optional<ControllerKind> controllerKindFromString(const std::string& s) {
  for (ControllerKind k : {ControllerKind::kGuide, ControllerKind::kWaitAndMove, ControllerKind::kFollowPerson}) {
    if (s == toString(k)) return k;
  }
  return std::nullopt;
}

GuideRun runGuide(const GuideScenario& sc, ControllerKind kind, std::uint64_t seed, const GuideParams& params,
                  const navigation::RuleSet& rules) {
  navigation::SimConfig cfg;
  cfg.max_time_s = sc.max_time_s;
  cfg.goal_tolerance_m = params.goal_tolerance_m;
  cfg.seed = seed;
  navigation::Simulation sim(sc.map, rules, cfg);
  checkFree(sim.knownMap(), sim.structure(), sc.from_M, "--from", rules.robot.radius_m);
  checkFree(sim.knownMap(), sim.structure(), sc.to_M, "--to", rules.robot.radius_m);
  navigation::GridSearch gs(sim.knownMap(), sim.structure());
  navigation::SearchRequest rq;
  rq.start_M = sc.from_M;
  rq.goal_M = sc.to_M;
  rq.inflation_m = rules.robot.radius_m;
  const navigation::SearchResult sr = gs.search(rq);
  if (sr.status != navigation::SearchStatus::kFound) {
    throw InputError(InputIssue{{sc.map.name, 0, 0}, "--to", "a goal reachable from --from", toString(sr.status)});
  }
  const std::vector<Vec2> direct = gs.shortcut(sr.path_M, rules.robot.radius_m);
  const double shortest = navigation::polylineLength(direct);
  Vec2 dir = direct.size() >= 2 ? Vec2(direct[1] - direct[0]) : Vec2(sc.to_M - sc.from_M);
  const double theta = std::atan2(dir.y(), dir.x());
  navigation::RobotState start;
  start.p_M = sc.from_M;
  start.theta_rad = theta;
  sim.setRobot(start, sc.to_M);

  GuideRun run;
  run.kind = kind;
  run.person = sc.person;
  run.seed = seed;
  GuidedPerson* guided = nullptr;
  if (isTrackPath(sc.person)) {
    const auto tracks = navigation::loadTracksCsv(sc.person);
    if (tracks.empty() || tracks.front().t_s.size() < 2) {
      throw InputError(InputIssue{{sc.person, 0, 0}, "tracks", "at least one track with 2 samples", "none"});
    }
    navigation::PersonState s0;
    s0.id = tracks.front().id;
    s0.p_M = tracks.front().positionAt(tracks.front().start());
    s0.v_M = tracks.front().velocityAt(tracks.front().start());
    sim.addPerson(s0, std::make_unique<navigation::ReplayBehaviour>(tracks.front()));
  } else {
    auto b = std::make_unique<GuidedPerson>(sc.person, seed, sc.stochastic);
    guided = b.get();
    navigation::PersonState s0 = b->initialState(sc.from_M, theta);
    // A wall behind the start: place the person at the nearest free spot the robot can see.
    const auto placeable = [&](const Vec2& q) {
      return sim.structure().clearance(sim.knownMap(), q) >= 0.4 &&
             navigation::lineOfSight(sim.knownMap(), sc.from_M, q);
    };
    if (!placeable(s0.p_M)) {
      const Vec2 f(std::cos(theta), std::sin(theta));
      const Vec2 l(-f.y(), f.x());
      for (const Vec2& off : {Vec2(-1.3 * f + 0.6 * l), Vec2(-1.3 * f - 0.6 * l), Vec2(-0.9 * l), Vec2(0.9 * l),
                              Vec2(-0.8 * f), Vec2(-0.2 * f + 1.2 * l), Vec2(-0.2 * f - 1.2 * l)}) {
        if (placeable(sc.from_M + off)) {
          s0.p_M = sc.from_M + off;
          break;
        }
      }
    }
    sim.addPerson(s0, std::move(b));
  }

  std::unique_ptr<navigation::RobotController> ctrl;
  GuideController* guide = nullptr;
  FollowPersonController* chaser = nullptr;
  switch (kind) {
    case ControllerKind::kGuide: {
      auto g = std::make_unique<GuideController>(params, rules, 0);
      guide = g.get();
      ctrl = std::move(g);
      break;
    }
    case ControllerKind::kWaitAndMove: ctrl = std::make_unique<WaitAndMoveController>(params, rules, 0); break;
    case ControllerKind::kFollowPerson: {
      auto f = std::make_unique<FollowPersonController>(params, rules, 0);
      chaser = f.get();
      ctrl = std::move(f);
      break;
    }
  }
  sim.begin(*ctrl);
  while (sim.step(*ctrl)) {
    if (guide && guide->finished()) break;
  }
  run.sim = sim.result();
  if (guide) {
    run.states = guide->states();
    run.belief = guide->belief();
    run.deviation_records = guide->deviations();
    run.route_M = guide->initialRoute();
    run.searches = guide->searches();
  } else {
    run.route_M = direct;
  }
  if (chaser) run.chase_starts = chaser->chases();
  if (guided) run.person_phases = guided->timeline();
  run.metrics = computeGuideMetrics(run, params, shortest, guided != nullptr, sim.knownMap());
  personComfort(run, rules, run.metrics);
  return run;
}

std::string guideRunJson(const GuideRun& run, bool pretty) {
  json j;
  j["controller"] = toString(run.kind);
  j["person"] = run.person;
  j["seed"] = run.seed;
  j["robot"] = trajectoryJson(run.sim.robot);
  j["person_trajectory"] = run.sim.people.empty() ? json::array() : trajectoryJson(run.sim.people[0]);
  json states = json::array();
  for (const auto& s : run.states) states.push_back({{"t", s.t_s}, {"state", toString(s.state)}, {"reason", s.reason}});
  j["states"] = states;
  json belief = json::array();
  for (const auto& b : run.belief) {
    belief.push_back({{"t", b.t_s},
                      {"state", toString(b.state)},
                      {"set", b.variance_set},
                      {"u", b.sample.u_m},
                      {"v", b.sample.v_m},
                      {"angle", b.sample.angle_rad},
                      {"speed_diff", b.sample.speed_diff_mps},
                      {"d1", b.sample.d1},
                      {"d2", b.sample.d2},
                      {"d", b.sample.distance2()},
                      {"d_mentor", b.d_mentor},
                      {"d_resume", b.d_resume},
                      {"band", toString(b.band)},
                      {"visible", b.visible},
                      {"activity", b.activity}});
  }
  j["belief"] = belief;
  json devs = json::array();
  for (const auto& d : run.deviation_records) {
    json pts = json::array();
    for (std::size_t i = 0; i < d.plan.points_M.size(); ++i)
      pts.push_back({{"name", d.plan.names[i]}, {"p", vec(d.plan.points_M[i])}});
    json path = json::array();
    for (const Vec2& q : d.path_M) path.push_back(vec(q));
    devs.push_back({{"t", d.t_s},
                    {"meeting_point", vec(d.meet.p_M)},
                    {"meeting_t", d.meet.t_s},
                    {"intercept", d.meet.intercept},
                    {"intermediate_goal", vec(d.intermediate_goal_M)},
                    {"robot_region", toString(d.plan.robot_region)},
                    {"goal_region", toString(d.plan.goal_region)},
                    {"goal_side", d.plan.goal_side > 0 ? "left" : "right"},
                    {"rule", d.plan.rule},
                    {"points", pts},
                    {"final_heading", vec(d.final_heading)},
                    {"path", path},
                    {"reengaged_t", orNull(d.reengaged_t_s)}});
  }
  j["deviations"] = devs;
  json searches = json::array();
  for (const auto& [t, p] : run.searches) searches.push_back({{"t", t}, {"last_seen", vec(p)}});
  j["searches"] = searches;
  json phases = json::array();
  for (const auto& p : run.person_phases) {
    phases.push_back({{"t", p.t_s}, {"phase", p.name}, {"committed", p.committed}, {"target", vec(p.target_M)}});
  }
  j["person_phases"] = phases;
  json events = json::array();
  for (const auto& e : run.sim.events) events.push_back({{"t", e.t_s}, {"type", e.type}, {"reason", e.reason}});
  j["events"] = events;
  json route = json::array();
  for (const Vec2& q : run.route_M) route.push_back(vec(q));
  j["route"] = route;
  j["metrics"] = metricsJson(run.metrics);
  return j.dump(pretty ? 2 : -1);
}

std::string guideRunSvg(const GuideRun& run, const navigation::OccupancyGrid& map) {
  Vec2 lo = Vec2::Constant(1e18);
  Vec2 hi = Vec2::Constant(-1e18);
  const auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& s : run.sim.robot) grow(s.p_M);
  for (const auto& tr : run.sim.people)
    for (const auto& s : tr) grow(s.p_M);
  for (const Vec2& q : run.route_M) grow(q);
  lo -= Vec2::Constant(3.0);
  hi += Vec2::Constant(3.0);
  const double scale = 40.0;  // px per metre
  const double W = (hi.x() - lo.x()) * scale;
  const double Hh = (hi.y() - lo.y()) * scale;
  const auto X = [&](double x) { return (x - lo.x()) * scale; };
  const auto Y = [&](double y) { return (hi.y() - y) * scale; };
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << Hh << "\" viewBox=\"0 0 " << W
    << " " << Hh << "\">\n<title>manava guide: " << toString(run.kind) << ", person " << run.person << "</title>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g fill=\"#444\">\n";
  const navigation::Cell c0 = map.cellAt(lo);
  const navigation::Cell c1 = map.cellAt(hi);
  const double r = map.resolution();
  for (int y = std::max(0, c0.y); y <= std::min(map.height() - 1, c1.y); ++y) {
    int x = std::max(0, c0.x);
    const int xe = std::min(map.width() - 1, c1.x);
    while (x <= xe) {
      if (!map.blocked({x, y})) {
        ++x;
        continue;
      }
      const int xs = x;
      while (x <= xe && map.blocked({x, y})) ++x;
      const Vec2 a = map.centre({xs, y}) - Vec2::Constant(0.5 * r);
      o << "<rect x=\"" << X(a.x()) << "\" y=\"" << Y(a.y() + r) << "\" width=\"" << (x - xs) * r * scale
        << "\" height=\"" << r * scale << "\"/>\n";
    }
  }
  o << "</g>\n";
  const auto poly = [&](const std::vector<Vec2>& pts, const char* style) {
    if (pts.size() < 2) return;
    o << "<polyline fill=\"none\" " << style << " points=\"";
    for (const Vec2& q : pts) o << X(q.x()) << "," << Y(q.y()) << " ";
    o << "\"/>\n";
  };
  poly(run.route_M, "stroke=\"#9c9\" stroke-width=\"2\"");
  std::vector<Vec2> rp;
  std::vector<Vec2> hp;
  for (const auto& s : run.sim.robot) rp.push_back(s.p_M);
  if (!run.sim.people.empty()) {
    for (const auto& s : run.sim.people[0]) {
      if (s.active) hp.push_back(s.p_M);
    }
  }
  for (const auto& d : run.deviation_records) {
    poly(d.path_M, "stroke=\"#2a2\" stroke-width=\"3\" stroke-dasharray=\"6,3\"");
    o << "<circle cx=\"" << X(d.meet.p_M.x()) << "\" cy=\"" << Y(d.meet.p_M.y()) << "\" r=\"6\" fill=\"orange\"/>\n";
    o << "<rect x=\"" << X(d.intermediate_goal_M.x()) - 5 << "\" y=\"" << Y(d.intermediate_goal_M.y()) - 5
      << "\" width=\"10\" height=\"10\" fill=\"purple\"/>\n";
    for (std::size_t i = 0; i < d.plan.points_M.size(); ++i) {
      const Vec2& q = d.plan.points_M[i];
      o << "<circle cx=\"" << X(q.x()) << "\" cy=\"" << Y(q.y()) << "\" r=\"4\" fill=\"#2a2\"/><text x=\""
        << X(q.x()) + 5 << "\" y=\"" << Y(q.y()) - 5 << "\" font-size=\"11\">" << d.plan.names[i] << "</text>\n";
    }
  }
  poly(rp, "stroke=\"#1f5fbf\" stroke-width=\"2.5\"");
  poly(hp, "stroke=\"#d22\" stroke-width=\"2\" stroke-dasharray=\"4,3\"");
  for (const auto& s : run.states) {
    std::size_t k = 0;
    while (k + 1 < run.sim.robot.size() && run.sim.robot[k].t_s < s.t_s) ++k;
    if (run.sim.robot.empty()) break;
    const Vec2 q = run.sim.robot[k].p_M;
    o << "<text x=\"" << X(q.x()) + 4 << "\" y=\"" << Y(q.y()) + 14 << "\" font-size=\"11\" fill=\"#1f5fbf\">"
      << toString(s.state) << "</text>\n";
  }
  o << "<text x=\"8\" y=\"16\" font-size=\"13\">robot (blue), person (red dashed), route (light green), deviation "
       "(green dashed), meeting point (orange), P_IG (purple)</text>\n</svg>\n";
  return o.str();
}

GuideScenario syntheticHallScenario(const std::string& person) {
  GuideScenario s;
  s.map = navigation::loadRosMap(dataDir() / "guide" / "hall" / "map.yaml");
  s.from_M = Vec2(3.0, 4.5);
  s.to_M = Vec2(27.0, 4.5);
  s.person = person;
  return s;
}

std::optional<GuideScenario> realMapScenario(const std::filesystem::path& shared, const std::string& person) {
  const auto yaml = shared / "maps" / "laas" / "map.yaml";
  std::error_code ec;
  if (shared.empty() || !std::filesystem::exists(yaml, ec)) return std::nullopt;
  GuideScenario s;
  s.map = navigation::loadRosMap(yaml);
  s.from_M = Vec2(2.0, 1.0);
  s.to_M = Vec2(6.0, 16.0);
  s.person = person;
  return s;
}

std::vector<SuiteRow> runSuite(const GuideScenario& base, const std::vector<std::string>& behaviours,
                               const std::vector<std::uint64_t>& seeds, const GuideParams& params,
                               const navigation::RuleSet& rules, const ProgressFn& progress) {
  std::vector<SuiteRow> rows;
  const std::size_t total = behaviours.size() * seeds.size() * 3;
  for (const std::string& b : behaviours) {
    for (std::uint64_t seed : seeds) {
      for (ControllerKind k : {ControllerKind::kGuide, ControllerKind::kWaitAndMove, ControllerKind::kFollowPerson}) {
        GuideScenario sc = base;
        sc.person = b;
        sc.stochastic = true;
        const GuideRun r = runGuide(sc, k, seed, params, rules);
        rows.push_back({b, seed, k, r.metrics});
        if (progress) progress(static_cast<double>(rows.size()) / static_cast<double>(total), b);
      }
    }
  }
  return rows;
}

std::vector<SuiteSummary> summarize(const std::vector<SuiteRow>& rows) {
  std::vector<SuiteSummary> out;
  for (ControllerKind k : {ControllerKind::kGuide, ControllerKind::kWaitAndMove, ControllerKind::kFollowPerson}) {
    SuiteSummary s;
    s.kind = k;
    double t_sum = 0.0;
    int t_n = 0;
    double e_sum = 0.0;
    int e_n = 0;
    double r_sum = 0.0;
    int r_n = 0;
    for (const SuiteRow& row : rows) {
      if (row.kind != k) continue;
      const GuideMetrics& m = row.metrics;
      ++s.runs;
      s.unnecessary_deviations += std::max(0, m.unnecessary_deviations);
      s.deviations += m.deviations;
      s.waits += m.waits;
      s.leave_episodes += m.leave_episodes;
      s.reengaged += m.reengaged;
      if (m.time_to_reengage_s >= 0) {
        t_sum += m.time_to_reengage_s * m.reengaged;
        t_n += m.reengaged;
      }
      if (m.meeting_point_error_m >= 0) {
        e_sum += m.meeting_point_error_m;
        ++e_n;
      }
      const bool returns = row.behaviour != "leave_for_good";
      s.goal_with_person_possible += returns;
      s.goal_with_person += returns && m.goal_reached;
      if (m.goal_reached) {
        r_sum += m.time_ratio;
        ++r_n;
      }
      if (!returns) {
        ++s.leave_for_good_runs;
        s.broke_off_leave_for_good += m.broke_off;
      }
    }
    if (t_n) s.mean_time_to_reengage_s = t_sum / t_n;
    if (e_n) s.mean_meeting_point_error_m = e_sum / e_n;
    if (r_n) s.mean_time_ratio = r_sum / r_n;
    out.push_back(s);
  }
  return out;
}

std::string suiteJson(const std::vector<SuiteRow>& rows, const std::vector<SuiteSummary>& summary) {
  json j;
  json rs = json::array();
  for (const SuiteRow& r : rows) {
    rs.push_back({{"behaviour", r.behaviour},
                  {"seed", r.seed},
                  {"controller", toString(r.kind)},
                  {"metrics", metricsJson(r.metrics)}});
  }
  json ss = json::array();
  for (const SuiteSummary& s : summary) {
    ss.push_back({{"controller", toString(s.kind)},
                  {"runs", s.runs},
                  {"deviations", s.deviations},
                  {"unnecessary_deviations", s.unnecessary_deviations},
                  {"waits", s.waits},
                  {"leave_episodes", s.leave_episodes},
                  {"reengaged", s.reengaged},
                  {"mean_time_to_reengage_s", orNull(s.mean_time_to_reengage_s)},
                  {"mean_meeting_point_error_m", orNull(s.mean_meeting_point_error_m)},
                  {"goal_with_person", s.goal_with_person},
                  {"goal_with_person_possible", s.goal_with_person_possible},
                  {"mean_time_ratio", orNull(s.mean_time_ratio)},
                  {"leave_for_good_runs", s.leave_for_good_runs},
                  {"broke_off_leave_for_good", s.broke_off_leave_for_good}});
  }
  j["runs"] = rs;
  j["summary"] = ss;
  return j.dump(2);
}

std::string suiteMarkdown(const std::vector<SuiteSummary>& summary) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "| controller | runs | deviations | unnecessary | waits | re-engaged / leave episodes | time to re-engage (s) | "
       "meeting-point error (m) | goal with person | time / direct (reached) | break on leave_for_good |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto num = [&](double v) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    if (v < 0) {
      s << "n/a";
    } else {
      s << v;
    }
    return s.str();
  };
  for (const SuiteSummary& s : summary) {
    o << "| " << toString(s.kind) << " | " << s.runs << " | " << s.deviations << " | " << s.unnecessary_deviations
      << " | " << s.waits << " | " << s.reengaged << " / " << s.leave_episodes << " | "
      << num(s.mean_time_to_reengage_s) << " | " << num(s.mean_meeting_point_error_m) << " | " << s.goal_with_person
      << " / " << s.goal_with_person_possible << " | " << num(s.mean_time_ratio) << " | " << s.broke_off_leave_for_good
      << " / " << s.leave_for_good_runs << " |\n";
  }
  return o.str();
}

}  // namespace manava::guide
