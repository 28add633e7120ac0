// SVG rendering of a map, its structure (Voronoi, IBLs by label), people with their personal and
// social regions, and the robot path (spec ch06 §13 "debug layers").
#pragma once

#include <string>
#include <vector>

#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

struct SvgOptions {
  bool voronoi = true;
  bool ibls = true;
  double region_every_s = 4.0;  ///< draw people's regions every this many seconds (when not at closest approach)
  /// Draw each person's personal/social regions once, where they were closest to the robot, and
  /// only for people who came within `region_range_m`; others get their track only.
  bool regions_at_closest_approach = true;
  double region_range_m = 5.0;
};

/// The whole picture as an SVG document (1 px per cell, y up as in the map): cells, Voronoi cells,
/// IBLs by label, people's tracks, bodies at their closest approach and regions, the robot's
/// trajectory (blue), its last planned path (green), start (green disc) and goal (red disc).
std::string renderSvg(const OccupancyGrid& map, const Structure& s, const RuleSet& rules, const SimResult* run,
                      const std::vector<Vec2>& path_M, const SvgOptions& opt = {});

}  // namespace manava::navigation
