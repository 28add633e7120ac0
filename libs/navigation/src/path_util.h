// Private helpers of the social planner: polyline utilities, IBL crossing extraction and
// labelling (Alg. .2), the static rule application (SR_P, spec §9.2) and milestone assembly.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "manava/navigation/global_planner.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/rules.h"

namespace manava::navigation::detail {

/// Cumulative arc length at each vertex.
std::vector<double> cumulative(const std::vector<Vec2>& p);
/// Arc-length position of the point of `path` nearest to q (0 for an empty path).
double arcParam(const std::vector<Vec2>& path, const Vec2& q);
/// Inserts points so that no segment is longer than `step`.
std::vector<Vec2> densify(const std::vector<Vec2>& p, double step);
/// Removes points closer than `min_gap` to the previous kept one (first and last kept).
std::vector<Vec2> dedupe(const std::vector<Vec2>& p, double min_gap);
/// Chaikin corner cutting, `rounds` times (endpoints kept).
std::vector<Vec2> chaikin(const std::vector<Vec2>& p, int rounds);
/// Segment index and nearest point of the polyline to q.
std::pair<std::size_t, Vec2> projectOntoPolyline(const std::vector<Vec2>& p, const Vec2& q);
/// Smallest obstacle clearance along the polyline, sampled every `step`.
double minClearance(const OccupancyGrid& g, const Structure& s, const std::vector<Vec2>& p, double step);

/// Crossed IBLs along a dense path (samples at most one cell apart), first crossing of each IBL.
std::vector<Crossing> extractCrossings(const OccupancyGrid& g, const Structure& s, const std::vector<Vec2>& path);
/// Algorithm .2: narrow/door → NARROW; corridor runs → entry, exit, inner INACTIVE (one inner
/// crossing kept active every 2 m so curved corridors are not cut); the rest WIDE.
void labelCrossings(const Structure& s, const std::vector<Crossing>& cbp, std::map<int, CrossingLabel>& labels);
/// Labels for IBLs first crossed in later iterations (kept labels are never changed).
void labelNewCrossings(const Structure& s, const std::vector<Crossing>& cbp, std::map<int, CrossingLabel>& labels);
/// Marks the cells of an IBL in `blocked`.
void markIbl(const OccupancyGrid& g, const Ibl& ibl, std::vector<std::uint8_t>& blocked);
/// SR_P on one crossing: S.1 then C.2 / S.4 (spec §9.2). Returns true when the point moved.
bool applyStaticRules(const RuleSet& rules, const Ibl& ibl, Crossing& c, double resolution);
/// Fixed milestones + active crossing points in path order, plus SP corners between them
/// (string pulling at d2 where possible, else at the robot radius).
std::vector<Vec2> assembleMilestones(const GridSearch& search, const std::vector<Vec2>& sp,
                                     const std::vector<std::size_t>& fixed_index, const std::vector<Crossing>& cbp,
                                     const RuleSet& rules);

}  // namespace manava::navigation::detail
