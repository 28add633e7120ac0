// The discretised workspace of Mightability Analysis (thesis §4.2.1, §4.2.2, §5.2.2): per cell
// the occupying entity, support-surface cells with their supporting entity, container open sides.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "manava/core/bitset.h"
#include "manava/core/ids.h"
#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/world/scene.h"

namespace manava::perspective {

/// Grid set-up parameters.
struct GridParams {
  /// Shape sampling step as a fraction of the cell (points at most this far apart mark cells).
  /// 0.5 keeps 3 cm thin objects (tapes) in the grid; the original code sampled at 0.75 cell
  /// (original_code_parameters.md §3).
  double sample_fraction = 0.5;
  /// Facets whose normal is within this angle of vertical are support candidates (5°, §3.1).
  double support_normal_tolerance_rad = deg2rad(5.0);

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("sample_fraction", p.sample_fraction, params::between(0.05, 1));  // > 1 loses thin objects; tiny: unbounded work
    v("support_normal_tolerance_deg", p.support_normal_tolerance_rad, params::degrees(params::between(0, 45)));
  }
};

/// A 3D grid over the scene's workspace box. Cell (i, j, k) covers
/// [min + (i, j, k) * cell, min + (i + 1, j + 1, k + 1) * cell); index = i + nx * (j + ny * k).
/// Owner priority when several entities touch a cell: object > furniture > agent (an agent's own
/// cells, skipped by its own rays, never punch holes into furniture), then the entity with fewer
/// cells (an object inside or under another keeps its cells), then the name: never the order of
/// the scene file.
class WorkspaceGrid {
 public:
  static constexpr std::int32_t kFree = -1;

  /// Voxelises every entity of `scene`. O(sampled points) ≈ volume / (0.5 cell)^3.
  WorkspaceGrid(const world::Scene& scene, const GridParams& params = {});

  const world::Workspace& workspace() const { return ws_; }
  std::array<int, 3> dims() const { return {nx_, ny_, nz_}; }
  std::size_t cellCount() const { return owner_.size(); }
  double cell() const { return ws_.cell; }

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx_) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny_) * static_cast<std::size_t>(k));
  }
  std::array<int, 3> coords(std::size_t idx) const {
    const int i = static_cast<int>(idx % static_cast<std::size_t>(nx_));
    const std::size_t r = idx / static_cast<std::size_t>(nx_);
    return {i, static_cast<int>(r % static_cast<std::size_t>(ny_)),
            static_cast<int>(r / static_cast<std::size_t>(ny_))};
  }
  bool inside(int i, int j, int k) const { return i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_; }
  /// Cell containing world point p; false when p is outside the workspace.
  bool cellOf(const Vec3& p_W, std::array<int, 3>& ijk) const;
  Vec3 center(std::size_t idx) const;

  /// Entity index occupying the cell, or kFree.
  std::int32_t owner(std::size_t idx) const { return owner_[idx]; }
  const std::vector<std::int32_t>& owners() const { return owner_; }
  /// Owners as one byte per cell (0 free, else entity index + 1) when the scene has fewer than 255
  /// entities (a quarter of the memory: the ray and reach loops stay in cache); empty otherwise.
  const std::vector<std::uint8_t>& ownerCodes() const { return owner8_; }
  const Bitset& occupied() const { return occupied_; }
  /// Every cell an entity touches (including cells another entity owns).
  const Bitset& cellsOf(EntityId e) const { return cells_[e.value()]; }
  /// Cells just above horizontal support facets (the free layer on the table top).
  const Bitset& supportCells() const { return support_; }
  /// Supporting entity of a support cell, or kFree.
  std::int32_t supportOwner(std::size_t idx) const { return support_owner_[idx]; }
  /// Support cells of one entity.
  const Bitset& supportCellsOf(EntityId e) const { return support_of_[e.value()]; }
  /// Cells of container openings (horizontal open sides, §5.2.2) and of one container.
  const Bitset& openSideCells() const { return open_; }
  const Bitset& openSideCellsOf(EntityId e) const { return open_of_[e.value()]; }

  /// Re-voxelises one entity after it moved (scene holds the new pose). Cost O(its cells).
  /// @returns the cells whose owner changed (old ∪ new footprint).
  Bitset updateEntity(const world::Scene& scene, EntityId e);

 private:
  void voxelise(const world::Scene& scene, EntityId e, Bitset& out) const;
  void extractSupports(const world::Scene& scene, EntityId e);
  void resolveOwner(std::size_t idx);
  /// Whether entity a takes a shared cell from entity b (see the class comment).
  bool before(std::size_t a, std::size_t b) const;

  world::Workspace ws_;
  GridParams params_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::int32_t> owner_;
  std::vector<std::uint8_t> owner8_;
  std::vector<std::uint8_t> priority_;   ///< per entity: 0 object, 1 furniture, 2 agent
  std::vector<std::size_t> cell_count_;  ///< per entity: cells it touches
  std::vector<std::string> names_;
  Bitset occupied_;
  std::vector<Bitset> cells_;
  Bitset support_, open_;
  std::vector<std::int32_t> support_owner_;
  std::vector<Bitset> support_of_, open_of_;
};

/// Visits the cells a segment crosses, in order, with the 3D DDA of Amanatides & Woo (1987):
/// f(cell_index, t_enter) for every cell of the grid the segment p0 + t·d, t ∈ [0, t_max], passes
/// through (d need not be unit; t in units of |d|). Stops early when f returns false. The segment
/// is clipped to the grid box first. Allocation-free.
template <class F>
void marchSegment(const WorkspaceGrid& grid, const Vec3& p0, const Vec3& d, double t_max, F&& f);

}  // namespace manava::perspective

#include "manava/perspective/dda_impl.h"
