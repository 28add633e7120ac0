// Inline body of marchSegment (workspace_grid.h): the 3D DDA over the workspace grid.
#pragma once

#include <cmath>
#include <limits>

namespace manava::perspective {

/// The DDA of marchSegment as an explicit cursor, for loops that change what they do per cell
/// along the way (visits exactly the cells marchSegment visits, in the same order, with the same t).
class DdaCursor {
 public:
  /// False when the segment misses the grid (no cell to visit).
  bool start(const WorkspaceGrid& grid, const Vec3& p0, const Vec3& d, double t_max) {
    const world::Workspace& ws = grid.workspace();
    const auto n = grid.dims();
    const double c = ws.cell;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double t0 = 0.0;
    t1_ = t_max;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-15) {
        if (p0[a] < ws.min[a] || p0[a] >= ws.min[a] + n[a] * c) return false;
      } else {
        double ta = (ws.min[a] - p0[a]) / d[a];
        double tb = (ws.min[a] + n[a] * c - p0[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1_ = std::min(t1_, tb);
      }
    }
    if (t0 > t1_) return false;
    const std::ptrdiff_t stride[3] = {1, static_cast<std::ptrdiff_t>(n[0]), static_cast<std::ptrdiff_t>(n[0]) * n[1]};
    double t_next[3], t_delta[3];
    int rem[3];
    std::ptrdiff_t dstep[3];
    int ijk[3];
    for (int a = 0; a < 3; ++a) {
      const double x = (p0[a] + t0 * d[a] - ws.min[a]) / c;
      int i = static_cast<int>(std::floor(x));
      i = std::clamp(i, 0, n[a] - 1);
      ijk[a] = i;
      if (d[a] > 1e-15) {
        rem[a] = n[a] - 1 - i;
        dstep[a] = stride[a];
        t_delta[a] = c / d[a];
        t_next[a] = (ws.min[a] + (i + 1) * c - p0[a]) / d[a];
      } else if (d[a] < -1e-15) {
        rem[a] = i;
        dstep[a] = -stride[a];
        t_delta[a] = -c / d[a];
        t_next[a] = (ws.min[a] + i * c - p0[a]) / d[a];
      } else {
        rem[a] = 0;
        dstep[a] = 0;
        t_delta[a] = kInf;
        t_next[a] = kInf;
      }
    }
    idx_ = grid.index(ijk[0], ijk[1], ijk[2]);
    t_ = t0;
    tx_ = t_next[0];
    ty_ = t_next[1];
    tz_ = t_next[2];
    dtx_ = t_delta[0];
    dty_ = t_delta[1];
    dtz_ = t_delta[2];
    rx_ = rem[0];
    ry_ = rem[1];
    rz_ = rem[2];
    dx_ = dstep[0];
    dy_ = dstep[1];
    dz_ = dstep[2];
    return true;
  }
  /// Where start() puts a segment that begins inside the grid: false when p0 is outside
  /// [min, min + n * cell) on some axis; else its cell, as start() computes it (t0 = 0).
  static bool cellOf(const WorkspaceGrid& grid, const Vec3& p0, int ijk[3]) {
    const world::Workspace& ws = grid.workspace();
    const auto n = grid.dims();
    const double c = ws.cell;
    for (int a = 0; a < 3; ++a) {
      if (!(p0[a] >= ws.min[a] && p0[a] < ws.min[a] + n[a] * c)) return false;
      const double x = (p0[a] - ws.min[a]) / c;  // start(): p0 + 0 * d, the same up to the sign of a zero
      ijk[a] = std::clamp(static_cast<int>(std::floor(x)), 0, n[a] - 1);
    }
    return true;
  }
  /// start() for a p0 inside the grid whose cell is ijk (from cellOf): the entry time is 0 and
  /// the entry cell known, so only the far face of each axis is intersected. Same state and
  /// answer as start().
  bool startInside(const WorkspaceGrid& grid, const Vec3& p0, const Vec3& d, double t_max, const int ijk[3]) {
    const world::Workspace& ws = grid.workspace();
    const auto n = grid.dims();
    const double c = ws.cell;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    t1_ = t_max;
    const std::ptrdiff_t stride[3] = {1, static_cast<std::ptrdiff_t>(n[0]), static_cast<std::ptrdiff_t>(n[0]) * n[1]};
    double t_next[3], t_delta[3];
    int rem[3];
    std::ptrdiff_t dstep[3];
    for (int a = 0; a < 3; ++a) {
      const int i = ijk[a];
      if (d[a] > 1e-15) {
        t1_ = std::min(t1_, (ws.min[a] + n[a] * c - p0[a]) / d[a]);
        rem[a] = n[a] - 1 - i;
        dstep[a] = stride[a];
        t_delta[a] = c / d[a];
        t_next[a] = (ws.min[a] + (i + 1) * c - p0[a]) / d[a];
      } else if (d[a] < -1e-15) {
        t1_ = std::min(t1_, (ws.min[a] - p0[a]) / d[a]);
        rem[a] = i;
        dstep[a] = -stride[a];
        t_delta[a] = -c / d[a];
        t_next[a] = (ws.min[a] + i * c - p0[a]) / d[a];
      } else {
        if (std::abs(d[a]) >= 1e-15)
          t1_ = std::min(t1_, std::max((ws.min[a] - p0[a]) / d[a], (ws.min[a] + n[a] * c - p0[a]) / d[a]));
        rem[a] = 0;
        dstep[a] = 0;
        t_delta[a] = kInf;
        t_next[a] = kInf;
      }
    }
    idx_ = grid.index(ijk[0], ijk[1], ijk[2]);
    t_ = 0.0;
    tx_ = t_next[0];
    ty_ = t_next[1];
    tz_ = t_next[2];
    dtx_ = t_delta[0];
    dty_ = t_delta[1];
    dtz_ = t_delta[2];
    rx_ = rem[0];
    ry_ = rem[1];
    rz_ = rem[2];
    dx_ = dstep[0];
    dy_ = dstep[1];
    dz_ = dstep[2];
    return !(0.0 > t1_);
  }
  std::size_t idx() const { return idx_; }
  double t() const { return t_; }
  /// Moves to the next cell; false at the end of the segment or the grid. The axis is the one of
  /// the smallest crossing time, ties to the later axis as in marchSegment's rule. All state is
  /// scalar (no arrays indexed by axis), so the loop keeps it in registers; leaving the grid is a
  /// per-axis count of the cells left in the step direction instead of a two-sided index check.
  bool next() {
    if (tx_ < ty_) {
      if (tx_ < tz_) return advance(tx_, dtx_, rx_, dx_);
      return advance(tz_, dtz_, rz_, dz_);
    }
    if (ty_ < tz_) return advance(ty_, dty_, ry_, dy_);
    return advance(tz_, dtz_, rz_, dz_);
  }

 private:
  bool advance(double& t_next, double t_delta, int& rem, std::ptrdiff_t dstep) {
    t_ = t_next;
    if (t_ > t1_) return false;
    if (rem == 0) return false;
    --rem;
    idx_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(idx_) + dstep);
    t_next += t_delta;
    return true;
  }

  double t_ = 0, t1_ = 0;
  double tx_ = 0, ty_ = 0, tz_ = 0;
  double dtx_ = 0, dty_ = 0, dtz_ = 0;
  int rx_ = 0, ry_ = 0, rz_ = 0;
  std::ptrdiff_t dx_ = 0, dy_ = 0, dz_ = 0;
  std::size_t idx_ = 0;
};

template <class F>
void marchSegment(const WorkspaceGrid& grid, const Vec3& p0, const Vec3& d, double t_max, F&& f) {
  DdaCursor cur;
  if (!cur.start(grid, p0, d, t_max)) return;
  do {
    if (!f(cur.idx(), cur.t())) return;
  } while (cur.next());
}

}  // namespace manava::perspective
