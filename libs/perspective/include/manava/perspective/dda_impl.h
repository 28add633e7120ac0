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
    for (int a = 0; a < 3; ++a) {
      const double x = (p0[a] + t0 * d[a] - ws.min[a]) / c;
      int i = static_cast<int>(std::floor(x));
      i = std::clamp(i, 0, n[a] - 1);
      ijk_[a] = i;
      n_[a] = n[a];
      if (d[a] > 1e-15) {
        step_[a] = 1;
        t_delta_[a] = c / d[a];
        t_next_[a] = (ws.min[a] + (i + 1) * c - p0[a]) / d[a];
      } else if (d[a] < -1e-15) {
        step_[a] = -1;
        t_delta_[a] = -c / d[a];
        t_next_[a] = (ws.min[a] + i * c - p0[a]) / d[a];
      } else {
        step_[a] = 0;
        t_delta_[a] = kInf;
        t_next_[a] = kInf;
      }
      dstep_[a] = step_[a] * stride[a];
    }
    idx_ = grid.index(ijk_[0], ijk_[1], ijk_[2]);
    t_ = t0;
    tx_ = t_next_[0];
    ty_ = t_next_[1];
    tz_ = t_next_[2];
    return true;
  }
  std::size_t idx() const { return idx_; }
  double t() const { return t_; }
  /// Moves to the next cell; false at the end of the segment or the grid. The crossing times live
  /// in registers and the axis is chosen without branches (same choice and same arithmetic as
  /// indexing by axis: the smallest crossing, ties to the later axis as in marchSegment's rule).
  bool next() {
    const bool x_first = tx_ < ty_ ? tx_ < tz_ : false;
    const bool y_first = !(tx_ < ty_) && ty_ < tz_;
    const bool z_first = !x_first && !y_first;
    t_ = x_first ? tx_ : (y_first ? ty_ : tz_);
    if (t_ > t1_) return false;
    const int a = x_first ? 0 : (y_first ? 1 : 2);
    ijk_[a] += step_[a];
    if (ijk_[a] < 0 || ijk_[a] >= n_[a]) return false;
    idx_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(idx_) + dstep_[a]);
    tx_ = x_first ? tx_ + t_delta_[0] : tx_;
    ty_ = y_first ? ty_ + t_delta_[1] : ty_;
    tz_ = z_first ? tz_ + t_delta_[2] : tz_;
    return true;
  }

 private:
  int ijk_[3], step_[3], n_[3];
  std::ptrdiff_t dstep_[3];
  double t_next_[3], t_delta_[3];
  double t_ = 0, t1_ = 0;
  double tx_ = 0, ty_ = 0, tz_ = 0;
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
