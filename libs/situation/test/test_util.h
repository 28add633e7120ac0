// Helpers of the situation tests: scenes from text, fact lookups.
#pragma once

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "manava/situation/assessor.h"
#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR (generated)

namespace manava::situation::testing {

inline world::Scene sceneFromText(const std::string& yaml) {
  return world::parseScene(yaml, "test.yaml", MANAVA_DATA_DIR "/scenes");
}
inline world::Scene sceneFile(const std::string& name) {
  return world::loadScene(std::string(MANAVA_DATA_DIR "/scenes/") + name);
}

/// Robot facts of the given predicates as "isOn(a, b)" / "isIn(a, b)=lyingInside" strings.
inline std::set<std::string> factSet(const FactStore& s, std::set<std::string> predicates,
                                     const std::string& owner = kRobotOwner) {
  std::set<std::string> out;
  for (const auto& [k, f] : s.current()) {
    if (k.owner != owner || !predicates.count(k.predicate)) continue;
    out.insert(k.text() + (f.value == FactValue(true) ? "" : "=" + valueText(f.value)));
  }
  return out;
}

/// The value of a robot fact as text, "" when absent.
inline std::string valueOf(const FactStore& s, const std::string& subject, const std::string& predicate,
                           const std::string& target = "", const std::string& part = "") {
  const Fact* f = s.find(FactKey{kRobotOwner, subject, predicate, target, part});
  return f ? valueText(f->value) : "";
}

/// Slab test: does the ray p + s·d (s > 0) cross the box? An independent check of gaze and
/// pointing facts (the detectors use angular cones instead).
inline bool rayHitsBox(const Vec3& p, const Vec3& d, const Aabb& b) {
  double lo = 0, hi = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (p[k] < b.min[k] || p[k] > b.max[k]) return false;
      continue;
    }
    double t0 = (b.min[k] - p[k]) / d[k], t1 = (b.max[k] - p[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return lo <= hi;
}

/// Distance from point q to the ray p + s·d (s >= 0, d unit).
inline double rayDistance(const Vec3& p, const Vec3& d, const Vec3& q) {
  const double s = std::max(0.0, (q - p).dot(d));
  return (p + s * d - q).norm();
}

}  // namespace manava::situation::testing

namespace manava::situation::testing {

/// Runs a scenario's stream through an assessor; returns it (the scene lives in `scene`).
struct Replay {
  world::Scene scene;
  std::unique_ptr<SituationAssessor> sa;
  std::vector<world::WorldFrame> frames;
};
inline std::unique_ptr<Replay> replay(const std::string& scene_yaml, const std::string& stream, bool perspective,
                                      const SituationParams& params = defaultSituationParams()) {
  auto r = std::make_unique<Replay>();
  r->scene = sceneFromText(scene_yaml);
  r->frames = world::parseWorldStream(stream, "stream.jsonl");
  world::validateWorldStream(r->scene, r->frames, "stream.jsonl");
  r->sa = std::make_unique<SituationAssessor>(r->scene, params, AssessorOptions{perspective, false});
  r->sa->start(r->frames.front().t);
  for (const auto& f : r->frames) r->sa->step(f, "stream.jsonl");
  return r;
}

/// The robot's value changes of one fact key, in order: (t, value or "" when it stopped holding).
inline std::vector<std::pair<double, std::string>> timeline(const FactStore& s, const std::string& subject,
                                                            const std::string& predicate, const std::string& part = "",
                                                            const std::string& target = "*") {
  std::vector<std::pair<double, std::string>> out;
  for (const Change& c : s.changes()) {
    if (c.key.owner != kRobotOwner || c.key.subject != subject || c.key.predicate != predicate || c.key.part != part)
      continue;
    if (target != "*" && c.key.target != target) continue;
    std::string v = c.has_new ? valueText(c.new_value) : "";
    if (c.has_new && !c.key.target.empty()) v += "@" + c.key.target;
    if (!out.empty() && out.back().first == c.t && out.back().second.empty())
      out.back().second = v;  // close+open
    else
      out.emplace_back(c.t, v);
  }
  return out;
}

}  // namespace manava::situation::testing
