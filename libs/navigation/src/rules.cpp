#include "manava/navigation/rules.h"

#include <cmath>
#include <utility>

#include "manava/core/file_io.h"

namespace manava::navigation {

const char* toString(Zone z) {
  switch (z) {
    case Zone::kIntimate: return "intimate";
    case Zone::kPersonal: return "personal";
    case Zone::kSocial: return "social";
    case Zone::kOutside: return "outside";
  }
  return "?";
}

Zone ProximityParams::zoneOf(const Vec2& p) const {
  if (intimate.contains(p)) return Zone::kIntimate;
  if (personal.contains(p)) return Zone::kPersonal;
  if (social.contains(p)) return Zone::kSocial;
  return Zone::kOutside;
}

namespace {

RegionShape readRegion(const YamlValue& v, RegionShape r) {
  v.allowOnly({"front_m", "back_m", "left_m", "right_m", "side_m"});
  if (auto x = v.find("front_m")) r.front_m = x->asPositive();
  if (auto x = v.find("back_m")) r.back_m = x->asPositive();
  if (auto x = v.find("side_m")) r.left_m = r.right_m = x->asPositive();
  if (auto x = v.find("left_m")) r.left_m = x->asPositive();
  if (auto x = v.find("right_m")) r.right_m = x->asPositive();
  return r;
}

void readDouble(const YamlValue& v, std::string_view key, double& out, bool positive = true) {
  if (auto x = v.find(key)) out = positive ? x->asPositive() : x->asNonNegative();
}

void readCrowd(const YamlValue& v, CrowdRules& c) {
  v.allowOnly({"enabled", "min_people", "exit_people", "radius_m", "personal_front_cost_per_s",
               "personal_side_cost_per_s", "intimate_cost_per_s", "wrong_side_cost", "prediction_growth_mps"});
  if (auto x = v.find("enabled")) c.enabled = x->asBool();
  if (auto x = v.find("min_people")) c.min_people = x->asInt();
  if (auto x = v.find("exit_people")) c.exit_people = x->asInt();
  if (c.min_people < 1) v.at("min_people").fail("an integer >= 1", v.at("min_people").describe());
  if (c.exit_people < 0 || c.exit_people > c.min_people) {
    const YamlValue& at = v.find("exit_people") ? v.at("exit_people") : v;
    at.fail("an integer in [0, min_people]", std::to_string(c.exit_people));
  }
  readDouble(v, "radius_m", c.radius_m);
  readDouble(v, "personal_front_cost_per_s", c.personal_front_cost_per_s, false);
  readDouble(v, "personal_side_cost_per_s", c.personal_side_cost_per_s, false);
  readDouble(v, "intimate_cost_per_s", c.intimate_cost_per_s, false);
  readDouble(v, "wrong_side_cost", c.wrong_side_cost, false);
  readDouble(v, "prediction_growth_mps", c.prediction_growth_mps, false);
}

/// W1..W10 as a list in Fig. 6.15's order, or by name (any subset; the rest keep their defaults).
void readWeights(const YamlValue& v, DiscomfortWeights& w) {
  const std::pair<const char*, double*> named[] = {{"entry_side_narrow", &w.entry_side_narrow},
                                                   {"entry_side_open", &w.entry_side_open},
                                                   {"entry_front_narrow", &w.entry_front_narrow},
                                                   {"entry_front_open", &w.entry_front_open},
                                                   {"surprise_moving", &w.surprise_moving},
                                                   {"surprise_standing", &w.surprise_standing},
                                                   {"wrong_side_behind_narrow", &w.wrong_side_behind_narrow},
                                                   {"wrong_side_behind_open", &w.wrong_side_behind_open},
                                                   {"wrong_side_front_narrow", &w.wrong_side_front_narrow},
                                                   {"wrong_side_front_open", &w.wrong_side_front_open}};
  if (v.isSequence()) {
    const auto list = v.asNumbers(10);
    for (std::size_t i = 0; i < 10; ++i) {
      if (list[i] < 0.0) v.fail("10 weights >= 0 (W1..W10)", v.describe());
      *named[i].second = list[i];
    }
    return;
  }
  v.allowOnly({"entry_side_narrow", "entry_side_open", "entry_front_narrow", "entry_front_open", "surprise_moving",
               "surprise_standing", "wrong_side_behind_narrow", "wrong_side_behind_open", "wrong_side_front_narrow",
               "wrong_side_front_open"});
  for (const auto& [k, p] : named) readDouble(v, k, *p, false);
}

}  // namespace

RuleSet ruleSetFromYaml(const YamlValue& doc) {
  RuleSet r;
  doc.allowOnly({"traffic_side", "rules", "robot", "proximity", "groups", "structure", "s1_fraction", "s4_clearance_m",
                 "pass_margin_m", "trigger_range_m", "prediction_horizon_s", "max_static_iterations",
                 "max_dynamic_iterations", "weights", "crowd"});
  if (auto v = doc.find("traffic_side"))
    r.traffic = v->asEnum({"right", "left"}) == "right" ? TrafficSide::kRight : TrafficSide::kLeft;
  if (auto v = doc.find("rules")) {
    v->allowOnly({"S1", "S2", "S3", "S4", "P1", "P2", "P3", "C1", "C2", "C3"});
    auto flag = [&](const char* k, bool& b) {
      if (auto x = v->find(k)) b = x->asBool();
    };
    flag("S1", r.enabled.s1);
    flag("S2", r.enabled.s2);
    flag("S3", r.enabled.s3);
    flag("S4", r.enabled.s4);
    flag("P1", r.enabled.p1);
    flag("P2", r.enabled.p2);
    flag("P3", r.enabled.p3);
    flag("C1", r.enabled.c1);
    flag("C2", r.enabled.c2);
    flag("C3", r.enabled.c3);
  }
  if (auto v = doc.find("robot")) {
    v->allowOnly({"radius_m", "margin_m", "nominal_speed_mps", "max_speed_mps", "max_accel_mps2", "max_turn_rate_rps",
                  "max_reverse_speed_mps"});
    readDouble(*v, "radius_m", r.robot.radius_m);
    readDouble(*v, "margin_m", r.robot.margin_m, false);
    readDouble(*v, "nominal_speed_mps", r.robot.nominal_speed_mps);
    readDouble(*v, "max_speed_mps", r.robot.max_speed_mps);
    readDouble(*v, "max_accel_mps2", r.robot.max_accel_mps2);
    readDouble(*v, "max_turn_rate_rps", r.robot.max_turn_rate_rps);
    readDouble(*v, "max_reverse_speed_mps", r.robot.max_reverse_speed_mps, false);
    if (r.robot.nominal_speed_mps > r.robot.max_speed_mps)
      v->at("nominal_speed_mps").fail("a speed <= max_speed_mps", v->at("nominal_speed_mps").describe());
  }
  if (auto v = doc.find("proximity")) {
    v->allowOnly({"intimate", "personal", "social", "side_span_deg", "front_cone_deg"});
    if (auto x = v->find("intimate")) r.proximity.intimate = readRegion(*x, r.proximity.intimate);
    if (auto x = v->find("personal")) r.proximity.personal = readRegion(*x, r.proximity.personal);
    if (auto x = v->find("social")) r.proximity.social = readRegion(*x, r.proximity.social);
    readDouble(*v, "side_span_deg", r.proximity.side_span_deg);
    if (auto x = v->find("front_cone_deg")) {
      r.proximity.front_cone_deg = x->asDouble();
      if (!(r.proximity.front_cone_deg > 0.0 && r.proximity.front_cone_deg <= 90.0))
        x->fail("an angle in (0, 90] degrees", x->describe());
    }
  }
  if (auto v = doc.find("groups")) {
    v->allowOnly({"link_distance_m", "max_speed_diff_mps", "max_heading_diff_deg", "moving_speed_mps"});
    readDouble(*v, "link_distance_m", r.groups.link_distance_m);
    readDouble(*v, "max_speed_diff_mps", r.groups.max_speed_diff_mps);
    readDouble(*v, "max_heading_diff_deg", r.groups.max_heading_diff_deg);
    readDouble(*v, "moving_speed_mps", r.groups.moving_speed_mps);
  }
  if (auto v = doc.find("structure")) {
    v->allowOnly({"ic_angle_tolerance_deg", "voronoi_min_angle_deg", "ibl_spacing_m", "narrow_width_m",
                  "corridor_min_length_m", "corridor_parallel_deg", "door_probe_m", "corner_window_m"});
    auto& s = r.structure;
    readDouble(*v, "ic_angle_tolerance_deg", s.ic_angle_tolerance_deg);
    readDouble(*v, "voronoi_min_angle_deg", s.voronoi_min_angle_deg);
    readDouble(*v, "ibl_spacing_m", s.ibl_spacing_m);
    readDouble(*v, "narrow_width_m", s.narrow_width_m);
    readDouble(*v, "corridor_min_length_m", s.corridor_min_length_m);
    readDouble(*v, "corridor_parallel_deg", s.corridor_parallel_deg);
    readDouble(*v, "door_probe_m", s.door_probe_m);
    readDouble(*v, "corner_window_m", s.corner_window_m);
  }
  if (auto v = doc.find("s1_fraction")) {
    r.s1_fraction = v->asDouble();
    if (r.s1_fraction < 0.5 || r.s1_fraction > 1.0)
      v->fail("a fraction in [0.5, 1] of the IBL from its left end", v->describe());
  }
  readDouble(doc, "s4_clearance_m", r.s4_clearance_m);
  readDouble(doc, "pass_margin_m", r.pass_margin_m, false);
  readDouble(doc, "trigger_range_m", r.trigger_range_m);
  readDouble(doc, "prediction_horizon_s", r.prediction_horizon_s);
  if (auto v = doc.find("max_static_iterations")) r.max_static_iterations = std::max(1, v->asInt());
  if (auto v = doc.find("max_dynamic_iterations")) r.max_dynamic_iterations = std::max(1, v->asInt());
  if (auto v = doc.find("weights")) readWeights(*v, r.weights);
  if (auto v = doc.find("crowd")) readCrowd(*v, r.crowd);
  return r;
}

RuleSet loadRuleSet(const std::filesystem::path& path) { return ruleSetFromYaml(loadYamlFile(path)); }

RuleSet defaultRuleSet() {
  const auto p = dataDir() / "navigation" / "rules.yaml";
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return loadRuleSet(p);
  return RuleSet{};
}

}  // namespace manava::navigation
