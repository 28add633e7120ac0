// Accuracy against the exact reference, and the seeded random scenes it runs on.
#include "manava/perspective/accuracy.h"

#include <fmt/format.h>

#include <algorithm>

#include "manava/core/deadline.h"
#include "manava/core/random.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::perspective {

namespace {

/// Cells whose centre lies within r of any of `points`.
Bitset near(const WorkspaceGrid& g, const std::vector<Vec3>& points, double r) {
  Bitset b(g.cellCount());
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const Vec3 p = g.center(c);
    for (const Vec3& q : points)
      if ((p - q).squaredNorm() <= r * r) {
        b.set(c);
        break;
      }
  }
  return b;
}

struct Agreement {
  double agree = 1.0, iou = 1.0;
};
Agreement compare(const Bitset& a, const Bitset& b, const Bitset& within) {
  Bitset diff = a | b;
  diff.subtract(a & b);
  diff &= within;
  Bitset both = a & b, any = a | b;
  both &= within;
  any &= within;
  const double n = static_cast<double>(within.count());
  return {n > 0 ? 1.0 - static_cast<double>(diff.count()) / n : 1.0,
          any.count() > 0 ? static_cast<double>(both.count()) / static_cast<double>(any.count()) : 1.0};
}

}  // namespace

nlohmann::json perspectiveAccuracy(const world::Scene& scene, const PerspectiveParams& params, double radius) {
  PerspectiveEngine fast(scene, params), ref(scene, params);
  Stopwatch sw_fast;
  fast.computeAll();
  const double fast_ms = sw_fast.elapsedMs();
  Stopwatch sw_ref;
  ref.computeAll({.naive = true});
  const double ref_ms = sw_ref.elapsedMs();
  nlohmann::json j;
  j["scene"] = scene.name;
  j["cells"] = fast.grid().cellCount();
  j["agents"] = nlohmann::json::array();
  int verdict_mm = 0, least_mm = 0;
  double min_agree = 1.0, min_iou = 1.0;
  for (std::size_t i = 0; i < fast.agents().size(); ++i) {
    const AgentPerspective& x = fast.agents()[i];
    const AgentPerspective& y = ref.agents()[i];
    const AgentId a = x.agent;
    nlohmann::json ja;
    ja["id"] = scene.agent(a).name;
    int see_v = 0, reach_v = 0, see_l = 0, reach_l = 0, see_n = 0, reach_n = 0;
    for (std::size_t k = 0; k < x.see.size(); ++k)
      for (std::size_t e = 0; e < x.see[k].objects.size(); ++e) {
        ++see_n;
        const ObjectSee &p = x.see[k].objects[e], &q = y.see[k].objects[e];
        if (p.status != q.status || p.occluders != q.occluders) ++see_v;
      }
    for (std::size_t k = 0; k < x.reach.size(); ++k)
      for (std::size_t h = 0; h < x.reach[k].objects.size(); ++h)
        for (std::size_t e = 0; e < x.reach[k].objects[h].size(); ++e) {
          ++reach_n;
          const ObjectReach &p = x.reach[k].objects[h][e], &q = y.reach[k].objects[h][e];
          if (p.status != q.status || p.obstructors != q.obstructors) ++reach_v;
        }
    for (std::size_t e = 0; e < x.least.size(); ++e)
      for (int ab = 0; ab < 2; ++ab) {
        const LeastEffort &p = x.least[e][static_cast<std::size_t>(ab)], &q = y.least[e][static_cast<std::size_t>(ab)];
        const bool same = p.effort == q.effort && p.state == q.state && p.hands == q.hands && p.blockers == q.blockers;
        if (!same) ++(ab == 0 ? see_l : reach_l);
      }
    // Cells near the current eye / shoulders (the first see / reach state is the current posture).
    std::vector<Vec3> eye, shoulders;
    if (!x.see_states.empty()) eye.push_back(x.states[static_cast<std::size_t>(x.see_states[0])].X_WE.translation());
    if (!x.reach_states.empty()) shoulders = x.states[static_cast<std::size_t>(x.reach_states[0])].p_WS_steps.front();
    const Bitset near_eye = near(fast.grid(), eye, radius), near_sh = near(fast.grid(), shoulders, radius);
    for (Ability ab : {Ability::kSee, Ability::kReach}) {
      nlohmann::json jb;
      jb["verdicts"] = ab == Ability::kSee ? see_n : reach_n;
      jb["verdict_mismatches"] = ab == Ability::kSee ? see_v : reach_v;
      jb["least_mismatches"] = ab == Ability::kSee ? see_l : reach_l;
      const Bitset& within = ab == Ability::kSee ? near_eye : near_sh;
      jb["map_cells"] = within.count();
      for (int L = 0; L < kMapLevels; ++L) {
        const Agreement g = compare(fast.map(a, ab, Effort(L)), ref.map(a, ab, Effort(L)), within);
        jb["map_agreement"].push_back(g.agree);
        jb["map_iou"].push_back(g.iou);
        if (within.count() > 0) {
          min_agree = std::min(min_agree, g.agree);
          min_iou = std::min(min_iou, g.iou);
        }
      }
      ja[abilityName(ab)] = jb;
    }
    verdict_mm += see_v + reach_v;
    least_mm += see_l + reach_l;
    j["agents"].push_back(ja);
  }
  j["verdict_mismatches"] = verdict_mm;
  j["least_mismatches"] = least_mm;
  j["min_map_agreement"] = min_agree;
  j["min_map_iou"] = min_iou;
  j["fast_ms"] = fast_ms;
  j["reference_ms"] = ref_ms;
  return j;
}

std::string randomPerspectiveScene(std::uint64_t seed, double cell) {
  Rng rng(seed);
  std::string s = fmt::format(
      "name: random-{}\nworkspace: {{min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: {}}}\nobjects:\n", seed, cell);
  const double tw = rng.uniform(0.8, 1.4), td = rng.uniform(0.6, 1.0), th = rng.uniform(0.65, 0.8);
  s += fmt::format(
      "  - {{id: table, type: furniture, shape: {{box: [{:.3f}, {:.3f}, {:.3f}]}}, pose: {{xyz: [0, 0, "
      "{:.4f}]}}}}\n",
      tw, td, th, 0.5 * th);
  int n = 0;
  const auto onTable = [&](double sx, double sy, double sz, double x, double y, double z0) {
    s += fmt::format(
        "  - {{id: o{}, type: object, shape: {{box: [{:.3f}, {:.3f}, {:.3f}]}}, pose: {{xyz: [{:.3f}, "
        "{:.3f}, {:.4f}], rpy: [0, 0, {:.1f}]}}}}\n",
        n++, sx, sy, sz, x, y, z0 + 0.5 * sz, rng.uniform(-45, 45));
  };
  const int objects = rng.uniformInt(2, 5);
  for (int i = 0; i < objects; ++i) {
    const double sx = rng.uniform(0.03, 0.3), sy = rng.uniform(0.03, 0.3), sz = rng.uniform(0.02, 0.3);
    const double x = rng.uniform(-0.5, 0.5) * tw, y = rng.uniform(-0.5, 0.5) * td;
    onTable(sx, sy, sz, x, y, th);
    const int extra = rng.uniformInt(0, 2);
    if (extra == 1) {  // something inside it (enclosed)
      s += fmt::format(
          "  - {{id: o{}, type: object, shape: {{sphere: {{radius: {:.3f}}}}}, pose: {{xyz: [{:.3f}, "
          "{:.3f}, {:.4f}]}}}}\n",
          n++, 0.25 * std::min({sx, sy, sz}), x, y, th + 0.5 * sz);
    } else if (extra == 2) {  // something standing on it (touching)
      const double h2 = rng.uniform(0.02, 0.15);
      s += fmt::format(
          "  - {{id: o{}, type: object, shape: {{cylinder: {{radius: {:.3f}, height: {:.3f}}}}}, pose: "
          "{{xyz: [{:.3f}, {:.3f}, {:.4f}]}}}}\n",
          n++, 0.4 * std::min(sx, sy), h2, x, y, th + sz + 0.5 * h2);
    }
  }
  s += "agents:\n";
  const int agents = rng.uniformInt(1, 3);
  const double seats[3][3] = {{0.5 * tw + 0.35, 0.0, 180}, {0.0, 0.5 * td + 0.35, -90}, {-0.5 * tw - 0.5, 0.0, 0}};
  for (int i = 0; i < agents; ++i) {
    const double dx = rng.uniform(-0.1, 0.1), dy = rng.uniform(-0.1, 0.1);
    if (i == 2 && rng.uniform(0, 1) < 0.6) {
      s += fmt::format(
          "  - {{id: pr2, type: robot, model: pr2, posture: rest, pose: {{xyz: [{:.3f}, {:.3f}, 0], rpy: [0, 0, "
          "{}]}}}}\n",
          seats[i][0] - 0.1, seats[i][1] + dy, seats[i][2]);
      continue;
    }
    const bool standing = rng.uniform(0, 1) < 0.3;
    s += fmt::format(
        "  - {{id: human{}, type: human, posture: {}, height: {:.2f}, pose: {{xyz: [{:.3f}, {:.3f}, 0], "
        "rpy: [0, 0, {:.1f}]}}}}\n",
        i, standing ? "standing" : "sitting", rng.uniform(1.5, 1.9), seats[i][0] + dx + (standing ? 0.1 : 0),
        seats[i][1] + dy, seats[i][2] + rng.uniform(-15, 15));
  }
  return s;
}

}  // namespace manava::perspective
