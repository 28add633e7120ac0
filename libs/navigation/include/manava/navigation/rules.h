// The rule set of the socially-aware planner as data (thesis §6.2.2–§6.2.3; spec ch06 §3, §15):
// S.1–S.4 social conventions, P.1–P.3 proximity regions, C.1–C.3 clearance, traffic side,
// group thresholds and the unwanted-behaviour weights W1..W10. Loaded from data/navigation/rules.yaml.
#pragma once

#include <array>
#include <filesystem>

#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/core/yaml_input.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Which side pedestrians keep to. Mirrors S.1, S.2 and S.3 (spec §3.1).
enum class TrafficSide { kRight, kLeft };

/// A region around a person in the person frame H (x along the heading, y to the left), metres:
/// a front semi-ellipse (semi-axes front × left/right) and a rear one (back × left/right).
/// Left and right may differ (group regions, spec §8).
struct RegionShape {
  double front_m = 1.0;
  double back_m = 1.0;
  double left_m = 1.0;
  double right_m = 1.0;
  /// True when p_H (person frame) lies inside or on the boundary. Inline: the crowd planner asks
  /// it millions of times per second.
  bool contains(const Vec2& p_H) const {
    const double a = p_H.x() >= 0.0 ? front_m : back_m;
    const double b = p_H.y() >= 0.0 ? left_m : right_m;
    if (a <= 0.0 || b <= 0.0) return false;
    const double u = p_H.x() / a;
    const double v = p_H.y() / b;
    return u * u + v * v <= 1.0;
  }
  RegionShape grown(double front, double back, double left, double right) const {
    return {front_m + front, back_m + back, left_m + left, right_m + right};
  }
  /// `side_m` sets left and right at once; left_m / right_m, read after it, override one side.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("front_m", p.front_m, params::positive());
    v("back_m", p.back_m, params::positive());
    v("side_m", p, params::alias([](const YamlValue& y, RegionShape& r, IssueCollector& issues) {
        params::detail::readAny(y, r.left_m, issues, params::positive());
        r.right_m = r.left_m;
      }));
    v("left_m", p.left_m, params::positive());
    v("right_m", p.right_m, params::positive());
  }
};

/// Hall zones used by P.1–P.3 and the metrics (spec §3.2; numbers from §15).
enum class Zone { kIntimate = 0, kPersonal = 1, kSocial = 2, kOutside = 3 };
const char* toString(Zone z);

/// Proximity regions (spec §3.2 table): intimate ≈ 0.45 m; personal 1.2 m in front (the minimum
/// social distance) and 0.7 m at the side (the comfortable lateral passing distance); social
/// 3.5 m in front (the maximum social distance). Rear and social-side sizes are GAPs → INTERP.
struct ProximityParams {
  RegionShape intimate{0.45, 0.45, 0.45, 0.45};
  RegionShape personal{1.2, 0.5, 0.7, 0.7};
  RegionShape social{3.5, 1.0, 1.5, 1.5};
  double side_span_deg = 100.0;  ///< "slightly beyond 90°": sectors beyond this angle from the heading are rear
  /// Half-angle of the front sector of Fig. 6.15 (an entry here weighs W3/W4, elsewhere W1/W2):
  /// the thesis draws front and side quadrants, so ±45° about the heading.
  double front_cone_deg = 45.0;
  /// Zone of p_H in the person frame; the innermost region containing it.
  Zone zoneOf(const Vec2& p_H) const;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("intimate", p.intimate);
    v("personal", p.personal);
    v("social", p.social);
    v("side_span_deg", p.side_span_deg, params::range(0, 180, true));
    v("front_cone_deg", p.front_cone_deg, params::range(0, 90, true));
  }
};

/// The robot's body and motion limits (spec §13 "Robot state"; speed range 0.5–1 m/s, §15).
struct RobotParams {
  double radius_m = 0.3;  ///< disc footprint
  double margin_m = 0.1;  ///< safety margin added to C-rule distances
  double nominal_speed_mps = 0.7;
  double max_speed_mps = 1.0;
  double max_accel_mps2 = 1.0;
  double max_turn_rate_rps = 2.0;
  double max_reverse_speed_mps = 0.3;  ///< backing off (the social robot's safety layer); 0 forbids reversing

  /// nominal <= max speed is checked by the rule-set reader (RuleSet::validate()).
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("radius_m", p.radius_m, params::positive());
    v("margin_m", p.margin_m, params::nonNegative());
    v("nominal_speed_mps", p.nominal_speed_mps, params::positive());
    v("max_speed_mps", p.max_speed_mps, params::positive());
    v("max_accel_mps2", p.max_accel_mps2, params::positive());
    v("max_turn_rate_rps", p.max_turn_rate_rps, params::positive());
    v("max_reverse_speed_mps", p.max_reverse_speed_mps, params::nonNegative());
  }
};

/// Group detection (spec §8; thresholds are GAPs, INTERP values).
struct GroupParams {
  double link_distance_m = 1.2;  ///< each member within personal space of another
  double max_speed_diff_mps = 0.3;
  double max_heading_diff_deg = 30.0;
  double moving_speed_mps = 0.2;  ///< slower counts as standing

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("link_distance_m", p.link_distance_m, params::positive());
    v("max_speed_diff_mps", p.max_speed_diff_mps, params::positive());
    v("max_heading_diff_deg", p.max_heading_diff_deg, params::range(0, 180, true));
    v("moving_speed_mps", p.moving_speed_mps, params::positive());
  }
};

/// How a close encounter is classified (social_cost.h): angle thresholds on the relative heading
/// |robot heading − person heading| in [0°, 180°].
struct EncounterParams {
  double pass_within_deg = 45.0;      ///< ≥ 180° − this (near opposite headings): head-on pass
  double overtake_within_deg = 45.0;  ///< ≤ this (near equal headings): overtaking; between: crossing

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("pass_within_deg", p.pass_within_deg, params::between(0, 90));
    v("overtake_within_deg", p.overtake_within_deg, params::between(0, 90));
  }
};

/// Enable flags for each rule, so scenarios can switch rules off one at a time.
struct RuleSwitches {
  bool s1 = true, s2 = true, s3 = true, s4 = true;
  bool p1 = true, p2 = true, p3 = true;
  bool c1 = true, c2 = true, c3 = true;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("S1", p.s1);
    v("S2", p.s2);
    v("S3", p.s3);
    v("S4", p.s4);
    v("P1", p.p1);
    v("P2", p.p2);
    v("P3", p.p3);
    v("C1", p.c1);
    v("C2", p.c2);
    v("C3", p.c3);
  }
};

/// Unwanted-behaviour weights of thesis Fig. 6.15 (spec §10.3), W1..W10 in declaration order
/// (rules.yaml may list them in that order or name them). I: entries into personal space,
/// II: surprise appearances, III: passes on the wrong side.
struct DiscomfortWeights {
  double entry_side_narrow = 1;         ///< W1
  double entry_side_open = 2;           ///< W2
  double entry_front_narrow = 4;        ///< W3
  double entry_front_open = 3;          ///< W4
  double surprise_moving = 3;           ///< W5: the person is walking
  double surprise_standing = 1;         ///< W6
  double wrong_side_behind_narrow = 4;  ///< W7: the robot overtakes, in a narrow passage
  double wrong_side_behind_open = 3;    ///< W8
  double wrong_side_front_narrow = 2;   ///< W9: head-on (or being overtaken)
  double wrong_side_front_open = 1;     ///< W10

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("entry_side_narrow", p.entry_side_narrow, params::nonNegative());
    v("entry_side_open", p.entry_side_open, params::nonNegative());
    v("entry_front_narrow", p.entry_front_narrow, params::nonNegative());
    v("entry_front_open", p.entry_front_open, params::nonNegative());
    v("surprise_moving", p.surprise_moving, params::nonNegative());
    v("surprise_standing", p.surprise_standing, params::nonNegative());
    v("wrong_side_behind_narrow", p.wrong_side_behind_narrow, params::nonNegative());
    v("wrong_side_behind_open", p.wrong_side_behind_open, params::nonNegative());
    v("wrong_side_front_narrow", p.wrong_side_front_narrow, params::nonNegative());
    v("wrong_side_front_open", p.wrong_side_front_open, params::nonNegative());
  }
  /// W1..W10 as a list of 10 in this order, or the mapping by name (rules.yaml `weights:`).
  static void readListOrNames(const YamlValue& v, DiscomfortWeights& w, IssueCollector& issues);
};
inline constexpr DiscomfortWeights kThesisWeights{};

/// Crowd mode (docs/navigation.md): when the social robot hands its people to the space–time
/// crowd planner, and what a step among people costs there, in seconds of travel time.
struct CrowdRules {
  bool enabled = true;
  int min_people = 4;   ///< visible people within radius_m that switch the crowd mode on
  int exit_people = 2;  ///< it switches off below this (hysteresis at the edge of a crowd)
  double radius_m = 4.0;
  double personal_front_cost_per_s = 4.5;  ///< in a person's personal space, in front of them (W3/W4 > W1/W2)
  double personal_side_cost_per_s = 3.0;   ///< … at their side or back
  double intimate_cost_per_s = 12.0;
  double wrong_side_cost = 2.0;        ///< a head-on pass or overtaking on the wrong side (III)
  double prediction_growth_mps = 0.3;  ///< regions grow by this per second of prediction (walkers turn)

  /// exit_people <= min_people is checked by the rule-set reader (RuleSet::validate()).
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("enabled", p.enabled);
    v("min_people", p.min_people, params::atLeast(1));
    v("exit_people", p.exit_people, params::atLeast(0));
    v("radius_m", p.radius_m, params::positive());
    v("personal_front_cost_per_s", p.personal_front_cost_per_s, params::nonNegative());
    v("personal_side_cost_per_s", p.personal_side_cost_per_s, params::nonNegative());
    v("intimate_cost_per_s", p.intimate_cost_per_s, params::nonNegative());
    v("wrong_side_cost", p.wrong_side_cost, params::nonNegative());
    v("prediction_growth_mps", p.prediction_growth_mps, params::nonNegative());
  }
};

/// All rules and their parameters. The C-rule distances derive from the robot size only
/// (spec §3.3 INTERP): d2 = r + m, d1 = d3 = 2 (r + m).
struct RuleSet {
  TrafficSide traffic = TrafficSide::kRight;
  RuleSwitches enabled;
  RobotParams robot;
  ProximityParams proximity;
  GroupParams groups;
  StructureParams structure;
  double s1_fraction = 0.75;  ///< S.1 target along the IBL from its left end: middle of the right half (spec §9.2)
  double s4_clearance_m =
      1.2;  ///< S.4: distance kept from an occluding corner (personal-space front, spec §9.2 INTERP)
  double pass_margin_m = 0.15;   ///< extra lateral room beyond personal space + robot radius when passing
  double trigger_range_m = 8.0;  ///< humans farther than this are not reasoned about (spec §6 GAP → INTERP 5–8 m)
  double prediction_horizon_s = 10.0;  ///< linear prediction horizon
  int max_static_iterations = 6;       ///< cap of the IBL fixed point (the thesis converged in 2–3)
  int max_dynamic_iterations = 6;      ///< cap of Algorithm .3 rounds
  DiscomfortWeights weights = kThesisWeights;
  CrowdRules crowd;
  EncounterParams encounter;  ///< head-on / overtaking / crossing thresholds of the metrics and the cost model

  double d1() const { return 2.0 * (robot.radius_m + robot.margin_m); }
  double d2() const { return robot.radius_m + robot.margin_m; }
  double d3() const { return 2.0 * (robot.radius_m + robot.margin_m); }
  /// +1 for right-hand traffic, -1 for left: the side sign used to mirror S.1–S.3.
  double sideSign() const { return traffic == TrafficSide::kRight ? 1.0 : -1.0; }
  /// Lateral distance (person centre to robot centre) the planner keeps when passing.
  double passingOffset() const { return proximity.personal.left_m + robot.radius_m + pass_margin_m; }

  /// rules.yaml: one field list for the reader, the JSON echo and the range checks.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("traffic_side", p.traffic,
      params::names<TrafficSide>({{"right", TrafficSide::kRight}, {"left", TrafficSide::kLeft}}));
    v("rules", p.enabled);
    v("robot", p.robot);
    v("proximity", p.proximity);
    v("groups", p.groups);
    v("structure", p.structure);
    v("s1_fraction", p.s1_fraction, params::between(0.5, 1.0));
    v("s4_clearance_m", p.s4_clearance_m, params::positive());
    v("pass_margin_m", p.pass_margin_m, params::nonNegative());
    v("trigger_range_m", p.trigger_range_m, params::positive());
    v("prediction_horizon_s", p.prediction_horizon_s, params::positive());
    v("max_static_iterations", p.max_static_iterations, params::atLeast(1));
    v("max_dynamic_iterations", p.max_dynamic_iterations, params::atLeast(1));
    v("weights", p.weights, params::custom(&DiscomfortWeights::readListOrNames));
    v("crowd", p.crowd);
    v("encounter", p.encounter);
  }
  /// params::validate plus the relations between fields (nominal <= max speed, crowd hysteresis).
  std::vector<std::string> validate() const;
};

/// Reads a rule set; every key is optional (defaults above) but unknown keys are errors.
/// @throws InputError with file, line and key for bad values (every one of them).
RuleSet ruleSetFromYaml(const YamlValue& doc);
RuleSet loadRuleSet(const std::filesystem::path& path);
/// The bundled data/navigation/rules.yaml, or the built-in defaults when it is absent.
RuleSet defaultRuleSet();

}  // namespace manava::navigation
