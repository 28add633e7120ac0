// The exact reference of the place maps (the ground truth of the accuracy tests and the baseline
// of the benchmark): per see-state one ray from the eye to the centre of every cell inside the
// field of view and the view distance, per reach-state and hand one straight segment from each
// swept shoulder point to the centre of every cell within arm length and the yaw window, both
// against the scene's shapes (Embree), the agent itself transparent. A cell counts as seen /
// reached when the line meets nothing before it, or first meets a shape inside the cell itself
// (the grid's rule that the first occupied cell is seen). No grid, no reuse between states.
#include <algorithm>
#include <cmath>

#include "engine_internal.h"

namespace manava::perspective::detail {

namespace {

/// Casts `rays` towards `centres` (batched) and sets bit c of `yes` when the ray reaches cell c,
/// of `no` otherwise.
void classify(const WorkspaceGrid& grid, const world::RayCaster& rc, EntityId self, std::vector<world::Ray>& rays,
              std::vector<std::size_t>& cells, Bitset& yes, Bitset& no) {
  std::vector<world::RayHit> hits(rays.size());
  rc.castBatch(rays, hits, self);
  const double half = 0.5 * grid.cell() + 1e-6;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const std::size_t c = cells[i];
    bool reached = !hits[i].hit();
    if (!reached) {
      const Vec3 p = rays[i].origin.cast<double>() + static_cast<double>(hits[i].t) * rays[i].direction.cast<double>();
      reached = ((p - grid.center(c)).cwiseAbs().array() <= half).all();
    }
    (reached ? yes : no).set(c);
  }
  rays.clear();
  cells.clear();
}

world::Ray rayTo(const Vec3& o, const Vec3& p) {
  world::Ray r;
  const Vec3 v = p - o;
  const double d = v.norm();
  r.origin = o.cast<float>();
  r.direction = d > 1e-12 ? Vec3f(Vec3(v / d).cast<float>()) : Vec3f(Vec3f::UnitX());
  r.t_min = 0.0f;
  r.t_max = static_cast<float>(d);
  return r;
}

bool inYawWindow(const Vec3& v, double base_yaw, const ReachWindow& w, bool right) {
  if (std::hypot(v.x(), v.y()) < 1e-9) return true;
  const double phi = wrapAngle(std::atan2(v.y(), v.x()) - base_yaw);
  return right ? (phi >= -w.back_rad - 1e-9 && phi <= w.front_rad + 1e-9)
               : (phi >= -w.front_rad - 1e-9 && phi <= w.back_rad + 1e-9);
}

}  // namespace

void exactSeeMap(const ExactContext& ctx, const WorkspaceGrid& grid, const VirtualState& s, SeeResult& r) {
  const world::Agent& agent = ctx.scene.agent(ctx.agent);
  const auto& sem = agent.model->semantics;
  const std::size_t n = grid.cellCount();
  r.visible = Bitset(n);
  r.occluded = Bitset(n);
  const Vec3 eye = s.X_WE.translation();
  const Mat3 R_EW = s.X_WE.linear().transpose();
  const double max_d = ctx.params.max_view_distance;
  std::vector<world::Ray> rays;
  std::vector<std::size_t> cells;
  rays.reserve(4096);
  cells.reserve(4096);
  for (std::size_t c = 0; c < n; ++c) {
    const Vec3 p = grid.center(c);
    const Vec3 v = p - eye;
    const double d = v.norm();
    if (d > max_d || d < 1e-9 || !inFieldOfView(R_EW * v, 0.5 * sem.fov_h, 0.5 * sem.fov_v)) continue;
    rays.push_back(rayTo(eye, p));
    cells.push_back(c);
    if (rays.size() == 4096) classify(grid, ctx.caster, agent.entity, rays, cells, r.visible, r.occluded);
  }
  classify(grid, ctx.caster, agent.entity, rays, cells, r.visible, r.occluded);
}

void exactReachMap(const ExactContext& ctx, const WorkspaceGrid& grid, const VirtualState& s, ReachResult& out) {
  const world::Agent& agent = ctx.scene.agent(ctx.agent);
  const auto& arms = agent.model->semantics.arms;
  const std::size_t n = grid.cellCount();
  const ReachWindow w = windowFor(ctx.params, agent);
  const double yaw = baseYaw(agent.X_WB);
  out.reachable.assign(arms.size(), Bitset(n));
  out.obstructed.assign(arms.size(), Bitset(n));
  std::vector<world::Ray> rays;
  std::vector<std::size_t> cells;
  for (std::size_t h = 0; h < arms.size(); ++h) {
    const double radius = arms[h].reach_length * ctx.params.reach_scale;
    const bool right = arms[h].side != "left";
    for (const std::vector<Vec3>& step : s.p_WS_steps) {
      const Vec3& sh = step[h];
      // Only the cells of the box around the arm's sphere.
      std::array<int, 3> lo{}, hi{};
      const auto dims = grid.dims();
      for (int a = 0; a < 3; ++a) {
        const double l = (sh[a] - radius - grid.workspace().min[a]) / grid.cell();
        const double u = (sh[a] + radius - grid.workspace().min[a]) / grid.cell();
        lo[static_cast<std::size_t>(a)] = std::max(0, static_cast<int>(std::floor(l)));
        hi[static_cast<std::size_t>(a)] =
            std::min(dims[static_cast<std::size_t>(a)] - 1, static_cast<int>(std::floor(u)));
      }
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) {
            const std::size_t c = grid.index(i, j, k);
            const Vec3 v = grid.center(c) - sh;
            if (v.norm() > radius || !inYawWindow(v, yaw, w, right)) continue;
            rays.push_back(rayTo(sh, grid.center(c)));
            cells.push_back(c);
          }
      classify(grid, ctx.caster, agent.entity, rays, cells, out.reachable[h], out.obstructed[h]);
    }
    out.obstructed[h].subtract(out.reachable[h]);
  }
}

}  // namespace manava::perspective::detail
