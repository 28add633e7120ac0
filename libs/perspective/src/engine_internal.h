// Private pieces of the perspective engine shared by its .cpp files.
#pragma once

#include <vector>

#include "manava/perspective/perspective_engine.h"
#include "manava/world/collision.h"

namespace manava::perspective::detail {

/// One cell offset of a reach stencil, with the previous cell on the straight line from the
/// shoulder cell (a ray tree: parents always come first, sorted by distance).
struct StencilEntry {
  int dx, dy, dz;
  int parent;   ///< index into the stencil, -1 for the origin
  float dist;   ///< m
};

/// All cells within the arm's radius and shoulder yaw window, relative to the shoulder cell.
struct ReachStencil {
  double radius = 0;
  double yaw = 0;  ///< base yaw it was built for
  int half = 0;    ///< offsets lie in [-half, half]^3
  std::vector<StencilEntry> entries;
  std::vector<int> lut;  ///< (dx+half) + side*((dy+half) + side*(dz+half)) -> entry or -1
  int lookup(int dx, int dy, int dz) const {
    const int side = 2 * half + 1;
    if (std::abs(dx) > half || std::abs(dy) > half || std::abs(dz) > half) return -1;
    return lut[static_cast<std::size_t>((dx + half) + side * ((dy + half) + side * (dz + half)))];
  }
};

ReachStencil buildStencil(double radius, double cell, double base_yaw, const ReachWindow& w, bool right);
ReachWindow windowFor(const PerspectiveParams& p, const world::Agent& a);
double baseYaw(const Pose& X_WB);

/// Builds the feasible virtual states of one agent (collision-limited sweeps).
std::vector<VirtualState> enumerateStates(const world::Scene& scene, AgentId agent,
                                          const world::CollisionWorld& collision, const PerspectiveParams& params,
                                          const EffortHierarchy& hierarchy, const EffortCapLevels& caps);

/// Scratch buffers for the visibility fans (reused between calls: no allocation when warm).
struct SeeScratch {
  std::vector<int> through, hit, nrays;
  std::vector<float> occl;
};

/// Computes the see-results of the given states of one agent (same eye point shares one fan).
void computeSee(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent,
                const std::vector<VirtualState>& states, const std::vector<int>& which,
                const PerspectiveParams& params, bool naive, std::vector<SeeResult>& out, SeeScratch& scratch);

/// Groups see-states sharing an eye point (greedy, in order): the fan-sharing rule of computeSee.
std::vector<std::vector<int>> groupByEye(const std::vector<VirtualState>& states, const std::vector<int>& which,
                                         double share_distance);

/// Computes one reach-state for every arm.
void computeReach(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent, const VirtualState& s,
                  const std::vector<ReachStencil>& stencils, bool naive, ReachResult& out,
                  std::vector<std::int32_t>& blocker_scratch);

/// Whether a straight segment from p to the centre of cell `target` is free of occupied cells
/// other than those of `self` and `target_owner`.
bool segmentFree(const WorkspaceGrid& grid, const Vec3& p, std::size_t target, std::int32_t self,
                 std::int32_t target_owner);

}  // namespace manava::perspective::detail

namespace manava::perspective {
/// Engine internals: collision world, reach stencils, scratch buffers.
struct PerspectiveEngine::Impl {
  explicit Impl(const world::Scene& s) : collision(s) {}
  world::CollisionWorld collision;
  std::vector<std::vector<detail::ReachStencil>> stencils;  ///< [agent][arm]
  detail::SeeScratch see_scratch;
  std::vector<std::int32_t> blocker;
  std::vector<Aabb> entity_boxes;  ///< at the last computation, for change tests
};
}  // namespace manava::perspective
