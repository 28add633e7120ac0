#include "manava/navigation/social_cost.h"

#include "manava/navigation/grid_map.h"

namespace manava::navigation {

EncounterKind classifyEncounter(double robot_heading_rad, double person_heading_rad, const EncounterParams& p) {
  constexpr double kEps = 1e-9;  // inclusive boundaries despite rounding in deg2rad / wrapAngle
  const double rel = std::abs(wrapAngle(robot_heading_rad - person_heading_rad));
  if (rel <= deg2rad(p.overtake_within_deg) + kEps) return EncounterKind::kOvertaking;
  if (rel >= kPi - deg2rad(p.pass_within_deg) - kEps) return EncounterKind::kHeadOnPass;
  return EncounterKind::kCrossing;
}

namespace {

/// Free distance from p sideways (side +1: left of the heading) to the first blocked cell, up to 6 m.
double lateralRoom(const OccupancyGrid& g, const Vec2& p, double heading, double side) {
  const Vec2 n = side * Vec2(-std::sin(heading), std::cos(heading));
  for (double d = 0.0; d < 6.0; d += 0.5 * g.resolution()) {
    if (g.blocked(g.cellAt(p + d * n))) return d;
  }
  return 6.0;
}

}  // namespace

void SocialCostModel::applyRoomRule(PassJudgement& j, const OccupancyGrid& map, const Vec2& person_M,
                                    double person_heading_rad, double person_radius_m) const {
  if (!j.hasConvention()) return;
  if (lateralRoom(map, person_M, person_heading_rad, j.ideal_side) - person_radius_m < rules_.d1())
    j.ideal_side = -j.ideal_side;
}

}  // namespace manava::navigation
