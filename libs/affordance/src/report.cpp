// JSON of task candidates and object properties (docs/affordance.md "JSON").
#include "manava/affordance/report.h"

#include <cmath>
#include <cstdio>

namespace manava::affordance {

namespace {

nlohmann::json round3(const Vec3& v) {
  auto r = [](double x) { return std::round(x * 1e6) / 1e6; };
  return {r(v.x()), r(v.y()), r(v.z())};
}

nlohmann::json quat(const Mat3& R) {
  const Quat q(R);
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace

nlohmann::json taskJson(const TaskResult& r, const perspective::PerspectiveEngine& engine, std::size_t max_candidates) {
  const auto& scene = engine.scene();
  const auto& h = engine.hierarchy();
  using perspective::Ability;
  nlohmann::json j;
  j["task"] = r.task;
  j["performer"] = scene.agent(r.performer).name;
  j["target"] = scene.agent(r.target).name;
  j["object"] = r.object ? nlohmann::json(scene.entity(*r.object).name) : nlohmann::json(nullptr);
  j["status"] = std::string(toString(r.outcome.status));
  auto eff = [&](const AgentEfforts& e) {
    return nlohmann::json{{"see", h.name(Ability::kSee, e.see)}, {"reach", h.name(Ability::kReach, e.reach)}};
  };
  j["efforts"] = {{"performer", eff(r.performer_efforts)}, {"target", eff(r.target_efforts)}};
  j["count"] = r.candidates.size();
  auto& cs = j["candidates"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    if (max_candidates && i >= max_candidates) break;
    const auto& c = r.candidates[i];
    cs.push_back({{"xyz", round3(c.xyz)},
                  {"weight", std::round(c.weight * 1e6) / 1e6},
                  {"support", c.support ? nlohmann::json(scene.entity(*c.support).name) : nlohmann::json(nullptr)}});
  }
  auto& red = j["reduction"] = nlohmann::json::array();
  for (const auto& s : r.reduction) red.push_back({{"constraint", s.constraint}, {"cells", s.cells}});
  auto& f = j["failures"] = nlohmann::json::array();
  for (const auto& x : r.outcome.failures)
    f.push_back({{"stage", x.stage}, {"constraint", x.constraint}, {"message", x.message}});
  return j;
}

nlohmann::json propertiesJson(const ObjectProperties& p, const std::string& object) {
  nlohmann::json j;
  j["object"] = object;
  j["hand"] = p.hand;
  j["cache"] = p.cache;
  j["build_ms"] = p.build_ms;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(p.shape.hash));
  j["shape"] = {{"hash", hash},
                {"com", round3(p.shape.com)},
                {"bounds", {{"min", round3(p.shape.bounds.min)}, {"max", round3(p.shape.bounds.max)}}},
                {"longest_side", p.shape.longest_side}};
  auto& gs = j["grasps"] = nlohmann::json::array();
  for (const auto& g : p.grasps)
    gs.push_back({{"type", graspTypeName(g.type)},
                  {"xyz", round3(g.X_OG.translation())},
                  {"quat", quat(g.X_OG.linear())},
                  {"approach", round3(g.X_OG.linear().col(0))},
                  {"closing", round3(g.X_OG.linear().col(1))},
                  {"opening", g.opening},
                  {"depth", g.depth},
                  {"antipodality", g.antipodality},
                  {"com_distance", g.com_distance},
                  {"quality", g.quality}});
  auto& ps = j["placements"] = nlohmann::json::array();
  for (const auto& s : p.placements)
    ps.push_back({{"normal", round3(s.normal_O)},
                  {"stability", s.stability},
                  {"area", s.area},
                  {"xyz", round3(s.X_SO.translation())},
                  {"quat", quat(s.X_SO.linear())}});
  auto& y = j["yaws_deg"] = nlohmann::json::array();
  for (double a : p.yaws) y.push_back(std::round(a * 180.0 / kPi * 1e6) / 1e6);
  return j;
}

}  // namespace manava::affordance
