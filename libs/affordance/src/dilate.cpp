// Exact sphere dilation of a cell set through the squared Euclidean distance transform: one 1D
// lower-envelope pass per axis (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled
// Functions", 2012). Used for the object-size growth of §5.2.4.1, where the radius (2·l) spans
// many cells and a per-cell stencil would cost |m| · r³.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry_internal.h"

namespace manava::affordance {

namespace {

// In place: d[i] = min_j (f[j] + (i − j)²) over a line of n samples with stride `stride`.
void envelope(double* d, int n, std::size_t stride, std::vector<double>& f, std::vector<int>& v,
              std::vector<double>& z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) f[static_cast<std::size_t>(i)] = d[static_cast<std::size_t>(i) * stride];
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[static_cast<std::size_t>(q)] == kInf) continue;
    double s = -kInf;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      s = ((f[static_cast<std::size_t>(q)] + q * q) - (f[static_cast<std::size_t>(p)] + p * p)) / (2.0 * (q - p));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = k == 0 ? -kInf : s;
    z[static_cast<std::size_t>(k) + 1] = kInf;
  }
  if (k < 0) return;  // the whole line is infinite
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(j) + 1] < q) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    d[static_cast<std::size_t>(q) * stride] = f[static_cast<std::size_t>(p)] + (q - p) * (q - p);
  }
}

}  // namespace

Bitset dilateBySphere(const Bitset& m, const std::array<int, 3>& dims, double cell, double radius) {
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  const std::size_t n = m.size();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  m.forEach([&](std::size_t i) { d[i] = 0.0; });
  const int longest = std::max({nx, ny, nz});
  std::vector<double> f(static_cast<std::size_t>(longest)), z(static_cast<std::size_t>(longest) + 1);
  std::vector<int> v(static_cast<std::size_t>(longest));
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx), sz = static_cast<std::size_t>(nx) * ny;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) envelope(d.data() + j * sy + k * sz, nx, sx, f, v, z);
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) envelope(d.data() + i * sx + k * sz, ny, sy, f, v, z);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) envelope(d.data() + i * sx + j * sy, nz, sz, f, v, z);
  const double r2 = (radius / cell) * (radius / cell) + 1e-9;
  Bitset out(n);
  for (std::size_t i = 0; i < n; ++i)
    if (d[i] <= r2) out.set(i);
  return out;
}

}  // namespace manava::affordance
