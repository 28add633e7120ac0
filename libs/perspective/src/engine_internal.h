// Private pieces of the perspective engine shared by its .cpp files.
#pragma once

#include <array>
#include <limits>
#include <unordered_map>
#include <vector>

#include "manava/perspective/perspective_engine.h"
#include "manava/world/collision.h"
#include "manava/world/raycast.h"

namespace manava::perspective::detail {

/// One cell offset of a reach stencil, with the previous cell on the straight line from the
/// shoulder cell (a ray tree: parents always come first, sorted by distance).
struct StencilEntry {
  int dx, dy, dz;
  int parent;  ///< index into the stencil, -1 for the origin
  float dist;  ///< m
};

/// All cells within the arm's radius and shoulder yaw window, relative to the shoulder cell.
struct ReachStencil {
  double radius = 0;
  double yaw = 0;                        ///< base yaw it was built for
  double cell = 0, back = 0, front = 0;  ///< grid cell and window it was built for
  bool right = true;
  int half = 0;  ///< offsets lie in [-half, half]^3
  std::vector<StencilEntry> entries;
  std::vector<int> lut;                    ///< (dx+half) + side*((dy+half) + side*(dz+half)) -> entry or -1
  std::vector<std::ptrdiff_t> lin;         ///< per entry: dx + nx*(dy + ny*dz) on the grid it was built for
  std::vector<int> child_start, children;  ///< CSR of the ray tree: children of entry i
  int lookup(int dx, int dy, int dz) const {
    const int side = 2 * half + 1;
    if (std::abs(dx) > half || std::abs(dy) > half || std::abs(dz) > half) return -1;
    return lut[static_cast<std::size_t>((dx + half) + side * ((dy + half) + side * (dz + half)))];
  }
};

ReachStencil buildStencil(double radius, double cell, double base_yaw, const ReachWindow& w, bool right,
                          const std::array<int, 3>& dims);

/// Nonzero words of a cell set (an entity's cells are a few hundred words of a 180 000-cell grid):
/// intersection counts against full-grid bitsets without touching the empty words.
struct SparseCells {
  std::vector<std::uint32_t> word;
  std::vector<Bitset::Word> mask;
  void build(const Bitset& b);
  std::size_t countAnd(const Bitset& o) const {
    std::size_t n = 0;
    const auto& w = o.words();
    for (std::size_t k = 0; k < word.size(); ++k) n += static_cast<std::size_t>(std::popcount(mask[k] & w[word[k]]));
    return n;
  }
  bool intersects(const Bitset& o) const {
    const auto& w = o.words();
    for (std::size_t k = 0; k < word.size(); ++k)
      if (mask[k] & w[word[k]]) return true;
    return false;
  }
};

/// One stencil walk: what one hand reaches from one shoulder cell. Reach states are unions of
/// walks (one per distinct shoulder cell of their sweep); walks are shared between states.
/// Bits are stored for the words the stencil cube covers only.
struct ReachWalk {
  int hand = 0;
  std::array<int, 3> o{};  ///< shoulder cell
  std::size_t lo = 0;      ///< first word of the window
  std::vector<Bitset::Word> reach, obst;
  bool testReach(std::size_t c) const { return bitIn(reach, c); }
  bool testObst(std::size_t c) const { return bitIn(obst, c); }
  bool bitIn(const std::vector<Bitset::Word>& w, std::size_t c) const {
    const std::size_t k = (c >> 6);
    if (k < lo || k >= lo + w.size()) return false;
    return (w[k - lo] >> (c & 63)) & 1u;
  }
};

/// The walks of one agent and which walks every reach state unites.
struct ReachCache {
  std::vector<ReachWalk> walks;  ///< pool: the first `used` are live
  std::size_t used = 0;
  std::unordered_map<std::uint64_t, int> by_key;           ///< (hand, shoulder cell) -> walk
  std::vector<std::vector<std::vector<int>>> state_walks;  ///< [reach state][hand] -> walks
  std::vector<std::int32_t> blk;                           ///< walk scratch
  bool valid = false;  ///< walks match the results (false after the naive reference)
  void clear() {
    used = 0;
    by_key.clear();
    state_walks.clear();
  }
};

/// What the reach computation reads besides the state.
struct ReachContext {
  const WorkspaceGrid& grid;
  const world::Scene& scene;
  AgentId agent;
  const std::vector<ReachStencil>& stencils;
  const std::vector<SparseCells>& entity_cells;
};
ReachWindow windowFor(const PerspectiveParams& p, const world::Agent& a);
double baseYaw(const Pose& X_WB);

/// Builds the feasible virtual states of one agent (collision-limited sweeps). `swept` receives the
/// bounds of the upper-torso geometry over every configuration the sweeps tested: an entity that
/// stays outside it cannot change the states.
std::vector<VirtualState> enumerateStates(const world::Scene& scene, AgentId agent,
                                          const world::CollisionWorld& collision, const PerspectiveParams& params,
                                          const EffortHierarchy& hierarchy, const EffortCapLevels& caps,
                                          Aabb* swept = nullptr);

/// Scratch buffers of the see propagation (reused between calls: no allocation when warm).
struct SeeScratch {
  std::vector<float> light;   ///< [cell]: light a cell passes on (0..1), see visibility.cpp
  std::vector<int> order[3];  ///< per axis: cell indices outward from the eye's
  struct Axis {
    int s;    ///< step away from the eye (-1, 0, +1)
    float w;  ///< upwind weight |centre - eye| on this axis (0 on the eye's index)
    bool in;  ///< whether the upwind neighbour lies in the grid
  };
  std::vector<float> wx, ones;  ///< per x index: upwind weight; 1 (light from outside the grid)
  std::vector<float> ra, rb;    ///< per x index of the current row: light = ra * upwind x + rb
  Bitset self_cells;            ///< cells the agent owns
};

/// See-states sharing an eye point: one visibility propagation serves them all (it does not
/// depend on where the head looks); each member keeps only the cells inside its field of view.
struct SeeFan {
  std::vector<int> members;  ///< state indices
  Vec3 eye = Vec3::Zero();
  std::vector<Mat3> R_MW;                       ///< [member]: world -> member eye frame
  int lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};  ///< cell index box of its view region
  int e[3] = {0, 0, 0};                         ///< the eye's cell
  /// Cells of the light pass: per row (in the pass's order) the index range [i0, i1] near a view cone.
  struct Span {
    std::ptrdiff_t row;  ///< index of cell (0, j, k)
    int j, k, i0, i1;
  };
  std::vector<Span> spans;
  std::vector<float> light;  ///< the pass's light on the span cells, in span order (for updates)
  Bitset seen;               ///< cells receiving enough light
};
struct SeeFans {
  std::vector<SeeFan> fans;
  bool valid = false;
};

/// What the see computation reads besides the states.
struct SeeContext {
  const WorkspaceGrid& grid;
  const world::Scene& scene;
  AgentId agent;
  const PerspectiveParams& params;
  const std::vector<SparseCells>& entity_cells;
};

/// Computes the see-results of the states `which` (same eye point shares one fan) and records the
/// fans; out is indexed by state.
void computeSee(const SeeContext& ctx, const std::vector<VirtualState>& states, const std::vector<int>& which,
                std::vector<SeeResult>& out, SeeScratch& scratch, SeeFans& fans);
/// After cells inside `box` changed owner: recomputes the see maps of every fan whose view region
/// holds the box and writes the results (result_of[state], null for none). Returns false when the
/// caller must recompute the agent's see itself. `changed` receives the state indices whose maps
/// changed.
bool updateSee(const SeeContext& ctx, const Aabb& box, SeeFans& fans, SeeScratch& scratch,
               const std::vector<SeeResult*>& result_of, std::vector<int>& changed);

/// Groups see-states sharing an eye point (greedy, in order): the fan-sharing rule of computeSee.
std::vector<std::vector<int>> groupByEye(const std::vector<VirtualState>& states, const std::vector<int>& which,
                                         double share_distance);

/// Computes one reach-state for every arm (the reference: one segment per cell, no reuse).
void naiveReach(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent, const VirtualState& s,
                const std::vector<ReachStencil>& stencils, ReachResult& out);
/// Computes reach-state k for every arm through the agent's walk cache (walks shared between states).
void computeReach(const ReachContext& ctx, const VirtualState& s, std::size_t k, ReachCache& cache, ReachResult& out);
/// (Re)walks one walk from its shoulder cell on the current grid.
void rewalk(const ReachContext& ctx, ReachWalk& w, ReachCache& cache);
/// After the cells `touched` changed owner: re-classifies the stencil cells whose line crosses
/// them in every walk, then the changed cells and every object of each reach result.
/// Returns whether any reach bit changed (`moved`: the entities whose cells changed).
bool updateReach(const ReachContext& ctx, const std::vector<std::size_t>& touched, const std::vector<EntityId>& moved,
                 ReachCache& cache, std::vector<ReachResult>& results);
/// Per-object status and obstructors of hand h of a reach result from its bitsets and walks.
/// `only`: recompute just these objects (null: all).
void finishReachHand(const ReachContext& ctx, const ReachCache& cache, const std::vector<int>& walks, std::size_t h,
                     ReachResult& out, const std::vector<EntityId>* only = nullptr);
/// Builds a reach result from its walks (bitsets, per-object status, obstructors).
void composeReach(const ReachContext& ctx, const ReachCache& cache, const std::vector<std::vector<int>>& walks,
                  ReachResult& out);

/// Whether a straight segment from p to the centre of cell `target` is free of occupied cells
/// other than those of `self` and `target_owner`.
bool segmentFree(const WorkspaceGrid& grid, const Vec3& p, std::size_t target, std::int32_t self,
                 std::int32_t target_owner);

/// Points on every entity's surface, just inside it: the targets of the exact object tests.
struct ObjectSamples {
  std::vector<std::vector<Vec3>> pts;  ///< [entity], world frame
  void build(const world::Scene& scene, EntityId e);
};

/// What the exact object tests read.
struct ExactContext {
  const world::Scene& scene;
  AgentId agent;
  const PerspectiveParams& params;
  const world::RayCaster& caster;
  const ObjectSamples& samples;
};

/// Whether direction v (eye frame, +x forward) lies in a field of view of half angles h, v.
bool inFieldOfView(const Vec3& v_E, double half_h, double half_v);

/// Whether an eye at X_WE sees a sample of `target` (full field of view, view distance), and
/// whether a shoulder reaches one within `radius` by a free straight segment (displacement).
bool seesAnySample(const ExactContext& ctx, const Pose& X_WE, EntityId target);
bool reachesAnySample(const ExactContext& ctx, const Vec3& shoulder, double radius, EntityId target);

/// Object verdicts of one see-state by rays aimed at the objects' samples (status, score,
/// occluders nearest first); visible_cells and fov_fraction are left as they are.
void exactSeeObjects(const ExactContext& ctx, const VirtualState& s, SeeResult& r);

/// The exact reference of one see-state's place map (a ray per cell centre in the field of view).
void exactSeeMap(const ExactContext& ctx, const WorkspaceGrid& grid, const VirtualState& s, SeeResult& r);
/// The exact reference of one reach-state's place maps (a segment per cell and swept shoulder).
void exactReachMap(const ExactContext& ctx, const WorkspaceGrid& grid, const VirtualState& s, ReachResult& out);

/// What one shoulder point reaches of one entity: the nearest free sample, or the blockers.
struct PointReach {
  bool done = false, blocked = false;
  float free_dist = std::numeric_limits<float>::infinity();
  std::vector<std::pair<std::int32_t, float>> blockers;  ///< entity, distance of its first hit
};
/// Per (hand, exact shoulder point) and entity, shared between the reach states of one agent.
struct ExactReachCache {
  std::unordered_map<std::uint64_t, std::size_t> index;
  std::vector<std::vector<PointReach>> points;
  std::vector<std::pair<double, const Vec3*>> cand;
  void clear() {
    index.clear();
    points.clear();
  }
  const PointReach& get(const ExactContext& ctx, std::size_t hand, const Vec3& shoulder, std::size_t e);
};
/// Object verdicts of one reach-state for every hand by straight segments to the samples.
void exactReachObjects(const ExactContext& ctx, const VirtualState& s, ExactReachCache& cache, ReachResult& out);

}  // namespace manava::perspective::detail

namespace manava::perspective {
/// Engine internals: collision world, reach stencils, scratch buffers.
struct PerspectiveEngine::Impl {
  explicit Impl(const world::Scene& s) : collision(s), caster(s) {}
  world::CollisionWorld collision;
  world::RayCaster caster;                                  ///< exact object tests
  detail::ObjectSamples samples;                            ///< [entity]: surface points
  std::vector<detail::ExactReachCache> exact_reach;         ///< [agent]
  std::vector<std::vector<detail::ReachStencil>> stencils;  ///< [agent][arm]
  std::vector<detail::ReachCache> reach_cache;              ///< [agent]
  std::vector<detail::SparseCells> entity_cells;            ///< [entity]: grid.cellsOf
  std::vector<detail::SeeFans> see_fans;                    ///< [agent]
  std::vector<Aabb> swept;                                  ///< [agent]: upper-torso bounds over the state sweeps
  detail::SeeScratch see_scratch;
  std::vector<Aabb> entity_boxes;  ///< at the last computation, for change tests
  /// What the grid, collision and ray structures were built or last updated from: entity poses
  /// and agent bases and joints (computeAll() brings them up to date with the scene).
  std::vector<Pose> synced_pose;
  std::vector<std::pair<Pose, Eigen::VectorXd>> synced_agent;
};
}  // namespace manava::perspective
