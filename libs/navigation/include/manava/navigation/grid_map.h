// Occupancy grids in the ROS map_server format (PGM + YAML), the input of the socially-aware
// planner (thesis ch. 6.2.1; spec ch06 §13 "Inputs").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "manava/core/math.h"

namespace manava::navigation {

/// State of one grid cell after thresholding.
enum class CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

/// Integer cell coordinates; (0, 0) is the lower-left cell (ROS convention: image row H-1).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A 2-D occupancy grid with a metric frame M (the map frame of the YAML `origin`).
/// Cell (x, y) covers [origin + x*res, origin + (x+1)*res) along each axis (origin yaw is 0 here;
/// a non-zero yaw is rejected at load time). Unknown cells are treated as blocked by planners.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  /// All-free grid of `width` x `height` cells of `resolution_m` metres, lower-left corner at
  /// `origin_M`. @throws std::invalid_argument for non-positive sizes.
  OccupancyGrid(int width, int height, double resolution_m, Vec2 origin_M = Vec2::Zero());

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  std::size_t size() const { return cells_.size(); }

  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cellOf(int idx) const { return {idx % width_, idx / width_}; }
  CellState at(Cell c) const { return cells_[static_cast<std::size_t>(index(c))]; }
  CellState at(int idx) const { return cells_[static_cast<std::size_t>(idx)]; }
  void set(Cell c, CellState s) { cells_[static_cast<std::size_t>(index(c))] = s; }
  /// True for occupied or unknown cells and for everything outside the grid.
  bool blocked(Cell c) const { return !inside(c) || at(c) != CellState::kFree; }

  /// Cell containing the metric point p_M (may be outside the grid).
  Cell cellAt(const Vec2& p_M) const;
  /// Centre of a cell in metres, frame M.
  Vec2 centre(Cell c) const;
  /// Marks every cell whose centre lies within `radius_m` of `centre_M` as `state`.
  void fillDisc(const Vec2& centre_M, double radius_m, CellState state);
  /// Marks the axis-aligned rectangle [lo, hi] (metres, frame M) as `state`.
  void fillRect(const Vec2& lo_M, const Vec2& hi_M, CellState state);

  /// Name for messages and SVG titles (the YAML path when loaded).
  std::string name;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.05;
  Vec2 origin_ = Vec2::Zero();
  std::vector<CellState> cells_;
};

/// A free width × height area (metres, origin at 0) enclosed by one-cell walls: the open space of
/// replays, tests and benchmarks.
OccupancyGrid walledArea(double width_m, double height_m, double resolution_m = 0.05);

/// Reads a ROS map_server YAML (keys image, resolution, origin, negate, occupied_thresh,
/// free_thresh, optional mode) and its PGM image (P2 ASCII or P5 binary, maxval <= 255).
/// Occupancy p = (255 - v)/255 (negate 0) or v/255 (negate 1), both scaled by maxval;
/// p > occupied_thresh is occupied, p < free_thresh is free, anything else unknown
/// ("trinary" mode; "scale" and "raw" are read the same way for planning).
/// @throws InputError naming the file, line and key for bad YAML, missing or bad images.
OccupancyGrid loadRosMap(const std::filesystem::path& yaml_path);

/// Parses PGM bytes; `name` is used in messages. Row 0 of the image becomes the TOP row (y = H-1).
/// @throws InputError for malformed headers or truncated pixel data.
struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<std::uint8_t> pixels;  ///< row-major, image row 0 first
};
PgmImage parsePgm(const std::string& bytes, const std::string& name);

/// Writes a grid as a P5 PGM (free 254, occupied 0, unknown 205) plus its YAML, atomically.
void writeRosMap(const OccupancyGrid& grid, const std::filesystem::path& yaml_path);

}  // namespace manava::navigation
