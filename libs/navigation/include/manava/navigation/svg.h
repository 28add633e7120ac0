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
  double region_every_s = 4.0;  ///< draw people's regions every this many seconds
};

/// The whole picture as an SVG document (1 px per cell, y up as in the map).
std::string renderSvg(const OccupancyGrid& map, const Structure& s, const RuleSet& rules, const SimResult* run,
                      const std::vector<Vec2>& path_M, const SvgOptions& opt = {});

}  // namespace manava::navigation
