// The one social cost model (thesis Fig. 6.15; spec ch06 §10.3 I–III): what the robot's
// position relative to a person means — which proxemic region it is in, whether it is in front
// of them, whether it just passed them and on which side, what kind of encounter that was — and
// what each unwanted event weighs. The crowd planner (step costs), the safety filter (rollout
// costs) and the metrics (the score) all ask it, so a change of the rule changes all three.
//
// Positions are in the person frame H (x along the person's heading, y to their left), as
// PersonState::toLocal gives them.
#pragma once

#include <cmath>

#include "manava/core/math.h"
#include "manava/navigation/rules.h"

namespace manava::navigation {

class OccupancyGrid;

/// How a close encounter is classified at its passing moment (spec anchors "Passing-side
/// correctness": only passing and overtaking events have a side convention).
enum class EncounterKind { kHeadOnPass, kOvertaking, kCrossing };

// EncounterParams (the angle thresholds) are in rules.h: rules.yaml `encounter:`.

/// Classifies by relative heading; both boundaries are inclusive (exactly 45° off is a pass /
/// an overtaking with the defaults).
EncounterKind classifyEncounter(double robot_heading_rad, double person_heading_rad, const EncounterParams& p = {});

/// A pass judged at the sample where the robot's longitudinal coordinate changed sign.
struct PassJudgement {
  EncounterKind kind = EncounterKind::kCrossing;
  bool robot_behind = false;  ///< the robot came from behind the person (it overtakes them)
  double ideal_side = 1.0;    ///< +1: the person's left, −1: their right
  double actual_side = 1.0;   ///< where the robot is at the pass (the centre line counts as left)
  bool hasConvention() const { return kind != EncounterKind::kCrossing; }
  /// A head-on pass or an overtaking on the side against the traffic convention (III).
  bool wrongSide() const { return hasConvention() && actual_side != ideal_side; }
};

class SocialCostModel {
 public:
  /// The encounter thresholds of the rule set (rules.yaml `encounter:`).
  explicit SocialCostModel(const RuleSet& rules) : SocialCostModel(rules, rules.encounter) {}
  SocialCostModel(const RuleSet& rules, EncounterParams encounter)
      : rules_(rules),
        encounter_(encounter),
        front_cos_(std::cos(deg2rad(rules.proximity.front_cone_deg))),
        fov_rad_(deg2rad(rules.proximity.side_span_deg)) {}

  const RuleSet& rules() const { return rules_; }
  const ProximityParams& regions() const { return rules_.proximity; }
  const DiscomfortWeights& weights() const { return rules_.weights; }
  const EncounterParams& encounter() const { return encounter_; }

  // --- Regions -------------------------------------------------------------------------------
  Zone zone(const Vec2& q_H) const { return rules_.proximity.zoneOf(q_H); }
  /// Inside the intimate or the personal region: where an entry is a type I event.
  bool inPersonalSpace(const Vec2& q_H) const {
    return rules_.proximity.intimate.contains(q_H) || rules_.proximity.personal.contains(q_H);
  }
  /// The front cone: strictly ahead of the person and within front_cone_deg of their heading,
  /// the boundary included (the 1e-12 absorbs the rounding of cos and norm, so a point exactly
  /// on the 45° ray is in front whichever consumer asks). The person's own centre is not.
  bool inFront(const Vec2& q_H) const { return q_H.x() > 0.0 && q_H.x() >= (front_cos_ - 1e-12) * q_H.norm(); }
  /// Within the person's field of view (side_span_deg either side of the heading).
  bool inFieldOfView(const Vec2& q_H) const { return std::abs(std::atan2(q_H.y(), q_H.x())) <= fov_rad_; }

  // --- Passes ----------------------------------------------------------------------------------
  /// The robot passed the person between two samples: its longitudinal coordinate changed sign
  /// with either sample inside `social` (the social region, or a grown one for predictions).
  static bool passed(const Vec2& q_prev_H, const Vec2& q_H, const RegionShape& social) {
    return (q_prev_H.x() > 0.0) != (q_H.x() > 0.0) && (social.contains(q_H) || social.contains(q_prev_H));
  }
  bool passed(const Vec2& q_prev_H, const Vec2& q_H) const { return passed(q_prev_H, q_H, rules_.proximity.social); }
  /// Encounter class and sides of a pass. Ideal side: the person's left in right-hand traffic for
  /// a head-on pass (S.2) and for the robot overtaking (S.3); when the person overtakes the
  /// robot, the overtaker keeps to the left of the one overtaken, so the robot belongs on the
  /// person's right. Mirrored for left-hand traffic.
  PassJudgement judgePass(const Vec2& q_prev_H, const Vec2& q_H, double robot_heading_rad,
                          double person_heading_rad) const {
    PassJudgement j;
    j.kind = classifyEncounter(robot_heading_rad, person_heading_rad, encounter_);
    j.robot_behind = q_prev_H.x() < 0.0;
    const bool overtaken = !j.robot_behind && j.kind == EncounterKind::kOvertaking;
    j.ideal_side = overtaken ? -rules_.sideSign() : rules_.sideSign();
    j.actual_side = q_H.y() >= 0.0 ? 1.0 : -1.0;
    return j;
  }
  /// The C-rules first (metrics): when the ideal side lacked d1 of room beside the person, the
  /// other side is the right one. Probes the map from the person's centre sideways.
  void applyRoomRule(PassJudgement& j, const OccupancyGrid& map, const Vec2& person_M, double person_heading_rad,
                     double person_radius_m) const;

  // --- Weights (thesis Fig. 6.15) ---------------------------------------------------------------
  /// I: an entry into personal space, by where it happened.
  double entryWeight(bool front, bool narrow) const {
    const DiscomfortWeights& W = rules_.weights;
    return front ? (narrow ? W.entry_front_narrow : W.entry_front_open)
                 : (narrow ? W.entry_side_narrow : W.entry_side_open);
  }
  /// II: appearing inside someone's personal space from where they could not see the robot.
  double surpriseWeight(bool person_moving) const {
    return person_moving ? rules_.weights.surprise_moving : rules_.weights.surprise_standing;
  }
  /// III: a pass on the wrong side, by whether the robot came from behind.
  double wrongSideWeight(bool robot_behind, bool narrow) const {
    const DiscomfortWeights& W = rules_.weights;
    return robot_behind ? (narrow ? W.wrong_side_behind_narrow : W.wrong_side_behind_open)
                        : (narrow ? W.wrong_side_front_narrow : W.wrong_side_front_open);
  }

  // --- Rates of the space–time crowd search (RuleSet::crowd, seconds of travel per second) ------
  /// Cost per second of being at q_H: intimate region, else `personal` (possibly grown for the
  /// prediction's uncertainty), in front or at the side; 0 outside.
  double occupancyRate(const Vec2& q_H, const RegionShape& personal) const {
    const CrowdRules& C = rules_.crowd;
    if (rules_.proximity.intimate.contains(q_H)) return C.intimate_cost_per_s;
    if (!personal.contains(q_H)) return 0.0;
    return inFront(q_H) ? C.personal_front_cost_per_s : C.personal_side_cost_per_s;
  }
  /// Cost of one wrong-side pass in the crowd search (flat: the search has no narrow/open split).
  double crowdWrongSideCost() const { return rules_.crowd.wrong_side_cost; }

 private:
  RuleSet rules_;
  EncounterParams encounter_;
  double front_cos_;
  double fov_rad_;
};

}  // namespace manava::navigation
