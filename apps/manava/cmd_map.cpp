// `manava map info MAP.yaml [--clearance M] [--json]`: what a ROS map holds before planning on it:
// size, resolution, origin and bounds, free / occupied / unknown cells, its connected free regions,
// and far-apart start/goal pairs a robot of the given clearance can use (the coordinates users
// otherwise guess: (0, 0) of the LAAS map is inside a wall).
#include <algorithm>
#include <cstdio>
#include <deque>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_checks.h"
#include "cli_json.h"
#include "command.h"
#include "manava/core/error.h"
#include "manava/navigation/grid_map.h"

namespace manava::cli {
namespace {

using navigation::Cell;
using navigation::CellState;
using navigation::OccupancyGrid;

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

/// 8-connected components of the cells where `member` holds: a label per cell (-1 outside) and
/// the size of each component. 8-connected, as the planners' endpoint check counts regions.
struct Regions {
  std::vector<int> label;
  std::vector<int> size;
  int largest() const {
    return size.empty() ? -1 : static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  }
};

template <class Member>
Regions labelRegions(const OccupancyGrid& g, Member&& member) {
  Regions r;
  r.label.assign(g.size(), -1);
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(g.size()); ++start) {
    if (r.label[start] >= 0 || !member(start)) continue;
    const int id = static_cast<int>(r.size.size());
    r.size.push_back(0);
    r.label[start] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const Cell c = g.cellOf(stack.back());
      stack.pop_back();
      ++r.size[id];
      for (int k = 0; k < 8; ++k) {
        const Cell n{c.x + kDx[k], c.y + kDy[k]};
        if (!g.inside(n)) continue;
        const int ni = g.index(n);
        if (r.label[ni] >= 0 || !member(ni)) continue;
        r.label[ni] = id;
        stack.push_back(ni);
      }
    }
  }
  return r;
}

/// Per cell, the chessboard distance in cells to the nearest blocked cell or the map edge: a free
/// cell at distance d has a free square of 2d - 1 cells around it, so its clearance is at least
/// (d - 0.5) cells.
std::vector<int> clearanceCells(const OccupancyGrid& g) {
  std::vector<int> d(g.size(), -1);
  std::deque<int> queue;
  for (int i = 0; i < static_cast<int>(g.size()); ++i) {
    const Cell c = g.cellOf(i);
    const bool edge = c.x == 0 || c.y == 0 || c.x == g.width() - 1 || c.y == g.height() - 1;
    if (g.at(i) != CellState::kFree) {
      d[i] = 0;
      queue.push_back(i);
    } else if (edge) {
      d[i] = 1;
      queue.push_back(i);
    }
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const Cell c = g.cellOf(i);
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (!g.inside(n) || d[g.index(n)] >= 0) continue;
      d[g.index(n)] = d[i] + 1;
      queue.push_back(g.index(n));
    }
  }
  return d;
}

/// Steps (8-connected) from `from` to every cell where `member` holds; -1 where unreachable.
template <class Member>
std::vector<int> stepsFrom(const OccupancyGrid& g, int from, Member&& member) {
  std::vector<int> steps(g.size(), -1);
  std::deque<int> queue{from};
  steps[from] = 0;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const Cell c = g.cellOf(i);
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (!g.inside(n) || steps[g.index(n)] >= 0 || !member(g.index(n))) continue;
      steps[g.index(n)] = steps[i] + 1;
      queue.push_back(g.index(n));
    }
  }
  return steps;
}

int argmax(const std::vector<int>& v) { return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin()); }

nlohmann::json point(const OccupancyGrid& g, int cell) {
  const Vec2 p = g.centre(g.cellOf(cell));
  return nlohmann::json::array({p.x(), p.y()});
}

nlohmann::json mapInfo(const OccupancyGrid& g, const std::string& file, double clearance_m) {
  const double res = g.resolution();
  const double cell_area = res * res;
  long long counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < g.size(); ++i) ++counts[static_cast<int>(g.at(static_cast<int>(i)))];
  const Regions free = labelRegions(g, [&](int i) { return g.at(i) == CellState::kFree; });

  nlohmann::json j = jsonDocument("map-info");
  j["file"] = file;
  j["size_cells"] = {{"width", g.width()}, {"height", g.height()}};
  j["resolution_m"] = res;
  j["origin_m"] = {g.origin().x(), g.origin().y()};
  j["bounds_m"] = {{"min", {g.origin().x(), g.origin().y()}},
                   {"max", {g.origin().x() + g.width() * res, g.origin().y() + g.height() * res}}};
  j["cell_counts"] = {{"free", counts[0]}, {"occupied", counts[1]}, {"unknown", counts[2]}};
  j["free_area_m2"] = static_cast<double>(counts[0]) * cell_area;
  j["free_region_count"] = free.size.size();
  const int big = free.largest();
  j["largest_free_region"] =
      big < 0 ? nlohmann::json(nullptr)
              : nlohmann::json{{"cell_count", free.size[big]}, {"area_m2", free.size[big] * cell_area}};

  // Start/goal pairs: cells whose clearance holds the robot, in the largest region of such cells
  // (so it can drive between them), chosen far apart by steps: a double sweep gives a and b near
  // the region's diameter, c is the cell farthest from both.
  const std::vector<int> clear = clearanceCells(g);
  const double need_cells = clearance_m / res + 0.5;
  auto roomy = [&](int i) { return g.at(i) == CellState::kFree && clear[i] >= need_cells; };
  const Regions roomy_regions = labelRegions(g, roomy);
  j["clearance_m"] = clearance_m;
  j["suggested_pairs"] = nlohmann::json::array();
  const int region = roomy_regions.largest();
  if (region >= 0) {
    auto in_region = [&](int i) { return roomy_regions.label[i] == region; };
    const int seed = static_cast<int>(std::find(roomy_regions.label.begin(), roomy_regions.label.end(), region) -
                                      roomy_regions.label.begin());
    const int a = argmax(stepsFrom(g, seed, in_region));
    const std::vector<int> from_a = stepsFrom(g, a, in_region);
    const int b = argmax(from_a);
    const std::vector<int> from_b = stepsFrom(g, b, in_region);
    std::vector<int> nearest(g.size(), -1);
    for (std::size_t i = 0; i < g.size(); ++i) nearest[i] = std::min(from_a[i], from_b[i]);
    const int c = argmax(nearest);
    auto pair = [&](int s, int t, int steps) {
      j["suggested_pairs"].push_back({{"from_m", point(g, s)}, {"to_m", point(g, t)}, {"step_count", steps}});
    };
    if (b != a) pair(a, b, from_a[b]);
    if (nearest[c] > 0) {
      pair(a, c, from_a[c]);
      pair(b, c, from_b[c]);
    }
  }
  tidyNumbers(j, 6);
  return j;
}

void printInfo(const nlohmann::json& j) {
  std::printf("map %s: %d x %d cells of %.3f m, origin (%.2f, %.2f), bounds x [%.2f, %.2f] y [%.2f, %.2f] m\n",
              j["file"].get<std::string>().c_str(), j["size_cells"]["width"].get<int>(),
              j["size_cells"]["height"].get<int>(), j["resolution_m"].get<double>(), j["origin_m"][0].get<double>(),
              j["origin_m"][1].get<double>(), j["bounds_m"]["min"][0].get<double>(),
              j["bounds_m"]["max"][0].get<double>(), j["bounds_m"]["min"][1].get<double>(),
              j["bounds_m"]["max"][1].get<double>());
  std::printf("cells: %lld free (%.1f m2), %lld occupied, %lld unknown\n", j["cell_counts"]["free"].get<long long>(),
              j["free_area_m2"].get<double>(), j["cell_counts"]["occupied"].get<long long>(),
              j["cell_counts"]["unknown"].get<long long>());
  std::printf("free regions (8-connected): %zu", j["free_region_count"].get<std::size_t>());
  if (!j["largest_free_region"].is_null())
    std::printf(", the largest %.1f m2", j["largest_free_region"]["area_m2"].get<double>());
  std::printf("\n");
  if (j["suggested_pairs"].empty()) {
    std::printf("no free cell has %.2f m of clearance: no start/goal to suggest\n", j["clearance_m"].get<double>());
    return;
  }
  std::printf("far-apart start/goal pairs with %.2f m clearance:\n", j["clearance_m"].get<double>());
  for (const auto& p : j["suggested_pairs"]) {
    std::printf("  --from %g,%g --to %g,%g\n", p["from_m"][0].get<double>(), p["from_m"][1].get<double>(),
                p["to_m"][0].get<double>(), p["to_m"][1].get<double>());
  }
}

Runner setupMap(CLI::App& sub) {
  sub.require_subcommand(1);
  struct Options {
    std::string file;
    double clearance_m = 0.35;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* info = sub.add_subcommand("info", "Size, cells, free regions and usable start/goal pairs of a ROS map");
  info->add_option("MAP", o->file, "ROS map_server YAML")->required();
  info->add_option("--clearance", o->clearance_m, "robot radius for the suggested start/goal pairs (m)")
      ->check(finiteIn(0.0, 10.0))
      ->capture_default_str();
  info->add_flag("--json", o->json, "JSON output (schema manava.map-info/1, docs/cli.md)");
  info->footer("Example: manava map info data/maps/corridor_door_hall.yaml --json");
  return [o]() {
    const OccupancyGrid grid = navigation::loadRosMap(o->file);
    const nlohmann::json j = mapInfo(grid, o->file, o->clearance_m);
    if (o->json) {
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      printInfo(j);
    }
    return 0;
  };
}

MANAVA_COMMAND("map", "Inspect a ROS map: size, free space, regions, usable start/goal pairs", 45, setupMap);

}  // namespace
}  // namespace manava::cli
