// Environment structure for the socially-aware planner (thesis §6.2.1; spec ch06 §2):
// distance transform, discrete Voronoi diagram, interesting cells and their boundary lines (IBLs)
// with clearance and topological labels, and the local update for a previously unknown obstacle.
#pragma once

#include <cstdint>
#include <vector>

#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/navigation/grid_map.h"

namespace manava::navigation {

/// Static topological label of an IBL (spec §2.3). Path-dependent labels (corridor entry/exit,
/// inactive, processed) are assigned by the planner (Algorithm .2).
enum class IblKind : std::uint8_t { kWide, kNarrow, kDoor, kCorridor };
const char* toString(IblKind k);

/// Parameters of the structure extraction. The thesis gives no numbers (spec §15 "GAP"); the
/// defaults are the spec §2.2/§2.3 interpretations, documented per field.
struct StructureParams {
  double ic_angle_tolerance_deg = 20.0;  ///< |∠P1 C P2 − 180°| bound for an interesting cell (spec §2.2 step 3: 10–20°)
  double voronoi_min_angle_deg = 90.0;  ///< two nearest sites count as "different" beyond this angle (spec §2.2 step 2)
  double ibl_spacing_m = 0.6;           ///< thinning: no two IBL midpoints closer than this (spec §2.2 step 5)
  double narrow_width_m = 2.5;          ///< T_narrow: IBLs shorter than this are narrow (spec §2.3, GAP → 2.5 m)
  double corridor_min_length_m = 3.0;   ///< L_min: a run of parallel narrow IBLs this long is a corridor
  double corridor_parallel_deg = 15.0;  ///< IBLs of one corridor differ by less than this in direction
  double door_probe_m = 1.0;            ///< a door has wide space this far on both sides
  double corner_window_m = 0.25;  ///< half-size of the window that tests an IBL end for a convex (occluding) corner
  /// Side of a cell of the coarse level used by coarse-to-fine search (not in the thesis: a
  /// speed device for fine grids; 0.2 m = 4 LAAS cells, 16 at 4x upsampling).
  double coarse_cell_m = 0.2;

  /// rules.yaml `structure:` (angles stay in degrees here, so no unit conversion).
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("ic_angle_tolerance_deg", p.ic_angle_tolerance_deg, params::range(0, 90, true));
    v("voronoi_min_angle_deg", p.voronoi_min_angle_deg, params::range(0, 180, true));
    v("ibl_spacing_m", p.ibl_spacing_m, params::positive());
    v("narrow_width_m", p.narrow_width_m, params::positive());
    v("corridor_min_length_m", p.corridor_min_length_m, params::positive());
    v("corridor_parallel_deg", p.corridor_parallel_deg, params::range(0, 90, true));
    v("door_probe_m", p.door_probe_m, params::positive());
    v("corner_window_m", p.corner_window_m, params::positive());
    v("coarse_cell_m", p.coarse_cell_m, params::positive());
  }
};

/// Distance of every cell to the nearest blocked cell and that cell (the "site").
/// Blocked = occupied or unknown. Exact Euclidean distance between cell centres, computed by the
/// linear-time separable EDT of Felzenszwalb & Huttenlocher (a column pass, then the lower
/// envelope of parabolas per row); on equal distances the site is the one that pass picks, the
/// same for a full build and an incremental update.
struct DistanceField {
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  std::vector<float> dist_m;       ///< metres from the cell centre to the nearest site centre; 0 on blocked cells
  std::vector<std::int32_t> site;  ///< index of the nearest blocked cell, -1 when the grid has none
  /// The column pass: row of the nearest blocked cell in the cell's own column, -1 when none
  /// (kept so that an edit re-runs only the columns and rows it touches).
  std::vector<std::int32_t> column_row;
};

/// One interesting boundary line (IBL): the segment P1P2 between the two opposite nearest
/// obstacle points of an interesting cell, trimmed to the obstacle surfaces. Frame M, metres.
struct Ibl {
  int id = 0;
  Vec2 p1_M = Vec2::Zero();
  Vec2 p2_M = Vec2::Zero();
  Vec2 mid_M = Vec2::Zero();
  double length_m = 0.0;  ///< the local clearance (spec §2.1)
  IblKind kind = IblKind::kWide;
  bool p1_convex_corner = false;  ///< end P1 lies on a convex (occluding) wall corner (for S.4)
  bool p2_convex_corner = false;
  int component = -1;  ///< id of the corridor run this IBL belongs to (kCorridor only)
};

/// The coarse level of the structure (coarse-to-fine search, cost_field.h): the grid in blocks of
/// block x block cells, each with the largest clearance of its cells, so "some cell of this block
/// can hold the robot" is one comparison.
struct CoarseLevel {
  int block = 0;  ///< fine cells per coarse cell side
  int width = 0;
  int height = 0;
  std::vector<float> max_clearance_m;  ///< per coarse cell, row-major
  int coarseIndex(Cell fine) const { return (fine.y / block) * width + fine.x / block; }
};

/// Everything the planner needs about the static environment.
/// Invalidated (must be rebuilt or updated) when the grid changes.
struct Structure {
  DistanceField field;
  std::vector<std::uint8_t> voronoi;      ///< 1 for Voronoi cells, per grid index
  std::vector<std::uint8_t> interesting;  ///< 1 for interesting cells
  std::vector<Ibl> ibls;
  std::vector<std::int32_t> ibl_at;  ///< IBL id rasterized per cell (4-connected lines), -1 elsewhere
  CoarseLevel coarse;
  StructureParams params;
  /// Process-unique stamp, renewed by buildStructure and by every updateStructureLocal; caches
  /// derived from the structure (GoalCostField) compare it. Copies share it (same content).
  std::uint64_t revision = 0;

  /// Clearance (metres) of a metric point: distance to the nearest blocked cell, 0 outside the grid.
  double clearance(const OccupancyGrid& grid, const Vec2& p_M) const;
};

/// Full distance transform of `grid`.
DistanceField computeDistanceField(const OccupancyGrid& grid);

/// Builds distance field, Voronoi cells, ICs, thinned and labelled IBLs.
/// O(N) for the field and the cell tests; the IBL steps are near-linear in the interesting cells.
Structure buildStructure(const OccupancyGrid& grid, const StructureParams& params = {});

/// A window of cells [lo, hi], inclusive.
struct CellWindow {
  Cell lo;
  Cell hi;
  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
};

/// Incremental rebuild after cells inside `edited` changed state in `grid`, either way (an
/// obstacle seen, moved or removed). The result equals buildStructure(grid, s.params) exactly,
/// field by field (tested after random edits): only the columns crossing the edit re-run the EDT
/// column pass, only the rows whose column data changed re-run the row pass, Voronoi/IC tests
/// re-run in the bounding box of changed sites grown by one cell, and the IBLs (a pure function
/// of the interesting cells) are re-extracted. Returns the reclassified window (empty: nothing
/// changed). A structure of another grid size is rebuilt in full.
CellWindow updateStructure(Structure& s, const OccupancyGrid& grid, CellWindow edited);

/// updateStructure for the bounding box of `new_blocked` (cells that became occupied; `grid`
/// already contains them), e.g. a previously unknown obstacle (spec §2.4/§7).
CellWindow updateStructureLocal(Structure& s, const OccupancyGrid& grid, const std::vector<Cell>& new_blocked);

}  // namespace manava::navigation
